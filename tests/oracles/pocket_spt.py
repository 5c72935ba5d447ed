"""Brute-force shortest path trees in the pockets of a polygon's hull.

For integer polygons in general position (no three vertices collinear):
the visibility graph of each pocket (the chain between two consecutive hull
boundary vertices, closed by the lid) with exact integer predicates, and
Dijkstra from the pocket's first hull vertex.  Quadratic in edges per
segment, cubic in all: for small polygons only.
"""

from __future__ import annotations

import heapq
import math


def orient(a, b, c) -> int:
    v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (v > 0) - (v < 0)


def general_position(pts) -> bool:
    """No three vertices collinear."""
    n = len(pts)
    return all(
        orient(pts[i], pts[j], pts[k]) != 0
        for i in range(n)
        for j in range(i + 1, n)
        for k in range(j + 1, n)
    )


def _crosses(a, b, c, d) -> bool:
    return orient(a, b, c) * orient(a, b, d) < 0 and orient(c, d, a) * orient(c, d, b) < 0


def _in_closed_ring(ring, p) -> bool:
    inside = False
    m = len(ring)
    for k in range(m):
        a, b = ring[k], ring[(k + 1) % m]
        if (orient(a, b, p) == 0 and min(a[0], b[0]) <= p[0] <= max(a[0], b[0])
                and min(a[1], b[1]) <= p[1] <= max(a[1], b[1])):
            return True
        if (a[1] > p[1]) != (b[1] > p[1]):
            if (orient(a, b, p) if b[1] > a[1] else -orient(a, b, p)) > 0:
                inside = not inside
    return inside


def pocket_trees(pts, hull_boundary):
    """For each pocket of the CCW integer polygon ``pts`` (consecutive
    entries ``ha, hz`` of ``hull_boundary`` more than one edge apart):
    ``(chain, parent)``, the pocket's vertices from ``ha`` to ``hz`` in
    boundary order and, per chain position, the chain position of its
    parent in the shortest path tree from ``ha`` (-1 for ``ha``)."""
    n = len(pts)
    doubled = [(2 * x, 2 * y) for x, y in pts]  # midpoints stay integer
    hb = list(hull_boundary)
    out = []
    for t in range(len(hb)):
        ha, hz = hb[t], hb[(t + 1) % len(hb)]
        length = (hz - ha) % n
        if length < 2:
            continue
        chain = [(ha + k) % n for k in range(length + 1)]
        ring = [doubled[v] for v in chain]
        m = len(ring)
        adj = [[] for _ in range(m)]
        for a in range(m):
            for b in range(a + 1, m):
                u, v = ring[a], ring[b]
                ok = not any(_crosses(u, v, ring[k], ring[(k + 1) % m]) for k in range(m))
                if ok and b != a + 1:
                    ok = _in_closed_ring(ring, ((u[0] + v[0]) // 2, (u[1] + v[1]) // 2))
                if ok:
                    w = math.hypot(u[0] - v[0], u[1] - v[1])
                    adj[a].append((b, w))
                    adj[b].append((a, w))
        dist = [math.inf] * m
        parent = [-1] * m
        dist[0] = 0.0
        heap = [(0.0, 0)]
        while heap:
            d, a = heapq.heappop(heap)
            if d > dist[a]:
                continue
            for b, w in adj[a]:
                if d + w < dist[b]:
                    dist[b] = d + w
                    parent[b] = a
                    heapq.heappush(heap, (dist[b], b))
        out.append((chain, parent))
    return out
