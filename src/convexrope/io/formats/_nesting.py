"""Closed loops nested into parts: an outer loop with the loops directly
inside it as its holes (used by the DXF and SVG readers).

A loop's parent is the smallest loop that contains it (its first vertex
decided inside by the exact even-odd test of
:func:`convexrope.core.rings.point_in_ring`); the depth counts the
ancestors.  Loops at even depth are parts, loops at odd depth are holes of
their parent, and an island in a hole is a part again.  Bounding boxes
prune the containment tests; nothing recurses.
"""

from __future__ import annotations

import numpy as np

from ...core.rings import point_in_ring

__all__ = ["nest", "ring_area", "tree"]


def ring_area(ring) -> float:
    """The signed area of a closed ring (positive counter-clockwise).

    >>> ring_area([(0, 0), (2, 0), (2, 1), (0, 1)])
    2.0
    """
    r = np.asarray(ring, dtype=np.float64)
    x, y = r[:, 0], r[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def tree(rings) -> tuple[list[int], list[int], list[int]]:
    """``(order, parent, depth)`` of ``rings``: the indices by decreasing
    area, each ring's smallest container (-1 for none) and the number of
    rings around it.

    >>> square = lambda x, y, s: [(x, y), (x + s, y), (x + s, y + s), (x, y + s)]
    >>> tree([square(1, 1, 1), square(0, 0, 10)])
    ([1, 0], [1, -1], [1, 0])
    """
    n = len(rings)
    arrs = [np.asarray(r, dtype=np.float64) for r in rings]
    if n == 0:
        return [], [], []
    area = np.array([abs(ring_area(r)) for r in arrs])
    lo = np.array([r.min(axis=0) for r in arrs])
    hi = np.array([r.max(axis=0) for r in arrs])
    order = sorted(range(n), key=lambda k: (-area[k], k))
    idx = np.array(order)
    lo_o, hi_o = lo[idx], hi[idx]  # in processing order: the first i are placed
    parent = [-1] * n
    depth = [0] * n
    for i, k in enumerate(order):
        if i == 0:
            continue
        box = ((lo_o[:i, 0] <= lo[k, 0]) & (lo_o[:i, 1] <= lo[k, 1])
               & (hi_o[:i, 0] >= hi[k, 0]) & (hi_o[:i, 1] >= hi[k, 1]))
        for j in idx[:i][box][::-1].tolist():  # smallest area first
            if point_in_ring(arrs[k][0], arrs[j]):
                parent[k] = j
                depth[k] = depth[j] + 1
                break
    return order, parent, depth


def nest(rings) -> list[tuple[int, list[int]]]:
    """``[(outer, [holes...]), ...]``: the parts made of ``rings``, as
    indices, the largest loop first (outer loops and holes).

    >>> square = lambda x, y, s: [(x, y), (x + s, y), (x + s, y + s), (x, y + s)]
    >>> nest([square(1, 1, 1), square(0, 0, 10), square(5, 5, 2), square(20, 0, 1)])
    [(1, [2, 0]), (3, [])]
    """
    order, parent, depth = tree(rings)
    holes: dict[int, list[int]] = {}
    for j in order:
        if depth[j] % 2:
            holes.setdefault(parent[j], []).append(j)
    return [(k, holes.get(k, [])) for k in order if depth[k] % 2 == 0]
