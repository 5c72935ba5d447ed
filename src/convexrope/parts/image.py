"""Silhouettes from images: outer contours, simplified, analysed (extra
``[image]``: scikit-image).

The paper (Sec. I) names image interpretation as an application of the
convex ropes.  :func:`analyse_image` takes a picture of a part (PNG, JPEG,
TIFF, anything ``skimage.io.imread`` reads, or an array), and

1. segments it (:func:`to_mask`): a binary image (at most two grey levels)
   is its own mask; otherwise the grey levels are thresholded, at Otsu's
   threshold by default or at a given fraction of full scale (0.5 is mid
   grey, whatever the bit depth).  ``object`` says which side is the part:
   ``"dark"`` (pixels below the threshold), ``"light"`` (above), or
   ``"auto"`` (the side that covers less of the image border: the
   background is what surrounds the part).  An alpha channel is segmented
   (the opaque part being the object) only when it cuts an object out of a
   transparent background, or when asked (``alpha="use"``); the channel
   used and why are reported (``segmentation["reason"]``);
2. extracts the outer contour of each 4-connected piece of the mask by
   marching squares (``skimage.measure.find_contours`` at level 0.5, the
   background taken as 8-connected), its holes filled (and counted);
3. simplifies it by Douglas-Peucker (``skimage.measure.approximate_polygon``)
   to ``tolerance`` pixels; if the result is not a simple polygon (checked
   exactly) the tolerance is halved until it is (the raw marching-squares
   contour is simple), and the tolerance used is reported;
4. analyses each polygon with :func:`convexrope.ropes` and
   :func:`convexrope.grasps` (by default with ``angle_tol`` =
   :data:`DEFAULT_ANGLE_TOL`, since contours from pixels are parallel only
   approximately).

Coordinates
-----------
Pixel ``(row, col)`` has its centre at ``x = col``, ``y = row``: x to the
right, **y down**, origin at the centre of the top-left pixel, as in the
image itself.  With ``scale`` (physical units per pixel) every coordinate,
width and gripper dimension is in physical units: ``(x, y) = scale * (col,
row)``.  The library's senses (``"ccw"``/``"cw"``) and orientations are those
of the x, y axes, so with y down a ``"ccw"`` turn looks clockwise on the
screen.  Polygons are reported with the library's usual conventions:
counterclockwise in (x, y) and starting at the lexicographically smallest
vertex.

Steps 1-3 live in :mod:`.silhouettes` (their public names are importable
from here); this module runs them (:func:`analyse_image`) and holds the
results.  Figures: :func:`convexrope.plotting.image_figure`.
"""

from __future__ import annotations

import math
import os
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..errors import ImageError, ImageWarning, InvalidPolygonError
from ..io.documents import document, grasp_records, jsonable, ropes_record
from .frames import analyse_polygon, options_record
from .silhouettes import (
    DEFAULT_MIN_AREA,
    DEFAULT_TOLERANCE,
    Piece,
    outer_contours,
    read_image,
    simplify,
    to_mask,
)

__all__ = [
    "DEFAULT_ANGLE_TOL",
    "DEFAULT_MIN_AREA",
    "DEFAULT_TOLERANCE",
    "ImageAnalysis",
    "ImageContour",
    "ImageError",
    "ImageWarning",
    "Piece",
    "analyse_image",
    "contour_tol",
    "outer_contours",
    "read_image",
    "simplify",
    "to_mask",
]

#: Default parallelism tolerance (radians, 3 degrees) for grasps on image
#: contours: an edge of L pixels simplified to 1 pixel has a direction
#: uncertain by about 2/L radians.
DEFAULT_ANGLE_TOL = math.radians(3.0)


def contour_tol(simplified_px: float, scale: float = 1.0) -> float:
    """The length tolerance of a contour, in output units: a pixel (the
    marching-squares contour is within about half a pixel of the object's
    edge) or the Douglas-Peucker tolerance used, whichever is larger, times
    ``scale``.

    >>> contour_tol(1.0, 0.2), contour_tol(2.5)
    (0.2, 2.5)
    """
    return max(1.0, float(simplified_px)) * float(scale)


# -- analysis ------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ImageContour:
    """One analysed outer contour.

    Attributes
    ----------
    index : int
        Position in :attr:`ImageAnalysis.contours` (largest area first).
    polygon_px : (n, 2)
        The simplified polygon in pixels (x = column, y = row).
    polygon : (n, 2)
        The same in output units (``scale * polygon_px``); what was analysed.
    tolerance : float
        Douglas-Peucker tolerance used, pixels (may be below the one asked
        for, to keep the polygon simple).
    raw_points : int
        Points of the marching-squares contour.
    area_px : int
        Pixels of the piece (holes not filled).
    holes : int
        Holes in the piece (filled for the contour; they cannot change what
        is reachable from outside).
    touches_border : bool
        The piece touches the image border: its outline is cut by the frame.
    ropes : Ropes
    grasps : Grasps
        Analysis of ``polygon`` (its own vertex numbering), best first.
    """

    index: int
    polygon_px: np.ndarray
    polygon: np.ndarray
    tolerance: float
    raw_points: int
    area_px: int
    holes: int
    touches_border: bool
    ropes: object
    grasps: object

    def to_dict(self) -> dict:
        """JSON-ready dict (schema ``$defs/image_contour``): ``ropes`` is the
        ropes record of a ``ropes`` document, ``grasps`` the planar grasp
        records of a ``grasps`` document."""
        return jsonable(
            {
                "index": self.index,
                "polygon": self.polygon.tolist(),
                "polygon_px": self.polygon_px.tolist(),
                "tolerance_px": self.tolerance,
                "tol": self.grasps.tol,
                "raw_points": self.raw_points,
                "area_px": self.area_px,
                "holes": self.holes,
                "touches_border": self.touches_border,
                "visible": np.flatnonzero(self.ropes.visible).tolist(),
                "ropes": ropes_record(self.ropes),
                "grasps": grasp_records(self.grasps),
            }
        )


@dataclass(frozen=True, eq=False)
class ImageAnalysis:
    """The result of :func:`analyse_image`.

    Attributes
    ----------
    source : str
    shape : (rows, cols)
    image : ndarray
        The pixels (for figures).
    mask : (rows, cols) bool
    segmentation : dict
        As returned by :func:`to_mask`.
    scale : float
        Output units per pixel (1.0: pixels).
    unit : str
    contours : tuple of ImageContour
    warnings : tuple of str
    options : dict
        ``threshold``, ``object``, ``tolerance_px``, ``min_area_px``,
        ``angle_tol``, ``kinds``, ``top``.
    gripper : convexrope.grasp.Gripper
        The gripper every contour was analysed with.
    """

    source: str
    shape: tuple
    image: np.ndarray = field(repr=False)
    mask: np.ndarray = field(repr=False)
    segmentation: dict
    scale: float
    unit: str
    contours: tuple
    warnings: tuple
    options: dict
    gripper: object = None

    def to_dict(self) -> dict:
        """The ``image`` JSON document (schema version
        :data:`convexrope.io.documents.SCHEMA_VERSION`, ``$defs/image_document``)."""
        return jsonable(
            document(
                "image",
                source=self.source,
                shape=list(self.shape),
                coordinates=(
                    "x = column, y = row (y down), origin at the centre of the top-left "
                    "pixel, multiplied by scale"
                ),
                scale=self.scale,
                unit=self.unit,
                segmentation=self.segmentation,
                options=options_record(self.options, self.gripper),
                warnings=list(self.warnings),
                contours=[c.to_dict() for c in self.contours],
            )
        )


def _warn(msgs: list, text: str) -> None:
    msgs.append(text)
    warnings.warn(text, ImageWarning, stacklevel=3)


def analyse_image(
    source,
    *,
    threshold=None,
    object: str = "auto",
    alpha: str = "auto",
    tolerance: float = DEFAULT_TOLERANCE,
    scale: float | None = None,
    unit: str | None = None,
    min_area: int = DEFAULT_MIN_AREA,
    max_contours: int | None = None,
    gripper=None,
    angle_tol: float = DEFAULT_ANGLE_TOL,
    kinds=("squeeze", "expansion"),
    top: int | None = None,
) -> ImageAnalysis:
    """Segment an image, take its outer contours, simplify and analyse them.

    Parameters
    ----------
    source : path or array
        An image file, or pixels (2D grey, 3D colour, or a boolean mask).
    threshold, object, alpha
        See :func:`to_mask`.
    tolerance : float
        Douglas-Peucker tolerance in pixels (:func:`simplify`).
    scale : float, optional
        Physical units per pixel; coordinates, widths and the gripper are then
        in those units.  Default 1 (pixels).
    unit : str, optional
        Name of the unit for reports (default ``"px"``, or ``"units"`` with a
        scale).
    min_area : int
        Smallest piece kept, in pixels.
    max_contours : int, optional
        Analyse only the largest pieces.
    gripper, angle_tol, kinds, top
        As for :func:`convexrope.grasps` (``top`` per contour).

    Raises
    ------
    ImageError
        The image cannot be read, or has no object (or no piece of at least
        ``min_area`` pixels whose contour could be analysed).
    """
    if isinstance(source, (str, os.PathLike)):
        name = os.fspath(source)
        img = read_image(source)
    else:
        name = "<array>"
        img = np.asarray(source)
    s = 1.0 if scale is None else float(scale)
    if not (math.isfinite(s) and s > 0):
        raise ValueError(f"scale must be a positive number, got {scale}")
    unit = unit or ("px" if scale is None else "units")
    mask, seg = to_mask(img, threshold=threshold, object=object, alpha=alpha)
    msgs: list[str] = []
    notes: list[str] = []
    blobs = outer_contours(mask, min_area=min_area, messages=notes)
    for t in notes:
        _warn(msgs, f"{name}: {t}")
    if max_contours is not None:
        blobs = blobs[: int(max_contours)]
    out = []
    for k, b in enumerate(blobs):
        where = (f"{name}: contour {k} (rows {b.bbox[0]}-{b.bbox[2] - 1}, "
                 f"columns {b.bbox[1]}-{b.bbox[3] - 1})")
        if b.touches_border:
            _warn(msgs, f"{where} touches the image border: its outline is cut by the frame")
        try:
            poly_px, used = simplify(b.contour, tolerance)
        except InvalidPolygonError as exc:
            _warn(msgs, f"{where}: {exc}; skipped")
            continue
        if used < tolerance:
            _warn(msgs, f"{where}: simplified to {used:.3g} px instead of {tolerance:.3g} px "
                        "to keep the polygon simple")
        poly = poly_px * s
        try:
            r, gs = analyse_polygon(poly, gripper=gripper, angle_tol=angle_tol,
                                    kinds=kinds, top=top, tol=contour_tol(used, s))
        except InvalidPolygonError as exc:  # pragma: no cover - simplify checked it
            _warn(msgs, f"{where}: cannot be analysed: {exc}; skipped")
            continue
        out.append(ImageContour(len(out), poly_px, poly, used, len(b.contour), b.area,
                                b.holes, b.touches_border, r, gs))
    if not out:
        raise ImageError(
            f"{name}: no contour to analyse"
            + (f" ({'; '.join(msgs)})" if msgs else f" (no piece of {min_area} pixels or more)")
        )
    opts = {
        "threshold": seg["threshold"],
        "object": seg["object"],
        "alpha": alpha,
        "tolerance_px": float(tolerance),
        "min_area_px": int(min_area),
        "angle_tol": float(angle_tol),
        "kinds": list(kinds),
        "top": top,
    }
    return ImageAnalysis(name, tuple(mask.shape), img, mask, seg, s, unit, tuple(out),
                         tuple(msgs), opts, out[0].grasps.gripper)
