"""The exact point-in-ring test against shapely and on near-degenerate cases."""

import random
from fractions import Fraction

import numpy as np
import polygons as G
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from convexrope.core.rings import point_in_ring


def test_square_inside_outside_boundary():
    sq = [(0, 0), (2, 0), (2, 2), (0, 2)]
    assert point_in_ring((1, 1), sq)
    assert not point_in_ring((3, 1), sq)
    assert not point_in_ring((-1, 1), sq)
    assert not point_in_ring((1, 2), sq)  # on the boundary: outside
    assert point_in_ring((1, 1), sq[::-1])  # orientation does not matter


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_agrees_with_shapely_off_the_boundary(seed):
    R = random.Random(seed)
    ring = np.array(G.paper_random(R), dtype=float)
    poly = shapely.Polygon(ring)
    lo, hi = ring.min(axis=0), ring.max(axis=0)
    for _ in range(40):
        p = (R.uniform(lo[0] - 1, hi[0] + 1), R.uniform(lo[1] - 1, hi[1] + 1))
        if poly.boundary.distance(shapely.Point(p)) < 1e-9:
            continue
        assert point_in_ring(p, ring) == poly.contains(shapely.Point(p))


def _exact_inside(p, ring):
    """Even-odd rule in rational arithmetic (the oracle)."""
    px, py = map(Fraction, p)
    inside = False
    n = len(ring)
    for k in range(n):
        (x0, y0), (x1, y1) = map(Fraction, ring[k]), map(Fraction, ring[(k + 1) % n])
        if (y0 > py) != (y1 > py):
            xc = x0 + (py - y0) * (x1 - x0) / (y1 - y0)
            if xc > px:
                inside = not inside
            elif xc == px:
                return False  # on the boundary
    return inside


def test_exact_next_to_an_edge():
    """Points a few ulps either side of a slanted edge: the answer is the
    rational one, where a float interpolation of the crossing can round."""
    R = random.Random(7)
    for _ in range(300):
        x1, y1 = R.uniform(0.1, 1.0), R.uniform(1.0, 3.0)
        ring = [(0.0, 0.0), (x1, y1), (-1.0, y1), (-1.0, 0.0)]
        t = R.uniform(0.1, 0.9)
        x, y = x1 * t, y1 * t
        for _ in range(R.randint(0, 3)):
            x = float(np.nextafter(x, R.choice((-1.0, 2.0))))
        assert point_in_ring((x, y), ring) == _exact_inside((x, y), ring)
