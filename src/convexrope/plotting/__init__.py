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

The panels live in :mod:`.ropes` (polygon, trees, vertex, arcs) and
:mod:`.grasps` (jaws), the figures of 3D sections and images in
:mod:`.parts` (:func:`mesh_figure`, :func:`image_figure`), the demo's in
:mod:`.demo` (:func:`demo_figure`); the colours and axes helpers in
:mod:`.style`.  Every public name is importable from here.
"""


from __future__ import annotations

import math

from .demo import demo_figure
from .grasps import distinct_grasps, draw_grasp, grasp_label, plot_grasps
from .parts import image_figure, jaw_segments, mesh_figure
from .ropes import default_vertex, plot_arcs, plot_polygon, plot_tree, plot_vertex
from .style import (
    COLORS,
    GIDS,
    KINDS,
    LABEL_MAX_N,
    _as_ropes,
    draw_part,
    legend_inside,
    panel_size,
    require_matplotlib,
)

__all__ = [
    "COLORS", "GIDS", "KINDS", "LABEL_MAX_N", "default_vertex", "demo_figure",
    "distinct_grasps", "draw_grasp", "draw_part", "expand_kinds", "figure", "grasp_label",
    "image_figure", "jaw_segments", "legend_inside", "mesh_figure", "panel_size",
    "plot_arcs", "plot_grasps", "plot_polygon", "plot_tree", "plot_vertex",
    "require_matplotlib", "save",
]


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
    grasps : Grasps or sequence of Grasp, optional
        For the ``grasps`` panel; computed with :func:`convexrope.grasps`
        and ``grasp_kw`` (``gripper=``, ``angle_tol=``, ``kinds=``) if not given.
    top : int
        How many grasps to draw, best first.
    distinct : bool
        Leave out grasps on the same contacts as a better one.
    size : (width, height) in inches, optional
        Default: :func:`panel_size` per panel.
    """
    require_matplotlib()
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
                from ..grasp import grasps as find_grasps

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
