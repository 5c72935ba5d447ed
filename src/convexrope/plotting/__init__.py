"""The paper's figures for any polygon (matplotlib; extra ``[plot]``).

Each ``plot_*`` function draws one kind of figure on a matplotlib ``Axes``
(a new one when ``ax`` is None) and returns the axes; :func:`figure` lays
several kinds out on one :class:`~matplotlib.figure.Figure` and
:func:`save` writes it.  Every function takes a :class:`~convexrope.Ropes`
or anything :func:`convexrope.ropes` accepts.

=============  ================================================================
kind           what is drawn
=============  ================================================================
``polygon``    the polygon, its convex hull, hidden vertices
``ccw-tree``   the looped tree of CCW convex ropes (Figs. 5-6)
``cw-tree``    the looped tree of CW convex ropes
``vertex``     for one vertex: its CCW and CW ropes, cardioid hull (Fig. 4),
               free arc and the two obstructing vertices (Fig. 2), and the
               shadow construction with clearances (Fig. 7)
``arcs``       every visible vertex with its free arc; hidden vertices
``grasps``     the best grasps as gripper jaws with palm (Fig. 1)
=============  ================================================================

Every artist carries a ``gid`` naming what it shows (``"hull"``,
``"rope-ccw"``, ``"jaw"``, ...; see :data:`GIDS`), so tests and users can find
it (``ax.findobj(lambda a: a.get_gid() == "hull")``); SVG output keeps them
as element ids.
"""

from __future__ import annotations

import math

import numpy as np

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


def _mpl():
    try:
        import matplotlib  # noqa: F401
        from matplotlib.figure import Figure  # noqa: F401
    except ImportError:  # pragma: no cover - depends on the environment
        from ..errors import MissingDependencyError

        raise MissingDependencyError(
            "figures need matplotlib: pip install 'convexrope[plot]'") from None
    import matplotlib

    return matplotlib


def _as_ropes(r):
    from ..core import Ropes, ropes

    return r if isinstance(r, Ropes) else ropes(r)


def _new_ax(ax):
    if ax is not None:
        return ax
    _mpl()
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
    _mpl()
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
    _mpl()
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
    _mpl()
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


def _grasp_dicts(grasps):
    if hasattr(grasps, "to_dicts"):
        return grasps.to_dicts()
    return list(grasps)


def _num(v):
    if isinstance(v, str):
        return math.inf if v == "inf" else -math.inf if v == "-inf" else float(v)
    return math.nan if v is None else float(v)


def draw_grasp(ax, r, g: dict, color, rank: int | None = None, finger_length=math.inf,
               label=None):
    """One grasp (a dict as in ``Grasps.to_dicts()``) as two jaws and a palm;
    returns the corners of the drawing (for the axis limits).

    The fingertips are at the grasp's ``pose`` (midway between them) and
    ``width`` apart along ``closing``; each finger runs back from its tip
    against ``approach`` for ``finger_length`` (when infinite: to behind the
    part) and is drawn as a bar on the side of its finger line away from the
    part (outside for a squeeze, inside the pocket for an expansion); the
    palm joins the two finger bases."""
    _mpl()
    from matplotlib.patches import Polygon as MPolygon

    u = np.asarray(g["approach"], dtype=float)
    u = u / math.hypot(*u)
    c = np.asarray(g["closing"], dtype=float)
    c = c / math.hypot(*c)
    s = _scale(r)
    thick = 0.025 * s
    pose = np.asarray([_num(v) for v in g["pose"][:2]])
    half = 0.5 * _num(g["width"])
    tips = [pose - half * c, pose + half * c]
    fl = _num(finger_length)
    if not (math.isfinite(fl) and fl > 0):
        back = float((r.vertices @ u).min()) - 0.06 * s  # behind the whole part
        fl = float(pose @ u) - back
    fl = max(fl, thick)
    out = -1.0 if g.get("kind") != "expansion" else 1.0  # finger 0's bar side along c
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
    pts = np.vstack([np.asarray(ct["points"], dtype=float).reshape(-1, 2)
                     for ct in g["contacts"]])
    ax.scatter(pts[:, 0], pts[:, 1], s=28, color=color, edgecolor="black", lw=0.6,
               zorder=10, gid="contact")
    if rank is not None:
        at = (b0 + b1) / 2 - u * 2.6 * thick
        ax.annotate(f"#{rank}", at, ha="center", va="center", fontsize=8, color=color,
                    fontweight="bold", zorder=10, gid="grasp-label")
    return np.vstack([np.array(corners), palm, [(b0 + b1) / 2 - u * 4 * thick]])


def distinct_grasps(gs: list) -> list:
    """The grasps (dicts) with a pair of contacts not seen before, in order:
    drops the same grasp approached from the opposite side."""
    seen = set()
    out = []
    for g in gs:
        key = frozenset(tuple(sorted(ct["vertices"])) for ct in g["contacts"]), g["kind"]
        if key not in seen:
            seen.add(key)
            out.append(g)
    return out


def grasp_label(rank: int, g: dict) -> str:
    surf = "-".join(c["surface"] for c in g["contacts"])
    return f"#{rank} {g['kind']} ({surf}), width {_num(g['width']):.3g}"


def plot_grasps(grasps, ax=None, *, ropes=None, top=3, labels="auto", finger_length=None,
                distinct=False, title=None):
    """The ``top`` best grasps (a :class:`~convexrope.grasp.Grasps` or its
    ``to_dicts()``) drawn as parallel jaws with a palm (Fig. 1); rank 1 is
    the best.  ``ropes`` is needed when ``grasps`` is a list of dicts.  With
    ``distinct``, a grasp on the same contacts as a better one (the same
    grasp approached from the other side) is left out."""
    r = ropes if ropes is not None else getattr(grasps, "ropes", None)
    if r is None:
        raise ValueError("plot_grasps needs ropes= when given grasp dicts")
    r = _as_ropes(r)
    if finger_length is None:
        finger_length = getattr(getattr(grasps, "gripper", None), "finger_length", math.inf)
    gs = _grasp_dicts(grasps)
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


def expand_kinds(kinds) -> list[str]:
    """Kinds with the shorthands ``all`` and ``trees`` expanded, in order."""
    if isinstance(kinds, str):
        kinds = [kinds]
    out: list[str] = []
    for k in kinds:
        k = k.lower()
        if k == "all":
            add = list(KINDS)
        elif k == "trees":
            add = ["ccw-tree", "cw-tree"]
        elif k in KINDS:
            add = [k]
        else:
            raise ValueError(f"unknown figure kind {k!r}: known kinds are "
                             f"{', '.join(KINDS)}, trees, all")
        out += [a for a in add if a not in out]
    return out


def figure(r, kinds=("polygon",), *, vertex=None, grasps=None, top=3, distinct=False,
           labels="auto", size=None, dpi=100, ncols=None, title=None, **grasp_kw):
    """A :class:`~matplotlib.figure.Figure` with one panel per kind.

    Parameters
    ----------
    r : Ropes or vertices
    kinds : str or sequence of str
        Panels from :data:`KINDS` (``"all"``, ``"trees"`` shorthands).
    vertex : int, optional
        The vertex of the ``vertex`` panel (default :func:`default_vertex`).
    grasps : Grasps or list of dicts, optional
        For the ``grasps`` panel; computed with :func:`convexrope.grasps`
        and ``grasp_kw`` (``gripper=``, ``angle_tol=``, ``kinds=``) if not given.
    top : int
        How many grasps to draw, best first.
    distinct : bool
        Leave out grasps on the same contacts as a better one.
    size : (width, height) in inches, optional
        Default: :func:`panel_size` per panel.
    """
    _mpl()
    from matplotlib.figure import Figure

    r = _as_ropes(r)
    kinds = expand_kinds(kinds)
    n = len(kinds)
    ncols = ncols or (n if n <= 3 else (2 if n == 4 else 3))
    nrows = math.ceil(n / ncols)
    if size is None:
        pw, ph = panel_size(r)
        size = (pw * ncols, ph * nrows)
    fig = Figure(figsize=size, dpi=dpi, layout="constrained")
    for k, kind in enumerate(kinds):
        ax = fig.add_subplot(nrows, ncols, k + 1)
        if kind == "polygon":
            plot_polygon(r, ax, labels=labels)
        elif kind in ("ccw-tree", "cw-tree"):
            plot_tree(r, kind[:-5], ax, labels=labels)
        elif kind == "vertex":
            plot_vertex(r, vertex, ax, labels=labels)
        elif kind == "arcs":
            plot_arcs(r, ax, labels=labels)
        elif kind == "grasps":
            if grasps is None:
                from ..grasp.planner import grasps as find_grasps

                grasps = find_grasps(r, **grasp_kw)
            plot_grasps(grasps, ax, ropes=r, top=top, labels=labels, distinct=distinct)
    if title:
        fig.suptitle(title, fontsize=12)
    return fig


def save(fig, path, *, dpi=None, format=None) -> None:  # noqa: A002
    """Write ``fig`` (PNG, SVG or PDF by the extension of ``path``, or
    ``format``); the image is exactly the figure's size times ``dpi``."""
    _settle(fig)
    fig.savefig(path, dpi=dpi if dpi is not None else fig.dpi, format=format,
                facecolor="white", metadata=None)


def _settle(fig) -> None:
    """Let constrained layout converge: the legends below the axes are only
    measured once drawn, so draw twice before saving."""
    if fig.get_layout_engine() is None:
        return
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    canvas.draw()
    canvas.draw()
