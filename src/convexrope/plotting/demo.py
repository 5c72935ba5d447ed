"""The figure of ``convexrope demo`` (matplotlib)."""

from __future__ import annotations

from .grasps import plot_grasps
from .ropes import plot_arcs, plot_tree, plot_vertex
from .style import legend_inside, panel_size, require_matplotlib

__all__ = ["demo_figure"]


def demo_figure(parts: dict, grasps_by_part: dict, dpi=100):
    """The demo's figure of one or two parts.

    For the first part: its best distinct grasps (Fig. 1), a pocket
    vertex's ropes, free arc and shadows (Figs. 2, 4, 7), its CCW rope tree
    (Figs. 5-6) and its free arcs; for the second part (if any) its pocket
    vertex, in a tall panel on the right.

    Parameters
    ----------
    parts : dict of str to Ropes
        The parts by name, in order.
    grasps_by_part : dict of str to Grasps
        At least the first part's grasps.
    dpi : int

    Returns
    -------
    matplotlib.figure.Figure
    """
    require_matplotlib()
    from matplotlib.figure import Figure

    names = list(parts)
    first = names[0]
    r0 = parts[first]
    w, h = panel_size(r0)
    second = names[1] if len(names) > 1 else None
    extra = 0.0
    if second is not None:
        w2, h2 = panel_size(parts[second])
        extra = (2 * h) * (w2 / h2)
    fig = Figure(figsize=(2 * w + extra, 2 * h + 0.5), dpi=dpi, layout="constrained")
    gsp = fig.add_gridspec(2, 3 if second else 2,
                           width_ratios=[w, w, extra] if second else [w, w])
    plot_grasps(grasps_by_part[first], fig.add_subplot(gsp[0, 0]), top=3,
                distinct=True, title=f"{first}: best grasps (Fig. 1)")
    ax = plot_vertex(r0, None, fig.add_subplot(gsp[0, 1]))
    ax.set_title(f"{first}: " + ax.get_title(), fontsize=10)
    plot_tree(r0, "ccw", fig.add_subplot(gsp[1, 0]),
              title=f"{first}: CCW rope tree (Figs. 5-6)")
    plot_arcs(r0, fig.add_subplot(gsp[1, 1]),
              title=f"{first}: free arcs; hidden vertices")
    if second is not None:
        ax = plot_vertex(parts[second], None, fig.add_subplot(gsp[:, 2]))
        ax.set_title(f"{second}: " + ax.get_title(), fontsize=10)
        legend_inside(ax, "upper right")
    fig.suptitle("convexrope demo: reachable grasps and convex ropes", fontsize=12)
    return fig
