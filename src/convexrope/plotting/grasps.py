"""Grasps drawn as parallel jaws with a palm (Fig. 1; matplotlib).

Every function takes typed grasps: a :class:`~convexrope.grasp.Grasps` or
any sequence of :class:`~convexrope.grasp.Grasp`.
"""

from __future__ import annotations

import math

import numpy as np

from .style import (
    _TITLES,
    COLORS,
    _as_ropes,
    _finish,
    _legend,
    _new_ax,
    _scale,
    draw_part,
    require_matplotlib,
)

__all__ = ["distinct_grasps", "draw_grasp", "grasp_label", "plot_grasps"]


def draw_grasp(ax, r, g, color, rank: int | None = None, finger_length=math.inf,
               label=None):
    """One :class:`~convexrope.grasp.Grasp` as two jaws and a palm; returns
    the corners of the drawing (for the axis limits).

    The fingertips are at the grasp's ``pose`` (midway between them) and
    ``width`` apart along ``closing``; each finger runs back from its tip
    against ``approach`` for ``finger_length`` (when infinite: to behind the
    part) and is drawn as a bar on the side of its finger line away from the
    part (outside for a squeeze, inside the pocket for an expansion); the
    palm joins the two finger bases."""
    require_matplotlib()
    from matplotlib.patches import Polygon as MPolygon

    u = np.asarray(g.approach, dtype=float)
    u = u / math.hypot(*u)
    c = np.asarray(g.closing, dtype=float)
    c = c / math.hypot(*c)
    s = _scale(r)
    thick = 0.025 * s
    pose = np.asarray(g.pose[:2], dtype=float)
    half = 0.5 * float(g.width)
    tips = [pose - half * c, pose + half * c]
    fl = float(finger_length)
    if not (math.isfinite(fl) and fl > 0):
        back = float((r.vertices @ u).min()) - 0.06 * s  # behind the whole part
        fl = float(pose @ u) - back
    fl = max(fl, thick)
    out = -1.0 if g.kind != "expansion" else 1.0  # finger 0's bar side along c
    corners = []
    for k, tip in enumerate(tips):
        side = c * (out if k == 0 else -out) * thick
        base = tip - u * fl
        quad = np.array([tip, tip + side, base + side, base])
        ax.add_patch(MPolygon(quad, closed=True, facecolor=color, alpha=0.8,
                              edgecolor="black", lw=0.6, zorder=9, gid="jaw",
                              label=label if k == 0 else None))
        corners += [tip + side, base + side]
    b0, b1 = corners[1], corners[3]
    palm = np.array([b0, b1, b1 - u * thick, b0 - u * thick])
    ax.add_patch(MPolygon(palm, closed=True, facecolor=color, alpha=0.8,
                          edgecolor="black", lw=0.6, zorder=9, gid="palm"))
    pts = np.vstack([np.asarray(ct.points, dtype=float).reshape(-1, 2) for ct in g.contacts])
    ax.scatter(pts[:, 0], pts[:, 1], s=28, color=color, edgecolor="black", lw=0.6,
               zorder=10, gid="contact")
    if rank is not None:
        at = (b0 + b1) / 2 - u * 2.6 * thick
        ax.annotate(f"#{rank}", at, ha="center", va="center", fontsize=8, color=color,
                    fontweight="bold", zorder=10, gid="grasp-label")
    return np.vstack([np.array(corners), palm, [(b0 + b1) / 2 - u * 4 * thick]])


def distinct_grasps(gs) -> list:
    """The grasps with a pair of contacts not seen before, in order: drops
    the same grasp approached from the opposite side.

    >>> import convexrope
    >>> gs = convexrope.grasps([(0, 0), (4, 0), (4, 2), (0, 2)])
    >>> len(gs), len(distinct_grasps(gs))  # each pair of sides from both sides
    (4, 2)
    """
    seen = set()
    out = []
    for g in gs:
        key = frozenset(tuple(sorted(ct.vertices)) for ct in g.contacts), g.kind
        if key not in seen:
            seen.add(key)
            out.append(g)
    return out


def grasp_label(rank: int, g) -> str:
    """The legend entry of the grasp of rank ``rank``: kind, surfaces, width.

    >>> import convexrope
    >>> grasp_label(1, convexrope.grasps([(0, 0), (4, 0), (4, 2), (0, 2)])[0])
    '#1 squeeze (edge-edge), width 2'
    """
    surf = "-".join(c.surface for c in g.contacts)
    return f"#{rank} {g.kind} ({surf}), width {float(g.width):.3g}"


def plot_grasps(grasps, ax=None, *, ropes=None, top=3, labels="auto", finger_length=None,
                distinct=False, title=None):
    """The ``top`` best grasps drawn as parallel jaws with a palm (Fig. 1);
    rank 1 is the best.

    ``grasps`` is a :class:`~convexrope.grasp.Grasps` (which knows its ropes
    and gripper) or a sequence of :class:`~convexrope.grasp.Grasp`, best
    first (then ``ropes`` is needed).  With ``distinct``, a grasp on the same
    contacts as a better one (the same grasp approached from the other side)
    is left out."""
    r = ropes if ropes is not None else getattr(grasps, "ropes", None)
    if r is None:
        raise ValueError("plot_grasps needs ropes= when given a sequence of grasps")
    r = _as_ropes(r)
    if finger_length is None:
        finger_length = getattr(getattr(grasps, "gripper", None), "finger_length", math.inf)
    gs = list(grasps)
    if distinct:
        gs = distinct_grasps(gs)
    if top is not None:
        gs = gs[:top]
    ax = _new_ax(ax)
    draw_part(ax, r, labels=labels, hull=True, hidden=False, start=False)
    pal = COLORS["grasps"]
    corners = []
    for k in range(len(gs) - 1, -1, -1):  # best drawn last (on top)
        g = gs[k]
        corners.append(draw_grasp(ax, r, g, pal[k % len(pal)], rank=k + 1,
                                  finger_length=finger_length, label=grasp_label(k + 1, g)))
    if not gs:
        ax.annotate("no reachable grasp for this gripper", (0.5, 0.03),
                    xycoords="axes fraction", ha="center", fontsize=8, gid="grasp-label")
    ax = _finish(ax, r, title if title is not None else _TITLES["grasps"], legend=False,
                 pad=0.06, extra=np.vstack(corners) if corners else None)
    handles, lab = ax.get_legend_handles_labels()
    order = sorted(range(len(lab)), key=lambda i: (not lab[i].startswith("#"), lab[i]))
    if handles:
        _legend(ax, [handles[i] for i in order], [lab[i] for i in order], ncol=2)
    return ax
