"""The rope engine against first principles, the exact oracle and symmetries."""

from __future__ import annotations

import math
import random
from fractions import Fraction

import numpy as np
import polygons as G
import pytest
from compare import disagreements
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from naive import oracle

import convexrope
from convexrope.testing import check_ropes

# --------------------------------------------------------------------------
# base cases from first principles
# --------------------------------------------------------------------------


def test_triangle():
    r = convexrope.ropes([(0, 0), (4, 0), (1, 3)])
    assert r.hull.tolist() == [0, 1, 2]
    assert r.visible.all()
    assert r.ccw_source.tolist() == [2, 0, 1]
    assert r.cw_source.tolist() == [1, 2, 0]
    assert np.isinf(r.ccw_shadow.clearance).all() and np.isinf(r.cw_shadow.clearance).all()
    assert (r.ccw_shadow.edge == -1).all()


@pytest.mark.parametrize("n", [3, 4, 7, 50])
@pytest.mark.parametrize("reverse", [False, True])
def test_convex_polygon(n, reverse):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False) + 0.1
    pts = np.c_[np.cos(t), np.sin(t)] * 1000
    if reverse:
        pts = pts[::-1]
    r = convexrope.ropes(pts)
    assert r.visible.all()
    assert len(r.hull) == n
    step = -1 if reverse else 1
    for j in range(n):
        # sources are the hull neighbours: CCW source is the CCW predecessor
        assert r.ccw_source[j] == (j - step) % n
        assert r.cw_source[j] == (j + step) % n
    assert np.isinf(r.ccw_shadow.clearance).all()
    assert np.isinf(r.cw_shadow.clearance).all()
    # arcs of a convex polygon's corners are wider than pi
    w = r.arc_angles[:, 1] - r.arc_angles[:, 0]
    assert (w > np.pi).all() and (w < 2 * np.pi).all()


def test_square_with_collinear_vertex():
    r = convexrope.ropes([(0, 0), (2, 0), (4, 0), (4, 4), (0, 4)])
    assert r.hull.tolist() == [0, 2, 3, 4]
    assert r.hull_boundary.tolist() == [0, 1, 2, 3, 4]
    assert r.visible.all()
    assert r.ccw_source[1] == 0 and r.cw_source[1] == 2
    # the CCW ray of vertex 1 runs along edge (1, 2): clearance 0, edge 1
    assert r.ccw_shadow.clearance[1] == 0 and r.ccw_shadow.edge[1] == 1
    assert r.cw_shadow.clearance[1] == 0 and r.cw_shadow.edge[1] == 0
    # vertex 0's CCW source is the hull vertex before it, its CW source the
    # nearest vertex on the bounding ray (1, not 2)
    assert r.ccw_source[0] == 4 and r.cw_source[0] == 1
    # the width of a collinear vertex's free arc is exactly pi
    assert r.arc_angles[1, 1] - r.arc_angles[1, 0] == pytest.approx(np.pi)


def test_u_shape_hides_slot_bottom():
    pts = G.FIXTURES["U"]
    r = convexrope.ropes(pts)
    assert not disagreements(pts, r)
    assert r.hidden.size > 0


def test_spiral_hides_inner_vertices():
    from convexrope.examples import SPIRAL

    r = convexrope.ropes(SPIRAL)
    assert r.hidden.tolist() == list(range(6, 14))
    assert not disagreements(SPIRAL.tolist(), r)
    with pytest.raises(ValueError, match="not externally visible"):
        r.rope(8)


@pytest.mark.parametrize("name", sorted(G.FIXTURES))
def test_fixture_against_oracle(name):
    pts = G.FIXTURES[name]
    r = convexrope.ropes(pts)
    assert disagreements(pts, r) == []
    check_ropes(r, full=True)


# --------------------------------------------------------------------------
# the two errors of the printed algorithm
# --------------------------------------------------------------------------


def test_counterexample_shadow_first_hit():
    pts = [(0, 8), (18, 0), (11, 14), (13, 8), (7, 9), (10, 11)]
    r = convexrope.ropes(pts)
    assert r.ccw_source[5] == 2
    sh = r.ccw_shadow
    assert sh.edge[5] == 3
    assert sh.point[5] == pytest.approx([175 / 19, 164 / 19], rel=1e-14)
    assert sh.clearance[5] == pytest.approx(15 * math.sqrt(10) / 19, rel=1e-14)
    assert not disagreements(pts, r)


def test_counterexample_stale_path_angle():
    pts = [(29, 4), (17, 15), (26, 22), (23, 16), (29, 26), (0, 27), (30, 0)]
    r = convexrope.ropes(pts)
    assert r.visible[3] and r.ccw_source[3] == 0
    sh = r.ccw_shadow
    assert sh.edge[3] == 1
    assert sh.point[3] == pytest.approx([542 / 25, 466 / 25], rel=1e-14)
    assert sh.clearance[3] == pytest.approx(33 / (5 * math.sqrt(5)), rel=1e-14)
    assert not disagreements(pts, r)


def test_no_size_limit():
    # the C code caps n at 999; a 5000-gon with a deep pocket still works
    rng = random.Random(5)
    pts = G.random_star(rng, 1200, integer=False)
    pts = pts[:600] + [(0.0, 0.0)] + pts[600:]  # a notch to the centre
    r = convexrope.ropes(pts)
    assert r.n == 1201 and r.visible[600]  # seen down the notch
    o = oracle(pts)
    assert r.visible.tolist() == o["visible"]
    assert r.ccw_source.tolist() == o["ccw_source"]


# --------------------------------------------------------------------------
# oracle agreement on random polygons of every generator
# --------------------------------------------------------------------------

GENERATORS = {
    "star": lambda R: G.random_star(R, R.randint(3, 40)),
    "two_opt": lambda R: G.two_opt(R, R.randint(3, 30)),
    "space_partition": lambda R: G.space_partition(R, R.randint(3, 40)),
    "grid_walk": lambda R: G.grid_walk(R, R.randint(4, 50)),
    "degenerate": lambda R: G.degenerate(R, R.randint(4, 30)),
    "near_degenerate": lambda R: G.near_degenerate(R, R.randint(4, 20)),
    "paper": lambda R: G.paper_random(R),
}


@pytest.mark.parametrize("gen", sorted(GENERATORS))
def test_random_against_oracle(gen):
    bad = []
    for k in range(150):
        R = random.Random(f"{gen}-{k}")
        pts = GENERATORS[gen](R)
        r = convexrope.ropes(pts)
        d = disagreements(pts, r)
        if d:
            bad.append((k, d[:2]))
        check_ropes(r)
    assert bad == []


def test_leftmost_ties_do_not_matter():
    # three or more vertices on the minimum x: any start, same answers
    for k in range(60):
        R = random.Random(f"ties-{k}")
        pts = G.degenerate(R, R.randint(6, 24))
        xs = [p[0] for p in pts]
        assert xs.count(min(xs)) >= 3
        o = oracle(pts)
        for s in range(len(pts)):
            q = pts[s:] + pts[:s]
            r = convexrope.ropes(q)
            assert r.visible.tolist() == o["visible"][s:] + o["visible"][:s]


# --------------------------------------------------------------------------
# metamorphic symmetries
# --------------------------------------------------------------------------


def _canon(r):
    """Result fields as plain Python data, for equality tests."""
    return (
        r.hull.tolist(),
        r.hull_boundary.tolist(),
        r.visible.tolist(),
        r.ccw_source.tolist(),
        r.cw_source.tolist(),
        r.ccw_shadow.edge.tolist(),
        r.cw_shadow.edge.tolist(),
    )


def _sym_polys():
    for k in range(40):
        R = random.Random(f"sym-{k}")
        gen = sorted(GENERATORS)[k % len(GENERATORS)]
        yield GENERATORS[gen](R)


def _back(a, old):
    """Map vertex indices of a relabelled polygon back (-1 stays -1)."""
    a = np.asarray(a)
    return np.where(a < 0, -1, old[a % len(old)])


def test_rotating_start_vertex():
    for pts in _sym_polys():
        base = convexrope.ropes(pts)
        n = len(pts)
        s = n // 3 + 1
        q = pts[s:] + pts[:s]
        r = convexrope.ropes(q)
        old = (np.arange(n) + s) % n  # new index -> old index
        assert _back(r.ccw_source, old).tolist() == np.roll(base.ccw_source, -s).tolist()
        assert _back(r.cw_source, old).tolist() == np.roll(base.cw_source, -s).tolist()
        assert sorted(_back(r.hull, old).tolist()) == sorted(base.hull.tolist())
        np.testing.assert_allclose(
            r.ccw_shadow.clearance, np.roll(base.ccw_shadow.clearance, -s), rtol=1e-12
        )


def test_reversing_keeps_geometric_senses():
    for pts in _sym_polys():
        base = convexrope.ropes(pts)
        n = len(pts)
        r = convexrope.ropes(pts[::-1])
        old = n - 1 - np.arange(n)
        assert _back(r.ccw_source, old).tolist() == base.ccw_source[::-1].tolist()
        assert _back(r.cw_source, old).tolist() == base.cw_source[::-1].tolist()
        np.testing.assert_allclose(
            r.ccw_shadow.clearance, base.ccw_shadow.clearance[::-1], rtol=1e-12
        )


def test_mirror_swaps_senses():
    for pts in _sym_polys():
        base = convexrope.ropes(pts)
        r = convexrope.ropes([(-x, y) for x, y in pts])
        assert r.ccw_source.tolist() == base.cw_source.tolist()
        assert r.cw_source.tolist() == base.ccw_source.tolist()
        np.testing.assert_allclose(
            r.ccw_shadow.clearance, base.cw_shadow.clearance, rtol=1e-12
        )
        r2 = convexrope.ropes([(x, -y) for x, y in pts])
        assert r2.ccw_source.tolist() == base.cw_source.tolist()


@pytest.mark.parametrize("scale", [2.0**-40, 0.5, 8.0, 2.0**60])
def test_translate_and_power_of_two_scale(scale):
    for pts in _sym_polys():
        base = convexrope.ropes(pts)
        r = convexrope.ropes([(x * scale, y * scale) for x, y in pts])
        assert _canon(r) == _canon(base)
        np.testing.assert_allclose(
            r.ccw_shadow.clearance, base.ccw_shadow.clearance * scale, rtol=1e-12
        )
        if all(float(x).is_integer() and float(y).is_integer() for x, y in pts):
            t = convexrope.ropes([(x + 1024, y - 4096) for x, y in pts])
            assert _canon(t) == _canon(base)


# --------------------------------------------------------------------------
# hypothesis
# --------------------------------------------------------------------------


@st.composite
def simple_polygons(draw):
    kind = draw(st.sampled_from(sorted(GENERATORS)))
    seed = draw(st.integers(0, 2**32 - 1))
    R = random.Random(seed)
    pts = GENERATORS[kind](R)
    shift = draw(st.integers(0, len(pts) - 1))
    pts = pts[shift:] + pts[:shift]
    if draw(st.booleans()):
        pts = pts[::-1]
    return pts


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(simple_polygons())
def test_hypothesis_oracle(pts):
    r = convexrope.ropes(pts)
    assert disagreements(pts, r) == []


@settings(max_examples=60, deadline=None)
@given(
    st.lists(
        st.tuples(st.integers(-3, 3), st.integers(-3, 3)), min_size=3, max_size=12, unique=True
    )
)
def test_hypothesis_any_ring_is_answered_or_rejected(ring):
    """Arbitrary small integer rings: either a clear error, or a correct answer."""
    from naive import is_simple

    try:
        r = convexrope.ropes(ring)
    except convexrope.InvalidPolygonError as exc:
        assert not is_simple(ring)
        assert str(exc)
        return
    assert is_simple(ring)
    assert disagreements(ring, r) == []


# --------------------------------------------------------------------------
# exact predicates on hard floats
# --------------------------------------------------------------------------


def test_near_degenerate_floats_exact():
    # vertices 0.5 + i * 2**-53 style: nearly collinear rows
    e = 2.0**-53
    pts = [(0.5, 0.5), (0.75, 0.5 + e), (1.0, 0.5), (1.0, 1.0), (0.75, 0.5 + 3 * e), (0.5, 1.0)]
    r = convexrope.ropes(pts)
    assert disagreements(pts, r) == []


def test_huge_and_tiny_magnitudes():
    pts = [(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)]
    base = convexrope.ropes(pts)
    for s in (1e300, 1e-300, 2.0**-1070):
        r = convexrope.ropes([(x * s, y * s) for x, y in pts])
        assert _canon(r) == _canon(base)


def test_dynamic_range_too_wide_is_a_clear_error():
    with pytest.raises(convexrope.InvalidPolygonError, match="vertex 1 .*2\\*\\*400"):
        convexrope.ropes([(0, 0), (1e-200, 1.0), (1e200, 0), (0, 1e200)])


def test_fraction_exact_float_inputs():
    # floats whose exact values matter: check with the oracle (Fractions)
    pts = [(0.1, 0.1), (0.7, 0.1), (0.7, 0.3), (0.3, 0.3), (0.3 + 2**-50, 0.5), (0.1, 0.5)]
    assert oracle(pts)["n"] == 6
    r = convexrope.ropes(pts)
    assert disagreements(pts, r) == []
    assert Fraction(r.vertices[4][0]) == Fraction(0.3 + 2**-50)


# --------------------------------------------------------------------------
# the certificate checker itself can fail
# --------------------------------------------------------------------------


@pytest.mark.parametrize("budget", [8, -1])
def test_check_ropes_catches_corruption(budget, monkeypatch):
    """Corrupted sources, hull and visibility are refused, also with the
    certificate's shortest path trees answering from the start."""
    import dataclasses

    from convexrope.core import raycast
    from convexrope.testing import CertificateError

    monkeypatch.setattr(raycast, "BUDGET", budget)

    pts = G.FIXTURES["spiral"]
    r = convexrope.ropes(pts)
    check_ropes(r, full=True)
    vis = np.flatnonzero(r.visible & ~np.isin(np.arange(r.n), r.hull_boundary))
    j = int(vis[0]) if vis.size else int(np.flatnonzero(r.visible)[1])
    bad_src = r._sources.copy()  # the stored sources: (ccw, cw) rows
    bad_src[0, j] = (j + 2) % r.n
    with pytest.raises(CertificateError):
        check_ropes(dataclasses.replace(r, _sources=bad_src), full=True)
    bad_hull = np.append(r.hull, r.hidden[:1]) if r.hidden.size else r.hull[:-1]
    with pytest.raises(CertificateError):
        check_ropes(dataclasses.replace(r, hull=bad_hull))
    bad_vis = r.visible.copy()
    bad_vis[r.hidden[0]] = True
    with pytest.raises(CertificateError):
        check_ropes(dataclasses.replace(r, visible=bad_vis))
