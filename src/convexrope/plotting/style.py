"""Shared look of every figure: colours, artist ids, axes set-up (matplotlib).

The constants (:data:`KINDS`, :data:`GIDS`, :data:`COLORS`,
:data:`LABEL_MAX_N`), :func:`require_matplotlib`, the axes helpers every
panel uses and :func:`draw_part`, the part under every panel.
"""

from __future__ import annotations

import numpy as np

from ..errors import require

KINDS = ("polygon", "ccw-tree", "cw-tree", "vertex", "arcs", "grasps")

#: The gid of every kind of artist drawn.
GIDS = (
    "polygon", "hull", "hidden", "vertex-label", "tree-ccw", "tree-cw", "hull-loop",
    "rope-ccw", "rope-cw", "cardioid", "free-arc", "free-ray", "obstructing", "target",
    "shadow-ray", "shadow-point", "shadow-edge", "clearance", "arc", "jaw", "palm",
    "contact", "grasp-label", "start",
)

#: Colours (Okabe-Ito, readable with colour-vision deficiencies).
COLORS = {
    "part": "#d9d9d9",
    "edge": "#333333",
    "hull": "#0072B2",
    "ccw": "#D55E00",
    "cw": "#009E73",
    "arc": "#56B4E9",
    "obstructing": "#CC79A7",
    "shadow": "#E69F00",
    "hidden": "#000000",
    "target": "#F0E442",
    "grasps": ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"),
}

#: Vertex numbers are drawn by default for polygons up to this many vertices.
LABEL_MAX_N = 40

_TITLES = {
    "polygon": "polygon and convex hull",
    "ccw-tree": "CCW convex rope tree (Figs. 5-6)",
    "cw-tree": "CW convex rope tree",
    "vertex": "vertex {j}: ropes, free arc, shadows (Figs. 2, 4, 7)",
    "arcs": "visible vertices and their free arcs",
    "grasps": "best grasps (Fig. 1)",
}



def require_matplotlib():
    """matplotlib, or a :class:`~convexrope.errors.MissingDependencyError`
    naming it and the ``plot`` extra."""
    require("matplotlib.figure", "plot", "drawing figures", "matplotlib")
    return require("matplotlib", "plot", "drawing figures")


def _as_ropes(r):
    from ..core import Ropes, ropes

    return r if isinstance(r, Ropes) else ropes(r)


def _new_ax(ax):
    if ax is not None:
        return ax
    require_matplotlib()
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6, 5), layout="constrained")
    return fig.add_subplot()


def _scale(r) -> float:
    v = r.vertices
    return float(max(np.ptp(v[:, 0]), np.ptp(v[:, 1]), 1e-300))


def _want_labels(r, labels) -> bool:
    if labels == "auto" or labels is None:
        return r.n <= LABEL_MAX_N
    return bool(labels)


def _outward(r) -> np.ndarray:
    """Unit directions pointing away from the part at each vertex (for labels)."""
    v = r.vertices
    prev = np.roll(v, 1, axis=0)
    nxt = np.roll(v, -1, axis=0)
    a = prev - v
    b = nxt - v
    a /= np.maximum(np.hypot(a[:, 0], a[:, 1]), 1e-300)[:, None]
    b /= np.maximum(np.hypot(b[:, 0], b[:, 1]), 1e-300)[:, None]
    cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    # In CCW order a vertex is convex when the turn prev->v->next is left,
    # i.e. when cross(a, b) < 0.
    convex = cross < 0 if r.input_ccw else cross > 0
    d = -(a + b)
    d[~convex] *= -1
    small = np.hypot(d[:, 0], d[:, 1]) < 1e-9
    if small.any():  # straight vertex: the edge normal pointing outside
        e = nxt - prev
        nrm = np.stack([e[:, 1], -e[:, 0]], axis=1) * (1 if r.input_ccw else -1)
        d[small] = nrm[small]
    d /= np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-300)[:, None]
    return d


def _finish(ax, r, title=None, legend=True, pad=0.12, extra=None):
    ax.set_aspect("equal", adjustable="box")
    v = r.vertices
    s = _scale(r)
    if extra is not None and len(extra):
        v = np.vstack([v, np.asarray(extra, dtype=float).reshape(-1, 2)])
    ax.set_xlim(v[:, 0].min() - pad * s, v[:, 0].max() + pad * s)
    ax.set_ylim(v[:, 1].min() - pad * s, v[:, 1].max() + pad * s)
    ax.grid(True, color="#eeeeee", lw=0.6, zorder=0)
    ax.set_axisbelow(True)
    if title:
        ax.set_title(title, fontsize=10)
    if legend:
        handles, lab = ax.get_legend_handles_labels()
        if handles:
            seen = {}
            for h, t in zip(handles, lab, strict=True):
                seen.setdefault(t, h)
            _legend(ax, list(seen.values()), list(seen.keys()))
    return ax


def _legend(ax, handles, labels, ncol=3):
    # Below the axes, a fixed distance (in font sizes) under the tick labels.
    ax.legend(handles, labels, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, 0.0),
              ncol=min(ncol, len(labels)), framealpha=0.9, borderaxespad=2.6,
              handlelength=1.6, columnspacing=1.2)


def legend_inside(ax, loc="upper right"):
    """Move an axes' legend (drawn below it by default) inside the axes."""
    leg = ax.get_legend()
    if leg is None:
        return
    handles = leg.legend_handles
    labels = [t.get_text() for t in leg.get_texts()]
    leg.remove()
    ax.legend(handles, labels, fontsize=7, loc=loc, framealpha=0.9)


def panel_size(r, width: float = 5.0) -> tuple[float, float]:
    """A panel's (width, height) in inches fitting the part's aspect ratio,
    with room for the title and the legend below."""
    v = r.vertices
    s = _scale(r)
    w = np.ptp(v[:, 0]) + 0.24 * s
    h = np.ptp(v[:, 1]) + 0.24 * s
    aspect = min(max(h / w, 0.45), 2.2)
    return (width, width * aspect * 0.92 + 1.3)


def draw_part(ax, r, *, labels="auto", hull=True, hidden=True, faint=False, start=True):
    """The part (filled polygon), optionally its hull, hidden vertices, the
    start vertex and vertex numbers."""
    require_matplotlib()
    from matplotlib.patches import Polygon as MPolygon

    v = r.vertices
    ax.add_patch(MPolygon(v, closed=True, facecolor=COLORS["part"],
                          edgecolor=COLORS["edge"], lw=1.0 if faint else 1.4,
                          alpha=0.8 if faint else 1.0, zorder=1, gid="polygon",
                          label="part"))
    if hull:
        h = v[np.append(r.hull, r.hull[0])]
        ax.plot(h[:, 0], h[:, 1], ls="--", lw=1.2, color=COLORS["hull"], zorder=2,
                gid="hull", label="convex hull")
    if hidden and len(r.hidden):
        hv = v[r.hidden]
        ax.scatter(hv[:, 0], hv[:, 1], marker="x", s=36, color=COLORS["hidden"], lw=1.5,
                   zorder=6, gid="hidden", label="hidden vertex")
    if start:
        ax.scatter([v[r.start, 0]], [v[r.start, 1]], marker="s", s=30,
                   facecolor="white", edgecolor=COLORS["edge"], zorder=6, gid="start",
                   label=f"start vertex {r.start}")
    if _want_labels(r, labels):
        d = _outward(r) * 0.035 * _scale(r)
        for j in range(r.n):
            ax.annotate(str(j), v[j] + d[j], ha="center", va="center", fontsize=7,
                        color="#222222", zorder=7, gid="vertex-label")
    return ax

