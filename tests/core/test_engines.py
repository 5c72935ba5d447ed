"""The fast engine against the paper's: identical results on every generator.

``ropes(P)`` (the fast engine) and ``ropes(P, engine="paper")`` must agree in
every reported array, bit for bit (NaN where NaN), on every polygon the test
generators make, the degenerate ones included (collinear runs, repeated
directions, axis-aligned combs, spirals).  The fast engine scans short pocket
chains as the paper engine does and searches long ones on its box tree; the
second run of each test sets the threshold to -1, so that every shadow is
found by the box tree (:mod:`convexrope.core.raycast`), and the third also
spends the box tree's budget from the start, so that every shadow comes
from the pockets' shortest path trees (:mod:`convexrope.core.spm`).

The fast engine's rope pass (:mod:`convexrope.core.rope_fast`) is also
compared with the paper's kernel directly, in both senses, with its jump
threshold at 2 and 3 (every search path runs even on small polygons) and at
its default; on Fig. 10 combs and coastline-like polygons of several sizes
it must also really jump (far fewer pushes than the paper's pass).
"""

from __future__ import annotations

import random

import numpy as np
import polygons as G
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from results import ropes_differences

import convexrope
from convexrope.core import raycast
from convexrope.core.rope_fast import JUMP_MIN, _log_write, _written_since, rope_pass_fast
from convexrope.core.rope_pass import (
    N_STATS,
    STAT_PATCHES,
    STAT_PUSHES,
    STAT_RESTORED,
    rope_pass,
)
from convexrope.core.validate import prepare
from convexrope.testing import check_ropes


def differences(pts, mode: str = "default") -> list[str]:
    """Every field in which the two engines differ on ``pts``; in the
    ``trees`` mode also every shadow the shortest path trees did not answer
    (the fast engine then searched the box tree: ``pocket_edges > 0``)."""
    fast = convexrope.ropes(pts)
    out = ropes_differences(convexrope.ropes(pts, engine="paper"), fast)
    if mode == "trees" and fast.stats["shadow"]["pocket_edges"]:
        out.append(f"{fast.stats['shadow']['pocket_edges']} edges searched, not mapped")
    return out


GENERATORS = G.generators()

FIXED = {
    **{f"fixture_{k}": v for k, v in G.FIXTURES.items()},
    **{f"comb_{t}_{f}": G.comb(t, f) for t in (1, 2, 5, 13) for f in (2, 3, 9, 40)},
    **{f"rect_comb_{t}": G.rect_comb(t) for t in (1, 2, 7, 40)},
    "rect_comb_thin": G.rect_comb(25, w=1, gap=1, h=9, base=1),
    "gear": G.gear(),
    "gear_big": G.gear(teeth_per_side=6, body=40, tooth=3, depth=5),
}


@pytest.fixture(params=["default", "tree_only", "trees"])
def threshold(request, monkeypatch):
    """``tree_only``: every shadow searched on the box tree; ``trees``: every
    shadow answered by the pockets' shortest path trees
    (:mod:`convexrope.core.spm`, the budget spent from the start)."""
    if request.param in ("tree_only", "trees"):
        monkeypatch.setattr(raycast, "LOCAL", -1)
    if request.param == "trees":
        monkeypatch.setattr(raycast, "BUDGET", -1)
    return request.param


@pytest.mark.parametrize("gen", sorted(GENERATORS))
def test_random_generators(gen, threshold):
    bad = []
    for k in range(120):
        R = random.Random(f"engines-{gen}-{k}")
        pts = G.reorient(R, GENERATORS[gen](R))
        d = differences(pts, threshold)
        if d:
            bad.append((k, d))
    assert bad == []


@pytest.mark.parametrize("name", sorted(FIXED))
def test_fixed_polygons(name, threshold):
    rng = random.Random(name)
    pts = FIXED[name]
    for _ in range(3):  # the same polygon from other start vertices and orientations
        assert differences(pts, threshold) == []
        check_ropes(convexrope.ropes(pts), full=True)
        pts = G.reorient(rng, pts)


@pytest.mark.parametrize("n", [300, 2000])
def test_larger_polygons(n, threshold):
    """Long pockets (the box tree's home ground with the default threshold):
    stars with deep spikes and combs of many teeth."""
    R = random.Random(n)
    assert differences(G.random_star(R, n, integer=False), threshold) == []
    assert differences(G.comb(n // 6, n // 2), threshold) == []
    assert differences(G.rect_comb(n // 4), threshold) == []


@pytest.mark.parametrize("gen", ["degenerate", "near_degenerate", "grid_walk", "paper"])
def test_full_certificate_on_random_generators(gen):
    """``check_ropes(full=True)`` (exact ray shots on the box tree) accepts
    every result, degenerate sets included."""
    for k in range(60):
        R = random.Random(f"certificate-{gen}-{k}")
        check_ropes(convexrope.ropes(G.reorient(R, GENERATORS[gen](R))), full=True)


@pytest.mark.parametrize("gen", ["degenerate", "grid_walk", "paper", "star"])
def test_full_certificate_with_the_trees(gen, monkeypatch):
    """``check_ropes(full=True)`` with its budget spent from the start (rope
    segments and free arcs answered by the pockets' shortest path trees):
    it accepts every result, and it answers without the box tree (a
    source the trees do not confirm would be searched there)."""
    monkeypatch.setattr(raycast, "BUDGET", -1)
    for k in range(60):
        R = random.Random(f"certificate-trees-{gen}-{k}")
        check_ropes(convexrope.ropes(G.reorient(R, GENERATORS[gen](R))), full=True)


@pytest.mark.parametrize("gen", ["degenerate", "grid_walk", "near_degenerate"])
def test_free_arcs_no_float_can_aim_into_are_decided_by_the_trees(gen, monkeypatch):
    """The free arcs no float direction lies strictly inside (about 0.7 per
    polygon on these generators) are confirmed by the shortest path trees,
    in O(1) each: the O(n) rational ray test is never needed."""
    import convexrope.testing as T

    def refuse(*args):
        raise AssertionError("a free arc was left to the rational ray test")

    monkeypatch.setattr(T, "_mid_direction", refuse)
    for k in range(60):
        R = random.Random(f"free-arcs-{gen}-{k}")
        check_ropes(convexrope.ropes(G.reorient(R, GENERATORS[gen](R))), full=True)


@pytest.mark.parametrize("budget", [8, -1])
def test_full_certificate_catches_a_source_behind_an_edge(budget, monkeypatch):
    """A source moved to a vertex that is not visible along the segment: the
    rope segment then meets the polygon before it (``U`` fixture); also
    with the trees answering from the start (budget -1: the moved source is
    no tree parent, so the box tree searches the segment and finds the
    edge)."""
    import dataclasses

    from convexrope.testing import CertificateError

    monkeypatch.setattr(raycast, "BUDGET", budget)
    r = convexrope.ropes(G.FIXTURES["U"])
    bad = r._sources.copy()
    j = int(np.flatnonzero(r.visible)[3])
    bad[0, j] = (j + r.n // 2) % r.n
    with pytest.raises(CertificateError):
        check_ropes(dataclasses.replace(r, _sources=bad), full=True)


def test_unknown_engine_is_refused():
    with pytest.raises(ValueError, match="engine must be one of"):
        convexrope.ropes([(0, 0), (1, 0), (0, 1)], engine="nope")


# --------------------------------------------------------------------------
# the rope pass alone: rope_fast against the paper's kernel
# --------------------------------------------------------------------------


def pass_differences(pts, jump_mins=(2, 3, JUMP_MIN)) -> list[str]:
    """Where the fast rope pass differs from the paper's (sources with the
    killed records, hull stack) in either sense, for each jump threshold,
    or breaks the bound on restores: at most 2n positions rewritten per
    pass (``docs/algorithm.md``, "Restores cost O(n)")."""
    prep = prepare(pts, validate=False)
    out = []
    for sense, x, y in (("ccw", prep.x, prep.y), ("cw", prep.xq, prep.yq)):
        src, hull = rope_pass(x, y, np.zeros(N_STATS, np.int64))
        for jm in jump_mins:
            st_ = np.zeros(N_STATS, np.int64)
            src2, hull2 = rope_pass_fast(x, y, st_, jm)
            if not np.array_equal(src, src2):
                out.append(f"{sense} source, jump_min={jm}")
            if not np.array_equal(hull, hull2):
                out.append(f"{sense} hull, jump_min={jm}")
            if st_[STAT_RESTORED] > 2 * prep.n:
                out.append(f"{sense} restored {st_[STAT_RESTORED]} > 2n, jump_min={jm}")
    return out


def pushes(pts, kernel):
    prep = prepare(pts, validate=False)
    st_ = np.zeros(N_STATS, np.int64)
    kernel(prep.x, prep.y, st_)
    return int(st_[STAT_PUSHES])


@pytest.mark.parametrize("gen", sorted(GENERATORS))
def test_fast_pass_on_random_generators(gen):
    bad = []
    for k in range(300):
        R = random.Random(f"rope-fast-{gen}-{k}")
        d = pass_differences(G.reorient(R, GENERATORS[gen](R)))
        if d:
            bad.append((k, d))
    assert bad == []


@pytest.mark.parametrize("name", sorted(FIXED))
def test_fast_pass_on_fixed_polygons(name):
    rng = random.Random(name)
    pts = FIXED[name]
    for _ in range(4):
        assert pass_differences(pts) == []
        pts = G.reorient(rng, pts)


FAMILIES = {
    "fig10_comb": lambda n, R: G.c_comb(n // 4, n // 2),
    "fig10_comb_overhang": lambda n, R: G.c_comb(n // 4, n // 2, overhang=True),
    "fig10_comb_blunt": lambda n, R: G.c_comb(n // 8, n // 2, tips=3),
    "fig10_comb_blunt_overhang": lambda n, R: G.c_comb(n // 12, n // 2, overhang=True, tips=5),
    "fig10_comb_blunter": lambda n, R: G.c_comb(n // 20, n // 2, tips=9),
    "arc_comb": lambda n, R: G.comb(n // 6, n // 2),
    "filleted_comb": lambda n, R: G.filleted_comb(max(1, n // 50), max(3, n // 10), 40),
    "filleted_comb_short": lambda n, R: G.filleted_comb(max(1, n // 16), max(3, n // 4), 11),
    "rect_comb": lambda n, R: G.rect_comb(n // 4),
    "coastline": lambda n, R: G.radial_coastline(R, n),
    "coastline_densified": lambda n, R: G.radial_coastline(R, n // 8, densify=3),
    "displaced_coastline": lambda n, R: [tuple(p) for p in G.displaced_coastline(
        n, np.random.default_rng(R.randrange(2**32))).tolist()],
}


@pytest.mark.parametrize("n", [100, 1000, 10_000])
@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_fast_pass_on_combs_and_coastlines(family, n):
    R = random.Random(f"{family}-{n}")
    pts = FAMILIES[family](n, R)
    assert pass_differences(pts) == []
    assert pass_differences(G.reorient(R, pts), jump_mins=(2, JUMP_MIN)) == []


@pytest.mark.parametrize("family", ["fig10_comb", "fig10_comb_overhang", "fig10_comb_blunt",
                                    "fig10_comb_blunt_overhang", "fig10_comb_blunter",
                                    "arc_comb"])
def test_fast_pass_jumps_on_combs(family):
    """The paper's pass pushes O(n) entries per tooth on these; the fast pass
    about one per vertex."""
    pts = FAMILIES[family](10_000, random.Random(0))
    fast = pushes(pts, rope_pass_fast)
    assert fast < 2 * len(pts)
    assert pushes(pts, rope_pass) > 5 * fast


def test_write_log_against_brute_force():
    """``_written_since`` gives the highest position written after a time,
    whatever the order of the writes."""
    R = random.Random(7)
    for _ in range(200):
        size = R.randint(1, 60)
        wt = np.empty(size + 1, np.int64)
        wp = np.empty(size + 1, np.int64)
        h = 0
        writes = []
        for t in range(1, R.randint(1, 80)):
            p = R.randint(1, size)
            writes.append((t, p))
            h = _log_write(wt, wp, h, t, p)
            assert h <= size
            for since in range(t + 1):
                want = max((q for s, q in writes if s > since), default=0)
                assert _written_since(wt, wp, h, since) == want


@pytest.mark.parametrize("m", [11, 40, 100])
def test_restored_chains_on_filleted_combs(m):
    """Every tooth's flank overwrites the arc's chain far above the top,
    and the chain is restored when the flank is unlinked again: exactly
    the paper pass's result, with every search path (jump_min 2)."""
    pts = G.filleted_comb(60, 120, m)
    prep = prepare(pts, validate=False)
    for x, y in ((prep.x, prep.y), (prep.xq, prep.yq)):
        src, hull = rope_pass(x, y, np.zeros(N_STATS, np.int64))
        for jm in (2, JUMP_MIN):
            src2, hull2 = rope_pass_fast(x, y, np.zeros(N_STATS, np.int64), jm)
            assert np.array_equal(src, src2) and np.array_equal(hull, hull2)


@pytest.mark.parametrize(
    "name, pts",
    [
        ("filleted 40", G.filleted_comb(400, 800, 40)),
        ("filleted 100", G.filleted_comb(200, 400, 100)),
        ("blunt tips", G.c_comb(300, 600, tips=5)),
        ("overhang", G.c_comb(300, 600, overhang=True)),
    ],
)
def test_restores_rewrite_at_most_2n_positions(name, pts):
    """The bound proven in docs/algorithm.md: every rewritten position is
    charged to a push of a new vertex or to the last restore of a vertex
    before it leaves the tree for good.  Restoring the whole saved chain
    instead of the positions written since breaks it on every one of these
    (3.4-46 per vertex; measured 0.02-0.93 here)."""
    prep = prepare(pts, validate=False)
    for x, y in ((prep.x, prep.y), (prep.xq, prep.yq)):
        for jm in (2, JUMP_MIN):
            st_ = np.zeros(N_STATS, np.int64)
            rope_pass_fast(x, y, st_, jm)
            assert st_[STAT_RESTORED] <= 2 * prep.n, name


@pytest.mark.parametrize("m", [40, 100])
def test_fast_pass_stays_linear_on_filleted_combs(m):
    """U-shaped teeth: the tooth's flank overwrites the arc's chain far
    above the top.  While such ghosts were kept in records with dirty
    marks (at most 16 of them), teeth of 40 vertices took 7.2 steps per
    vertex at n = 34,406 and 137,606 but 11.3 at 550,406, and teeth of 100
    vertices 6.1, 13.5 and 35.9 at 82,406 to 1,318,406; with restored
    chains 4 to 6 at every size (5.1 and 5.0 here for 40, 6.1 and 5.2
    for 100)."""
    steps = []
    for teeth in (800, 3200):
        prep = prepare(G.filleted_comb(teeth, 2 * teeth, m), validate=False)
        st_ = np.zeros(N_STATS, np.int64)
        rope_pass_fast(prep.x, prep.y, st_)
        steps.append((st_[STAT_PUSHES] + st_[STAT_PATCHES]) / prep.n)
    assert steps[1] < 7.0
    assert steps[1] < 1.15 * steps[0]


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_engines_agree_on_combs_and_coastlines(family):
    """Everything ``ropes`` returns, both engines, at a size where the
    paper engine's quadratic shadow scans stay short."""
    R = random.Random(family)
    pts = FAMILIES[family](2000, R)
    assert differences(pts) == []
    assert differences(G.reorient(R, pts)) == []


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_trees_agree_on_combs_and_coastlines(family, monkeypatch):
    """Every long-pocket shadow answered by the shortest path trees, on the
    families of the benchmark: what the paper engine gives."""
    monkeypatch.setattr(raycast, "LOCAL", -1)
    monkeypatch.setattr(raycast, "BUDGET", -1)
    R = random.Random(family)
    pts = FAMILIES[family](2000, R)
    assert differences(pts, "trees") == []
    assert differences(G.reorient(R, pts), "trees") == []


def test_shadow_step_switches_to_the_trees_when_the_budget_is_spent(monkeypatch):
    """With a budget of 0 the step searches the box tree until its work is
    positive, then reads the trees: both ran, and the result is the paper
    engine's."""
    monkeypatch.setattr(raycast, "LOCAL", -1)
    monkeypatch.setattr(raycast, "BUDGET", 0)
    R = random.Random("switch")
    both = 0
    for pts in (G.random_star(R, 3000, integer=False), G.comb(200, 400),
                FAMILIES["coastline"](4000, R), G.rect_comb(300)):
        fast = convexrope.ropes(pts)
        assert ropes_differences(convexrope.ropes(pts, engine="paper"), fast) == []
        sh = fast.stats["shadow"]
        both += sh["mapped"] > 0 and sh["pocket_edges"] > 0
    assert both >= 3


@st.composite
def rope_polygons(draw):
    """Random simple polygons: a test generator with a drawn seed, or a comb
    or coastline-like polygon with drawn parameters; any start, either
    orientation."""
    kind = draw(st.sampled_from(sorted(GENERATORS) + ["c_comb", "arc_comb", "coastline"]))
    R = random.Random(draw(st.integers(0, 2**32 - 1)))
    if kind == "c_comb":
        pts = G.c_comb(draw(st.integers(1, 40)), draw(st.integers(2, 120)),
                       overhang=draw(st.booleans()),
                       gap=draw(st.sampled_from([0.01, 0.05, 0.3])), tips=draw(st.integers(1, 12)))
        assume(G.is_simple(pts))
    elif kind == "arc_comb":
        pts = G.comb(draw(st.integers(1, 30)), draw(st.integers(2, 120)))
    elif kind == "coastline":
        pts = G.radial_coastline(R, draw(st.integers(4, 400)), draw(st.integers(0, 2)),
                                 rough=draw(st.sampled_from([0.2, 0.35, 0.6])))
    else:
        pts = GENERATORS[kind](R)
    return G.reorient(R, pts)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(rope_polygons())
def test_hypothesis_fast_pass(pts):
    assert pass_differences(pts) == []


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(rope_polygons())
def test_hypothesis_engines(pts):
    assert differences(pts) == []


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(rope_polygons())
def test_hypothesis_trees(pts):
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(raycast, "LOCAL", -1)
        mp.setattr(raycast, "BUDGET", -1)
        assert differences(pts, "trees") == []


@pytest.mark.parametrize("gen", ["star", "grid_walk", "degenerate"])
def test_two_threads_give_what_one_gives(gen, threshold):
    """Large polygons split the shadow shooting in two halves on two threads:
    the same result as one thread (forced here on small polygons)."""
    from convexrope.core.analysis import _analyse
    from convexrope.core.validate import prepare

    for k in range(40):
        R = random.Random(f"threads-{gen}-{k}")
        prep = prepare(G.reorient(R, GENERATORS[gen](R)))
        a, b = _analyse(prep, threads=False), _analyse(prep, threads=True)
        assert ropes_differences(a, b) == []
        assert a.stats == b.stats
