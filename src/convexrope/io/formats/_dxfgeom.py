"""The points of one DXF curve entity, within a flattening tolerance.

:func:`entity_points` turns LINE, ARC, CIRCLE, ELLIPSE, SPLINE, LWPOLYLINE
and 2D POLYLINE entities (world coordinates, z dropped) into a chain of
points from the entity's start to its end, every curve replaced by chords
no farther than the tolerance from it:

* circular arcs (ARC, CIRCLE, polyline bulges): equal chords whose sagitta
  ``r (1 - cos(h / 2))`` is at most the tolerance;
* elliptical arcs: equal parameter steps ``h`` with ``a h^2 / 8 <= tol``
  (``a`` the major radius bounds the second derivative);
* non-rational splines: split into Bézier pieces by ezdxf, each with equal
  steps from the bound ``p (p - 1) max|P[i+2] - 2 P[i+1] + P[i]|`` on the
  second derivative of a degree-``p`` Bézier; rational splines (NURBS) are
  flattened by ezdxf's adaptive subdivision at that tolerance.

Line and polyline vertices are kept exactly as stored.  Every count is
asked of the file's :class:`~._flatten.Flattening` budget before a point is
made (ezdxf's adaptive flattening is checked while it runs).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ._flatten import Flattening, TooManyPoints

__all__ = ["Chain", "NotPlanar", "TooManyPoints", "entity_points"]

_TWO_PI = 2.0 * math.pi


class NotPlanar(ValueError):
    """The entity does not lie in a plane parallel to the drawing's xy plane."""


class Chain(NamedTuple):
    """The points of one entity, start to end (a closed entity's end is its start)."""

    points: np.ndarray  # (k, 2) float64
    curved: bool  # whether a curve was flattened (then within the tolerance)
    closed: bool  # whether the entity is closed by itself
    adaptive: bool = False  # flattened by ezdxf's adaptive subdivision


def _arc_count(r: float, sweep: float, tol: float) -> float:
    """Chords over ``|sweep|`` radians of a circle of radius ``r`` whose
    sagitta stays within ``tol`` (at least one per 120 degrees)."""
    # r (1 - cos(h / 2)) = 2 r sin(h / 4)^2 <= tol, without cancellation
    h = 4.0 * math.asin(math.sqrt(tol / (2.0 * r))) if tol < 2.0 * r else math.pi
    if h == 0.0:
        return math.inf
    return max(abs(sweep) / h, abs(sweep) / (_TWO_PI / 3.0), 1.0)


def _arc(cx, cy, r, a0, sweep, fl: Flattening, what: str) -> np.ndarray:
    n = fl.take(_arc_count(r, sweep, fl.tol), what)
    t = a0 + sweep * np.arange(n + 1) / n
    return np.column_stack([cx + r * np.cos(t), cy + r * np.sin(t)])


def _bulge_points(pts, closed: bool, fl: Flattening, what: str) -> tuple[np.ndarray, bool]:
    """``(x, y, bulge)`` vertices as a chain (closed: back to the first)."""
    from ezdxf.math import Vec2, bulge_to_arc

    verts = list(pts)
    if closed:
        verts = verts + [verts[0]]
    out = [(float(verts[0][0]), float(verts[0][1]))]
    curved = False
    for (x0, y0, b), (x1, y1, _) in zip(verts, verts[1:], strict=False):
        if b and (x0, y0) != (x1, y1):
            c, sa, ea, r = bulge_to_arc(Vec2(x0, y0), Vec2(x1, y1), b)
            sweep = 4.0 * math.atan(abs(b))
            if b > 0:  # counter-clockwise from (x0, y0)
                seg = _arc(c.x, c.y, r, sa, sweep, fl, what)
            else:  # bulge_to_arc returns it counter-clockwise from (x1, y1)
                seg = _arc(c.x, c.y, r, ea, -sweep, fl, what)
            out += [tuple(p) for p in seg[1:-1].tolist()]
            curved = True
        else:
            fl.take(1, what)
        out.append((float(x1), float(y1)))  # the stored vertex, exactly
    return np.asarray(out, dtype=np.float64), curved


def _polyline_vertices(e):
    if e.dxftype() == "LWPOLYLINE":
        return [(x, y, b) for x, y, b in e.get_points("xyb")], bool(e.closed)
    verts = [v for v in e.vertices if not v.dxf.flags & 16]  # not spline frame points
    return ([(v.dxf.location.x, v.dxf.location.y, v.dxf.get("bulge", 0.0)) for v in verts],
            bool(e.is_closed))


def _bezier_steps(ctrl, tol: float) -> float:
    p = len(ctrl) - 1
    if p < 2:
        return 1.0
    d = max(math.hypot(a[0] - 2 * b[0] + c[0], a[1] - 2 * b[1] + c[1])
            for a, b, c in zip(ctrl, ctrl[1:], ctrl[2:], strict=False))
    return math.sqrt(p * (p - 1) * d / (8.0 * tol)) if d > 0 else 1.0


def _spline(e, fl: Flattening, what: str) -> tuple[np.ndarray, bool]:
    from ezdxf.math import Bezier

    b = e.construction_tool()
    pieces = None
    if not b.is_rational:
        try:
            pieces = [[(float(v.x), float(v.y)) for v in c] for c in b.bezier_decomposition()]
        except (ValueError, TypeError, IndexError):  # unclamped knots and the like
            pieces = None
    if pieces:
        steps = [max(1, math.ceil(_bezier_steps(c, fl.tol))) for c in pieces]
        fl.take(float(sum(steps)) + 1, what)
        out = [pieces[0][0]]
        for c, n in zip(pieces, steps, strict=True):
            if len(c) == 2:
                out.append(c[1])
            else:
                out += [(float(v.x), float(v.y)) for v in Bezier(c).approximate(n)][1:]
        return np.asarray(out, dtype=np.float64), False
    out = []
    for k, v in enumerate(b.flattening(fl.tol, segments=4)):
        if k % 256 == 0:
            fl.take(256, what)
        out.append((float(v.x), float(v.y)))
    return np.asarray(out, dtype=np.float64), True


def _check_z_axis(e, kind: str) -> None:
    ext = e.dxf.get("extrusion", None)
    if ext is not None and (abs(ext.x) > 1e-12 or abs(ext.y) > 1e-12):
        raise NotPlanar(f"{kind} #{e.dxf.handle}: its plane (extrusion {tuple(ext)}) is not "
                        "parallel to the xy plane")


def entity_points(e, fl: Flattening) -> Chain:
    """The :class:`Chain` of a DXF entity (after ``ezdxf.upright``, so an
    entity's extrusion is +z when it lies in the xy plane).

    Raises :class:`NotPlanar` for an entity not parallel to the xy plane,
    :class:`~._flatten.TooManyPoints` past the budget, ``TypeError`` for an
    entity that is not a curve.
    """
    kind = e.dxftype()
    what = f"{kind} #{e.dxf.handle}"
    if kind == "LINE":
        s, t = e.dxf.start, e.dxf.end
        fl.take(2, what)
        return Chain(np.array([[s.x, s.y], [t.x, t.y]], dtype=np.float64), False, False)
    if kind in ("ARC", "CIRCLE"):
        _check_z_axis(e, kind)
        if e.dxf.extrusion.z < 0:
            raise NotPlanar(f"{what}: a mirrored (extrusion -z) {kind} left by upright")
        c, r = e.dxf.center, abs(float(e.dxf.radius))
        if not r > 0:
            raise ValueError(f"{what}: radius {e.dxf.radius}")
        if kind == "CIRCLE":
            pts = _arc(c.x, c.y, r, 0.0, _TWO_PI, fl, what)
            return Chain(pts[:-1], True, True)
        a0 = math.radians(e.dxf.start_angle)
        sweep = math.radians((e.dxf.end_angle - e.dxf.start_angle) % 360.0) or _TWO_PI
        pts = _arc(c.x, c.y, r, a0, sweep, fl, what)
        full = sweep == _TWO_PI
        return Chain(pts[:-1] if full else pts, True, full)
    if kind == "ELLIPSE":
        _check_z_axis(e, kind)
        ce = e.construction_tool()
        a = float(ce.major_axis.magnitude)
        span = (ce.end_param - ce.start_param) % _TWO_PI
        full = span < 1e-12 or abs(span - _TWO_PI) < 1e-12
        span = _TWO_PI if full else span
        if not a > 0:
            raise ValueError(f"{what}: the major axis has no length")
        h = math.sqrt(8.0 * fl.tol / a)
        n = fl.take(max(span / h if h > 0 else math.inf, span / (_TWO_PI / 3.0), 1.0), what)
        params = ce.start_param + span * np.arange(n + 1) / n
        pts = np.array([(v.x, v.y) for v in ce.vertices(params.tolist())], dtype=np.float64)
        return Chain(pts[:-1] if full else pts, True, full)
    if kind == "SPLINE":
        pts, adaptive = _spline(e, fl, what)
        closed = len(pts) > 2 and pts[0, 0] == pts[-1, 0] and pts[0, 1] == pts[-1, 1]
        return Chain(pts[:-1] if closed else pts, True, closed, adaptive)
    if kind in ("LWPOLYLINE", "POLYLINE"):
        if kind == "POLYLINE" and not e.is_2d_polyline:
            raise TypeError(f"{what}: a 3D polyline, mesh or polyface is not a planar outline")
        _check_z_axis(e, kind)
        verts, closed = _polyline_vertices(e)
        if not verts:
            raise ValueError(f"{what}: no vertices")
        pts, curved = _bulge_points(verts, closed, fl, what)
        return Chain(pts[:-1] if closed else pts, curved, closed)
    raise TypeError(f"{what}: not a curve")

