"""Silhouettes of an image: reading, segmenting into a mask, outer contours
and their simplification (extra ``[image]``: scikit-image).

Steps 1-3 of :mod:`convexrope.parts.image`, which documents them and the
coordinates.
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass

import numpy as np

from ..core.validate import prepare
from ..errors import ImageError, InvalidPolygonError, require
from .frames import _canonical_ring, _signed_area

__all__ = [
    "DEFAULT_MIN_AREA", "DEFAULT_TOLERANCE", "Piece", "outer_contours", "read_image",
    "simplify", "to_mask",
]

#: Default Douglas-Peucker tolerance, in pixels.
DEFAULT_TOLERANCE = 1.0

#: Pieces of the mask smaller than this many pixels are dropped as specks.
DEFAULT_MIN_AREA = 16


def _skimage():
    return require("skimage.measure", "image", "convexrope.parts.image", "scikit-image")


# -- reading and segmenting ----------------------------------------------


def read_image(path) -> np.ndarray:
    """The pixels of an image file (2D grey, or 3D with 3 or 4 channels).

    Raises
    ------
    ImageError
        If the file is missing or cannot be decoded.
    """
    _skimage()
    import skimage.io

    p = os.fspath(path)
    if not os.path.exists(p):
        raise ImageError(f"{p}: no such file")
    if os.path.isdir(p):
        raise ImageError(f"{p}: is a directory, not an image")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            img = skimage.io.imread(p)
    except Exception as exc:  # imageio/tifffile raise many kinds
        raise ImageError(f"{p}: cannot read an image: {exc or type(exc).__name__}") from None
    img = np.asarray(img)
    if img.ndim == 3 and img.shape[0] in (3, 4) and img.shape[2] not in (3, 4):
        img = np.moveaxis(img, 0, -1)  # channel-first TIFF
    if img.ndim not in (2, 3) or (img.ndim == 3 and img.shape[2] not in (1, 2, 3, 4)):
        raise ImageError(f"{p}: expected a 2D grey or colour image, got shape {img.shape}")
    return img


def _full_scale(img: np.ndarray) -> float:
    if img.dtype == bool:
        return 1.0
    if np.issubdtype(img.dtype, np.integer):
        return float(np.iinfo(img.dtype).max)
    return 1.0


#: The alpha channel separates an object (``alpha="auto"``) when at least
#: this share of the pixels is transparent (alpha below half) and as much is
#: opaque, and the transparent pixels cover most of the border.
ALPHA_MIN_SHARE = 0.01


def _alpha_separates(alpha: np.ndarray) -> tuple[bool, str]:
    """Whether a varying alpha channel cuts an object out of a transparent
    background, and why (or why not)."""
    opaque = alpha >= 0.5
    n = alpha.size
    clear = n - int(opaque.sum())
    share = clear / n
    border = 1.0 - float(_border(opaque).mean())
    if share < ALPHA_MIN_SHARE:
        return False, (f"alpha varies but only {clear} pixel(s) ({share:.2%}) are transparent: "
                       "too few to be a background")
    if 1.0 - share < ALPHA_MIN_SHARE:
        return False, f"alpha varies but {share:.2%} of the pixels are transparent"
    if border < 0.5:
        return False, (f"the transparent pixels ({share:.0%}) cover only {border:.0%} of the "
                       "border: they do not surround an object")
    return True, (f"{share:.0%} of the pixels are transparent and they cover {border:.0%} of the "
                  "border: an object cut out on a transparent background")


def _gray(img: np.ndarray, alpha: str = "auto") -> tuple[np.ndarray, str, str]:
    """Grey levels in [0, 1] (float), what they were taken from, and why."""
    img = np.asarray(img)
    if img.ndim == 3 and img.shape[2] == 1:
        img = img[:, :, 0]
    fs = _full_scale(img)
    a = img.astype(np.float64) / fs
    if a.ndim == 2:
        if alpha == "use":
            raise ImageError("--alpha use: the image has no alpha channel")
        return a, "grey", "a grey image"
    ch = a.shape[2]
    why = "no alpha channel"
    if ch in (2, 4):
        al = a[:, :, -1]
        if alpha == "use":
            if al.min() == al.max():
                raise ImageError(f"--alpha use: the alpha channel is constant "
                                 f"({al.min():.4g} of full scale): it separates nothing")
            return al, "alpha", "alpha asked for (--alpha use)"
        if alpha == "ignore":
            why = "alpha ignored (--alpha ignore)"
        elif al.min() == al.max():
            why = "alpha is constant"
        else:
            ok, why = _alpha_separates(al)
            if ok:
                return al, "alpha", why
        a = a[:, :, :-1]
    elif alpha == "use":
        raise ImageError("--alpha use: the image has no alpha channel")
    if a.shape[2] == 1:
        return a[:, :, 0], "grey", why
    return a @ np.array([0.2125, 0.7154, 0.0721]), "luminance", why


def _border(a: np.ndarray) -> np.ndarray:
    return np.concatenate([a[0], a[-1], a[1:-1, 0], a[1:-1, -1]])


def to_mask(image, *, threshold=None, object: str = "auto",
            alpha: str = "auto") -> tuple[np.ndarray, dict]:
    """Segment ``image`` (array) into a boolean object mask.

    Parameters
    ----------
    threshold : None, "otsu" or float in [0, 1]
        ``None``/``"otsu"``: Otsu's threshold (for an image with more than
        two grey levels); a float is a fraction of full scale.
    object : "auto", "dark" or "light"
        Which side of the threshold is the part (see the module notes); on
        the alpha channel, light is opaque and auto means opaque.  Always
        honoured.
    alpha : "auto", "use" or "ignore"
        Whether an alpha channel is segmented: ``"auto"`` uses it only when
        it cuts an object out of a transparent background (at least
        :data:`ALPHA_MIN_SHARE` of the pixels transparent, as many opaque,
        and the transparent ones covering most of the border), else the
        colours are.

    Returns
    -------
    (mask, info)
        ``info``: ``source`` (grey, luminance, alpha), ``reason`` (why that
        channel, in words), ``alpha`` (the mode), ``threshold`` (fraction of
        full scale, None for a binary image), ``method`` (``binary``,
        ``otsu``, ``fixed``) and ``object`` (dark or light).
    """
    _skimage()
    from skimage.filters import threshold_otsu

    if object not in ("auto", "dark", "light"):
        raise ValueError(f"object must be 'auto', 'dark' or 'light', got {object!r}")
    if alpha not in ("auto", "use", "ignore"):
        raise ValueError(f"alpha must be 'auto', 'use' or 'ignore', got {alpha!r}")
    img = np.asarray(image)
    if img.ndim not in (2, 3) or min(img.shape[:2]) < 1:
        raise ImageError(f"expected a 2D grey or colour image, got shape {img.shape}")
    g, src, reason = _gray(img, alpha)
    if not np.all(np.isfinite(g)):
        raise ImageError("the image has non-finite pixel values")
    levels = np.unique(g)
    side = "light" if src == "alpha" and object == "auto" else object
    if isinstance(threshold, str):
        if threshold.lower() != "otsu":
            raise ValueError(f"threshold must be 'otsu' or a number in [0, 1], got {threshold!r}")
        threshold = None
    if threshold is None and len(levels) <= 2:
        if len(levels) == 1:
            raise ImageError(
                f"the image is uniform (every pixel is {levels[0]:.4g} of full scale): "
                "there is no object to find"
            )
        t = 0.5 * float(levels[0] + levels[1])
        method = "binary"
    elif threshold is None:
        t = float(threshold_otsu(g))
        method = "otsu"
    else:
        t = float(threshold)
        if not 0.0 <= t <= 1.0:
            raise ValueError(f"threshold must be a fraction of full scale in [0, 1], got {t}")
        method = "fixed"
    light = g > t
    if side == "auto":
        # the background covers more of the border
        side = "dark" if _border(light).mean() > 0.5 else "light"
    mask = light if side == "light" else ~light
    info = {"source": src, "reason": reason, "alpha": alpha, "method": method,
            "threshold": None if method == "binary" else t, "object": side}
    if not mask.any():
        raise ImageError(
            f"no object pixels: nothing is {side}er than the threshold {t:.4g} "
            "(try --object or --threshold)"
        )
    if mask.all():
        raise ImageError(
            f"every pixel is {side}er than the threshold {t:.4g}: no background "
            "(try --object or --threshold)"
        )
    return mask, info


# -- contours ------------------------------------------------------------


@dataclass(frozen=True)
class Piece:
    """One 4-connected piece of a mask and its outer contour.

    Attributes
    ----------
    contour : (m, 2) float64
        Marching-squares outline (x = col, y = row), no repeated closing point.
    area : int
        Pixels of the piece (holes not filled).
    holes : int
        Holes in the piece.
    touches_border : bool
    bbox : (row0, col0, row1, col1)
        Bounding box, rows and columns ``row0 <= r < row1``.
    """

    contour: np.ndarray
    area: int
    holes: int
    touches_border: bool
    bbox: tuple


def outer_contours(mask, *, min_area: int = DEFAULT_MIN_AREA, messages=None) -> list:
    """Outer contours of the 4-connected pieces of ``mask``, largest first.

    Each contour is the marching-squares boundary (level 0.5) of the piece
    with its holes filled, as an ``(m, 2)`` ring of ``(x, y) = (col, row)``
    points (no repeated closing point).  Pieces of fewer than ``min_area``
    pixels are dropped (reported in ``messages``).

    Returns
    -------
    list of Piece
    """
    _skimage()
    from scipy import ndimage
    from skimage.measure import find_contours, label, regionprops

    m = np.asarray(mask, dtype=bool)
    if m.ndim != 2:
        raise ImageError(f"a mask must be 2D, got shape {m.shape}")
    msgs = messages if messages is not None else []
    lab = label(m, connectivity=1)
    h, w = m.shape
    out = []
    small = 0
    eight = np.ones((3, 3), dtype=bool)
    for reg in regionprops(lab):
        if reg.area < min_area:
            small += 1
            continue
        r0, c0, r1, c1 = reg.bbox
        comp = np.pad(lab[r0:r1, c0:c1] == reg.label, 1)
        filled = ndimage.binary_fill_holes(comp, structure=eight)
        holes = int(label(filled & ~comp, connectivity=2).max())
        cs = find_contours(filled.astype(np.float64), 0.5, fully_connected="low")
        closed = [c for c in cs if len(c) >= 4 and np.array_equal(c[0], c[-1])]
        if not closed:  # pragma: no cover - a padded filled piece always closes
            msgs.append(f"piece at rows {r0}-{r1 - 1}, columns {c0}-{c1 - 1}: no closed contour")
            continue
        c = max(closed, key=lambda q: abs(_signed_area(q)))
        xy = np.stack([c[:-1, 1] + (c0 - 1), c[:-1, 0] + (r0 - 1)], axis=1)
        border = r0 == 0 or c0 == 0 or r1 == h or c1 == w
        out.append(Piece(xy, int(reg.area), holes, bool(border), (r0, c0, r1, c1)))
    if small:
        msgs.append(f"{small} piece(s) smaller than {min_area} pixels dropped as specks")
    out.sort(key=lambda b: (-abs(_signed_area(b.contour)), b.bbox))
    return out


def _is_simple(p: np.ndarray) -> bool:
    try:
        prepare(p, validate=True)
    except InvalidPolygonError:
        return False
    return True


def simplify(ring, tolerance: float = DEFAULT_TOLERANCE, *, max_halvings: int = 12):
    """Douglas-Peucker simplification of a closed ring to ``tolerance`` that
    stays a simple polygon.

    The ring is started at its lexicographically smallest point (a convex
    hull vertex, so a true corner is kept); if the simplified polygon is not
    simple, or has fewer than 3 vertices, the tolerance is halved (at most
    ``max_halvings`` times, then 0, which keeps every non-collinear point).

    Returns
    -------
    (polygon, tolerance_used)
        ``polygon`` is ``(n, 2)``, counterclockwise, starting at its
        lexicographically smallest vertex.

    Raises
    ------
    InvalidPolygonError
        If even the unsimplified ring is not simple.
    """
    _skimage()
    from skimage.measure import approximate_polygon

    p = np.asarray(ring, dtype=np.float64).reshape(-1, 2)
    if len(p) >= 2 and np.array_equal(p[0], p[-1]):
        p = p[:-1]
    if len(p) < 3:
        raise InvalidPolygonError(f"a contour of {len(p)} points is not a polygon")
    k = int(np.lexsort((p[:, 1], p[:, 0]))[0])
    p = np.roll(p, -k, axis=0)
    closed = np.vstack([p, p[:1]])
    tol = float(tolerance)
    if not tol >= 0:
        raise ValueError(f"tolerance must be >= 0, got {tolerance}")
    tries = [tol * 0.5**i for i in range(max_halvings + 1)] if tol > 0 else []
    tries.append(0.0)
    last = None
    for t in tries:
        q = approximate_polygon(closed, t)[:-1]
        if len(q) < 3:
            continue
        last = q
        if _is_simple(q):
            return _canonical_ring(q), t
    # the last attempt (tolerance 0) is the contour without collinear points
    raise InvalidPolygonError(
        "the contour is not a simple polygon even without simplification"
        + ("" if last is None else f" ({len(last)} points)")
    )
