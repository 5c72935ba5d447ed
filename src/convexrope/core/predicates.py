"""Exact geometric predicates for numba.

Every decision the library makes is the sign of one expression of the form::

    (a - b) * (c - d) - (e - f) * (g - h)

over float64 input coordinates.  ``orient2d``, the cross product of two
difference vectors and the dot product of two difference vectors are all of
this shape.  The sign is computed with a floating-point filter (the error
bound of Shewchuk's ``orient2d``, which applies verbatim to this shape) and,
when the filter cannot decide, an exact evaluation with floating-point
expansions (two-sum, Dekker two-product), so the answer is exact for every
finite input in the supported range (see ``_validate``: coordinates are scaled
by a power of two so that no product overflows or underflows).

Never compile these with ``fastmath``: it reassociates the error-free
transformations and silently breaks them.
"""

from __future__ import annotations

import numpy as np

from ..config import jit

_EPS = 2.0**-53
# Shewchuk, "Adaptive precision floating-point arithmetic and fast robust
# geometric predicates" (1997), ccwerrboundA.
_ERRBOUND = (3.0 + 16.0 * _EPS) * _EPS
_SPLITTER = 2.0**27 + 1.0


@jit
def _two_sum(a, b):
    x = a + b
    bv = x - a
    av = x - bv
    return x, (a - av) + (b - bv)


@jit
def _split(a):
    c = _SPLITTER * a
    hi = c - (c - a)
    return hi, a - hi


@jit
def _two_product(a, b):
    x = a * b
    ahi, alo = _split(a)
    bhi, blo = _split(b)
    err = x - ahi * bhi - alo * bhi - ahi * blo
    return x, alo * blo - err


@jit
def _grow(e, m, b):
    """Add scalar ``b`` to the expansion ``e[:m]`` in place; return new length."""
    q = b
    for k in range(m):
        q, h = _two_sum(q, e[k])
        e[k] = h
    e[m] = q
    return m + 1


@jit
def _exact_sign(a, b, c, d, e, f, g, h):
    """Exact sign of (a-b)(c-d) - (e-f)(g-h) by expansion arithmetic."""
    buf = np.zeros(18)
    p1, p0 = _two_sum(a, -b)
    q1, q0 = _two_sum(c, -d)
    r1, r0 = _two_sum(e, -f)
    s1, s0 = _two_sum(g, -h)
    m = 0
    for u in (p1, p0):
        for v in (q1, q0):
            x, y = _two_product(u, v)
            m = _grow(buf, m, y)
            m = _grow(buf, m, x)
    for u in (r1, r0):
        for v in (s1, s0):
            x, y = _two_product(u, v)
            m = _grow(buf, m, -y)
            m = _grow(buf, m, -x)
    # ``_grow`` keeps the expansion non-overlapping and sorted by magnitude,
    # so the sign is the sign of its last non-zero component.
    for k in range(m - 1, -1, -1):
        if buf[k] > 0.0:
            return 1
        if buf[k] < 0.0:
            return -1
    return 0


@jit
def diffprod_sign(a, b, c, d, e, f, g, h):
    """Exact sign of ``(a-b)*(c-d) - (e-f)*(g-h)``."""
    left = (a - b) * (c - d)
    right = (e - f) * (g - h)
    det = left - right
    bound = _ERRBOUND * (abs(left) + abs(right))
    if det > bound:
        return 1
    if -det > bound:
        return -1
    return _exact_sign(a, b, c, d, e, f, g, h)


@jit
def orient(x, y, i, j, k):
    """Sign of the turn i -> j -> k: +1 left (CCW), -1 right, 0 collinear."""
    return diffprod_sign(x[j], x[i], y[k], y[i], y[j], y[i], x[k], x[i])


# Scalar forms.  Kernels call these with coordinates already loaded: numba
# compiles helpers that take arrays much worse (measured 3-4x slower loops)
# than helpers that take scalars.


@jit
def orient_xy(ax, ay, bx, by, cx, cy):
    """Sign of the turn a -> b -> c: +1 left (CCW), -1 right, 0 collinear."""
    if (cx == ax and cy == ay) or (cx == bx and cy == by):
        # c is a or b (edges that share an end): exactly 0, which the float
        # filter cannot certify, so it would take the exact path
        return 0
    return diffprod_sign(bx, ax, cy, ay, by, ay, cx, ax)


@jit
def cross_xy(ax, ay, bx, by, cx, cy, dx, dy):
    """Exact sign of cross(b - a, d - c)."""
    return diffprod_sign(bx, ax, dy, cy, by, ay, dx, cx)


@jit
def dot_xy(ax, ay, bx, by, cx, cy, dx, dy):
    """Exact sign of dot(b - a, d - c)."""
    return diffprod_sign(bx, ax, dx, cx, ay, by, dy, cy)
