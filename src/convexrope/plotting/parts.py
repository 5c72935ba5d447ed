"""Figures of 3D mesh sections and image silhouettes (matplotlib; extra ``[plot]``).

:func:`mesh_figure` draws a :class:`~convexrope.parts.mesh.MeshAnalysis`,
:func:`image_figure` an :class:`~convexrope.parts.image.ImageAnalysis`; both
reuse the planar grasp drawing of :mod:`convexrope.plotting.grasps`.
"""

from __future__ import annotations

import math
import os

import numpy as np

from .grasps import draw_grasp, grasp_label, plot_grasps
from .style import COLORS, require_matplotlib

__all__ = ["image_figure", "jaw_segments", "mesh_figure"]


def jaw_segments(g, polygon_3d: np.ndarray, finger_length: float, margin: float):
    """3D polylines of the two fingers and the palm of a lifted grasp.

    The fingers run from the tips (at the pose depth) back along the approach
    by ``finger_length``, or, for unlimited fingers, to ``margin`` behind the
    section polygon ``polygon_3d``; the palm joins their bases.

    Parameters
    ----------
    g : convexrope.parts.frames.Grasp3D
    polygon_3d : (n, 3) array
    finger_length, margin : float

    Returns
    -------
    (fingers, palm)
        Two (2, 3) arrays (tip, base) and the (2, 3) palm segment.
    """
    tips = g.tips
    if math.isfinite(finger_length):
        back = finger_length
    else:
        back = float((tips[0] @ g.approach) - (polygon_3d @ g.approach).min()) + margin
    bases = tips - back * g.approach
    fingers = [np.array([tips[k], bases[k]]) for k in range(2)]
    palm = np.array([bases[0], bases[1]])
    return fingers, palm


def mesh_figure(analysis, *, top: int = 3, max_sections: int = 3, size=None, dpi=100):
    """A Figure of a mesh analysis: one panel per section and a 3D view.

    The first ``max_sections`` sections get a panel each with their best
    ``top`` grasps (:func:`~convexrope.plotting.plot_grasps`); the last panel
    is a 3D view of the mesh, the section polygons and the best ``top``
    grasps overall (fingers drawn from the tips back along the approach, the
    palm joining their bases).

    Parameters
    ----------
    analysis : convexrope.parts.mesh.MeshAnalysis
    top : int
    max_sections : int
    size : (width, height) in inches, optional
        Default: 4.8 inches per panel, 5.4 high.
    dpi : int

    Returns
    -------
    matplotlib.figure.Figure
    """
    require_matplotlib()
    from matplotlib.figure import Figure
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    secs = list(analysis.sections[:max_sections])
    n = len(secs) + 1
    if size is None:
        size = (4.8 * n, 5.4)
    fig = Figure(figsize=size, dpi=dpi, layout="constrained")
    for k, s in enumerate(secs):
        ax = fig.add_subplot(1, n, k + 1)
        plot_grasps(
            s.grasps, ax, ropes=s.ropes, top=top,
            title=f"section {s.index}: {s.plane.label or s.plane.describe()}, "
                  f"piece {s.piece.piece}",
        )
        ax.title.set_fontsize(8)
    ax3 = fig.add_subplot(1, n, n, projection="3d")
    mesh = analysis.mesh
    tri = np.asarray(mesh.triangles)
    many = len(tri) > 4000
    coll = Poly3DCollection(tri, facecolor="#bbbbbb", edgecolor="none" if many else "#aaaaaa",
                            linewidths=0.15, alpha=0.2)
    coll.set_gid("mesh")
    ax3.add_collection3d(coll)
    for s in analysis.sections:
        p = s.piece.polygon_3d
        p = np.vstack([p, p[:1]])
        ax3.plot(p[:, 0], p[:, 1], p[:, 2], color="#222222", lw=1.6, gid="section")
    lo, hi = mesh.bounds
    margin = 0.08 * float(np.linalg.norm(hi - lo))
    fl = float(analysis.gripper.finger_length)
    pal = COLORS["grasps"]
    for r, g in enumerate(analysis.grasps[:top]):
        col = pal[r % len(pal)]
        fingers, palm = jaw_segments(g, analysis.sections[g.section].piece.polygon_3d, fl,
                                     margin)
        for f in fingers:
            ax3.plot(f[:, 0], f[:, 1], f[:, 2], color=col, lw=3, gid="jaw")
        ax3.plot(palm[:, 0], palm[:, 1], palm[:, 2], color=col, lw=3, gid="palm",
                 label=f"#{r + 1} {g.kind}, width {g.width:.3g}")
        fp = g.finger_points
        ax3.scatter(fp[:, 0], fp[:, 1], fp[:, 2], color=col, edgecolor="black", s=30,
                    gid="contact", depthshade=False)
    ext = np.array([lo, hi])
    ctr = ext.mean(axis=0)
    half = 0.5 * float((hi - lo).max()) * 1.15 or 1.0
    ax3.set_xlim(ctr[0] - half, ctr[0] + half)
    ax3.set_ylim(ctr[1] - half, ctr[1] + half)
    ax3.set_zlim(ctr[2] - half, ctr[2] + half)
    ax3.set_box_aspect((1, 1, 1))
    ax3.set_xlabel("x")
    ax3.set_ylabel("y")
    ax3.set_zlabel("z")
    ax3.set_title(f"{os.path.basename(str(analysis.info['source']))}: {analysis.mode}",
                  fontsize=9)
    if analysis.grasps:
        ax3.legend(loc="upper left", fontsize=7)
    return fig


def image_figure(analysis, *, top: int = 3, size=None, dpi=100):
    """A Figure of an image analysis: the image with every contour overlaid.

    Each contour's polygon, its visible vertices (hidden ones as crosses)
    and its best ``top`` grasps (drawn by
    :func:`~convexrope.plotting.draw_grasp`) are drawn over the faded
    picture, in output units with y down as in the image.

    Parameters
    ----------
    analysis : convexrope.parts.image.ImageAnalysis
    top : int
        Grasps drawn per contour.
    size : (width, height) in inches, optional
        Default: 7 inches wide, high as the image's aspect asks.
    dpi : int

    Returns
    -------
    matplotlib.figure.Figure
    """
    require_matplotlib()
    from matplotlib.figure import Figure

    h, w = analysis.shape
    s = analysis.scale
    if size is None:
        asp = h / max(w, 1)
        size = (7.0, max(3.5, min(10.0, 7.0 * asp)) + 0.8)
    fig = Figure(figsize=size, dpi=dpi, layout="constrained")
    ax = fig.add_subplot(1, 1, 1)
    img = analysis.image
    ext = (-0.5 * s, (w - 0.5) * s, (h - 0.5) * s, -0.5 * s)
    # the picture is shown faded, so that the overlays stay readable
    if img.ndim == 2 or (img.ndim == 3 and img.shape[2] == 1):
        ax.imshow(np.asarray(img).reshape(h, w), cmap="gray", extent=ext, interpolation="nearest",
                  alpha=0.45, gid="image")
    else:
        ax.imshow(img, extent=ext, interpolation="nearest", alpha=0.45, gid="image")
    corners = [np.array([[ext[0], ext[2]], [ext[1], ext[3]]])]
    pal = COLORS["grasps"]
    rank = 0
    for c in analysis.contours:
        p = np.vstack([c.polygon, c.polygon[:1]])
        ax.plot(p[:, 0], p[:, 1], color="#0072B2", lw=1.2, gid="polygon")
        vis = c.ropes.visible
        ax.scatter(c.polygon[vis, 0], c.polygon[vis, 1], s=10, color="#0072B2", zorder=5,
                   gid="visible")
        if (~vis).any():
            ax.scatter(c.polygon[~vis, 0], c.polygon[~vis, 1], s=18, marker="x",
                       color="#D55E00", zorder=5, gid="hidden")
        fl = getattr(getattr(c.grasps, "gripper", None), "finger_length", math.inf)
        for g in list(c.grasps)[:top]:
            rank += 1
            corners.append(draw_grasp(
                ax, c.ropes, g, pal[(rank - 1) % len(pal)], rank=rank, finger_length=fl,
                label=grasp_label(rank, g)))
    allc = np.vstack(corners)
    lo, hi = allc.min(axis=0), allc.max(axis=0)
    pad = 0.02 * float((hi - lo).max())
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(hi[1] + pad, lo[1] - pad)  # y down, as in the image
    ax.set_aspect("equal")
    u = analysis.unit
    ax.set_xlabel(f"x ({u}) = column" + ("" if s == 1 else f" x {s:g}"))
    ax.set_ylabel(f"y ({u}) = row, down" + ("" if s == 1 else f" x {s:g}"))
    ax.set_title(f"{os.path.basename(analysis.source)}: {len(analysis.contours)} contour(s)",
                 fontsize=9)
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="outside lower center", fontsize=7,
                   ncols=min(2, len(handles)))
    return fig
