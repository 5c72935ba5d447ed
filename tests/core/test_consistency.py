"""Regression (hardening 3): ``validate=False`` never answers on a ring that
cannot be simple; on simple rings it gives exactly what ``validate=True``
gives."""

from __future__ import annotations

import random

import numpy as np
import polygons as G
import pytest

import convexrope

BOW_TIE = [(0, 0), (2, 2), (2, 0), (0, 2)]
DOUBLE = [(np.cos(t), np.sin(t)) for t in np.linspace(0, 4 * np.pi, 11)[:-1]]  # winds twice
SPIKE = [(0, 0), (4, 0), (4, 4), (2, 4), (2, 6), (2, 2), (0, 4)]  # 4-5-6 folds back
OUTSIDE = [(0, 0), (4, 0), (4, 4), (0, 4), (2, -1), (1, 2)]  # crosses out past the hull


@pytest.mark.parametrize(("ring", "why"), [
    (BOW_TIE, "turns 0 times"),
    (DOUBLE, "turns 2 times"),
    (SPIKE, "folds straight back on itself at vertex 4"),
    (OUTSIDE, "cannot be simple"),
])
def test_validate_false_refuses_rings_that_cannot_be_simple(ring, why):
    with pytest.raises(convexrope.InvalidPolygonError, match="cannot be simple") as info:
        convexrope.ropes(ring, validate=False)
    assert why in str(info.value)
    with pytest.raises(convexrope.InvalidPolygonError):
        convexrope.grasps(ring)


def _star(n, rng):
    t = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.5, 1.0, n)
    return np.stack([r * np.cos(t), r * np.sin(t)], axis=1)


def test_random_crossing_rings_are_refused():
    """Uniform random rings, and random stars with two neighbours swapped
    (one local crossing each): all refused without the sweep."""
    rng = np.random.default_rng(20261214)
    tried = 0
    for k in range(120):
        n = int(rng.integers(5, 2000))
        P = rng.uniform(-1, 1, (n, 2)) if k % 2 else _star(n, rng)
        if k % 2 == 0:
            i = int(rng.integers(0, n - 1))
            P[[i, i + 1]] = P[[i + 1, i]]
        try:
            convexrope.ropes(P, validate=True)
            continue  # the swap happened to keep the ring simple
        except convexrope.InvalidPolygonError:
            tried += 1
        with pytest.raises(convexrope.InvalidPolygonError, match="cannot be simple"):
            convexrope.ropes(P, validate=False)
    assert tried > 60


@pytest.mark.parametrize("gen", ["paper", "degenerate", "near", "grid", "star", "twoopt"])
def test_simple_rings_pass_and_agree(gen):
    R = random.Random(f"consistency-{gen}")
    make = {
        "paper": G.paper_random,
        "degenerate": lambda R: G.degenerate(R, R.randint(4, 22)),
        "near": lambda R: G.near_degenerate(R, R.randint(4, 18)),
        "grid": lambda R: G.grid_walk(R, R.randint(4, 40)),
        "star": lambda R: G.random_star(R, R.randint(3, 200)),
        "twoopt": lambda R: G.two_opt(R, R.randint(4, 40)),
    }[gen]
    for _ in range(40):
        P = make(R)
        a, b = convexrope.ropes(P), convexrope.ropes(P, validate=False)
        assert a.hull.tolist() == b.hull.tolist()
        assert a.ccw_source.tolist() == b.ccw_source.tolist()
        assert a.cw_source.tolist() == b.cw_source.tolist()


def test_a_crossing_inside_one_pocket_is_left_to_the_sweep():
    """The documented limit of the certificate (docs/algorithm.md): a star
    with one vertex pulled across a neighbouring spike still turns once and
    looks simple at every vertex, so ``validate=False`` may answer; the
    default sweep names the edges that meet."""
    rng = np.random.default_rng(5)
    for _ in range(400):
        n = int(rng.integers(8, 60))
        P = _star(n, rng)
        i = int(rng.integers(n))
        P[i] = rng.uniform(-1, 1, 2)
        try:
            convexrope.ropes(P)
        except convexrope.InvalidPolygonError as exc:
            try:
                convexrope.ropes(P, validate=False)
            except convexrope.InvalidPolygonError:
                continue
            assert "is not simple: edge" in str(exc), str(exc)
            return
    pytest.fail("no ring of this kind passed the certificate")
