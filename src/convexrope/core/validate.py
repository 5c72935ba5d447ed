"""Input validation and normalisation: the one place where input is checked.

Conventions (written once, used everywhere)
-------------------------------------------
* A polygon is a ring of ``n >= 3`` vertices given in either orientation and
  from any start vertex.  A closing point equal to the first one is dropped.
  After that, the caller's vertex ``k`` is row ``k`` of the input and edge
  ``k`` joins vertex ``k`` to vertex ``(k + 1) % n``.  Every index the library
  returns is in this numbering.
* CCW and CW are geometric (x to the right, y up): the CCW neighbour of a
  vertex is the next one when the boundary is walked with the interior on the
  left, whatever order the caller used.
* Internally the kernels see the polygon counterclockwise, starting at the
  lexicographically smallest vertex (minimum x, then minimum y) and scaled by
  a power of two so that the largest coordinate magnitude lies in [0.5, 1).
  Scaling by a power of two is exact, so no decision changes; it keeps every
  product inside the exact range of the predicates.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..config import MIN_RELATIVE_MAGNITUDE, kernel
from ..errors import InvalidPolygonError
from ._assemble import build_internal, scan_input
from .predicates import orient_xy
from .simple import find_intersection_ordered, lex_order
from .star import star_certificate


@dataclass(frozen=True)
class Prepared:
    """A validated polygon in the kernels' internal form."""

    points: np.ndarray  # (n, 2) float64, caller's numbering, as given
    n: int
    order: np.ndarray  # internal index -> caller index, int64 (n,)
    input_ccw: bool  # whether the caller's order is counterclockwise
    x: np.ndarray  # internal CCW polygon, scaled, length n + 1
    y: np.ndarray
    xq: np.ndarray  # mirrored (y -> -y) and reversed: CCW again, length n + 1
    yq: np.ndarray
    inv: tuple  # (a, b): caller coordinates are internal ones * a * b (exact)
    holes: int  # interior rings of a shapely polygon that were ignored


#: Integers of larger magnitude do not all have an exact float64.
_EXACT_INT = 2**53


def _inexact_integer(where, value) -> InvalidPolygonError:
    v = int(value)
    try:
        near = f"it would round to {int(float(v))}"
    except OverflowError:
        near = "it is too large for a float64"
    text = str(v) if len(str(v)) <= 30 else f"{str(v)[:12]}... ({len(str(abs(v)))} digits)"
    return InvalidPolygonError(
        f"vertex {where} has the integer coordinate {text}, which a float64 cannot hold "
        f"exactly ({near}): pass floats, or shift or rescale the part"
    )


def _to_float64(vertices) -> np.ndarray:
    """``vertices`` as a C-contiguous float64 array of our own, refusing any
    integer coordinate that float64 would round (beyond 2**53)."""
    if isinstance(vertices, np.ndarray) and vertices.dtype == np.float64:
        return np.array(vertices, order="C", copy=True)  # the common case, one copy
    try:
        a = np.asarray(vertices)
        if a.dtype.kind in "iu":
            big = (a > _EXACT_INT) | (a < -_EXACT_INT)
            for idx in zip(*np.nonzero(big), strict=True):
                v = int(a[idx])
                if int(float(v)) != v:
                    raise _inexact_integer(idx[0], v)
        elif a.dtype == object:
            flat = a.ravel()
            out = np.empty(flat.shape, np.float64)
            for k, v in enumerate(flat.tolist()):
                if isinstance(v, int) and not isinstance(v, bool):
                    if not -_EXACT_INT <= v <= _EXACT_INT:
                        try:
                            f = float(v)
                        except OverflowError:
                            raise _inexact_integer(k // 2 if a.ndim == 2 else k, v) from None
                        if int(f) != v:
                            raise _inexact_integer(k // 2 if a.ndim == 2 else k, v)
                out[k] = float(v)
            a = out.reshape(a.shape)
        pts = np.asarray(a, dtype=np.float64, order="C")
    except InvalidPolygonError:
        raise
    except (TypeError, ValueError, OverflowError) as exc:
        raise InvalidPolygonError(f"vertices must be an (n, 2) array of numbers: {exc}") from None
    if pts is a and not a.flags.owndata:  # a view of the caller's buffer
        pts = pts.copy()
    return pts


def _coerce(vertices) -> tuple[np.ndarray, int]:
    holes = 0
    geom_type = getattr(vertices, "geom_type", None)
    if geom_type is not None:
        if geom_type == "Polygon":
            if vertices.is_empty:
                raise InvalidPolygonError("the shapely Polygon is empty")
            holes = len(vertices.interiors)
            vertices = np.asarray(vertices.exterior.coords)
        elif geom_type in ("LinearRing", "LineString"):
            vertices = np.asarray(vertices.coords)
        else:
            raise InvalidPolygonError(
                f"cannot analyse a shapely {geom_type}: pass one Polygon or LinearRing "
                "(for a MultiPolygon, analyse each of its .geoms)"
            )
        if vertices.ndim == 2 and vertices.shape[1] == 3:
            vertices = vertices[:, :2]  # drop z: the analysis is planar
    pts = _to_float64(vertices)
    if pts.size == 0:
        raise InvalidPolygonError("a polygon needs at least 3 distinct vertices, got 0")
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise InvalidPolygonError(
            f"vertices must have shape (n, 2), got shape {tuple(pts.shape)}"
        )
    return pts, holes


def prepare(vertices, validate: bool = True) -> Prepared:
    """Check ``vertices`` and build the internal polygon.

    With ``validate=True`` this includes the exact simplicity check; the shell
    may instead call :func:`prepare` with ``validate=False`` and run
    :func:`check_simple` itself (on a second thread for large inputs).

    Raises
    ------
    InvalidPolygonError
        With a message naming the fault and the vertex or edge indices.
    """
    pts, holes = _coerce(vertices)
    if pts.shape[0] >= 2 and np.array_equal(pts[0], pts[-1]):
        pts = pts[:-1]
    n = pts.shape[0]
    px = np.ascontiguousarray(pts[:, 0])
    py = np.ascontiguousarray(pts[:, 1])
    if n == 0:
        raise InvalidPolygonError("a polygon needs at least 3 distinct vertices, got 0")
    bad, dup, amax, amin, k = kernel(scan_input, px.shape[0])(px, py)
    if bad >= 0:
        raise InvalidPolygonError(
            f"vertex {bad} has a non-finite coordinate {tuple(pts[bad].tolist())}: "
            "every coordinate must be a finite number"
        )
    if n < 3:
        raise InvalidPolygonError(f"a polygon needs at least 3 distinct vertices, got {n}")
    if dup >= 0:
        raise InvalidPolygonError(
            f"vertices {dup} and {(dup + 1) % n} are the same point "
            f"{tuple(pts[dup].tolist())}: remove the repeated vertex"
        )
    if amin < amax * MIN_RELATIVE_MAGNITUDE:
        kk = int(np.flatnonzero((np.abs(pts) == amin).any(axis=1))[0])
        raise InvalidPolygonError(
            f"vertex {kk} has a coordinate of magnitude {amin:.3g}, more than 2**400 "
            f"times smaller than the largest ({amax:.3g}): the exact predicates cannot "
            "span that range; round it to 0 or rescale the part"
        )
    # Scale by a power of two (exact, in two steps so that subnormal input
    # can be scaled up) so that max |coordinate| is in [0.5, 1).  Every
    # decision below is made on the scaled coordinates.
    _, e = math.frexp(amax)
    s1 = math.ldexp(1.0, -e // 2)
    s2 = math.ldexp(1.0, -e - (-e // 2))
    xs = px * s1 * s2
    ys = py * s1 * s2

    # Start vertex: lexicographically smallest (a strict convex-hull corner,
    # whatever the tie-breaking in the caller's order).
    k = int(k)
    kp, kn = (k - 1) % n, (k + 1) % n
    o = kernel(orient_xy, 1)(xs[kp], ys[kp], xs[k], ys[k], xs[kn], ys[kn])
    if o == 0:
        raise InvalidPolygonError(
            f"vertices {kp}, {k}, {kn} are collinear at the extreme vertex {k}: the "
            "polygon has zero area there or its edges overlap"
        )
    input_ccw = o > 0
    ar = np.arange(n, dtype=np.int64)
    order = (k + ar) % n if input_ccw else (k - ar) % n
    x, y, xq, yq = kernel(build_internal, xs.shape[0])(xs, ys, order)
    inv = (1.0 / s1, 1.0 / s2)
    pts = np.ascontiguousarray(pts)
    for arr in (pts, order):
        arr.setflags(write=False)
    prep = Prepared(pts, n, order, bool(input_ccw), x, y, xq, yq, inv, holes)
    if validate:
        check_simple(prep)
    return prep


def star_simple(prep: Prepared) -> bool:
    """Whether the ring is proven simple in O(n) by being star-shaped
    (:func:`~convexrope.core.star.star_certificate`); False proves
    nothing."""
    n = prep.n
    return bool(kernel(star_certificate, n)(prep.x[:n], prep.y[:n]))


def simplicity_fault(prep: Prepared):
    """The two offending caller edges, or None when the ring is simple.

    A star-shaped ring is certified in O(n)
    (:func:`~convexrope.core.star.star_certificate`); any other runs the
    exact O(n log n) sweep, which also names the edges."""
    if star_simple(prep):
        return None
    n = prep.n
    x, y = prep.x[:n], prep.y[:n]
    a, b = kernel(find_intersection_ordered, n)(x, y, lex_order(x, y))
    if a < 0:
        return None
    # internal edge e joins internal vertices e, e+1: the caller's edge index
    def caller_edge(e):
        return int(prep.order[e] if prep.input_ccw else prep.order[(e + 1) % n])

    ea, eb = sorted((caller_edge(int(a)), caller_edge(int(b))))
    return ea, eb


def check_simple(prep: Prepared) -> None:
    """Raise :class:`InvalidPolygonError` unless the ring is simple."""
    fault = simplicity_fault(prep)
    if fault is not None:
        raise InvalidPolygonError(_intersection_message(prep.points, *fault))


def _intersection_message(pts: np.ndarray, a: int, b: int) -> str:
    n = pts.shape[0]
    if (a + 1) % n == b or (b + 1) % n == a:
        shared = b if (a + 1) % n == b else a
        return (
            f"the polygon is not simple: consecutive edges {a} and {b} overlap beyond "
            f"their shared vertex {shared} (the boundary folds back on itself)"
        )
    return (
        f"the polygon is not simple: edge {a} (vertices {a}-{(a + 1) % n}) and edge {b} "
        f"(vertices {b}-{(b + 1) % n}) meet; edges may only meet at the vertex two "
        "consecutive edges share"
    )
