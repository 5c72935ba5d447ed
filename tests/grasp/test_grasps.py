"""Tests of :mod:`convexrope.grasp`: the brute-force oracle
``tests/oracles/naive_grasps.py`` (exact, independent of the ropes) must agree
exactly with :func:`convexrope.grasp.grasps` on designed and random parts;
metamorphic invariances; hand-worked stability measures; the API."""

import doctest
import json
import math
import random

import naive_grasps
import numpy as np
import polygons
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit
from paths import DOCS
from polygons import gear, rect_comb

import convexrope
from convexrope.grasp import Contact, Grasp, Grasps, Gripper, Surfaces, codes, grasps, iter_grasps
from convexrope.grasp import _envelope as KV
from convexrope.grasp import _order as KO
from convexrope.grasp import planner as GM  # noqa: E402
from convexrope.grasp._bundles import envelope_work  # noqa: E402
from convexrope.grasp._context import _context  # noqa: E402
from convexrope.io import documents

FIX = polygons.FIXTURES

# --------------------------------------------------------------------------
# designed parts
# --------------------------------------------------------------------------

RECT = [(0, 0), (4, 0), (4, 2), (0, 2)]
TRIANGLE = [(0, 0), (4, 0), (0, 3)]
L_PART = FIX["L"]  # [(0,0),(4,0),(4,1),(1,1),(1,4),(0,4)]
U_OPEN = [(0, 0), (6, 0), (6, 5), (4, 5), (4, 1), (2, 1), (2, 5), (0, 5)]
T_PART = [(0, 0), (2, 0), (2, 3), (4, 3), (4, 4), (-2, 4), (-2, 3), (0, 3)]
#: Fig. 1: a block with V notches in its top and bottom; a finger along
#: y = 4 (resp. y = 0) touches the two corners only: two virtual surfaces.
FIG1 = [(0, 0), (2, 1), (4, 0), (4, 4), (2, 3), (0, 4)]
#: an offset parallelogram: bottom [0, 2] and top [3, 5] do not overlap
PARALLELOGRAM = [(0, 0), (2, 0), (5, 2), (3, 2)]






DESIGNED = {
    "rectangle": RECT, "triangle": TRIANGLE, "L": L_PART, "U_open": U_OPEN, "T": T_PART,
    "fig1": FIG1, "parallelogram": PARALLELOGRAM, "comb3": rect_comb(3), "comb5": rect_comb(5),
    "gear": gear(), "gear2": gear(2, 10), "U_slot": FIX["U"], "spiral": FIX["spiral"],
    "comb_fig10": FIX["comb_small"], "square_collinear": FIX["square_collinear"],
    "leftmost_ties": FIX["leftmost_ties"],
    # a finger along y = 3 from the right reaches (2, 3), where the line runs
    # on along the edge to the hidden vertex (1, 3) whose material lies on the
    # other side: the edge contact (5,3)-(4,3) ends, closed, at (2, 3)
    "edge_run_wrong_side": [(5, 1), (5, 2), (5, 3), (4, 3), (4, 2), (4, 1), (3, 1), (3, 2),
                            (2, 2), (1, 2), (1, 3), (2, 3), (2, 4), (1, 5), (0, 5), (0, 4),
                            (0, 3), (0, 1), (2, 0)],
}


# --------------------------------------------------------------------------
# comparison with the oracle
# --------------------------------------------------------------------------


def flat(x):
    """Nested tuples of numbers as one flat list (for pytest.approx)."""
    if isinstance(x, (tuple, list)):
        return [v for e in x for v in flat(e)]
    return [x]


def key_of(g):
    c0, c1 = g.contacts
    return naive_grasps.grasp_key(c0.vertices, c0.surface, c1.vertices, c1.surface)


def fast_map(pts, gripper=None, kinds=("squeeze", "expansion")):
    gripper = gripper or Gripper()
    out = {}
    for g in grasps(pts, gripper, kinds=kinds):
        k = key_of(g)
        assert k not in out, f"duplicate grasp {k}"
        out[k] = g
    return out


def _close(a, b, scale):
    if a == b:
        return True
    return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-9 * scale)


def assert_agrees(pts, gripper=None, kinds=("squeeze", "expansion")):
    """Same grasp set as the oracle, same kinds, widths, depth intervals and
    approach directions."""
    gripper = gripper or Gripper()
    fast = fast_map(pts, gripper, kinds)
    slow = naive_grasps.naive_grasps(pts, gripper.min_opening, gripper.max_opening,
                                     gripper.finger_length, kinds)
    missing = sorted(set(slow) - set(fast), key=str)
    extra = sorted(set(fast) - set(slow), key=str)
    assert not missing and not extra, f"missing {missing[:5]} extra {extra[:5]} for {pts}"
    scale = max(1.0, max(abs(c) for p in pts for c in p))
    for k, g in fast.items():
        s = slow[k]
        assert g.kind == s["kind"], k
        assert _close(g.width, s["width"], scale), (k, g.width, s["width"])
        for a, b in zip(g.depth, s["depth"], strict=True):
            assert _close(a, b, scale), (k, g.depth, s["depth"])
        assert np.allclose(g.approach, s["approach"], rtol=0, atol=1e-12), k
    return fast


@pytest.mark.parametrize("name", sorted(DESIGNED))
def test_designed_parts_agree_with_oracle(name):
    pts = DESIGNED[name]
    assert polygons.is_simple(pts)
    assert_agrees(pts)


@pytest.mark.parametrize("name", ["U_open", "comb3", "gear", "T", "fig1", "U_slot"])
def test_designed_parts_with_gripper_limits(name):
    pts = DESIGNED[name]
    for g in (Gripper(min_opening=2, max_opening=4), Gripper(finger_length=2.5),
              Gripper(min_opening=1, max_opening=6, finger_length=5)):
        assert_agrees(pts, g)
    assert_agrees(pts, kinds=("expansion",))
    assert_agrees(pts, kinds=("squeeze",))


GENERATORS = {
    "star": lambda r: polygons.random_star(r, r.randint(5, 18), radius=60),
    "two_opt": lambda r: polygons.two_opt(r, r.randint(5, 16), size=40),
    "space_partition": lambda r: polygons.space_partition(r, r.randint(5, 16), size=40),
    "grid_walk": lambda r: polygons.grid_walk(r, r.choice([8, 10, 12, 14, 16, 20])),
    "degenerate": lambda r: polygons.degenerate(r, r.randint(5, 16)),
    "near_degenerate": lambda r: polygons.near_degenerate(r, r.randint(5, 14)),
}
_UNIT = {"star": 5.0, "two_opt": 4.0, "space_partition": 4.0, "grid_walk": 1.0,
         "degenerate": 1.0, "near_degenerate": 1.0 / 16}


@pytest.mark.parametrize("gen", sorted(GENERATORS))
@pytest.mark.parametrize("seed", range(8))
def test_random_polygons_agree_with_oracle(gen, seed):
    rng = random.Random(1000 * seed + len(gen))
    pts = polygons.reorient(rng, GENERATORS[gen](rng))
    u = _UNIT[gen]
    assert_agrees(pts)
    assert_agrees(pts, Gripper(min_opening=u * rng.uniform(0.5, 2),
                               max_opening=u * rng.uniform(3, 6)))
    assert_agrees(pts, Gripper(finger_length=u * rng.uniform(0.5, 6)))


def test_paper_random_polygons_agree_with_oracle():
    for seed in range(2):
        pts = polygons.paper_random(random.Random(seed))
        assert_agrees(pts)


def test_exact_fallback_is_exercised_and_agrees(monkeypatch):
    """On grid polygons many decisions are exact ties the float filter hands
    to the Fraction fallback; the results still agree with the oracle."""
    calls = []
    orig = GM.resolve

    def spy(ctx, gripper, a, ints):
        calls.append(int((ints[:, codes.I_STATUS] == codes.UNDECIDED).sum()))
        return orig(ctx, gripper, a, ints)

    monkeypatch.setattr(GM, "resolve", spy)
    for seed in range(12):
        rng = random.Random(seed)
        pts = polygons.degenerate(rng, rng.randint(6, 14))
        r = convexrope.ropes(pts)  # a fresh context per polygon
        for g in (Gripper(), Gripper(min_opening=1, max_opening=3), Gripper(finger_length=2)):
            assert_agrees(pts, g)
            grasps(r, g)
    assert sum(calls) > 0


# --------------------------------------------------------------------------
# designed parts: hand-worked answers
# --------------------------------------------------------------------------


def test_rectangle_gives_exactly_its_two_pairs_of_opposite_sides():
    G = grasps(RECT)
    assert len(G) == G.total == 4
    pairs = {frozenset(frozenset(c.vertices) for c in g.contacts) for g in G}
    assert pairs == {frozenset({frozenset({0, 1}), frozenset({2, 3})}),
                     frozenset({frozenset({1, 2}), frozenset({3, 0})})}
    approaches = sorted(g.approach for g in G)
    assert approaches == [(-1.0, 0.0), (0.0, -1.0), (0.0, 1.0), (1.0, 0.0)]
    for g in G:
        assert g.kind == "squeeze"
        assert [c.surface for c in g.contacts] == ["edge", "edge"]
        assert [c.sense for c in g.contacts] == ["ccw", "cw"]
        assert g.depth == (0.0, math.inf)
        assert g.force_closure and g.misalignment == 0.0
        assert g.centroid_offset == pytest.approx(0.0, abs=1e-12)
        assert g.width_margin == math.inf
        assert g.center == pytest.approx((2.0, 1.0))
    # bottom/top from the left: width 2, contacts along [0, 4], pose at the far end
    g = next(g for g in G if g.approach == (1.0, 0.0))
    assert g.contacts[0].vertices == (0, 1) and g.contacts[1].vertices == (3, 2)
    assert g.width == 2.0 and g.overlap == 4.0 and g.pose_depth == 4.0
    assert g.closing == pytest.approx((0.0, 1.0))
    assert g.pose == pytest.approx((4.0, 1.0, 0.0, 2.0))
    assert flat(g.fingertips()) == pytest.approx([4.0, 0.0, 4.0, 2.0])
    # score: 0.5 * fc + 0.5 * mean(centering 1, overlap 4/6, margin 1, depth 1)
    assert g.score == pytest.approx(0.5 + 0.5 * (1 + 4 / 6 + 1 + 1) / 4)
    # the narrow grasps come first
    assert [x.width for x in G] == [2.0, 2.0, 4.0, 4.0]


def test_rectangle_with_gripper_limits():
    assert len(grasps(RECT, Gripper(max_opening=3))) == 2
    assert len(grasps(RECT, Gripper(min_opening=3))) == 2
    assert len(grasps(RECT, Gripper(max_opening=2.0))) == 2  # inclusive limits
    assert len(grasps(RECT, Gripper(max_opening=math.nextafter(2.0, 0)))) == 0
    assert len(grasps(RECT, Gripper(min_opening=4.0))) == 2
    assert len(grasps(RECT, Gripper(min_opening=math.nextafter(4.0, 5)))) == 0
    g = grasps(RECT, Gripper(max_opening=5))[0]
    assert g.width_margin == 3.0
    assert g.score == pytest.approx(0.5 + 0.5 * (1 + 4 / 6 + 3 / 5 + 1) / 4)
    # a finger of length 3: the palm meets the part's near side at depth 3
    g = next(g for g in grasps(RECT, Gripper(finger_length=3)) if g.approach == (1.0, 0.0))
    assert g.depth == (0.0, 3.0) and g.pose_depth == 3.0 and g.overlap == 3.0
    assert g.pose == pytest.approx((3.0, 1.0, 0.0, 2.0))


def test_triangle_has_only_surface_vertex_grasps():
    G = assert_agrees(TRIANGLE)
    assert len(G) == 6
    for g in G.values():
        assert sorted(c.surface for c in g.contacts) == ["edge", "vertex"]
        assert g.kind == "squeeze" and g.overlap == pytest.approx(0.0, abs=1e-12)
        assert g.force_closure
    # the hypotenuse with the right-angle corner, approached from (4, 0)'s end
    g = G[((1, 2), "edge", (0,), "vertex")]
    assert g.width == pytest.approx(2.4)
    assert g.approach == pytest.approx((-0.8, 0.6))
    assert g.depth == pytest.approx((3.2, math.inf))


def test_L_part_centroid_offset():
    """The vertical arm squeezed from above: the inner finger stops at the
    reflex corner (1, 1); centre (0.5, 2.5), centroid (9.5/7, 9.5/7).  The
    grasp line y = 2.5 lies 2.5 - 9.5/7 = 8/7 from the centroid; the part's
    size is the centroid's distance to (4, 0), sqrt(432.5)/7."""
    G = assert_agrees(L_PART)
    g = G[((5, 0), "edge", (4, 3), "edge")]
    assert g.kind == "squeeze" and g.approach == pytest.approx((0.0, -1.0))
    assert g.width == pytest.approx(1.0)
    assert g.depth == pytest.approx((0.0, 3.0)) and g.pose_depth == pytest.approx(3.0)
    assert g.overlap == pytest.approx(3.0)
    assert g.center == pytest.approx((0.5, 2.5))
    assert g.centroid_offset == pytest.approx(8 / math.sqrt(432.5))
    assert g.pose == pytest.approx((0.5, 1.0, -math.pi / 2, 1.0))
    assert g.closing == pytest.approx((1.0, 0.0))
    assert flat(g.contacts[0].region) == pytest.approx([0.0, 4.0, 0.0, 1.0])
    assert flat(g.contacts[1].region) == pytest.approx([1.0, 4.0, 1.0, 1.0])


def test_U_squeeze_and_expansion():
    G = assert_agrees(U_OPEN)
    kinds = {g.kind for g in G.values()}
    assert kinds == {"squeeze", "expansion"}
    # fingers inside the slot, from above, pushing on the inner walls
    g = G[((3, 4), "edge", (6, 5), "edge")]
    assert g.kind == "expansion" and g.width == pytest.approx(2.0)
    assert g.approach == pytest.approx((0.0, -1.0)) and g.depth == pytest.approx((0.0, 4.0))
    assert g.closing == pytest.approx((-1.0, 0.0))
    assert g.width_margin == pytest.approx(2.0)  # width - min_opening
    assert [x.kind for x in grasps(U_OPEN, kinds=("expansion",))] == ["expansion"]
    assert len(grasps(U_OPEN, Gripper(min_opening=2.5), kinds="expansion")) == 0
    # the outer walls, from above and from below
    outer = [g for g in G.values() if g.width == pytest.approx(6.0)]
    assert len(outer) == 2 and all(g.kind == "squeeze" for g in outer)


def test_T_stem_squeeze_stops_under_the_bar():
    G = assert_agrees(T_PART)
    g = G[((1, 2), "edge", (0, 7), "edge")]
    assert g.approach == pytest.approx((0.0, 1.0)) and g.width == pytest.approx(2.0)
    assert g.depth == pytest.approx((0.0, 3.0))  # clearance 0 at both reflex corners
    # an exact tie: the stem finger's limit equals the depth where the other
    # finger first meets the bar's end (a single feasible depth)
    g = G[((1, 2), "edge", (6, 5), "edge")]
    assert g.depth == (3.0, 3.0)


def test_fig1_virtual_surface_grasp():
    G = assert_agrees(FIG1)
    vv = [g for g in G.values() if [c.surface for c in g.contacts] == ["virtual", "virtual"]]
    assert len(vv) == 2
    g = G[((0, 2), "virtual", (5, 3), "virtual")]
    assert g.approach == pytest.approx((1.0, 0.0)) and g.width == pytest.approx(4.0)
    assert g.contacts[0].points == ((0.0, 0.0), (4.0, 0.0))
    assert g.overlap == pytest.approx(4.0) and g.force_closure


def test_comb_and_gear_runs():
    G = assert_agrees(rect_comb(4))
    # an expansion in every gap between teeth (from above)
    exp = [g for g in G.values() if g.kind == "expansion" and g.width == pytest.approx(2.0)]
    assert len(exp) >= 3
    G = assert_agrees(gear())
    # the three tooth tips of one side are collinear: one virtual run of 6
    assert max(len(c.vertices) for g in G.values() for c in g.contacts) == 6


def test_parallelogram_force_closure_and_gap():
    """Bottom [0, 2] and top [3, 5] do not overlap: gap 1 across width 2, so
    force closure needs mu > 1/2."""
    for mu, fc in ((0.5, False), (0.51, True), (0.0, False)):
        G = grasps(PARALLELOGRAM, Gripper(mu=mu))
        g = next(g for g in G if g.approach == pytest.approx((1.0, 0.0)))
        assert g.contacts[0].vertices == (0, 1) and g.contacts[1].vertices == (3, 2)
        assert g.overlap == pytest.approx(-1.0) and g.width == pytest.approx(2.0)
        assert g.depth == pytest.approx((3.0, math.inf)) and g.pose_depth == pytest.approx(5.0)
        assert g.center == pytest.approx((2.5, 1.0))
        assert g.centroid_offset == pytest.approx(0.0, abs=1e-12)
        assert g.force_closure is fc
        q = (1 + 0 + 1 + 1) / 4
        assert g.score == pytest.approx(0.5 * fc + 0.5 * q)


def test_angle_tol_pairs_nearly_parallel_sides():
    eps = 1e-3
    part = [(0, 0), (4, 0), (4, 2), (0, 2 + eps)]  # the top is tilted
    exact = grasps(part)
    assert not any([c.surface for c in g.contacts] == ["edge", "edge"]
                   and g.width < 3 for g in exact)
    tol = grasps(part, angle_tol=0.01)
    near = [g for g in tol if g.misalignment > 0]
    assert len(near) == 2
    for g in near:
        assert g.misalignment == pytest.approx(math.atan2(eps, 4))
        assert g.width == pytest.approx(2 + eps / 2)
        assert abs(g.approach[0]) == pytest.approx(1.0, abs=1e-6)
        assert {frozenset(c.vertices) for c in g.contacts} == {frozenset({0, 1}),
                                                                 frozenset({2, 3})}
        assert g.force_closure
    # every exact grasp is still there, with misalignment 0
    assert {key_of(g) for g in exact} <= {key_of(g) for g in tol}
    assert len(grasps(part, angle_tol=1e-5)) == len(exact)


# --------------------------------------------------------------------------
# metamorphic tests
# --------------------------------------------------------------------------


def _table(pts):
    return {key_of(g): g for g in grasps(pts)}


def _remap(key, f, swap=False):
    v0, s0, v1, s1 = key
    v0 = tuple(f(v) for v in v0)
    v1 = tuple(f(v) for v in v1)
    return (v1, s1, v0, s0) if swap else (v0, s0, v1, s1)


def _check_same(A, B, f=lambda v: v, swap=False, rot=lambda u: u):
    assert {_remap(k, f, swap) for k in A} == set(B)
    for k, g in A.items():
        h = B[_remap(k, f, swap)]
        assert h.kind == g.kind
        assert h.width == pytest.approx(g.width)
        assert h.depth == pytest.approx(g.depth)
        assert h.overlap == pytest.approx(g.overlap, abs=1e-9)
        assert h.score == pytest.approx(g.score)
        assert h.force_closure == g.force_closure
        assert np.allclose(rot(g.approach), h.approach, atol=1e-12)


METAMORPHIC = [RECT, TRIANGLE, U_OPEN, T_PART, FIG1, rect_comb(3), gear(2, 10), FIX["U"],
               FIX["spiral"], FIX["comb_small"], FIX["leftmost_ties"]]


@pytest.mark.parametrize("k", range(len(METAMORPHIC)))
def test_metamorphic(k):
    pts = METAMORPHIC[k]
    n = len(pts)
    A = _table(pts)
    # rotation by exactly 90 degrees
    B = _table([(-y, x) for x, y in pts])
    _check_same(A, B, rot=lambda u: (-u[1], u[0]))
    # mirror: the senses swap, so the two contacts trade places
    B = _table([(-x, y) for x, y in pts])
    _check_same(A, B, swap=True, rot=lambda u: (-u[0], u[1]))
    # reversed vertex order
    B = _table(pts[::-1])
    _check_same(A, B, f=lambda v: n - 1 - v)
    # another start vertex
    s = 3 % n
    B = _table(pts[s:] + pts[:s])
    _check_same(A, B, f=lambda v: (v - s) % n)
    # an exact translation and power-of-two scaling
    B = _table([(x + 1024, y - 2048) for x, y in pts])
    _check_same(A, B)


@settings(max_examples=25, deadline=None, derandomize=True)
@given(seed=st.integers(0, 10**6), rot=st.integers(0, 3), mirror=st.booleans(),
       start=st.integers(0, 50), rev=st.booleans())
def test_metamorphic_random(seed, rot, mirror, start, rev):
    rng = random.Random(seed)
    pts = polygons.degenerate(rng, rng.randint(5, 12)) if seed % 2 else \
        polygons.two_opt(rng, rng.randint(5, 12), size=30)
    n = len(pts)
    A = _table(pts)
    q = list(pts)
    for _ in range(rot):
        q = [(-y, x) for x, y in q]
    if mirror:
        q = [(-x, y) for x, y in q]
    idx = list(range(n))
    if rev:
        q, idx = q[::-1], idx[::-1]
    s = start % n
    q, idx = q[s:] + q[:s], idx[s:] + idx[:s]
    where = {old: new for new, old in enumerate(idx)}
    B = _table(q)

    def rotu(u):
        for _ in range(rot):
            u = (-u[1], u[0])
        return (-u[0], u[1]) if mirror else u

    _check_same(A, B, f=where.__getitem__, swap=mirror, rot=rotu)


# --------------------------------------------------------------------------
# surfaces
# --------------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(10))
def test_surfaces_agree_with_oracle_records(seed):
    rng = random.Random(seed)
    pts = polygons.reorient(rng, (polygons.degenerate if seed % 2 else polygons.two_opt)(
        rng, rng.randint(5, 16), **({} if seed % 2 else {"size": 30})))
    s = convexrope.surfaces(convexrope.ropes(pts))
    mine = {(s.vertices(k), str(s.sense[k]), str(s.surface[k])) for k in range(len(s))}
    oracle = {(r["vertices"], r["sense"], r["surface"]) for r in naive_grasps.naive_records(pts)}
    assert mine == oracle


def test_surfaces_object():
    r = convexrope.ropes(FIG1)
    s = convexrope.surfaces(r)
    assert isinstance(s, Surfaces) and isinstance(convexrope.surfaces(r), Surfaces)
    d = documents.surface_records(s)
    json.dumps(d, allow_nan=False)
    assert len(d) == len(s)
    virt = [x for x in d if x["surface"] == "virtual"]
    assert sorted(x["vertices"] for x in virt) == [[0, 2], [2, 0], [3, 5], [5, 3]]
    x = next(x for x in virt if x["vertices"] == [0, 2])
    assert x["sense"] == "ccw" and x["head"] == 2 and x["source"] == 0
    assert x["approach"] == [1.0, 0.0] and x["length"] == 4.0
    assert x["clearance"] == "inf" and x["depth"] == [4.0, "inf"] and not x["open_end"]
    # the finger along y = 4 touches (0, 4) first; the virtual contact begins
    # where it reaches (4, 4), at depth 4
    top = next(k for k in range(len(s)) if s.vertices(k) == (5, 3))
    assert s.depth[top].tolist() == [4.0, math.inf]
    # teeth tops on one line: each partial run ends (open) where the next begins
    s = convexrope.surfaces(convexrope.ropes(rect_comb(3, h=4, base=2)))
    runs = sorted((s.vertices(k), s.depth[k].tolist(), bool(s.open_end[k]))
                  for k in range(len(s)) if s.surface[k] == "virtual" and s.sense[k] == "cw"
                  and len(s.vertices(k)) > 2)
    assert [(len(v), d, o) for v, d, o in runs] == [(4, [4.0, 8.0], True),
                                                     (6, [8.0, math.inf], False)]
    assert x["normal"] == pytest.approx([0.0, 1.0])
    with pytest.raises(IndexError):
        s.vertices(len(s))
    with pytest.raises(TypeError):
        convexrope.surfaces(FIG1)


# --------------------------------------------------------------------------
# API
# --------------------------------------------------------------------------


@pytest.mark.parametrize("kw, msg", [
    ({"min_opening": -1}, "min_opening"),
    ({"min_opening": math.inf}, "min_opening"),
    ({"max_opening": 0}, "max_opening"),
    ({"min_opening": 3, "max_opening": 2}, "at least min_opening"),
    ({"finger_length": 0}, "finger_length"),
    ({"mu": -0.1}, "mu"),
    ({"mu": math.nan}, "NaN"),
    ({"max_opening": "wide"}, "real number"),
    ({"finger_length": True}, "real number"),
])
def test_gripper_validation(kw, msg):
    with pytest.raises(ValueError, match=msg):
        Gripper(**kw)


def test_gripper_defaults_and_dict():
    g = Gripper()
    assert (g.min_opening, g.max_opening, g.finger_length, g.mu) == (0.0, math.inf, math.inf, 0.5)
    assert documents.gripper_record(g) == {"min_opening": 0.0, "max_opening": "inf",
                                           "finger_length": "inf", "mu": 0.5}
    assert documents.gripper_from_record(documents.gripper_record(g)) == g
    assert Gripper(min_opening=1, max_opening=2).max_opening == 2.0
    with pytest.raises(AttributeError):
        g.mu = 1.0


def test_argument_validation():
    with pytest.raises(ValueError, match="angle_tol"):
        grasps(RECT, angle_tol=-0.1)
    with pytest.raises(ValueError, match="angle_tol"):
        grasps(RECT, angle_tol=1.0)
    with pytest.raises(ValueError, match="kinds"):
        grasps(RECT, kinds=("pinch",))
    with pytest.raises(ValueError, match="top"):
        grasps(RECT, top=-1)
    with pytest.raises(TypeError, match="Gripper"):
        grasps(RECT, {"max_opening": 3})
    with pytest.raises(convexrope.InvalidPolygonError):
        grasps([(0, 0), (1, 1), (0, 1), (1, 0)])


def test_sequence_top_and_iterator():
    pts = gear()
    r = convexrope.ropes(pts)
    G = grasps(r)
    assert isinstance(G, Grasps) and G.ropes is r and G.gripper == Gripper()
    assert len(G) == G.total > 50
    scores = [g.score for g in G]
    assert scores == sorted(scores, reverse=True)
    assert isinstance(G[0], Grasp) and isinstance(G[0].contacts[0], Contact)
    assert G[-1] == list(G)[-1]
    assert [key_of(g) for g in G[2:5]] == [key_of(g) for g in list(G)[2:5]]
    with pytest.raises(IndexError):
        G[len(G)]
    # deterministic, and the same from points or from ropes
    assert [key_of(g) for g in G] == [key_of(g) for g in grasps(pts)]
    # top=K: the first grasp of each of the first K jaw placements of the full
    # list, each with its other approach direction (the full list's reverse)
    firsts, seen = [], set()
    for g in G:
        if g.placement not in seen:
            seen.add(g.placement)
            firsts.append(g)
    assert len(firsts) < len(G)
    for g in G:
        if g.reverse is not None:
            assert g.reverse.placement == g.placement and g.reverse.kind == g.kind
            assert g.reverse.approach[0] * g.approach[0] + g.reverse.approach[1] * g.approach[1] < 0
    for K in (0, 1, 7, len(G) + 5):
        T = grasps(r, top=K, chunk_size=16)
        assert T.total is None  # pruned: the full list is not counted
        assert [key_of(g) for g in T] == [key_of(g) for g in firsts][:K]
        assert [g.placement for g in T] == list(range(min(K, len(firsts))))
        assert [None if g.reverse is None else key_of(g.reverse) for g in T] == \
            [None if g.reverse is None else key_of(g.reverse) for g in firsts][:K]
    it = list(iter_grasps(r, chunk_size=8))
    assert sorted(map(key_of, it), key=str) == sorted(map(key_of, G), key=str)
    assert {key_of(g) for g in grasps(r, kinds=("squeeze",))} == \
        {key_of(g) for g in G if g.kind == "squeeze"}


def test_grasp_records_and_to_array():
    G = grasps(T_PART, Gripper(max_opening=5))
    dicts = documents.grasp_records(G)
    text = json.dumps(dicts, allow_nan=False)
    assert "NaN" not in text
    keys = {"kind", "contacts", "approach", "closing", "width", "center", "pose", "depth",
            "overlap", "force_closure", "centroid_offset", "width_margin", "misalignment",
            "score"}
    for d, g in zip(dicts, G, strict=True):
        assert keys <= set(d)
        assert len(d["contacts"]) == 2
        for c, gc in zip(d["contacts"], g.contacts, strict=True):
            assert {"vertices", "points", "sense", "surface"} <= set(c)
            assert c["vertices"] == list(gc.vertices) and len(c["vertices"]) >= 1
            assert c["sense"] in ("ccw", "cw")
            assert c["surface"] in ("edge", "virtual", "vertex")
            assert all(isinstance(v, int) for v in c["vertices"])
        assert isinstance(d["force_closure"], bool)
        assert len(d["pose"]) == 4 and len(d["depth"]) == 2
        assert d["depth"][1] == "inf" or isinstance(d["depth"][1], float)
        assert math.hypot(*d["approach"]) == pytest.approx(1.0)
        assert math.hypot(*d["closing"]) == pytest.approx(1.0)
        assert abs(np.dot(d["approach"], d["closing"])) < 1e-12
    inf_depth = [d for d in dicts if d["depth"][1] == "inf"]
    assert inf_depth
    a = G.to_array()
    assert a.shape == (len(G),)
    assert a["kind"].tolist() == [g.kind for g in G]
    assert np.allclose(a["width"], [g.width for g in G])
    assert a["c0_count"].tolist() == [len(g.contacts[0].vertices) for g in G]
    assert a["c1_head"].tolist() == [g.contacts[1].vertices[-1] for g in G]
    assert np.isinf(a["depth"][:, 1]).sum() == len(inf_depth)


def test_fingertips_follow_the_pose():
    for g in grasps(U_OPEN):
        t0, t1 = g.fingertips()
        assert math.dist(t0, t1) == pytest.approx(g.width)
        mid = ((t0[0] + t1[0]) / 2, (t0[1] + t1[1]) / 2)
        assert mid == pytest.approx(g.pose[:2])
        # tip 0 lies on contact 0's finger line
        r0 = g.contacts[0].region
        cr = (t0[0] - r0[0][0]) * g.approach[1] - (t0[1] - r0[0][1]) * g.approach[0]
        assert cr == pytest.approx(0.0, abs=1e-9)
        assert g.depth[0] <= g.pose_depth <= g.depth[1]


def test_pocket_envelope_matches_linear_scan():
    """The polar envelopes answer a vertex contact's tip ray exactly as a scan
    of the whole pocket chain does."""
    NONE = codes.NO_ENVELOPE

    @njit
    def both(P, W, a_v, s_h, s_q):
        X = P.X
        Y = P.Y
        nxt = P.nxt
        prv = P.prv
        bad = 0
        tot = 0
        for v in a_v:
            G0, i0, G1, i1 = KV.vertex_envelopes(P, v, W)
            a = prv[v]
            b = nxt[v]
            for k in range(s_h.shape[0]):
                for flip in range(2):
                    dq = s_q[k] if flip == 0 else s_h[k]
                    dh = s_h[k] if flip == 0 else s_q[k]
                    if KO.rel_cmp(X[v], Y[v], X[a], Y[a], X[dq], Y[dq], X[dh], Y[dh],
                                  X[v], Y[v], X[b], Y[b]) >= 0:
                        continue  # not in v's exterior wedge
                    r1 = KV.vertex_end(P, v, dq, dh, W, G0, i0, G1, i1)
                    r2 = KV.vertex_end(P, v, dq, dh, W, NONE, -1, NONE, -1)
                    tot += 1
                    if r1[0] != r2[0] or r1[1] != r2[1] or r1[2] != r2[2]:
                        bad += 1
        return bad, tot

    total = 0
    for seed in range(30):
        rng = random.Random(seed)
        if seed % 3 == 0:
            pts = polygons.random_star(rng, rng.randint(8, 40), radius=1000)
        elif seed % 3 == 1:
            pts = polygons.two_opt(rng, rng.randint(8, 25), size=60)
        else:
            pts = polygons.degenerate(rng, rng.randint(8, 25))
        ctx = _context(convexrope.ropes(pts))
        bad, tot = both(ctx.P, envelope_work(ctx.n), ctx.A.vertex, ctx.S.head, ctx.S.source)
        assert bad == 0, pts
        total += tot
    assert total > 1000


def test_vertex_candidates_are_exactly_the_arc_stabbings():
    """The (surface, vertex) candidates, read off sorted directions by binary
    search, are exactly the pairs whose palm direction lies strictly inside
    the vertex's arc of the other sense (brute force, exact)."""
    for seed in range(12):
        rng = random.Random(seed)
        pts = (polygons.random_star(rng, rng.randint(8, 40), radius=1000) if seed % 2
               else polygons.degenerate(rng, rng.randint(8, 25)))
        ctx = _context(convexrope.ropes(pts))
        X, Y = ctx.P.X, ctx.P.Y
        A, S = ctx.A, ctx.S
        want = set()
        for i in range(A.vertex.shape[0]):
            v = int(A.vertex[i])
            ref = int(ctx.P.prv[v])
            lo = (int(A.lo_from[i]), int(A.lo_to[i]))
            hi = (int(A.hi_from[i]), int(A.hi_to[i]))
            for k in range(ctx.m):
                if S.sense[k] == A.sense[i]:
                    continue
                d = (int(S.head[k]), int(S.source[k]))
                below = KO.rel_cmp(X[v], Y[v], X[ref], Y[ref], X[lo[0]], Y[lo[0]], X[lo[1]],
                                   Y[lo[1]], X[d[0]], Y[d[0]], X[d[1]], Y[d[1]])
                above = KO.rel_cmp(X[v], Y[v], X[ref], Y[ref], X[d[0]], Y[d[0]], X[d[1]],
                                   Y[d[1]], X[hi[0]], Y[hi[0]], X[hi[1]], Y[hi[1]])
                if below < 0 and above < 0:
                    want.add((k, v))
        got = []
        for mode, a, b in GM._candidates(ctx, 0.0, 7):
            if mode == "sv":
                got += list(zip(a.tolist(), b.tolist(), strict=True))
        assert len(got) == len(set(got))
        assert set(got) == want


def test_doctests():
    import convexrope.grasp as grasp_package

    for mod in (grasp_package, GM):
        res = doctest.testmod(mod, optionflags=doctest.NORMALIZE_WHITESPACE)
        assert res.attempted > 0 and res.failed == 0, mod.__name__


def test_docs_page_examples():
    path = DOCS / "grasps.md"
    res = doctest.testfile(str(path), module_relative=False,
                           optionflags=doctest.NORMALIZE_WHITESPACE)
    assert res.attempted >= 3 and res.failed == 0
