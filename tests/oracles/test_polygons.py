"""Sanity tests for the random polygon generators in ``tests/support/polygons.py``."""

import random
from fractions import Fraction as Fr

import polygons
import pytest
from naive import is_simple, oracle, orientation


def _all_int(poly):
    return all(type(x) is int and type(y) is int for x, y in poly)


def _in_box(poly, lo, hi):
    return all(lo <= x <= hi and lo <= y <= hi for x, y in poly)


def _collinear_triples(poly):
    n = len(poly)
    c = 0
    for i in range(n):
        a, b, d = poly[i - 1], poly[i], poly[(i + 1) % n]
        if (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]) == 0:
            c += 1
    return c


GENERATORS = {
    "random_star": lambda rng, n: polygons.random_star(rng, n),
    "random_star_float": lambda rng, n: polygons.random_star(rng, n, integer=False, radius=1.0),
    "two_opt": lambda rng, n: polygons.two_opt(rng, n),
    "space_partition": lambda rng, n: polygons.space_partition(rng, n),
    "grid_walk": lambda rng, n: polygons.grid_walk(rng, max(n, 4)),
    "grid_walk_extra": lambda rng, n: polygons.grid_walk(rng, max(n, 4), extra=6),
    "degenerate": lambda rng, n: polygons.degenerate(rng, max(n, 4)),
    "near_degenerate": lambda rng, n: polygons.near_degenerate(rng, max(n, 4)),
}


@pytest.mark.parametrize("name", sorted(GENERATORS))
def test_generator_simple_sizes_deterministic(name):
    gen = GENERATORS[name]
    rng = random.Random(1234)
    for n in (3, 4, 5, 8, 13, 21, 34, 53, 58):
        if name in ("grid_walk", "grid_walk_extra", "degenerate", "near_degenerate") and n < 4:
            continue
        seed = rng.randrange(10 ** 9)
        p = gen(seed, n)
        assert len(p) == n
        assert is_simple(p), (name, n, p)
        assert all(isinstance(q, tuple) and len(q) == 2 for q in p)
        # determinism: same seed -> same polygon, Random instance == seed
        assert gen(seed, n) == p
        assert gen(random.Random(seed), n) == p
    a = gen(1, 20)
    b = gen(2, 20)
    assert a != b


def test_random_star():
    for s in range(20):
        p = polygons.random_star(s, 30, radius=1000, center=(5000, -3000))
        assert _all_int(p)
        assert orientation(p) == 1
        assert all((x - 5000) ** 2 + (y + 3000) ** 2 <= 1001 ** 2 for x, y in p)
    p = polygons.random_star(0, 30, integer=False)
    assert all(isinstance(x, float) for q in p for x in q)


def test_two_opt_and_space_partition_coordinates():
    for s in range(10):
        for gen in (polygons.two_opt, polygons.space_partition):
            p = gen(s, 40, size=300)
            assert _all_int(p) and _in_box(p, 0, 300)
            assert len(set(p)) == 40


def test_grid_walk_keeps_all_lattice_points():
    for s in range(15):
        n = 2 * random.Random(s).randint(2, 30)
        p = polygons.grid_walk(s, n, size=12)
        assert _all_int(p) and _in_box(p, 0, 12)
        assert orientation(p) == 1
        assert p[0] == min(p)
        for i in range(n):
            (x0, y0), (x1, y1) = p[i], p[(i + 1) % n]
            assert abs(x1 - x0) + abs(y1 - y0) == 1      # unit axis-parallel steps
    # odd n: one vertex removed, still simple
    p = polygons.grid_walk(5, 31)
    assert len(p) == 31 and is_simple(p)
    # large polygons have collinear runs and hidden vertices
    hidden = sum(oracle(polygons.grid_walk(s, 58)).get("visible").count(False) for s in range(10))
    assert hidden > 0
    assert all(_collinear_triples(polygons.grid_walk(s, 40)) >= 4 for s in range(5))


def test_degenerate():
    saw_diag = saw_vertex_hit = False
    for s in range(40):
        n = random.Random(s).randint(4, 30)
        p = polygons.degenerate(s, n)
        assert len(p) == n and is_simple(p)
        assert _all_int(p) and _in_box(p, 0, 6)
        mx = min(x for x, _ in p)
        assert sum(1 for x, _ in p if x == mx) >= 3
        saw_diag |= any(p[i][0] != p[i - 1][0] and p[i][1] != p[i - 1][1] for i in range(n))
        r = oracle(p)
        for sense in ("ccw", "cw"):
            saw_vertex_hit |= any(len(v["edges"]) == 2 for v in r["shadow"][sense].values())
    assert saw_diag and saw_vertex_hit
    # both orientations occur
    assert {orientation(polygons.degenerate(s, 12)) for s in range(20)} == {1, -1}
    # big n: grid enlarged, still degenerate
    p = polygons.degenerate(3, 58)
    assert len(p) == 58 and is_simple(p) and _all_int(p) and _in_box(p, 0, 9)


def test_near_degenerate():
    perturbed = 0
    for s in range(15):
        n = random.Random(s).randint(4, 24)
        p = polygons.near_degenerate(s, n)
        assert len(p) == n and is_simple(p)
        for x, y in p:
            assert isinstance(x, float) and isinstance(y, float)
            for c in (x, y):
                k = (Fr(c) - Fr(1, 2)) * 16
                base = round(k)
                off = (Fr(c) - Fr(1, 2) - Fr(base, 16)) * 2 ** 53
                assert off.denominator == 1 and abs(off) <= 3
                perturbed += off != 0
        oracle(p)   # must not choke on huge denominators
    assert perturbed > 20


def test_paper_random():
    sizes = set()
    for s in range(30):
        p = polygons.paper_random(s)
        assert len(p) in (53, 58)
        sizes.add(len(p))
        assert is_simple(p)
        assert _all_int(p) and _in_box(p, 0, 1000)
        assert polygons.paper_random(s) == p
    assert sizes == {53, 58}


def test_comb():
    for teeth, facets in ((1, 2), (3, 6), (10, 30), (25, 120)):
        p = polygons.comb(teeth, facets)
        assert p == polygons.comb(teeth, facets)
        assert len(p) == 6 + facets + 2 * teeth
        assert is_simple(p) and _all_int(p) and orientation(p) == 1
        arc = p[2:2 + facets]
        for i in range(1, facets - 1):   # strictly convex faceted arc
            a, b, c = arc[i - 1], arc[i], arc[i + 1]
            assert (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0
    # every tooth tip sees out through the slit; its CCW free-arc boundary
    # touches the faceted arc, so its rope wraps onto the curved surface; the
    # roots between teeth do not see out
    teeth, facets = 10, 30
    p = polygons.comb(teeth, facets)
    r = oracle(p)
    first_root = 2 + facets + 1
    arcv = set(range(2, 2 + facets))
    for k in range(teeth):
        root, tip = first_root + 2 * k, first_root + 2 * k + 1
        assert not r["visible"][root]
        assert r["visible"][tip]
        assert r["ccw_source"][tip] in arcv
        # the next tip, or for the last tooth the bar's end (x = 600u, y = 1400u)
        assert r["cw_source"][tip] == (tip + 2 if k < teeth - 1 else tip + 1)


def test_reorient():
    p = polygons.FIXTURES["L"]
    seen = set()
    for s in range(30):
        q = polygons.reorient(s, p)
        assert sorted(q) == sorted(p) and is_simple(q)
        seen.add(orientation(q))
    assert seen == {1, -1}


def test_fixtures():
    F = polygons.FIXTURES
    assert set(F) >= {"triangle", "square", "convex_hexagon", "square_collinear", "U", "L",
                      "spiral", "counterexample_shadow", "counterexample_stale_angle",
                      "leftmost_ties", "comb_small"}
    for name, p in F.items():
        assert is_simple(p), name
    assert F["counterexample_shadow"] == [(0, 8), (18, 0), (11, 14), (13, 8), (7, 9), (10, 11)]
    assert F["counterexample_stale_angle"] == [(29, 4), (17, 15), (26, 22), (23, 16), (29, 26),
                                               (0, 27), (30, 0)]
    p = F["leftmost_ties"]
    assert sum(1 for x, _ in p if x == min(q[0] for q in p)) >= 3
    assert F["comb_small"] == polygons.comb(3, 6)
