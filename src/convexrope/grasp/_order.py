"""Exact order of directions: comparisons, the one merge sort, groups.

Every index in the grasp kernels is the caller's vertex number.  Two
coordinate sets are passed around: ``X, Y`` are the caller's coordinates
scaled by a power of two (exact) so that the exact predicates of
:mod:`convexrope.core.predicates` cannot overflow; they are used for every
*decision*.  ``PX, PY`` are the caller's own coordinates; they are used only
for *reported* floats (widths, depths, points, scores).

A *direction* is always given by two points, ``from -> to``, and compared with
exact predicates: absolute order is "half-plane, then cross sign" with angle
0 (the +x axis) first; relative order around a vertex uses the same rule from
a reference direction.  No float angle takes part in a decision.

The comparisons take scalars (numba compiles helpers taking arrays markedly
slower); kernels take arrays and never validate.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from ..core.predicates import cross_xy, dot_xy


@jit(inline="always")
def _half(ax, ay, bx, by):
    """0 if the angle of b - a is in [0, pi), 1 if in [pi, 2 pi)."""
    if by > ay:
        return 0
    if by == ay and bx > ax:
        return 0
    return 1


@jit(inline="always")
def _cmp_in_halves(h1, h2, ax, ay, bx, by, cx, cy, dx, dy):
    """Order of the directions b - a and d - c, which lie in the half-planes
    h1 and h2 of the same reference: by half-plane, then within one by the
    sign of their cross product.  -1, 0, +1."""
    if h1 != h2:
        return -1 if h1 < h2 else 1
    s = cross_xy(ax, ay, bx, by, cx, cy, dx, dy)
    if s > 0:
        return -1
    if s < 0:
        return 1
    return 0


@jit(inline="always")
def dir_cmp(ax, ay, bx, by, cx, cy, dx, dy):
    """Exact comparison of the angles, in [0, 2 pi), of b - a and d - c:
    -1 (first is smaller), 0 (same direction), +1."""
    return _cmp_in_halves(_half(ax, ay, bx, by), _half(cx, cy, dx, dy),
                          ax, ay, bx, by, cx, cy, dx, dy)


@jit(inline="always")
def _rel_half(rax, ray, rbx, rby, ax, ay, bx, by):
    """0 if the CCW angle from direction rb - ra to b - a is in [0, pi)."""
    c = cross_xy(rax, ray, rbx, rby, ax, ay, bx, by)
    if c > 0:
        return 0
    if c < 0:
        return 1
    if dot_xy(rax, ray, rbx, rby, ax, ay, bx, by) > 0:
        return 0
    return 1


@jit(inline="always")
def rel_cmp(rax, ray, rbx, rby, ax, ay, bx, by, cx, cy, dx, dy):
    """Exact comparison of the CCW angles, measured from the reference
    direction rb - ra, of b - a and d - c: -1, 0, +1."""
    return _cmp_in_halves(_rel_half(rax, ray, rbx, rby, ax, ay, bx, by),
                          _rel_half(rax, ray, rbx, rby, cx, cy, dx, dy),
                          ax, ay, bx, by, cx, cy, dx, dy)


@jit
def sort_directions(fx, fy, tx, ty, relative, rax, ray, rbx, rby):
    """Indices sorting the directions ``(tx - fx, ty - fy)`` by exact angle:
    absolute, in [0, 2 pi) from the +x axis (``relative`` False), or the CCW
    angle from the reference direction ``rb - ra`` (``relative`` True).
    Equal directions keep their input order (a stable bottom-up merge sort,
    O(m log m) exact comparisons).

    The one sort of the grasp layer: the surfaces' palm directions
    (absolute) and the chain vertices of a pocket seen from its vertex
    (relative) both use it.  The comparator is chosen by a flag rather than
    passed in: numba never caches a kernel that takes a function.
    """
    m = fx.shape[0]
    a = np.arange(m).astype(np.int64)
    b = np.empty(m, np.int64)
    width = 1
    while width < m:
        lo = 0
        while lo < m:
            mid = min(lo + width, m)
            hi = min(lo + 2 * width, m)
            i = lo
            j = mid
            k = lo
            while i < mid and j < hi:
                p = a[i]
                q = a[j]
                if relative:
                    c = rel_cmp(rax, ray, rbx, rby, fx[p], fy[p], tx[p], ty[p],
                                fx[q], fy[q], tx[q], ty[q])
                else:
                    c = dir_cmp(fx[p], fy[p], tx[p], ty[p], fx[q], fy[q], tx[q], ty[q])
                # p comes from the left run: on a tie it stays first (stable)
                if c <= 0:
                    b[k] = p
                    i += 1
                else:
                    b[k] = q
                    j += 1
                k += 1
            while i < mid:
                b[k] = a[i]
                i += 1
                k += 1
            while j < hi:
                b[k] = a[j]
                j += 1
                k += 1
            lo += 2 * width
        a, b = b, a
        width *= 2
    return a


@jit
def direction_groups(fx, fy, tx, ty, order):
    """Group id (0, 1, ...) of each sorted position: consecutive directions
    that are exactly equal share a group."""
    m = order.shape[0]
    g = np.zeros(m, np.int64)
    cur = 0
    for k in range(1, m):
        p = order[k - 1]
        q = order[k]
        if dir_cmp(fx[p], fy[p], tx[p], ty[p], fx[q], fy[q], tx[q], ty[q]) != 0:
            cur += 1
        g[k] = cur
    return g
