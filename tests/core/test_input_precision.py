"""Regression (hardening 4): integer coordinates that float64 cannot hold
exactly are refused with a clear error naming the vertex, never rounded."""

from __future__ import annotations

import numpy as np
import pytest

import convexrope
from convexrope import io

#: Vertex 2 is one unit right of the line x = 2**53: a hull corner that
#: rounding to float64 would put on that line.
PART = [(0, 0), (2**53, 0), (2**53 + 1, 2**52), (2**53, 2**53), (0, 2**53)]


@pytest.mark.parametrize("as_", ["list", "int64", "uint64", "object"])
def test_integers_beyond_2_53_are_refused_not_rounded(as_):
    v = {"list": PART, "int64": np.array(PART, dtype=np.int64),
         "uint64": np.array(PART, dtype=np.uint64),
         "object": np.array(PART, dtype=object)}[as_]
    with pytest.raises(convexrope.InvalidPolygonError, match=r"vertex 2 .*9007199254740993"):
        convexrope.ropes(v)


def test_integers_that_float64_holds_are_accepted():
    exact = [(0, 0), (2**60, 0), (2**60, 2**60), (0, 2**60)]  # powers of two are exact
    assert convexrope.ropes(exact).hull.tolist() == [0, 1, 2, 3]
    assert convexrope.ropes(np.array(exact, dtype=np.int64)).hull.tolist() == [0, 1, 2, 3]
    small = np.array([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)], dtype=np.int32)
    assert convexrope.ropes(small).hull.tolist() == [0, 1, 2, 4]


def test_overflowing_integer_gives_clear_error():
    with pytest.raises(convexrope.InvalidPolygonError, match=r"vertex 1 .*401 digits.*too large"):
        convexrope.ropes([(0, 0), (10**400, 0), (0, 1)])


def test_callers_buffer_is_not_frozen():
    a = np.array([(0.0, 0.0), (4.0, 0.0), (4.0, 4.0)])
    convexrope.ropes(memoryview(a))
    convexrope.ropes(a)
    assert a.flags.writeable


TEXT = {
    "xy": "0 0\n9007199254740992 0\n9007199254740993 4503599627370496\n"
          "9007199254740992 9007199254740992\n0 9007199254740992\n",
    "csv": "x,y\n0,0\n9007199254740992,0\n9007199254740993,4503599627370496\n"
           "9007199254740992,9007199254740992\n0,9007199254740992\n",
    "wkt": "POLYGON ((0 0, 9007199254740992 0, 9007199254740993 4503599627370496, "
           "9007199254740992 9007199254740992, 0 9007199254740992, 0 0))",
    "geojson": '{"type": "Polygon", "coordinates": [[[0, 0], [9007199254740992, 0], '
               '[9007199254740993, 4503599627370496], [9007199254740992, 9007199254740992], '
               '[0, 9007199254740992], [0, 0]]]}',
}


@pytest.mark.parametrize("fmt", sorted(TEXT))
def test_text_files_with_inexact_integers_name_the_place(fmt):
    with pytest.raises(io.ParseError, match=r"9007199254740993 has no exact float64") as info:
        res = io.parse(TEXT[fmt].encode(), fmt, name="part." + fmt)
        for rec in res:  # per-polygon readers report the fault in the record
            if rec.error is not None:
                raise rec.error
    err = info.value
    assert err.source == "part." + fmt
    if fmt in ("xy", "csv"):
        assert err.line == {"xy": 3, "csv": 4}[fmt]  # the csv has a header line


def test_text_integer_too_large_for_float64():
    with pytest.raises(io.ParseError, match=r"too large for a float64"):
        io.parse(("0 0\n1" + "0" * 400 + " 0\n0 1\n").encode(), "xy", name="big.xy")
