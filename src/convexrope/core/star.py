"""A linear-time certificate of simplicity for star-shaped rings.

:func:`star_certificate` proves a ring simple (and counterclockwise) when a
point strictly left of every edge, around which the boundary winds once,
exists and is found: every edge then lies in its own open angular wedge
from that point.  The point is proposed in floats by Seidel's linear
program over the edges' half-planes (:func:`_kernel_lp`) and checked with
exact predicates only (:func:`_star_around`).  A ring it cannot certify
goes to the exact O(n log n) sweep of :mod:`convexrope.core.simple`, which
also names the edges that meet.

Kernels take arrays and never validate.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from .predicates import orient_xy

#: edges per block of the linear program's order (see star_certificate)
_LP_BLOCK = 8

#: the linear programs' directions: two opposite, then the perpendicular
#: pair; generic, so that ties in the box are unlikely
_DIRECTIONS = ((1.0, 0.37), (-1.0, -0.37), (-0.37, 1.0), (0.37, -1.0))


@jit
def _lp_edge(blocks, inner, q, n):
    """The ``q``-th edge of the blocked order: block ``blocks[q // B]``,
    and inside it the offset ``inner[q % B]`` (the last block may be
    short: its missing edges are ``>= n``)."""
    return blocks[q // _LP_BLOCK] * _LP_BLOCK + inner[q % _LP_BLOCK]


@jit
def _shuffled(m, st):
    """``0 .. m-1`` in a fixed pseudo-random order (xorshift Fisher-Yates
    from the seed ``st``)."""
    out = np.arange(m)
    for k in range(m - 1, 0, -1):
        st ^= st << np.uint64(13)
        st ^= st >> np.uint64(7)
        st ^= st << np.uint64(17)
        r = np.int64(st % np.uint64(k + 1))
        out[k], out[r] = out[r], out[k]
    return out


@jit
def _slab(lo, hi, a, u, vmin, vmax):
    """The parameters ``t`` in ``[lo, hi]`` with ``vmin <= a + t u <= vmax``
    (one coordinate of the box); an empty interval has ``lo > hi``."""
    if u != 0.0:
        t1 = (vmin - a) / u
        t2 = (vmax - a) / u
        return max(lo, min(t1, t2)), min(hi, max(t1, t2))
    if vmin <= a <= vmax:
        return lo, hi
    return np.inf, -np.inf


@jit
def _kernel_lp(x, y, blocks, inner, dx, dy, box, budget):
    """Seidel's incremental 2D linear program, in floats: a point of the
    polygon's kernel (left of every edge line) that maximises ``d . c``
    inside ``box`` = (xmin, xmax, ymin, ymax), taking the edges in the
    blocked order ``blocks``, ``inner`` (:func:`_lp_edge`).  Returns ``(ok, cx, cy,
    work)``; ``ok`` is False when the kernel looks empty or ``budget``
    evaluations are spent.  Only a candidate: :func:`star_certificate`
    decides exactly."""
    n = x.shape[0]
    xmin, xmax, ymin, ymax = box[0], box[1], box[2], box[3]
    cx = xmax if dx > 0 else xmin
    cy = ymax if dy > 0 else ymin
    work = 0
    m = blocks.shape[0] * _LP_BLOCK
    for q in range(m):
        k = _lp_edge(blocks, inner, q, n)
        if k >= n:
            continue
        k1 = k + 1 if k + 1 < n else 0
        ax = x[k]
        ay = y[k]
        ux = x[k1] - ax
        uy = y[k1] - ay
        # violated beyond rounding (collinear runs, e.g. densified edges,
        # would otherwise re-solve the program at every copy of a line)
        wx = cx - ax
        wy = cy - ay
        if ux * wy - uy * wx >= -1e-14 * (abs(ux) + abs(uy)) * (abs(wx) + abs(wy)):
            continue
        # the optimum moves onto this edge's line a + t u (Seidel's step):
        # a one-dimensional program over the box and the edges before it
        lo, hi = _slab(-np.inf, np.inf, ax, ux, xmin, xmax)
        lo, hi = _slab(lo, hi, ay, uy, ymin, ymax)
        work += q
        if work > budget:
            return False, cx, cy, work
        for r in range(q):
            j = _lp_edge(blocks, inner, r, n)
            if j >= n:
                continue
            j1 = j + 1 if j + 1 < n else 0
            vx = x[j1] - x[j]
            vy = y[j1] - y[j]
            # left of edge j: cross(v, a + t u - p_j) >= 0
            g0 = vx * (ay - y[j]) - vy * (ax - x[j])
            s = vx * uy - vy * ux
            if s > 0.0:
                lo = max(lo, -g0 / s)
            elif s < 0.0:
                hi = min(hi, -g0 / s)
            elif g0 < 0.0:
                return False, cx, cy, work
        if not lo <= hi:
            return False, cx, cy, work
        du = dx * ux + dy * uy
        t = hi if du > 0.0 else (lo if du < 0.0 else 0.5 * (lo + hi))
        cx = ax + t * ux
        cy = ay + t * uy
    return True, cx, cy, work


@jit(nogil=True)
def star_certificate(x, y):
    """Whether the ring is certified simple by being star-shaped, in O(n).

    The ring (open: edge ``k`` joins vertex ``k`` and ``(k + 1) % n``, as in
    :func:`convexrope.core.simple.find_intersection`) is certified when a point ``c`` lies strictly
    left of every edge, ``orient(c, p_k, p_{k+1}) > 0`` exactly, and the
    boundary winds around ``c`` exactly once (one edge crosses the
    half-line from ``c`` in direction +x, half-open in y, exact
    comparisons).  Then the edges lie in the open angular wedges
    ``(p_k, p_{k+1})`` seen from ``c``, which tile the turn once: two edges
    can only meet on a ray they share, i.e. when they are consecutive, and
    then only at their common vertex (every other point of an edge is
    strictly inside its wedge).  So the ring is simple and counterclockwise.

    ``c`` is found in floats: the midpoint of two opposite extreme points
    of the kernel (the intersection of the edges' left half-planes), or
    the mean of four when that midpoint fails, each
    by Seidel's linear program over the edges in a fixed pseudo-random
    order of blocks of 8 consecutive edges, shuffled inside each block too
    (random stars, wiggly and coastline-like polygons, circles and gears of
    500 to 1e6 vertices: 0.5-4.5n constraint evaluations each; blocks of 32
    in the order they come took 13n on circles), within a budget of ``32 n``
    evaluations for all of them, so that the call stays O(n) on any input.
    Only the exact test above decides; ``False`` proves nothing (the ring
    may be simple and not star-shaped, its kernel may be too thin, or it may
    be clockwise): the shell then runs the sweep.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0.0, 4.0, 4.0, 2.0, 0.0])
    >>> y = np.array([0.0, 0.0, 4.0, 1.0, 4.0])
    >>> bool(star_certificate(x, y))
    True
    >>> bool(star_certificate(x[::-1].copy(), y[::-1].copy()))  # clockwise
    False
    """
    n = x.shape[0]
    box = np.empty(4)
    box[0] = x.min()
    box[1] = x.max()
    box[2] = y.min()
    box[3] = y.max()
    # a fixed pseudo-random order (xorshift Fisher-Yates) of blocks of
    # consecutive edges, and of the edges inside a block: Seidel's expected
    # O(n) wants an order unrelated to the ring's, memory wants neighbours
    nb = (n + _LP_BLOCK - 1) // _LP_BLOCK
    blocks = _shuffled(nb, np.uint64(0x9E3779B97F4A7C15))
    inner = _shuffled(_LP_BLOCK, np.uint64(0x2545F4914F6CDD1D))
    # two opposite extreme points of the kernel: their midpoint is inside it,
    # strictly unless both lie on one edge line (a thin kernel along an
    # edge); then the mean of four, adding the perpendicular extremes
    budget = 32 * n  # shared by the programs: O(n) on any input
    sx = 0.0
    sy = 0.0
    for d in range(4):
        dx, dy = _DIRECTIONS[d]
        ok, px, py, w = _kernel_lp(x, y, blocks, inner, dx, dy, box, budget)
        if not ok:
            return False
        budget -= w
        sx += px
        sy += py
        if d == 1 and _star_around(x, y, 0.5 * sx, 0.5 * sy):
            return True
    return _star_around(x, y, 0.25 * sx, 0.25 * sy)


@jit
def _star_around(x, y, cx, cy):
    """The exact test of :func:`star_certificate` for the point ``c``."""
    n = x.shape[0]
    if not (np.isfinite(cx) and np.isfinite(cy)):
        return False
    up = 0
    for k in range(n):
        k1 = k + 1 if k + 1 < n else 0
        if orient_xy(cx, cy, x[k], y[k], x[k1], y[k1]) <= 0:
            return False
        # with c strictly left of every edge, an edge that rises across
        # y = cy crosses it right of c, and one that falls crosses left
        if y[k] <= cy < y[k1]:
            up += 1
            if up > 1:
                return False
    return up == 1
