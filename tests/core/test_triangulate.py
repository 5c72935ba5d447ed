"""The exact triangulation of :mod:`convexrope.core.triangulate`.

Every result is checked from first principles, in rational arithmetic: the
``m - 2`` triangles are counterclockwise and not degenerate, every edge of
the polygon is an edge of exactly one triangle (in the polygon's sense)
and no triangle edge runs along the outside, every other triangle edge is
shared by two triangles in opposite senses, and the areas add up to the
polygon's.  A set of triangles with these properties tiles the polygon.
"""

from __future__ import annotations

import random
from fractions import Fraction

import numpy as np
import polygons as G
import pytest

from convexrope.core.triangulate import (
    _sg_below,
    _sg_delete,
    _sg_insert,
    _sg_rebuild,
    triangulate,
)


def ccw_arrays(pts):
    pts = [(float(x), float(y)) for x, y in pts]
    m = len(pts)
    area = sum(pts[k][0] * pts[(k + 1) % m][1] - pts[(k + 1) % m][0] * pts[k][1]
               for k in range(m))
    if area < 0:
        pts = pts[::-1]
    return np.array([p[0] for p in pts]), np.array([p[1] for p in pts])


def fault(x, y, tri) -> str | None:
    """What is wrong with ``tri`` as a triangulation of the CCW polygon
    ``x, y``, exactly; ``None`` if nothing."""
    m = len(x)
    X = [Fraction(v) for v in x]
    Y = [Fraction(v) for v in y]

    def cross2(a, b, c):
        return (X[b] - X[a]) * (Y[c] - Y[a]) - (Y[b] - Y[a]) * (X[c] - X[a])

    if tri.shape != (m - 2, 3) or (tri < 0).any():
        return "no triangulation"
    edges = set()
    total = Fraction(0)
    for a, b, c in tri.tolist():
        area = cross2(a, b, c)
        if area <= 0:
            return f"triangle {(a, b, c)} is not counterclockwise"
        total += area
        for e in ((a, b), (b, c), (c, a)):
            if e in edges:
                return f"edge {e} in two triangles in the same sense"
            edges.add(e)
    for v in range(m):
        w = (v + 1) % m
        if (v, w) not in edges:
            return f"polygon edge {v} in no triangle"
        if (w, v) in edges:
            return f"a triangle outside polygon edge {v}"
    for a, b in edges:
        if b != (a + 1) % m and (b, a) not in edges:
            return f"diagonal {(a, b)} on one triangle only"
    if total != sum(X[k] * Y[(k + 1) % m] - X[(k + 1) % m] * Y[k] for k in range(m)):
        return "the areas do not add up"
    return None


@pytest.mark.parametrize("gen", sorted(G.generators()))
def test_random_generators(gen):
    """Every test generator, degenerate ones included (collinear runs, axis
    parallel edges, repeated directions), from several start vertices."""
    gens = G.generators()
    for k in range(150):
        R = random.Random(f"triangulate-{gen}-{k}")
        pts = G.reorient(R, gens[gen](R))
        x, y = ccw_arrays(pts)
        assert fault(x, y, triangulate(x, y)) is None, (gen, k)


@pytest.mark.parametrize("name", ["comb", "c_comb", "rect_comb", "filleted", "gear",
                                  "coastline", "spiral"])
def test_structured_polygons(name):
    """Combs (long sweep statuses, so the scapegoat tree rebuilds), a gear,
    a coastline and the fixtures' spiral."""
    pts = {
        "comb": lambda: G.comb(60, 80),
        "c_comb": lambda: G.c_comb(40, 60, overhang=True),
        "rect_comb": lambda: G.rect_comb(150),
        "filleted": lambda: G.filleted_comb(20, 30, 7),
        "gear": lambda: G.gear(teeth_per_side=6, body=40, tooth=3, depth=5),
        "coastline": lambda: G.radial_coastline(random.Random(5), 600, 1),
        "spiral": lambda: G.FIXTURES["spiral"],
    }[name]()
    x, y = ccw_arrays(pts)
    assert fault(x, y, triangulate(x, y)) is None


def test_broken_input_is_reported_not_crashed():
    """A ring that is not simple, or clockwise, gets rows of -1 or a set of
    triangles the check refuses, never a crash or a hang (the kernels never
    validate; an index out of range in a compiled kernel would end the
    process): a bow tie, clockwise rings, and random point lists."""
    x, y = ccw_arrays([(0, 0), (2, 0), (0, 1), (2, 1), (1, 3)])
    assert fault(x, y, triangulate(x, y)) is not None
    gens = G.generators()
    for k in range(200):
        R = random.Random(f"broken-{k}")
        x, y = ccw_arrays(G.random_star(R, R.randint(4, 40)))
        x, y = x[::-1].copy(), y[::-1].copy()  # clockwise
        assert fault(x, y, triangulate(x, y)) is not None
        m = R.randint(4, 30)
        x = np.array([float(R.randint(0, 9)) for _ in range(m)])
        y = np.array([float(R.randint(0, 9)) for _ in range(m)])
        triangulate(x, y)  # any answer, but an answer
        pts = gens["two_opt"](R)
        R.shuffle(pts)
        x, y = ccw_arrays(pts)
        triangulate(x, y)


def test_scapegoat_tree_stays_shallow_and_ordered():
    """The sweep status alone: horizontal edges at heights 0 .. k-1 (edge
    2i from (0, i) to (1, i)) inserted bottom up, the worst order for a
    plain search tree; the depth stays within log_{3/2} of the size plus
    two, the in-order sequence is by height, and the edge below a point is
    the one a scan finds, through deletions and the rebuilds they cause."""
    k = 300
    px = np.empty(2 * k)
    py = np.empty(2 * k)
    px[0::2] = 0.0
    px[1::2] = 1.0
    py[0::2] = np.arange(k)
    py[1::2] = np.arange(k)
    m = 2 * k
    left = np.full(m, -1, np.int64)
    right = np.full(m, -1, np.int64)
    par = np.full(m, -1, np.int64)
    flat = np.empty(m, np.int64)
    stack = np.empty(4 * m + 8, np.int64)

    def inorder(root):
        out, todo, u = [], [], root
        while todo or u >= 0:
            if u >= 0:
                todo.append(u)
                u = left[u]
            else:
                u = todo.pop()
                out.append(int(u))
                u = right[u]
        return out

    def depth(root):
        best, todo = 0, [(root, 1)] if root >= 0 else []
        while todo:
            u, d = todo.pop()
            best = max(best, d)
            todo += [(c, d + 1) for c in (left[u], right[u]) if c >= 0]
        return best

    root = -1
    live = []
    for i in range(k):
        live.append(2 * i)
        root = _sg_insert(px, py, 2 * i, 2 * i, left, right, par, root, len(live), flat, stack)
        assert depth(root) <= np.log(len(live)) / np.log(1.5) + 2
    assert inorder(root) == live
    rng = random.Random(3)
    peak = len(live)
    for e in rng.sample(live, 2 * k // 3):
        root = _sg_delete(e, left, right, par, root)
        live.remove(e)
        if 3 * len(live) < 2 * peak:
            root = _sg_rebuild(root, left, right, par, root, flat, stack)
            peak = len(live)
        assert inorder(root) == live
    # a query point just above height h + 0.5 (vertex 2j of a probe edge)
    for h in range(-1, k):
        qx = np.append(px, 0.5)
        qy = np.append(py, h + 0.5)
        got = _sg_below(qx, qy, m, left, right, root)
        want = max((e for e in live if py[e] <= h + 0.5), default=-1, key=lambda e: py[e])
        assert got == want
