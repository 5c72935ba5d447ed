"""The exact predicates against exact rational arithmetic, shared ends
included (the shortcuts for coincident points must give the exact sign)."""

from __future__ import annotations

from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

from convexrope.core.predicates import orient_xy
from convexrope.core.shooting import in_open_arc

# Magnitudes the engine hands the predicates: it scales every part and
# refuses coordinates more than 2**400 times smaller than the largest
# (config.MIN_RELATIVE_MAGNITUDE), so that no product underflows.
_COORD = st.one_of(st.integers(-3, 3).map(float),
                   st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False).filter(
                       lambda v: v == 0 or abs(v) > 2.0**-300))
_POINT = st.tuples(_COORD, _COORD)


def _sign(v) -> int:
    return (v > 0) - (v < 0)


def _cross(o, a, b, c) -> int:
    """Exact sign of cross(a - o, c - b)."""
    f = [tuple(map(Fraction, p)) for p in (o, a, b, c)]
    (ox, oy), (ax, ay), (bx, by), (cx, cy) = f
    return _sign((ax - ox) * (cy - by) - (ay - oy) * (cx - bx))


@settings(max_examples=400, deadline=None)
@given(_POINT, _POINT, _POINT, st.integers(0, 3))
def test_orient_is_exact_with_shared_points(a, b, c, same):
    if same == 1:
        c = a
    elif same == 2:
        c = b
    want = _cross(a, b, a, c)
    assert orient_xy(*a, *b, *c) == want


def _in_open_arc(j, a, s, b) -> bool:
    """The definition: direction j - s strictly inside the open arc from
    a - j counterclockwise to b - j (exact, with rationals)."""
    ab = _cross(j, a, j, b)
    ad = _cross(j, a, s, j)
    if ab > 0:
        return ad > 0 and _cross(s, j, j, b) > 0
    if ab < 0:
        return not (_cross(j, b, s, j) >= 0 and ad <= 0)
    return ad > 0


@settings(max_examples=400, deadline=None)
@given(_POINT, _POINT, _POINT, _POINT, st.booleans())
def test_in_open_arc_is_exact_when_the_rope_arrives_along_an_edge(j, a, s, b, along):
    if along:
        s = a
    assert in_open_arc(*j, *a, *s, *b) == _in_open_arc(j, a, s, b)
