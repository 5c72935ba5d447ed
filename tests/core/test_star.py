"""The O(n) certificate of simplicity for star-shaped rings
(:mod:`convexrope.core.star`).  Every random ring of ``test_simple.py`` is
also checked against it there: it never certifies a ring the brute force
finds not simple."""

from __future__ import annotations

import random

import numpy as np
import polygons as G
import pytest
from test_simple import certified, run, star_polygon

from convexrope.core.star import star_certificate


@pytest.mark.parametrize("n", [4, 10, 1000, 100_000])
def test_star_certificate_on_stars(n):
    """Random stars, also with sorted uniform angles, whose kernel is tiny
    (about 1e-10 of the radius at 1e6 vertices): certified counterclockwise,
    never clockwise."""
    rng = np.random.default_rng(n)
    t = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.5, 1.0, n)
    for x, y in ((r * np.cos(t), r * np.sin(t)), tuple(star_polygon(rng, n).T)):
        x = np.ascontiguousarray(x)
        y = np.ascontiguousarray(y)
        assert star_certificate(x, y)
        assert not star_certificate(x[::-1].copy(), y[::-1].copy())


def test_star_certificate_on_densified_coastlines():
    """Densified edges repeat each line many times: the certificate holds
    (the linear program allows for rounding, else it re-solves at copies
    of a line: 13 and 33n evaluations on a 1M-vertex coastline, over its
    budget)."""
    for base, dens in ((1 << 12, 6), (1 << 14, 2)):
        pts = np.asarray(G.radial_coastline(random.Random(base), base, dens))
        x = np.ascontiguousarray(pts[:, 0])
        y = np.ascontiguousarray(pts[:, 1])
        assert star_certificate(x, y)


@pytest.mark.parametrize("turns", [2, 3])
def test_star_certificate_refuses_a_ring_that_winds_twice(turns):
    """Every vertex is strictly counterclockwise of the last around the
    origin, but the ring goes round twice and crosses itself: only the
    winding count tells."""
    n = 60
    k = np.arange(n)
    t = 2 * np.pi * turns * (k + 0.5) / n
    r = 1.0 + 0.3 * (k % 2) + 0.01 * k / n
    x = np.ascontiguousarray(r * np.cos(t))
    y = np.ascontiguousarray(r * np.sin(t))
    assert run(np.c_[x, y]) != (-1, -1)
    assert not star_certificate(x, y)


def test_star_certificate_is_refused_without_a_kernel():
    """A simple ring that is not star-shaped (a spiral-like hook) and a
    comb: the certificate refuses, the sweep decides."""
    comb = [(0, 0), (9, 0), (9, 1)]
    for t in range(4, 0, -1):
        comb += [(2 * t, 5), (2 * t - 1, 5), (2 * t - 1, 1)]
    comb += [(0, 1)]
    assert run(comb) == (-1, -1)
    assert not certified(comb)


@pytest.mark.parametrize("n", [500, 100_000])
def test_star_certificate_on_smooth_parts(n):
    """Regular polygons and a gear: convex or star-shaped with a fat kernel,
    but the linear program meets their edges in angular runs (blocks of 32
    edges taken in their order spent 13n evaluations per program on
    circles and ran out of budget)."""
    t = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
    gear = 1.0 + 0.1 * np.sign(np.sin(40.0 * t))
    for r in (np.ones(n), gear):
        x = np.ascontiguousarray(r * np.cos(t))
        y = np.ascontiguousarray(r * np.sin(t))
        assert star_certificate(x, y)

