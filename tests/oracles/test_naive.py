"""Checks of the brute-force oracle ``tests/oracles/naive.py``: hand-worked cases, an
independent ray-casting re-implementation, a float cross-check with shapely,
and invariance under re-indexing, reversal, mirroring, translation, scaling."""

import functools
import math
import random
from fractions import Fraction as Fr

import polygons
import pytest
from naive import is_simple, oracle, orientation

FIX = polygons.FIXTURES

ESC = {"edges": set(), "point": None, "clearance2": None}


def zero(edge, p):
    return {"edges": {edge}, "point": (Fr(p[0]), Fr(p[1])), "clearance2": Fr(0)}


def hit(edges, p, c2):
    return {"edges": set(edges), "point": (Fr(p[0]), Fr(p[1])), "clearance2": Fr(c2)}


def vec(p):
    return (Fr(p[0]), Fr(p[1]))


# --------------------------------------------------------------------------
# hand-worked cases
# --------------------------------------------------------------------------

def check_convex_ccw(pts):
    """Strictly convex CCW polygon: everything visible, sources are the
    neighbours, every shadow ray escapes."""
    n = len(pts)
    r = oracle(pts)
    assert r["visible"] == [True] * n
    assert r["hull_boundary"] == list(range(n))
    assert r["ccw_source"] == [(j - 1) % n for j in range(n)]
    assert r["cw_source"] == [(j + 1) % n for j in range(n)]
    for j in range(n):
        p = pts[j]
        u0 = (Fr(pts[j - 1][0] - p[0]), Fr(pts[j - 1][1] - p[1]))
        u1 = (Fr(pts[(j + 1) % n][0] - p[0]), Fr(pts[(j + 1) % n][1] - p[1]))
        assert r["arc"][j] == (u0, u1)
        assert r["shadow"]["ccw"][j] == ESC
        assert r["shadow"]["cw"][j] == ESC
    return r


def test_triangle():
    r = check_convex_ccw(FIX["triangle"])
    assert r["hull"] == [0, 1, 2]
    assert r["orientation"] == 1
    assert r["n"] == 3


def test_square():
    r = check_convex_ccw(FIX["square"])
    assert r["hull"] == [0, 1, 2, 3]


def test_convex_hexagon():
    r = check_convex_ccw(FIX["convex_hexagon"])
    assert r["hull"] == [5, 0, 1, 2, 3, 4]   # starts at (-1, 3)


def test_square_collinear():
    pts = FIX["square_collinear"]
    r = oracle(pts)
    assert r["hull"] == [0, 2, 3, 4]
    assert r["hull_boundary"] == [0, 1, 2, 3, 4]
    assert all(r["visible"])
    assert r["ccw_source"] == [4, 0, 1, 2, 3]
    assert r["cw_source"] == [1, 2, 3, 4, 0]
    assert r["arc"][1] == ((Fr(-1), Fr(0)), (Fr(1), Fr(0)))
    # the mid-edge vertex: both shadow rays run along an incident edge
    assert r["shadow"]["ccw"][1] == zero(1, (1, 0))
    assert r["shadow"]["cw"][1] == zero(0, (1, 0))
    for j in (0, 2, 3, 4):
        assert r["shadow"]["ccw"][j] == ESC
        assert r["shadow"]["cw"][j] == ESC


def test_U():
    pts = FIX["U"]
    r = oracle(pts)
    assert r["hull"] == [0, 1, 2, 11]
    assert r["hull_boundary"] == [0, 1, 2, 3, 10, 11]
    # (7,4), (7,1), (1,1), (1,4) are hidden: from (1,1) the slot x in (3,5)
    # admits slopes dx/dy in (2/3, 4/3) at y = 4 but only (1/3, 2/3) at y = 7;
    # the common boundary slope 2/3 grazes (3,4) and (5,7).
    assert [j for j in range(12) if not r["visible"][j]] == [5, 6, 7, 8]
    assert r["ccw_source"] == [11, 0, 1, 2, 3, -1, -1, -1, -1, 3, 3, 10]
    assert r["cw_source"] == [1, 2, 3, 10, 10, -1, -1, -1, -1, 10, 11, 0]
    assert r["arc"][9] == (vec((2, 3)), vec((0, 3)))
    sh = r["shadow"]
    assert set(sh["ccw"]) == set(sh["cw"]) == {0, 1, 2, 3, 4, 9, 10, 11}
    assert sh["ccw"][9] == hit({6, 7}, (1, 1), 13)     # grazes vertex (1,1)
    assert sh["cw"][9] == hit({6}, (3, 1), 9)
    assert sh["ccw"][4] == hit({6}, (5, 1), 9)
    assert sh["cw"][4] == hit({5, 6}, (7, 1), 13)      # grazes vertex (7,1)
    assert sh["ccw"][3] == hit({9, 10}, (3, 7), 4)     # across the slot mouth
    assert sh["cw"][3] == zero(2, (5, 7))              # along edge (8,7)-(5,7)
    assert sh["ccw"][10] == zero(10, (3, 7))
    assert sh["cw"][10] == hit({2, 3}, (5, 7), 4)
    for j in (0, 1, 2, 11):
        assert sh["ccw"][j] == ESC and sh["cw"][j] == ESC


def test_L():
    r = oracle(FIX["L"])
    assert r["hull"] == [0, 1, 2, 4, 5]
    assert r["hull_boundary"] == [0, 1, 2, 4, 5]
    assert all(r["visible"])
    # (4,1) is a hull corner but its CW source is (1,4), not its neighbour
    assert r["ccw_source"] == [5, 0, 1, 2, 2, 4]
    assert r["cw_source"] == [1, 2, 4, 4, 5, 0]
    assert r["arc"][3] == (vec((3, 0)), vec((0, 3)))
    assert r["arc"][2] == (vec((0, -1)), vec((-3, 3)))
    # the reflex vertex: both continuations go into the interior
    assert r["shadow"]["ccw"][3] == zero(3, (1, 1))
    assert r["shadow"]["cw"][3] == zero(2, (1, 1))
    for j in (0, 1, 2, 4, 5):
        assert r["shadow"]["ccw"][j] == ESC and r["shadow"]["cw"][j] == ESC


def test_spiral():
    r = oracle(FIX["spiral"])
    assert r["hull"] == [0, 1, 2, 3]
    assert r["hull_boundary"] == [0, 1, 2, 3, 4, 15]
    assert [j for j in range(16) if not r["visible"][j]] == list(range(6, 14))
    cs, ws = r["ccw_source"], r["cw_source"]
    assert (cs[4], ws[4]) == (3, 15)
    assert (cs[5], ws[5]) == (4, 15)
    assert (cs[14], ws[14]) == (4, 15)
    assert (cs[15], ws[15]) == (4, 0)
    sh = r["shadow"]
    assert sh["ccw"][4] == hit({14, 15}, (0, 1), 1)
    assert sh["cw"][4] == zero(3, (0, 2))
    assert sh["ccw"][5] == hit({13}, (6, 2), 1)
    assert sh["cw"][5] == hit({13}, (6, Fr(11, 5)), Fr(26, 25))
    assert sh["ccw"][14] == zero(14, (6, 1))
    assert sh["cw"][14] == zero(13, (6, 1))
    assert sh["ccw"][15] == zero(15, (0, 1))
    assert sh["cw"][15] == hit({3, 4}, (0, 2), 1)


def test_leftmost_ties():
    pts = FIX["leftmost_ties"]
    assert sum(1 for p in pts if p[0] == 0) >= 3
    r = oracle(pts)
    assert r["hull"] == [0, 1, 2, 3]
    assert r["hull_boundary"] == [0, 1, 2, 3, 4, 6]
    assert all(r["visible"])
    assert r["ccw_source"] == [6, 0, 1, 2, 3, 4, 4]
    assert r["cw_source"] == [1, 2, 3, 4, 6, 6, 0]
    sh = r["shadow"]
    assert sh["ccw"][4] == hit({5, 6}, (0, 1), 4)
    assert sh["cw"][4] == zero(3, (0, 3))
    assert sh["ccw"][5] == zero(5, (2, 2))
    assert sh["cw"][5] == zero(4, (2, 2))
    assert sh["ccw"][6] == zero(6, (0, 1))
    assert sh["cw"][6] == hit({3, 4}, (0, 3), 4)
    for j in (0, 1, 2, 3):
        assert sh["ccw"][j] == ESC and sh["cw"][j] == ESC


def test_counterexample_shadow():
    pts = FIX["counterexample_shadow"]
    assert orientation(pts) == 1 and is_simple(pts)
    r = oracle(pts)
    assert r["visible"] == [True, True, True, True, False, True]
    assert r["ccw_source"][5] == 2
    s = r["shadow"]["ccw"][5]
    assert s["edges"] == {3}
    assert s["point"] == (Fr(175, 19), Fr(164, 19))
    assert s["clearance2"] == Fr(2250, 361)
    assert math.isclose(math.sqrt(s["clearance2"]), 15 * math.sqrt(10) / 19)
    # by hand: (10,11) + t(-1,-3) = (13,8) + u(-6,1)  =>  u = 12/19, t = 15/19
    # the CW side, also by hand: (10,11) + t(10,3) meets edge 2 at t = 2/11
    assert r["cw_source"][5] == 0
    assert r["shadow"]["cw"][5] == hit({2}, (Fr(130, 11), Fr(127, 11)), Fr(436, 121))


def test_counterexample_stale_angle():
    pts = FIX["counterexample_stale_angle"]
    assert orientation(pts) == 1 and is_simple(pts)
    r = oracle(pts)
    assert r["hull"] == [5, 6, 4]
    assert r["visible"] == [True, True, False, True, True, True, True]
    assert r["ccw_source"][3] == 0
    s = r["shadow"]["ccw"][3]
    # by hand: (23,16) + t(-6,12) = (17,15) + u(9,7)  =>  u = 13/25, t = 11/50
    assert s["edges"] == {1}
    assert s["point"] == (Fr(542, 25), Fr(466, 25))
    assert s["clearance2"] == Fr(1089, 125)
    assert abs(math.sqrt(s["clearance2"]) - 2.95) < 0.005
    assert r["cw_source"][3] == 4
    assert r["shadow"]["cw"][3] == hit({0}, (Fr(635, 31), Fr(366, 31)), Fr(22984, 961))


def test_comb_small():
    pts = FIX["comb_small"]
    r = oracle(pts)
    n = len(pts)
    tips = [10, 12, 14]
    arcv = set(range(2, 8))
    for t in tips:
        assert r["visible"][t]
        # one side of each tip's free arc touches a facet of the arc, the
        # other the next tip / the end of the bar
        assert r["ccw_source"][t] in arcv
        assert r["cw_source"][t] == (t + 2 if t < 14 else 15)
    for root in (9, 11, 13):
        assert not r["visible"][root]
    assert n == 6 + 6 + 2 * 3


def test_rule_a_along_the_other_incident_edge():
    """Rule (a) names the edge towards the CCW neighbour for sense 'ccw' even
    when the ray actually runs along the edge towards the CW neighbour.
    Here j = 27 = (1,4) has CCW neighbour (0,3) and CW neighbour (2,3); its
    CCW source is (0,5), and (0,5), (1,4), (2,3) are collinear, so the CCW
    shadow ray runs along edge 26 = (2,3)-(1,4); the literal rule gives
    edge 27 = (1,4)-(0,3)."""
    p = [(0, 1), (0, 0), (2, 0), (3, 0), (4, 0), (5, 0), (6, 0), (2, 1), (1, 2), (2, 2),
         (3, 1), (4, 2), (4, 3), (6, 1), (6, 4), (6, 5), (5, 4), (3, 3), (4, 5), (5, 6),
         (4, 6), (3, 6), (0, 6), (0, 5), (1, 5), (2, 4), (2, 3), (1, 4), (0, 3), (0, 2)]
    r = oracle(p)
    assert r["orientation"] == 1
    assert (r["ccw_source"][27], r["cw_source"][27]) == (23, 28)
    assert r["arc"][27] == (vec((-1, 1)), vec((-1, -1)))
    assert r["shadow"]["ccw"][27] == zero(27, (1, 4))
    assert r["shadow"]["cw"][27] == hit({24}, (Fr(3, 2), Fr(9, 2)), Fr(1, 2))
    assert r == brute_full(p)


def brute_full(p):
    r = oracle(p)
    b = brute(p)
    return {**r, **b}


def test_small_inputs_and_errors():
    with pytest.raises(ValueError):
        oracle([(0, 0), (1, 1)])
    with pytest.raises(ValueError):
        oracle([(0, 0), (1, 1), (2, 2)])
    bowtie = [(0, 0), (2, 2), (2, 0), (0, 2)]
    assert not is_simple(bowtie)
    with pytest.raises(ValueError):
        oracle(bowtie, check_simple=True)
    assert not is_simple([(0, 0), (2, 0), (1, 0), (1, 1)])        # spike
    assert not is_simple([(0, 0), (2, 0), (2, 0), (1, 1)])        # repeated vertex
    assert not is_simple([(0, 0), (2, 0), (1, 1), (2, 2), (0, 2), (1, 1)])  # touching
    assert not is_simple([(0, 0), (4, 0), (4, 2), (2, 0), (0, 2)])  # vertex on an edge
    assert is_simple([(0, 0), (4, 0), (4, 2), (2, 1), (0, 2)])
    assert orientation([(0, 0), (0, 1), (1, 0)]) == -1


def test_numpy_input():
    np = pytest.importorskip("numpy")
    pts = FIX["spiral"]
    r = oracle(pts)
    for arr in (np.array(pts, dtype=np.int64), np.array(pts, dtype=np.float32),
                np.array(pts, dtype=np.float64) * 1e15):
        q = oracle(arr)
        assert q["visible"] == r["visible"]
        assert q["ccw_source"] == r["ccw_source"] and q["cw_source"] == r["cw_source"]
        assert all(type(c.numerator) is int for u in q["arc"] if u for v in u for c in v)


def test_float_input_exact():
    # 0.1 is not 1/10; the oracle must use the exact binary value
    pts = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.1, 0.1 * 3), (0.0, 1.0)]
    r = oracle(pts)
    assert all(isinstance(c, Fr) for u in r["arc"][0] for c in u)
    assert r["arc"][0][0] == (Fr(0), Fr(1))


# --------------------------------------------------------------------------
# an independent, slower implementation by direct ray casting
# --------------------------------------------------------------------------

def _half(d):
    return 0 if (d[1] > 0 or (d[1] == 0 and d[0] > 0)) else 1


def _cmp_dir(a, b):
    ha, hb = _half(a), _half(b)
    if ha != hb:
        return ha - hb
    c = a[0] * b[1] - a[1] * b[0]
    return -1 if c > 0 else (1 if c < 0 else 0)


def _ray_hits(P, j, d):
    """Exact parameters t > 0 (in units of d) at which the ray p_j + t d meets
    the closed boundary; an incident edge counts only if the ray runs along
    it.  Returns list of (t, edge)."""
    n = len(P)
    px, py = P[j]
    out = []
    for e in range(n):
        a, b = P[e], P[(e + 1) % n]
        ax, ay = a[0] - px, a[1] - py
        bx, by = b[0] - px, b[1] - py
        ex, ey = bx - ax, by - ay
        det = d[0] * (-ey) - d[1] * (-ex)           # solve t d - u e = a
        if det != 0:
            t = Fr(ax * (-ey) - ay * (-ex), det)
            u = Fr(d[0] * ay - d[1] * ax, det)
            if t > 0 and 0 <= u <= 1:
                out.append((t, e))
        elif d[0] * ay - d[1] * ax == 0:            # collinear
            dd = d[0] * d[0] + d[1] * d[1]
            ts = [Fr(ax * d[0] + ay * d[1], dd), Fr(bx * d[0] + by * d[1], dd)]
            lo, hi = min(ts), max(ts)
            if hi > 0:
                # t > 0 part of the overlap is (max(lo, 0), hi]; lo <= 0 only
                # for an incident edge the ray runs along (reported as t = 0,
                # i.e. "meets arbitrarily close to p_j")
                out.append((lo if lo > 0 else Fr(0), e))
    return out


def _first_hit(P, j, d):
    hs = [(t, e) for t, e in _ray_hits(P, j, d) if t > 0]
    if not hs:
        return None, set()
    tmin = min(t for t, _ in hs)
    return tmin, {e for t, e in hs if t == tmin}


def _inside(P, q):
    """Strict point-in-polygon by crossing number, exact; q not on boundary."""
    qx, qy = q
    c = False
    n = len(P)
    for i in range(n):
        a, b = P[i], P[(i + 1) % n]
        if (a[1] > qy) != (b[1] > qy):
            x = a[0] + (qy - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            if x > qx:
                c = not c
    return c


def brute(points):
    """visible, sources and shadows from first principles: between two
    angularly consecutive vertex directions the ray from p_j is either always
    or never free, and a ray through a vertex is never free, so the free arc
    is exactly one such gap."""
    P = [(Fr(x), Fr(y)) for x, y in points]
    n = len(P)
    a2 = sum(P[i][0] * P[(i + 1) % n][1] - P[(i + 1) % n][0] * P[i][1] for i in range(n))
    nxt = (lambda i: (i + 1) % n) if a2 > 0 else (lambda i: (i - 1) % n)
    prv = (lambda i: (i - 1) % n) if a2 > 0 else (lambda i: (i + 1) % n)

    def edge(i, k):
        return i if (i + 1) % n == k else k

    res = {"visible": [], "ccw_source": [], "cw_source": [], "shadow": {"ccw": {}, "cw": {}}}
    for j in range(n):
        px, py = P[j]
        dirs = sorted({(P[k][0] - px, P[k][1] - py) for k in range(n) if k != j},
                      key=functools.cmp_to_key(_cmp_dir))
        uniq = []
        for d in dirs:
            if not uniq or _cmp_dir(uniq[-1], d) != 0:
                uniq.append(d)
        free = []
        m = len(uniq)
        for i in range(m):
            a, b = uniq[i], uniq[(i + 1) % m]
            c = a[0] * b[1] - a[1] * b[0]
            mid = (a[0] + b[0], a[1] + b[1]) if c > 0 else (-a[1], a[0])
            if not _ray_hits(P, j, mid):
                free.append((a, b))
        assert len(free) <= 1
        if not free:
            res["visible"].append(False)
            res["ccw_source"].append(-1)
            res["cw_source"].append(-1)
            continue
        res["visible"].append(True)
        srcs = []
        for u in free[0]:
            on = [k for k in range(n) if k != j and _cmp_dir(u, (P[k][0] - px, P[k][1] - py)) == 0]
            srcs.append(min(on, key=lambda k: (P[k][0] - px) ** 2 + (P[k][1] - py) ** 2))
        res["ccw_source"].append(srcs[0])
        res["cw_source"].append(srcs[1])
        for sense, s, nb in (("ccw", srcs[0], nxt(j)), ("cw", srcs[1], prv(j))):
            d = (px - P[s][0], py - P[s][1])
            along = False
            for k in ((j - 1) % n, (j + 1) % n):
                v = (P[k][0] - px, P[k][1] - py)
                if v[0] * d[1] - v[1] * d[0] == 0 and v[0] * d[0] + v[1] * d[1] > 0:
                    along = True
            t, es = _first_hit(P, j, d)
            if not along:
                tt = t / 2 if t is not None else Fr(1)
                q = (px + tt * d[0], py + tt * d[1])
                along = _inside(P, q)
            if along:
                rec = {"edges": {edge(j, nb)}, "point": P[j], "clearance2": Fr(0)}
            elif t is None:
                rec = {"edges": set(), "point": None, "clearance2": None}
            else:
                rec = {"edges": es, "point": (px + t * d[0], py + t * d[1]),
                       "clearance2": t * t * (d[0] ** 2 + d[1] ** 2)}
            res["shadow"][sense][j] = rec
    return res


def _brute_cases():
    rng = random.Random(20240611)
    cases = [(name, pts) for name, pts in FIX.items()]
    for i in range(6):
        cases.append((f"star{i}", polygons.random_star(rng, rng.randint(3, 16), radius=50)))
    for i in range(6):
        cases.append((f"twoopt{i}", polygons.two_opt(rng, rng.randint(4, 22), size=40)))
    for i in range(5):
        cases.append(
            (f"spacepart{i}", polygons.space_partition(rng, rng.randint(4, 20), size=40)))
    for i in range(6):
        cases.append((f"grid{i}", polygons.grid_walk(rng, rng.randint(4, 30))))
    for i in range(12):
        cases.append((f"degen{i}", polygons.degenerate(rng, rng.randint(4, 22))))
    for i in range(6):
        cases.append((f"neardegen{i}", polygons.near_degenerate(rng, rng.randint(4, 18))))
    cases.append(("paper", polygons.paper_random(rng)))
    return cases


BRUTE_CASES = _brute_cases()


@pytest.mark.parametrize("name,pts", BRUTE_CASES, ids=[c[0] for c in BRUTE_CASES])
def test_against_ray_casting(name, pts):
    assert is_simple(pts)
    r = oracle(pts)
    b = brute(pts)
    assert r["visible"] == b["visible"]
    assert r["ccw_source"] == b["ccw_source"]
    assert r["cw_source"] == b["cw_source"]
    assert r["shadow"] == b["shadow"]
    P = [(Fr(x), Fr(y)) for x, y in pts]
    hb = set(r["hull_boundary"])
    for j in range(len(pts)):
        if j in hb:
            assert r["visible"][j], "hull boundary vertices are always visible"
        if j in r["hull"]:
            # beyond a strict hull corner the ray from any polygon point
            # through it leaves the hull at once
            assert r["shadow"]["ccw"][j] == ESC and r["shadow"]["cw"][j] == ESC
        if r["visible"][j]:
            u0, u1 = r["arc"][j]
            assert u0 == (P[r["ccw_source"][j]][0] - P[j][0], P[r["ccw_source"][j]][1] - P[j][1])
            assert u1 == (P[r["cw_source"][j]][0] - P[j][0], P[r["cw_source"][j]][1] - P[j][1])
            for sense in ("ccw", "cw"):
                s = r["shadow"][sense][j]
                assert len(s["edges"]) <= 2
                if s["point"] is None:
                    assert s["clearance2"] is None and not s["edges"]
        else:
            assert r["arc"][j] is None
            assert j not in r["shadow"]["ccw"] and j not in r["shadow"]["cw"]


def test_hull_against_shapely():
    shapely = pytest.importorskip("shapely")
    from shapely.geometry import MultiPoint
    rng = random.Random(7)
    for _ in range(20):
        pts = polygons.paper_random(rng)
        r = oracle(pts)
        hull = MultiPoint(pts).convex_hull
        assert math.isclose(hull.area, shapely.geometry.Polygon([pts[i] for i in r["hull"]]).area)
        assert r["hull"][0] == min(range(len(pts)), key=lambda i: pts[i])
        bd = hull.exterior
        for i in range(len(pts)):
            on = bd.distance(shapely.geometry.Point(pts[i])) < 1e-9
            assert on == (i in r["hull_boundary"])


def test_shadows_against_shapely():
    """Float cross-check of clearances on random 53/58-gons."""
    pytest.importorskip("shapely")
    from shapely.geometry import LineString, Point, Polygon
    rng = random.Random(11)
    checked = 0
    for _ in range(8):
        pts = polygons.paper_random(rng)
        poly = Polygon(pts)
        ring = poly.exterior
        r = oracle(pts)
        for sense in ("ccw", "cw"):
            for j, s in r["shadow"][sense].items():
                src = r["ccw_source" if sense == "ccw" else "cw_source"][j]
                px, py = pts[j]
                dx, dy = px - pts[src][0], py - pts[src][1]
                L = 1e4 / math.hypot(dx, dy)
                ray = LineString([(px + dx * 1e-7, py + dy * 1e-7), (px + dx * L, py + dy * L)])
                inter = ray.intersection(ring)
                if s["clearance2"] == 0:
                    mid = Point(px + dx * 1e-6, py + dy * 1e-6)
                    assert poly.buffer(1e-9).contains(mid)
                    continue
                if s["point"] is None:
                    assert inter.is_empty
                    continue
                dist = Point(px, py).distance(inter)
                assert math.isclose(dist, math.sqrt(s["clearance2"]), rel_tol=1e-9, abs_tol=1e-9)
                hx, hy = map(float, s["point"])
                for e in s["edges"]:
                    seg = LineString([pts[e], pts[(e + 1) % len(pts)]])
                    assert seg.distance(Point(hx, hy)) < 1e-9
                checked += 1
    assert checked > 50


# --------------------------------------------------------------------------
# invariance
# --------------------------------------------------------------------------

def _edge_map(m, n):
    out = {}
    for e in range(n):
        a, b = m[e], m[(e + 1) % n]
        out[e] = a if (a + 1) % n == b else b
        assert (out[e] + 1) % n in (a, b) and out[e] in (a, b)
    return out


def _cyc_equal(a, b):
    if len(a) != len(b):
        return False
    if not a:
        return True
    k = b.index(a[0]) if a[0] in b else -1
    return k >= 0 and b[k:] + b[:k] == a


def assert_equivalent(r1, r2, m, mirror=False, T=lambda p: p, lin=lambda v: v, f=1):
    """r2 is the oracle of the transformed polygon; vertex j of polygon 1 is
    vertex m[j] of polygon 2; T maps points, lin maps vectors, f scales
    squared distances; mirror: an orientation-reversing map (CCW <-> CW)."""
    n = r1["n"]
    assert r2["n"] == n
    em = _edge_map(m, n)
    hull = [m[i] for i in r1["hull"]]
    if mirror:
        hull = hull[::-1]
    assert _cyc_equal(hull, r2["hull"])
    assert sorted(m[i] for i in r1["hull_boundary"]) == r2["hull_boundary"]
    c1, w1 = ("cw_source", "ccw_source") if mirror else ("ccw_source", "cw_source")
    s1 = {"ccw": "cw", "cw": "ccw"} if mirror else {"ccw": "ccw", "cw": "cw"}

    def mm(k):
        return -1 if k == -1 else m[k]

    for j in range(n):
        k = m[j]
        assert r2["visible"][k] == r1["visible"][j]
        assert r2["ccw_source"][k] == mm(r1[c1][j])
        assert r2["cw_source"][k] == mm(r1[w1][j])
        if r1["arc"][j] is None:
            assert r2["arc"][k] is None
        else:
            u0, u1 = r1["arc"][j]
            exp = (lin(u1), lin(u0)) if mirror else (lin(u0), lin(u1))
            assert r2["arc"][k] == exp
    for sense in ("ccw", "cw"):
        d2 = r2["shadow"][sense]
        d1 = r1["shadow"][s1[sense]]
        assert set(d2) == {m[j] for j in d1}
        for j, s in d1.items():
            t = d2[m[j]]
            assert t["edges"] == {em[e] for e in s["edges"]}
            assert t["point"] == (None if s["point"] is None else T(s["point"]))
            assert t["clearance2"] == (None if s["clearance2"] is None else s["clearance2"] * f)


def _invariance_cases():
    rng = random.Random(99)
    cases = list(FIX.items())
    for i in range(3):
        cases.append((f"paper{i}", polygons.paper_random(rng)))
    for i in range(4):
        cases.append((f"degen{i}", polygons.degenerate(rng, rng.randint(5, 25))))
    for i in range(2):
        cases.append((f"grid{i}", polygons.grid_walk(rng, rng.randint(10, 40))))
    for i in range(2):
        cases.append((f"near{i}", polygons.near_degenerate(rng, rng.randint(5, 20))))
    return cases


INV_CASES = _invariance_cases()


@pytest.mark.parametrize("name,pts", INV_CASES, ids=[c[0] for c in INV_CASES])
def test_invariance(name, pts):
    P = [(Fr(x), Fr(y)) for x, y in pts]
    n = len(P)
    r = oracle(P)
    assert r == oracle(pts)
    rng = random.Random(name)
    # rotate the start vertex
    for k in {1, n - 1, rng.randrange(n)}:
        Q = P[k:] + P[:k]
        assert_equivalent(r, oracle(Q), [(j - k) % n for j in range(n)])
    # reverse the order (CCW <-> CW input, same geometry)
    assert_equivalent(r, oracle(P[::-1]), [n - 1 - j for j in range(n)])
    # reverse and rotate
    k = rng.randrange(n)
    Q = P[::-1]
    Q = Q[k:] + Q[:k]
    assert_equivalent(r, oracle(Q), [(n - 1 - j - k) % n for j in range(n)])
    # mirror x -> -x (same order, so the orientation flips)
    def mir(p):
        return (-p[0], p[1])

    assert_equivalent(r, oracle([mir(p) for p in P]), list(range(n)), mirror=True, T=mir, lin=mir)
    # mirror y -> -y and reverse: orientation preserved, geometry mirrored
    def mir2(p):
        return (p[0], -p[1])

    assert_equivalent(r, oracle([mir2(p) for p in P[::-1]]), [n - 1 - j for j in range(n)],
                      mirror=True, T=mir2, lin=mir2)
    # translate by integers
    tx, ty = rng.randint(-1000, 1000), rng.randint(-1000, 1000)
    def tr(p):
        return (p[0] + tx, p[1] + ty)

    assert_equivalent(r, oracle([tr(p) for p in P]), list(range(n)), T=tr)
    # scale by 2
    def sc(p):
        return (2 * p[0], 2 * p[1])

    assert_equivalent(r, oracle([sc(p) for p in P]), list(range(n)), T=sc, lin=sc, f=4)
    # rotate by 90 degrees (orientation preserving, changes the hull start)
    def rot(p):
        return (-p[1], p[0])

    assert_equivalent(r, oracle([rot(p) for p in P]), list(range(n)), T=rot, lin=rot)


def test_speed_58gon():
    import time
    rng = random.Random(3)
    polys = []
    while len(polys) < 10:
        p = polygons.paper_random(rng)
        if len(p) == 58:
            polys.append(p)
    t = time.perf_counter()
    for p in polys:
        oracle(p)
    per = (time.perf_counter() - t) / len(polys)
    assert per < 0.05, "oracle took %.1f ms per 58-gon" % (per * 1000)
