"""A cheap certificate for results computed without the simplicity sweep.

With ``validate=False`` the engine trusts the caller that the ring is simple.
On a ring that is not, the passes still run to the end, but what they report
is meaningless (a hull of one corner, sources into nowhere).  Instead of
returning that, :func:`ropes` runs :func:`ring_fault` on the result: a few
necessary conditions of simplicity, each decided exactly, in O(n log h)
for h hull corners -- a fraction of the rope pass itself, against the
O(n log n) of the sweep (``benchmarks/bench_ropes.py`` measures both).

The conditions (in the kernels' internal polygon: CCW, vertex 0 the
lexicographically smallest, vertex n a copy of vertex 0):

1. The boundary turns exactly once around, counterclockwise: the winding
   count of its edge directions (the integer windings of
   :mod:`convexrope.core.rope_pass`, one exact ``orient2d`` per vertex) is
   1.  A figure-eight turns 0 times, a doubly wound ring twice; a spike
   (an edge folding back onto the previous one) is refused outright.
2. The hull the rope pass found (Sec. IV) is the convex hull of the
   vertices: its corners come in boundary order, turn strictly left, and
   every vertex lies in the closed convex polygon they span (a binary search
   over the fan from vertex 0, O(log h) exact tests per vertex).

What it catches and what it cannot (``benchmarks/certificate_coverage.py``
measures it on damaged random stars, deciding simplicity with the sweep):
every ring of uniform random points, every star with two neighbours
swapped, about 96 % of stars with a run of vertices reversed and about 72 %
of stars with one vertex moved to a random place are refused.  What passes
is a ring that crosses itself inside one pocket of its hull with crossings
of opposite signs (a vertex pulled across a neighbouring spike): its
winding, its turning in every pocket and every vertex's local picture are
those of a simple ring, and some of those rings get visible sets that
differ from the definition.  No local test can refuse them: a
self-overlapping ring (an immersed disc) satisfies every condition that
looks at vertices, edges and winding one at a time; only a global
intersection test tells it from a simple ring, and the one that runs in
practice is the O(n log n) sweep that ``validate=True`` runs.  So
``validate=False`` is for rings known to be simple (built by the caller,
or already checked); for anything else keep the default.  The kernels take
arrays and never validate.
"""

from __future__ import annotations

from ..config import jit, kernel
from .predicates import dot_xy, orient_xy
from .rope_pass import _add_turn

#: Codes of :func:`ring_fault_kernel` (0: no fault found).
OK = 0
WINDING = 1  # the boundary does not turn exactly once around
SPIKE = 2  # an edge folds straight back onto the previous one
HULL_ORDER = 3  # hull corners out of boundary order, or fewer than 3
HULL_TURN = 4  # the hull does not turn strictly left at a corner
OUTSIDE_HULL = 5  # a vertex lies outside the hull the pass found


@jit(nogil=True)
def ring_fault_kernel(x, y, corners):
    """``(code, where, value)``: the first necessary condition of simplicity
    that fails (a code above), at internal vertex ``where`` (-1 if none), and
    the winding count for :data:`WINDING`.  ``corners`` are the strict hull
    corners, internal indices, CCW from 0."""
    n = x.shape[0] - 1
    # 1. winding of the edge directions once around the boundary
    w = 0
    for i in range(n):
        k = i - 1 if i > 0 else n - 1
        j = i + 1
        # an exact reversal: orient 0 and the next edge points back
        if orient_xy(x[k], y[k], x[i], y[i], x[j], y[j]) == 0:
            if dot_xy(x[k], y[k], x[i], y[i], x[i], y[i], x[j], y[j]) < 0:
                return SPIKE, i, 0
        w = _add_turn(w, x, y, k, i, j)
    if w != 1:
        return WINDING, -1, w
    # 2. the hull: order, convexity, containment
    h = corners.shape[0]
    if h < 3 or corners[0] != 0:
        return HULL_ORDER, -1, 0
    for t in range(1, h):
        if corners[t] <= corners[t - 1]:
            return HULL_ORDER, corners[t], 0
    for t in range(h):
        a = corners[t - 1] if t > 0 else corners[h - 1]
        b = corners[t]
        c = corners[t + 1] if t + 1 < h else corners[0]
        if orient_xy(x[a], y[a], x[b], y[b], x[c], y[c]) <= 0:
            return HULL_TURN, b, 0
    c0x = x[0]
    c0y = y[0]
    first = corners[1]
    last = corners[h - 1]
    for i in range(1, n):
        px = x[i]
        py = y[i]
        if orient_xy(c0x, c0y, x[first], y[first], px, py) < 0:
            return OUTSIDE_HULL, i, 0
        if orient_xy(c0x, c0y, x[last], y[last], px, py) > 0:
            return OUTSIDE_HULL, i, 0
        # the fan wedge (corners[lo], corners[lo + 1]) holding p
        lo = 1
        hi = h - 1
        while hi - lo > 1:
            mid = (lo + hi) // 2
            m = corners[mid]
            if orient_xy(c0x, c0y, x[m], y[m], px, py) >= 0:
                lo = mid
            else:
                hi = mid
        a = corners[lo]
        b = corners[hi]
        if orient_xy(x[a], y[a], x[b], y[b], px, py) < 0:
            return OUTSIDE_HULL, i, 0
    return OK, -1, 0


_WHY = {
    WINDING: "its boundary turns {value} times around instead of once",
    SPIKE: "its boundary folds straight back on itself at vertex {vertex}",
    HULL_ORDER: "its convex hull corners do not come in boundary order",
    HULL_TURN: "its convex hull does not turn left at vertex {vertex}",
    OUTSIDE_HULL: "vertex {vertex} lies outside the hull the rope pass found",
}


def ring_fault(x, y, corners, order) -> str | None:
    """Why the ring cannot be simple, in the caller's numbering (``order``
    maps internal to caller indices), or ``None`` if every condition holds."""
    code, where, value = kernel(ring_fault_kernel, x.shape[0])(x, y, corners)
    if code == OK:
        return None
    vertex = int(order[where]) if where >= 0 else -1
    return _WHY[int(code)].format(vertex=vertex, value=int(value))
