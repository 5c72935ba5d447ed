"""The paper's panels of one polygon: the part and hull, the rope trees,
one vertex's constructions, the free arcs (matplotlib)."""

from __future__ import annotations

import math

import numpy as np

from .style import (
    _TITLES,
    COLORS,
    _as_ropes,
    _finish,
    _new_ax,
    _scale,
    draw_part,
    require_matplotlib,
)

__all__ = ["default_vertex", "plot_arcs", "plot_polygon", "plot_tree", "plot_vertex"]


def plot_polygon(r, ax=None, *, labels="auto", hull=True, hidden=True, title=None):
    """The polygon with its convex hull and hidden vertices."""
    r = _as_ropes(r)
    ax = _new_ax(ax)
    draw_part(ax, r, labels=labels, hull=hull, hidden=hidden)
    return _finish(ax, r, title if title is not None else _TITLES["polygon"])


def _arrow(ax, p, q, color, gid, lw=1.2, label=None, head=True):
    ax.annotate("", xy=q, xytext=p, zorder=4, gid=gid,
                arrowprops=dict(arrowstyle="-|>" if head else "-", color=color, lw=lw,
                                shrinkA=2, shrinkB=3, mutation_scale=9))
    if label:  # annotations do not enter the legend: add a proxy line
        ax.plot([], [], color=color, lw=lw, label=label, gid=gid)


def plot_tree(r, sense="ccw", ax=None, *, labels="auto", title=None):
    """The looped tree of the ``sense`` convex ropes (Figs. 5-6): an arrow from
    each visible vertex's source to the vertex; the loop around the hull
    (including ``source[start]``) is drawn thicker."""
    r = _as_ropes(r)
    ax = _new_ax(ax)
    draw_part(ax, r, labels=labels, hull=False, faint=True)
    color = COLORS[sense]
    v = r.vertices
    tree = r.tree(sense)
    hb = set(r.hull_boundary.tolist())
    gid = f"tree-{sense}"
    if len(tree) > 400:  # many vertices: lines instead of arrows
        from matplotlib.collections import LineCollection

        segs = [(v[p], v[c]) for c, p in tree]
        ax.add_collection(LineCollection(segs, colors=color, lw=0.6, zorder=4, gid=gid,
                                         label=f"{sense.upper()} source -> vertex"))
        loop = v[np.append(r.hull_boundary, r.hull_boundary[0])]
        ax.plot(loop[:, 0], loop[:, 1], color=COLORS["hull"], lw=1.6, zorder=4,
                gid="hull-loop", label="loop around the hull")
    else:
        first_loop = True
        first = True
        for c, p in tree:
            if c in hb and _on_loop(r, sense, c):
                _arrow(ax, v[p], v[c], COLORS["hull"], "hull-loop", lw=2.0,
                       label="loop around the hull" if first_loop else None)
                first_loop = False
            else:
                _arrow(ax, v[p], v[c], color, gid,
                       label=f"{sense.upper()} source -> vertex" if first else None)
                first = False
    return _finish(ax, r, title if title is not None else _TITLES[f"{sense}-tree"])


def _on_loop(r, sense, c) -> bool:
    """Whether vertex c's source edge is part of the hull loop of the tree."""
    src = r.ccw_source if sense == "ccw" else r.cw_source
    hb = r.hull_boundary.tolist()
    k = hb.index(c)
    nb = hb[k - 1] if sense == "ccw" else hb[(k + 1) % len(hb)]
    return int(src[c]) == nb


def default_vertex(r) -> int:
    """An instructive vertex for the ``vertex`` figure: among the visible
    vertices off the hull, one with a positive finite clearance behind it
    (so the shadow construction of Fig. 7 shows), the narrowest free arc
    first (the deepest in a pocket; ties: the smallest index); else the hull
    vertex after ``start``."""
    hb = set(r.hull_boundary.tolist())
    cand = [j for j in np.flatnonzero(r.visible).tolist() if j not in hb]
    if not cand:
        return int(r.hull[1 % len(r.hull)])
    width = r.arc_angles[:, 1] - r.arc_angles[:, 0]
    cl = np.stack([r.ccw_shadow.clearance, r.cw_shadow.clearance], axis=1)
    shows = ((cl > 0) & np.isfinite(cl)).any(axis=1)
    return int(min(cand, key=lambda j: (not shows[j], width[j], j)))


def plot_vertex(r, j=None, ax=None, *, rope=True, cardioid=True, arc=True, shadow=True,
                labels="auto", title=None):
    """Everything the paper constructs for one vertex ``j``: its CCW and CW
    convex ropes (Fig. 3) and cardioid hull (Fig. 4), its free arc with the
    two obstructing vertices a = CCW source and b = CW source (Fig. 2), and
    for each source the ray from the source through ``j`` to the shadowed
    edge with the clearance behind ``j`` (Fig. 7)."""
    require_matplotlib()
    from matplotlib.patches import Polygon as MPolygon
    from matplotlib.patches import Wedge

    r = _as_ropes(r)
    j = default_vertex(r) if j is None else r._check_vertex(j)
    ax = _new_ax(ax)
    draw_part(ax, r, labels=labels, hull=True, faint=True)
    v = r.vertices
    s = _scale(r)
    p = v[j]
    ax.scatter([p[0]], [p[1]], s=90, marker="o", facecolor=COLORS["target"],
               edgecolor="black", zorder=8, gid="target", label=f"vertex {j}")
    if not r.visible[j]:
        ax.annotate(f"vertex {j} is hidden: no convex rope", p, xytext=(0.5, 0.03),
                    textcoords="axes fraction", ha="center", fontsize=8, gid="target")
        return _finish(ax, r, title if title is not None else _TITLES["vertex"].format(j=j))
    a, b = int(r.ccw_source[j]), int(r.cw_source[j])
    if cardioid:
        ring = r.cardioid_hull(j)
        ax.add_patch(MPolygon(v[ring], closed=True, facecolor=COLORS["arc"], alpha=0.16,
                              edgecolor=COLORS["arc"], lw=0.8, zorder=0.5, gid="cardioid",
                              label="cardioid hull"))
    if rope:
        for sense in ("ccw", "cw"):
            path = v[r.rope(j, sense)]
            ax.plot(path[:, 0], path[:, 1], "-o", color=COLORS[sense], lw=2.0, ms=3.5,
                    zorder=5, gid=f"rope-{sense}", label=f"{sense.upper()} rope to {j}")
    if arc:
        a0, a1 = np.degrees(r.arc_angles[j])
        rad = 0.22 * s
        ax.add_patch(Wedge(p, rad, a0, a1, facecolor=COLORS["arc"], alpha=0.45,
                           edgecolor=COLORS["arc"], zorder=3, gid="free-arc",
                           label="free arc (visible from)"))
        for q in (a, b):
            d = v[q] - p
            d = d / math.hypot(*d)
            end = p + d * max(math.hypot(*(v[q] - p)), rad) * 1.15
            ax.plot([p[0], end[0]], [p[1], end[1]], ls=":", color=COLORS["obstructing"],
                    lw=1.2, zorder=4, gid="free-ray")
        ob = v[[a, b]]
        ax.scatter(ob[:, 0], ob[:, 1], s=70, marker="D", color=COLORS["obstructing"],
                   zorder=8, gid="obstructing", label="obstructing vertices a, b")
        for name, q in (("a", a), ("b", b)):
            d = v[q] - p
            at = v[q] + d / math.hypot(*d) * 0.06 * s  # beyond q, away from j
            ax.annotate(name, at, ha="center", va="center", fontsize=9,
                        fontweight="bold", color=COLORS["obstructing"], zorder=9,
                        gid="obstructing")
    if shadow:
        for sense, src, sh in (("ccw", a, r.ccw_shadow), ("cw", b, r.cw_shadow)):
            q = v[src]
            c = float(sh.clearance[j])
            if math.isinf(c):
                d = p - q
                d = d / math.hypot(*d)
                end = p + d * 0.35 * s
                ax.annotate("", xy=end, xytext=q, gid="shadow-ray", zorder=4,
                            arrowprops=dict(arrowstyle="-|>", color=COLORS["shadow"],
                                            lw=1.0, ls="--", mutation_scale=8))
                ax.annotate("escapes", end, fontsize=7, color=COLORS["shadow"],
                            gid="clearance")
                continue
            hit = sh.point[j]
            ax.plot([q[0], hit[0]], [q[1], hit[1]], ls="--", lw=1.0, color=COLORS["shadow"],
                    zorder=4, gid="shadow-ray", label="ray source -> vertex -> shadow")
            e = int(sh.edge[j])
            if e >= 0:
                ee = v[[e, (e + 1) % r.n]]
                ax.plot(ee[:, 0], ee[:, 1], lw=3.2, color=COLORS["shadow"], alpha=0.8,
                        zorder=4, gid="shadow-edge", label="shadowed edge")
            ax.scatter([hit[0]], [hit[1]], s=30, marker="o", color=COLORS["shadow"],
                       edgecolor="black", lw=0.5, zorder=8, gid="shadow-point")
            ax.plot([p[0], hit[0]], [p[1], hit[1]], lw=2.6, color=COLORS["shadow"],
                    solid_capstyle="butt", zorder=6, gid="clearance")
            mid = (p + hit) / 2
            ax.annotate(f"{sense.upper()} clearance {c:.3g}", mid,
                        xytext=(6, 8) if sense == "ccw" else (6, -14),
                        textcoords="offset points", fontsize=7, color="#8a5a00",
                        zorder=9, gid="clearance")
    return _finish(ax, r, title if title is not None else _TITLES["vertex"].format(j=j))


def plot_arcs(r, ax=None, *, labels="auto", radius=None, title=None):
    """Every externally visible vertex with a wedge over its free arc; hidden
    vertices crossed out."""
    require_matplotlib()
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Wedge

    r = _as_ropes(r)
    ax = _new_ax(ax)
    draw_part(ax, r, labels=labels, hull=False)
    s = _scale(r)
    rad = radius if radius is not None else (0.08 if r.n <= 60 else 0.03) * s
    wedges = []
    for j in np.flatnonzero(r.visible).tolist():
        a0, a1 = np.degrees(r.arc_angles[j])
        wedges.append(Wedge(r.vertices[j], rad, a0, a1))
    pc = PatchCollection(wedges, facecolor=COLORS["arc"], edgecolor="#2a7fb0", lw=0.5,
                         alpha=0.6, zorder=3, gid="arc")
    ax.add_collection(pc)
    ax.fill([], [], color=COLORS["arc"], alpha=0.6, label="free arc of a visible vertex",
            gid="arc")
    return _finish(ax, r, title if title is not None else _TITLES["arcs"])
