"""Bad input gets a clear error naming what is wrong and where."""

import numpy as np
import pytest
import shapely

import convexrope
import convexrope.io
from convexrope import InvalidPolygonError


@pytest.mark.parametrize(
    "pts, match",
    [
        ([(0, 0), (1, 0)], "at least 3"),
        ([], "at least 3"),
        ([(0, 0), (1, 0), (1, 0), (0, 1)], "vertices 1 and 2 are the same point"),
        ([(0, 0), (1, 0), (float("nan"), 1)], "vertex 2 has a non-finite"),
        ([(0, 0), (1, 0), (float("inf"), 1)], "vertex 2 has a non-finite"),
        ([(0, 0), (1, 0), (2, 0)], "collinear"),
        ([(0, 0), (2, 2), (2, 0), (0, 2)], "not simple: edge 0 .* and edge 2"),
        ([(0, 0), (4, 0), (4, 4), (2, 0), (0, 4)], "not simple"),
        ([(0, 0), (4, 0), (4, 4), (0, 4), (0, 2), (0, 6)], "not simple"),
        ([(0, 0), (1,)], "shape|sequence|inhomogeneous"),
        ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "shape \\(n, 2\\)"),
        ("abc", "must"),
    ],
)
def test_errors_name_the_fault(pts, match):
    with pytest.raises(InvalidPolygonError, match=match):
        convexrope.ropes(pts)


def test_error_is_a_value_error():
    assert issubclass(InvalidPolygonError, ValueError)


def test_validate_false_skips_only_simplicity():
    bow = [(0, 0), (2, 2), (2, 0), (0, 2)]
    with pytest.raises(InvalidPolygonError):
        convexrope.ropes(bow)
    # without the sweep the result is still certified (tests/core/test_consistency.py)
    with pytest.raises(InvalidPolygonError, match="cannot be simple"):
        convexrope.ropes(bow, validate=False)
    with pytest.raises(InvalidPolygonError, match="same point"):
        convexrope.ropes([(0, 0), (1, 0), (1, 0), (0, 1)], validate=False)


def test_closed_ring_and_orientations():
    sq = [(0, 0), (4, 0), (4, 4), (0, 4)]
    a = convexrope.ropes(sq)
    b = convexrope.ropes(sq + [sq[0]])
    assert b.n == 4 and a.ccw_source.tolist() == b.ccw_source.tolist()
    c = convexrope.ropes(sq[::-1])
    assert a.input_ccw and not c.input_ccw


def test_shapely_inputs():
    poly = shapely.Polygon(
        [(0, 0), (10, 0), (10, 10), (0, 10)], holes=[[(2, 2), (4, 2), (4, 4), (2, 4)]]
    )
    r = convexrope.ropes(poly)
    assert r.n == 4 and r.holes_ignored == 1 and r.visible.all()
    r2 = convexrope.ropes(poly.exterior)
    assert r2.ccw_source.tolist() == r.ccw_source.tolist()
    with pytest.raises(InvalidPolygonError, match="MultiPolygon"):
        convexrope.ropes(shapely.MultiPolygon([poly]))
    with pytest.raises(InvalidPolygonError, match="empty"):
        convexrope.ropes(shapely.Polygon())


def test_integer_and_sequence_inputs():
    pts = np.array([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)], dtype=np.int32)
    r = convexrope.ropes(pts)
    assert r.vertices.dtype == np.float64 and r.visible.all()
    assert convexrope.ropes([list(p) for p in pts.tolist()]).n == 5


def test_result_is_read_only():
    r = convexrope.ropes([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)])
    with pytest.raises(ValueError):
        r.ccw_source[0] = 3
    with pytest.raises(AttributeError):
        r.n = 7


def test_rope_cardioid_and_tree():
    r = convexrope.ropes([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)])
    assert r.rope(3, "ccw") == [0, 1, 2, 3]
    assert r.rope(3, "cw") == [0, 4, 3]
    assert r.cardioid_hull(3) == [0, 1, 2, 3, 4]
    assert r.cardioid_hull(2) == r.hull_boundary.tolist()
    t = r.tree("ccw")
    assert t.shape == (5, 2) and {tuple(e) for e in t.tolist()} >= {(3, 2), (0, 4)}
    with pytest.raises(ValueError, match="sense"):
        r.rope(3, "up")
    with pytest.raises(IndexError):
        r.rope(9)
    d = convexrope.io.to_document(r)["results"][0]["ropes"]
    assert d["ccw_shadow"]["clearance"][0] == "inf"


def test_untrusted_garbage_with_validate_false_never_crashes():
    """validate=False on non-simple rings: an answer or a clear error, never a
    crash, a hang or another exception type."""
    import random

    R = random.Random(3)
    for _ in range(3000):
        n = R.randint(3, 15)
        pts = [(R.randint(0, 5), R.randint(0, 5)) for _ in range(n)]
        try:
            convexrope.ropes(pts, validate=False)
        except InvalidPolygonError as exc:
            assert str(exc)
