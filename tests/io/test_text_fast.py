"""The bulk reader of the paper's format gives exactly what the line-by-line
reader gives, or leaves the file to it."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from convexrope.io.formats import text as T

TOKENS = st.sampled_from(["0", "-4", "4.5", "1e3", "-0", "nan", "inf", "1_0", "x",
                          "9007199254740993", "9007199254740992", "1e400", "0x10", ",", ";", " ",
                          "\t", "\n", "\r\n", "#c", "\u00a0", "\x0c", "2.2250738585072014e-308"])


@settings(max_examples=400, deadline=None)
@given(st.lists(TOKENS, max_size=40))
def test_bulk_and_line_by_line_readers_agree(parts):
    text = "".join(parts)
    fast = T._parse_xy_fast(text)
    try:
        slow = T._parse_xy_lines(text, "t.xy")
    except T.ParseError:
        assert fast is None
        return
    if fast is not None:
        assert fast.tobytes() == slow.tobytes()


def test_bulk_reader_takes_the_common_file():
    rng = np.random.default_rng(1)
    P = rng.uniform(-1e6, 1e6, (1000, 2))
    text = "\n".join(f"{x!r}, {y!r}" for x, y in P.tolist()) + "\n"
    fast = T._parse_xy_fast(text)
    assert fast is not None and np.array_equal(fast, P)


@pytest.mark.parametrize(("text", "where"), [
    ("0 0\n4 0\n4 x\n", "line 3, column 3"),
    ("0 0\n4 0 1\n4 4\n", "line 2, column 5"),
    ("0 0\n9007199254740993 0\n4 4\n", "line 2, column 1"),
])
def test_faults_are_still_named_by_line_and_column(text, where):
    with pytest.raises(T.ParseError, match=where):
        T.parse_xy(text, "t.xy")
