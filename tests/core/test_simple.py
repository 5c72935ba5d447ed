"""Tests for :mod:`convexrope.core.simple` (exact simplicity test of a ring).

The oracle is an O(n^2) brute force written here with ``fractions.Fraction``
(every float converts exactly), independent of ``_simple`` and of
``_predicates``: for every pair of edges it computes the exact intersection
set of the two closed segments (empty, a point or a segment) and calls the
pair illegal unless the set is empty or, for consecutive edges, exactly their
shared vertex.
"""

from __future__ import annotations

import json
import math
import os
import random
import subprocess
import sys
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from paths import SRC

from convexrope.core.simple import (
    _lex_order,
    find_intersection,
    find_intersection_ordered,
    lex_order,
)
from convexrope.core.star import star_certificate

ULP = 2.0**-53  # half the spacing of the floats in [0.5, 1)


# ---------------------------------------------------------------------------
# Brute-force oracle (Fractions only)
# ---------------------------------------------------------------------------


def _sub(p, q):
    return (p[0] - q[0], p[1] - q[1])


def _cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def _dot(u, v):
    return u[0] * v[0] + u[1] * v[1]


def _segment_intersection(p1, p2, p3, p4):
    """Exact intersection of closed segments [p1, p2] and [p3, p4].

    Returns ``None``, ``("pt", P)`` or ``("seg", P, Q)``; the segments must
    have positive length.
    """
    r = _sub(p2, p1)
    s = _sub(p4, p3)
    q = _sub(p3, p1)
    denom = _cross(r, s)
    if denom != 0:
        t = _cross(q, s) / denom
        u = _cross(q, r) / denom
        if 0 <= t <= 1 and 0 <= u <= 1:
            return ("pt", (p1[0] + t * r[0], p1[1] + t * r[1]))
        return None
    if _cross(q, r) != 0:
        return None  # parallel, distinct lines
    rr = _dot(r, r)
    t0 = _dot(q, r) / rr
    t1 = _dot(_sub(p4, p1), r) / rr
    lo = max(Fraction(0), min(t0, t1))
    hi = min(Fraction(1), max(t0, t1))
    if lo > hi:
        return None
    a = (p1[0] + lo * r[0], p1[1] + lo * r[1])
    if lo == hi:
        return ("pt", a)
    return ("seg", a, (p1[0] + hi * r[0], p1[1] + hi * r[1]))


def _exact(points):
    return [(Fraction(float(px)), Fraction(float(py))) for px, py in points]


def pair_illegal(pts, e, f):
    """Whether edges ``e`` and ``f`` of the exact ring ``pts`` meet illegally."""
    n = len(pts)
    if e == f:
        return False
    ve = {e, (e + 1) % n}
    vf = {f, (f + 1) % n}
    inter = _segment_intersection(pts[e], pts[(e + 1) % n], pts[f], pts[(f + 1) % n])
    if inter is None:
        return False
    shared = ve & vf
    if shared:  # consecutive edges: only their shared vertex is allowed
        (s,) = shared
        return inter != ("pt", pts[s])
    return True


def brute_simple(pts):
    n = len(pts)
    return not any(pair_illegal(pts, e, f) for e in range(n) for f in range(e + 1, n))


def has_degenerate_edge(points):
    n = len(points)
    return any(tuple(points[k]) == tuple(points[(k + 1) % n]) for k in range(n))


def run(points):
    """``find_intersection`` on a list of (x, y); the same answer with the
    status a scapegoat tree from the start and from a few steps in (the
    in-order sequence, and so every decision, does not depend on the
    tree's shape)."""
    arr = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    x = np.ascontiguousarray(arr[:, 0])
    y = np.ascontiguousarray(arr[:, 1])
    a, b = find_intersection(x, y)
    if len(x) >= 3:
        order = lex_order(x, y)
        for budget in (0, 7):
            assert find_intersection_ordered(x, y, order, budget) == (a, b), budget
    return int(a), int(b)


def certified(points):
    """Whether :func:`star_certificate` certifies the ring, in either
    orientation (it only certifies counterclockwise rings)."""
    arr = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    x = np.ascontiguousarray(arr[:, 0])
    y = np.ascontiguousarray(arr[:, 1])
    return bool(star_certificate(x, y) or star_certificate(x[::-1].copy(), y[::-1].copy()))


def check(points):
    """Compare ``find_intersection`` with the brute force, and the star
    certificate with both (it may refuse a simple ring, never certify
    another); return the sweep's answer."""
    assert not has_degenerate_edge(points)
    pts = _exact(points)
    res = run(points)
    simple = brute_simple(pts)
    if certified(points):
        assert simple, ("star certificate on a non-simple ring", points)
    if simple:
        assert res == (-1, -1), (points, res)
    else:
        a, b = res
        assert 0 <= a < b < len(points), (points, res)
        assert pair_illegal(pts, a, b), (points, res)
    return res


# ---------------------------------------------------------------------------
# Generators
# ---------------------------------------------------------------------------


def star_polygon(rng, n, integer=False, scale=1.0):
    """Random star polygon around the origin (simple for n >= 4)."""
    theta = 2 * np.pi * (np.arange(n) + rng.uniform(0.05, 0.95, n)) / n
    r = rng.uniform(0.3, 1.0, n) * scale
    x = r * np.cos(theta)
    y = r * np.sin(theta)
    if integer:
        x = np.round(x)
        y = np.round(y)
    return np.column_stack([x, y])


def angular_grid_polygon(rng, k, size):
    """Grid points ordered by angle around a random center (often simple).

    Full of collinear points, vertical edges and edges through vertices.
    """
    cells = [(i, j) for i in range(size + 1) for j in range(size + 1)]
    idx = rng.choice(len(cells), size=k, replace=False)
    pts = [cells[i] for i in idx]
    cx, cy = rng.uniform(0, size, 2)
    pts.sort(key=lambda p: (math.atan2(p[1] - cy, p[0] - cx), math.hypot(p[0] - cx, p[1] - cy)))
    return pts


def drop_degenerate(points):
    """Remove consecutive duplicates (cyclically), as the caller would."""
    out = []
    for p in points:
        if not out or tuple(out[-1]) != tuple(p):
            out.append(tuple(p))
    while len(out) > 1 and out[0] == out[-1]:
        out.pop()
    return out


# ---------------------------------------------------------------------------
# Named cases
# ---------------------------------------------------------------------------

NAMED = {
    # name: (points, simple?)
    "triangle": ([(0, 0), (1, 0), (0, 1)], True),
    "triangle_cw": ([(0, 0), (0, 1), (1, 0)], True),
    "collinear_triangle": ([(0, 0), (1, 0), (2, 0)], False),
    "collinear_triangle_2": ([(0, 0), (2, 0), (1, 0)], False),
    "collinear_vertical_triangle": ([(0, 0), (0, 2), (0, 1)], False),
    "square": ([(0, 0), (1, 0), (1, 1), (0, 1)], True),
    "bow_tie": ([(0, 0), (1, 1), (1, 0), (0, 1)], False),
    # Vertex 3 lies on the interior of edge 0.
    "touch": ([(0, 0), (2, 0), (2, 2), (1, 0), (0, 2)], False),
    # Vertex 2 lies on the interior of edge 4 (vertical).
    "touch_vertical": ([(0, 0), (2, 0), (0, 1), (2, 2), (0, 2)], False),
    # Edge 5 = (2,0)-(1,0) lies on edge 0 = (0,0)-(3,0).
    "collinear_overlap": (
        [(0, 0), (3, 0), (3, 2), (2, 2), (2, 0.5), (2, 0), (1, 0), (1, -1), (0, -1)],
        False,
    ),
    # Edges 0 = (0,0)-(2,0) and 4 = (3,0)-(1,0) overlap on y = 0 in [1, 2].
    "collinear_overlap_2": ([(0, 0), (2, 0), (2, -1), (3, -1), (3, 0), (1, 0), (1, 1)], False),
    # Consecutive edges 0 and 1 fold back onto each other.
    "spike": ([(0, 0), (2, 0), (1, 0), (1, 1)], False),
    "spike_vertical": ([(0, 0), (2, 0), (2, 2), (2, 1), (0, 2)], False),
    "spike_wrap": ([(1, 0), (1, 1), (0, 1), (0, 0), (2, 0)], False),
    # Collinear consecutive edges that continue straight on are fine.
    "collinear_vertex": ([(0, 0), (1, 0), (2, 0), (2, 2), (0, 2)], True),
    "collinear_vertices_vertical": ([(0, 0), (1, 0), (1, 1), (1, 2), (1, 3), (0, 3)], True),
    # Vertices 2 and 5 coincide (a figure eight pinched at a point).
    "coincident_vertices": ([(0, 0), (2, 0), (1, 1), (2, 2), (0, 2), (1, 1)], False),
    # Vertices 1 and 3 coincide: two non-consecutive vertices, n = 4.
    "coincident_vertices_4": ([(0, 0), (1, 1), (2, 0), (1, 1)], False),
    "vertical_edges": ([(0, 0), (0, 3), (1, 3), (1, 1), (2, 1), (2, 3), (3, 3), (3, 0)], True),
    # Two vertical edges on x = 1 overlapping in [1, 2].
    "vertical_overlap": ([(0, 0), (1, 0), (1, 2), (2, 2), (2, 3), (1, 3), (1, 1), (0, 1)], False),
    # Vertical edges on x = 1 meeting end to end: vertices 2 and 6 coincide.
    "vertical_end_touch": ([(0, 0), (1, 0), (1, 1), (2, 1), (2, 2), (1, 2), (1, 1), (0, 1)], False),
    # Comb: every other vertex on x = 0.
    "shared_x_comb": (
        [(0, 2 * i) if k == 0 else (1, 2 * i + 1) for i in range(6) for k in range(2)][:-1]
        + [(3, 10), (3, 0)],
        True,
    ),
    # Many vertices on one vertical line, monotone: simple.
    "shared_x_column": ([(0, i) for i in range(8)] + [(1, 7), (1, 0)], True),
    # The same with one fold on the column.
    "shared_x_column_fold": ([(0, 0), (0, 1), (0, 3), (0, 2), (0, 4), (1, 4), (1, 0)], False),
    # Four vertices on x = 0; edges 2 and 3 fold back along that line.
    "shared_x_touch": ([(0, 0), (1, 1), (0, 2), (0, 1.5), (0, 3), (-1, 3)], False),
    "negative_zero": ([(0.0, 0.0), (1, 0), (1, 1), (-0.0, 1), (-0.0, 0.5)], True),
    "negative_zero_dup": ([(0.0, 0.0), (1, 0), (-0.0, 0.0), (0, 1)], False),
}


@pytest.mark.parametrize("name", sorted(NAMED))
def test_named(name):
    points, simple = NAMED[name]
    assert brute_simple(_exact(points)) is simple  # the case says what it claims
    res = check(points)
    assert (res == (-1, -1)) is simple


def test_named_specific_pairs():
    # Only edges 0 and 2 meet (they cross at the centre).
    assert run(NAMED["bow_tie"][0]) == (0, 2)
    # A collinear triangle: edge 2 = (2,0)-(0,0) overlaps both others; edges
    # 0 and 1 continue straight on through vertex 1, which is legal.
    assert run(NAMED["collinear_triangle"][0]) in ((0, 2), (1, 2))
    # Spike: only edges 0 and 1 meet illegally.
    assert run(NAMED["spike"][0]) == (0, 1)
    # Coincident vertices 2 and 5: reported by the duplicate check.
    assert run(NAMED["coincident_vertices"][0]) == (2, 5)


def test_degenerate_edges_reported_not_crashing():
    assert run([(0, 0), (1, 0), (1, 0), (0, 1)]) == (1, 2)
    assert run([(0, 0), (1, 0), (0, 1), (0, 0)]) == (0, 3)
    assert run([(0, 0), (0, 0), (0, 0)]) == (0, 1)
    assert run([(0.0, 1.0), (-0.0, 1.0), (1, 1), (1, 0)]) == (0, 1)


def test_too_few_vertices():
    with pytest.raises(ValueError):
        run([(0, 0), (1, 0)])


# ---------------------------------------------------------------------------
# Single-defect rings with a known answer
# ---------------------------------------------------------------------------


def comb(m):
    """Comb ring: teeth (0,2i) -> (1,2i+1) -> (0,2i+2), closed through x = 3."""
    pts = []
    for i in range(m):
        pts.append((0.0, 2.0 * i))
        pts.append((1.0, 2.0 * i + 1))
    pts.append((0.0, 2.0 * m))
    pts.append((3.0, 2.0 * m))
    pts.append((3.0, 0.0))
    return pts


@pytest.mark.parametrize("tooth", [0, 1, 17, 250, 499])
def test_comb_single_touch(tooth):
    m = 500
    pts = comb(m)
    assert run(pts) == (-1, -1)
    n = len(pts)
    closing = n - 2  # edge (3, 2m) -> (3, 0)
    touched = list(pts)
    touched[2 * tooth + 1] = (3.0, 2.0 * tooth + 1)  # tip of the tooth on x = 3
    # Both edges at the tip touch the closing edge; nothing else is wrong.
    assert run(touched) in ((2 * tooth, closing), (2 * tooth + 1, closing))
    crossing = list(pts)
    crossing[2 * tooth + 1] = (3.5, 2.0 * tooth + 1)  # through the closing edge
    a, b = run(crossing)
    assert b == closing and a in (2 * tooth, 2 * tooth + 1)
    # A tooth touching the next one: (1, 2i+1) moved to (0, 2i+2)'s left.
    if tooth < m - 1:
        overlap = list(pts)
        overlap[2 * tooth + 1] = (0.0, 2.0 * tooth + 3)  # folds onto the column
        a, b = run(overlap)
        assert pair_illegal(_exact(overlap), a, b)


def test_star_polygons_large():
    rng = np.random.default_rng(1)
    for n in (4, 5, 10, 100, 1000, 20000):
        pts = star_polygon(rng, n)
        assert run(pts) == (-1, -1)


def test_star_polygon_integer_defects():
    """A far vertex moved onto the interior of an edge (a lattice point of it)."""
    rng = np.random.default_rng(2)
    n = 3000
    base = star_polygon(rng, n, integer=True, scale=1e6).astype(np.int64)
    assert not has_degenerate_edge(base.tolist())
    assert run(base) == (-1, -1)
    done = 0
    while done < 20:
        k = int(rng.integers(n))
        p, q = base[k], base[(k + 1) % n]
        d = q - p
        g = math.gcd(int(d[0]), int(d[1]))
        if g < 2:
            continue
        pts = base.copy()
        j = int((k + rng.integers(3, n - 2)) % n)
        pts[j] = p + (d // g) * int(rng.integers(1, g))
        a, b = run(pts)
        assert (a, b) != (-1, -1)  # vertex j lies on edge k
        assert pair_illegal(_exact(pts.tolist()), a, b)
        done += 1


def test_star_polygon_swapped_vertices():
    rng = np.random.default_rng(3)
    n = 5000
    base = star_polygon(rng, n)
    for _ in range(10):
        pts = base.copy()
        i = int(rng.integers(n))
        j = (i + int(rng.integers(2, n // 2))) % n
        pts[[i, j]] = pts[[j, i]]
        a, b = run(pts)
        assert (a, b) != (-1, -1)
        assert pair_illegal(_exact(pts.tolist()), a, b)


# ---------------------------------------------------------------------------
# Random rings against the brute force
# ---------------------------------------------------------------------------


def test_random_grid_rings():
    rng = np.random.default_rng(4)
    simple = 0
    total = 0
    for _ in range(600):
        n = int(rng.integers(3, 10))
        size = int(rng.integers(1, 5))
        pts = drop_degenerate(rng.integers(0, size + 1, size=(n, 2)).tolist())
        if len(pts) < 3:
            continue
        total += 1
        simple += check(pts) == (-1, -1)
    assert 0.05 * total < simple < 0.95 * total  # both answers well represented


def test_random_float_rings():
    rng = np.random.default_rng(5)
    for _ in range(200):
        n = int(rng.integers(3, 12))
        check(rng.uniform(-1, 1, size=(n, 2)).tolist())


def test_random_star_rings_brute():
    rng = np.random.default_rng(6)
    for _ in range(60):
        n = int(rng.integers(4, 30))
        pts = star_polygon(rng, n).tolist()
        assert check(pts) == (-1, -1)
        assert certified(pts)


def test_angular_grid_rings():
    """Nearly simple rings full of collinear points, plus single-vertex moves."""
    rng = np.random.default_rng(7)
    simple = 0
    total = 0
    for _ in range(150):
        size = int(rng.integers(2, 7))
        k = int(rng.integers(3, min(22, (size + 1) ** 2)))
        pts = angular_grid_polygon(rng, k, size)
        total += 1
        simple += check(pts) == (-1, -1)
        moved = list(pts)
        moved[int(rng.integers(k))] = tuple(int(v) for v in rng.integers(0, size + 1, 2))
        moved = drop_degenerate(moved)
        if len(moved) >= 3:
            check(moved)
    assert simple > 0.2 * total


def test_near_degenerate_floats():
    """Coordinates ``0.5 + k * 2**-53``: exact grids where float orient fails."""
    rng = np.random.default_rng(8)
    for _ in range(300):
        n = int(rng.integers(3, 9))
        kind = int(rng.integers(3))
        ks = rng.integers(-3, 4, size=(n, 2))
        if kind == 0:  # a tiny grid
            pts = [(0.5 + a * ULP, 0.5 + b * ULP) for a, b in ks]
        elif kind == 1:  # almost horizontal lines, unit x spacing
            pts = [(float(a), 0.5 + b * ULP) for a, b in ks]
        else:  # almost the diagonal y = x at scale 1..8
            s = rng.integers(1, 9, size=n)
            pts = [
                (0.5 * si + a * ULP, 0.5 * si + b * ULP) for si, (a, b) in zip(s, ks, strict=True)
            ]
        pts = drop_degenerate(pts)
        if len(pts) >= 3:
            check(pts)


# ---------------------------------------------------------------------------
# Hypothesis
# ---------------------------------------------------------------------------

_SETTINGS = settings(
    max_examples=250, deadline=None, suppress_health_check=[HealthCheck.filter_too_much]
)


@_SETTINGS
@given(st.lists(st.tuples(st.integers(0, 4), st.integers(0, 4)), min_size=3, max_size=9))
def test_hypothesis_grid(points):
    points = drop_degenerate(points)
    assume(len(points) >= 3)
    check(points)


_NEAR = st.builds(lambda b, k: b + k * ULP, st.sampled_from([0.5, 1.0, 2.0]), st.integers(-2, 2))


@_SETTINGS
@given(st.lists(st.tuples(_NEAR, _NEAR), min_size=3, max_size=8))
def test_hypothesis_near_degenerate(points):
    points = drop_degenerate(points)
    assume(len(points) >= 3)
    check(points)


@_SETTINGS
@given(
    st.integers(4, 40),
    st.integers(0, 2**32 - 1),
    st.integers(0, 39),
    st.tuples(st.integers(-6, 6), st.integers(-6, 6)),
)
def test_hypothesis_star_with_moved_vertex(n, seed, which, target):
    """An integer star polygon with one vertex moved to a random grid point."""
    rng = np.random.default_rng(seed)
    pts = drop_degenerate(star_polygon(rng, n, integer=True, scale=6).tolist())
    assume(len(pts) >= 3)
    check(pts)
    pts[which % len(pts)] = (float(target[0]), float(target[1]))
    pts = drop_degenerate(pts)
    assume(len(pts) >= 3)
    check(pts)


# ---------------------------------------------------------------------------
# Plain-Python execution (NUMBA_DISABLE_JIT=1)
# ---------------------------------------------------------------------------

_SUBPROCESS_SCRIPT = """
import json, sys, types
import numba
import numpy as np
assert numba.config.DISABLE_JIT
from convexrope.core import simple as _simple
assert isinstance(_simple.find_intersection, types.FunctionType)
out = []
for pts in json.loads(sys.stdin.read()):
    a = np.asarray(pts, dtype=np.float64)
    r = _simple.find_intersection(np.ascontiguousarray(a[:, 0]), np.ascontiguousarray(a[:, 1]))
    out.append([int(r[0]), int(r[1])])
print(json.dumps(out))
"""


def test_disable_jit_subprocess():
    rng = np.random.default_rng(9)
    cases = [[list(map(float, p)) for p in pts] for pts, _ in NAMED.values()]
    cases.append([list(p) for p in star_polygon(rng, 300).tolist()])
    cases.append([list(p) for p in comb(40)])
    for _ in range(30):
        pts = drop_degenerate(rng.integers(0, 4, size=(int(rng.integers(3, 9)), 2)).tolist())
        if len(pts) >= 3:
            cases.append([[float(v) for v in p] for p in pts])
    env = dict(os.environ)
    env["NUMBA_DISABLE_JIT"] = "1"
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(SRC), env.get("PYTHONPATH")]))
    proc = subprocess.run(
        [sys.executable, "-c", _SUBPROCESS_SCRIPT],
        input=json.dumps(cases),
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    got = [tuple(r) for r in json.loads(proc.stdout)]
    assert got == [run(pts) for pts in cases]
    for pts, res in zip(cases, got, strict=True):
        exact = _exact(pts)
        if res == (-1, -1):
            assert brute_simple(exact)
        else:
            assert pair_illegal(exact, *res)


@_SETTINGS
@given(st.lists(st.tuples(st.integers(0, 4), st.integers(0, 4)), min_size=3, max_size=12))
def test_numpy_order_is_the_sweep_order(points):
    """The shell passes :func:`lex_order`: the same stable order as the
    kernel's own merge sort and as ``np.lexsort``, ties included (equal x,
    equal points, -0.0 and 0.0), so both give the same pair."""
    a = np.asarray(points, dtype=np.float64)
    x, y = np.ascontiguousarray(a[:, 0]), np.ascontiguousarray(a[:, 1])
    order = lex_order(x, y)
    assert order.tolist() == _lex_order(x, y).tolist()
    assert order.tolist() == np.lexsort((y, x)).tolist()
    assert find_intersection_ordered(x, y, order) == find_intersection(x, y)
    # signed zeros compare equal: the same runs as lexsort's
    xz = np.where(x == 0, -0.0, x)
    assert lex_order(xz, y).tolist() == np.lexsort((y, xz)).tolist()


@pytest.mark.parametrize("n", [1000, 100_000])
def test_numpy_order_on_large_tied_and_untied_input(n):
    rng = np.random.default_rng(n)
    for x in (rng.random(n), np.floor(rng.random(n) * 50)):
        y = np.floor(rng.random(n) * 7)
        assert np.array_equal(lex_order(x, y), np.lexsort((y, x)))


def test_scapegoat_status_stays_shallow_and_ordered():
    """The status in its scapegoat mode alone: horizontal edges at heights
    0 .. k-1 inserted bottom up (the worst order for a plain search tree)
    keep the depth within log base 3/2 of the size plus one, the in-order
    list by height, through deletions and the rebuilds they cause."""
    from convexrope.core import simple as S

    k = 400
    tree = np.empty(k, dtype=S._NODE)
    root = np.zeros(6, dtype=np.int64)
    root[S._ROOT] = -1
    root[S._MODE] = 1
    flat = np.empty(k, dtype=np.int32)

    def depth():
        best, todo = 0, [(int(root[S._ROOT]), 0)] if root[S._ROOT] >= 0 else []
        while todo:
            u, d = todo.pop()
            best = max(best, d)
            todo += [(int(c), d + 1) for c in (tree[u]["lo"], tree[u]["hi"]) if c != -1]
        return best

    def in_order():
        u = int(root[S._ROOT])
        if u < 0:
            return []
        while tree[u]["lo"] != -1:
            u = int(tree[u]["lo"])
        out = []
        while u != -1:
            out.append(u)
            u = int(tree[u]["next"])
        return out

    for i in range(k):
        S._fresh(i, 0, tree)
        S._put(i, i, 0.0, float(i), 1.0, float(i), tree)
        hit, _, _ = S._insert(i, tree, root, flat)
        assert hit == -1
        assert depth() <= np.log(i + 1) / np.log(1.5) + 1
    assert in_order() == list(range(k))
    live = list(range(k))
    rng = random.Random(4)
    for e in rng.sample(live, 3 * k // 4):
        S._delete(e, tree, root, flat)
        live.remove(e)
        assert in_order() == live
        assert depth() <= np.log(2 * len(live) + 1) / np.log(1.5) + 1
