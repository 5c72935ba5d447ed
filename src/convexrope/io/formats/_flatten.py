"""Curve flattening under a tolerance and a budget of points, for every reader.

:class:`Flattening` carries the tolerance and the number of points one file
may still produce; :func:`cubic` and :func:`quad` replace a Bezier curve by
points no farther than the tolerance from it (a bound on the second
derivative fixes the number of uniform parameter steps, computed before any
point is made); :func:`flatten_path` does the same for an ezdxf path (DXF
bulges, arcs, ellipses and splines are cubic Beziers there).  Every count
is asked of the budget first, so no curve can exhaust the memory.
"""

from __future__ import annotations

import math

from ...config import FLATTEN_MIN_POINTS, FLATTEN_POINTS_PER_BYTE

__all__ = ["Flattening", "TooManyPoints", "cubic", "quad", "flatten_path"]


class TooManyPoints(ValueError):
    """Flattening a curve would pass the file's budget of points."""


class Flattening:
    """The tolerance of curve flattening and the budget of points it may
    produce in one file (:data:`convexrope.config.FLATTEN_POINTS_PER_BYTE`
    per byte of input, at least :data:`convexrope.config.FLATTEN_MIN_POINTS`).

    :meth:`take` is asked before a curve is flattened, with the number of
    points it needs (a float: it may be huge or infinite), and refuses it
    once the file's budget would be exceeded, so a 90-byte curve can never
    become millions of points.
    """

    __slots__ = ("tol", "left", "limit")

    def __init__(self, tol: float, input_size: int):
        self.tol = float(tol)
        self.limit = max(FLATTEN_MIN_POINTS, FLATTEN_POINTS_PER_BYTE * int(input_size))
        self.left = self.limit

    def take(self, n: float, what: str) -> int:
        """Reserve ``n`` points for ``what``; the whole number to produce."""
        if not n <= self.left:  # also NaN and inf
            need = "too many" if not math.isfinite(n) else f"{n:.3g}"
            raise TooManyPoints(
                f"flattening {what} at tolerance {self.tol:g} needs {need} points, more than "
                f"the {self.limit:,} this file may produce ({FLATTEN_POINTS_PER_BYTE:,} per "
                "byte of input): give a larger --tolerance"
            )
        k = max(1, math.ceil(n))
        self.left -= k
        return k


def _cubic_steps(p0, p1, p2, p3, tol: float) -> float:
    """Uniform parameter steps that keep the cubic Bezier within ``tol``:
    ``|B''| <= 6 d``, and a chord over a step ``h`` deviates at most
    ``|B''| h^2 / 8`` from the curve."""
    d = max(math.hypot(p0[0] - 2 * p1[0] + p2[0], p0[1] - 2 * p1[1] + p2[1]),
            math.hypot(p1[0] - 2 * p2[0] + p3[0], p1[1] - 2 * p2[1] + p3[1]))
    return math.sqrt(0.75 * (d / tol)) if d > 0 else 1.0


def _quad_steps(p0, p1, p2, tol: float) -> float:
    """As :func:`_cubic_steps` for a quadratic Bezier (``|B''| = 2 d``)."""
    d = math.hypot(p0[0] - 2 * p1[0] + p2[0], p0[1] - 2 * p1[1] + p2[1])
    return math.sqrt(0.25 * (d / tol)) if d > 0 else 1.0


def _cubic_points(p0, p1, p2, p3, n: int) -> list:
    out = []
    for k in range(1, n + 1):
        t = k / n
        s = 1 - t
        out.append((s**3 * p0[0] + 3 * s * s * t * p1[0] + 3 * s * t * t * p2[0] + t**3 * p3[0],
                    s**3 * p0[1] + 3 * s * s * t * p1[1] + 3 * s * t * t * p2[1] + t**3 * p3[1]))
    return out


def _quad_points(p0, p1, p2, n: int) -> list:
    out = []
    for k in range(1, n + 1):
        t = k / n
        s = 1 - t
        out.append((s * s * p0[0] + 2 * s * t * p1[0] + t * t * p2[0],
                    s * s * p0[1] + 2 * s * t * p1[1] + t * t * p2[1]))
    return out


def cubic(p0, p1, p2, p3, fl: Flattening, what: str = "a cubic curve") -> list:
    """The cubic Bezier ``p0 .. p3`` as points after ``p0``, within the tolerance."""
    return _cubic_points(p0, p1, p2, p3, fl.take(_cubic_steps(p0, p1, p2, p3, fl.tol), what))


def quad(p0, p1, p2, fl: Flattening, what: str = "a quadratic curve") -> list:
    """The quadratic Bezier ``p0 .. p2`` as points after ``p0``, within the tolerance."""
    return _quad_points(p0, p1, p2, fl.take(_quad_steps(p0, p1, p2, fl.tol), what))


def flatten_path(path, fl: Flattening, what: str) -> list:
    """The points of an ezdxf ``Path`` (its start, then every command's),
    its curves flattened as :func:`cubic` and :func:`quad` do.  The whole
    path's count is asked of the budget before any point is made."""
    from ezdxf.path import Command

    def xy(v):
        return (float(v.x), float(v.y))

    cur = xy(path.start)
    plan = []
    total = 0.0
    for cmd in path.commands():
        end = xy(cmd.end)
        if cmd.type == Command.CURVE4_TO:
            ctrl = (xy(cmd.ctrl1), xy(cmd.ctrl2))
            steps = _cubic_steps(cur, *ctrl, end, fl.tol)
        elif cmd.type == Command.CURVE3_TO:
            ctrl = (xy(cmd.ctrl),)
            steps = _quad_steps(cur, *ctrl, end, fl.tol)
        else:  # LINE_TO, MOVE_TO (a DXF polyline path has one subpath)
            ctrl, steps = None, 1.0
        plan.append((cur, ctrl, end, max(1, math.ceil(steps)) if math.isfinite(steps) else 0))
        total += steps
        cur = end
    fl.take(total + 1, what)
    pts = [xy(path.start)]
    for start, ctrl, end, n in plan:
        if ctrl is None:
            pts.append(end)
        elif len(ctrl) == 2:
            pts += _cubic_points(start, *ctrl, end, n)
        else:
            pts += _quad_points(start, *ctrl, end, n)
    return pts
