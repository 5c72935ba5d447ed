"""Regression (hardening 2): grasps at any scale float64 holds.

The planner works in the engine's power-of-two scaled coordinates and scales
lengths back exactly, so scaling a part (and its gripper) by 2**k scales
every width, point and depth by exactly 2**k and leaves every decision and
score unchanged, from subnormal input to 2**1000."""

from __future__ import annotations

import json
import warnings

import numpy as np
import pytest
from click.testing import CliRunner

import convexrope
from convexrope.cli import main
from convexrope.examples import BRACKET, HOOK, YOKE
from convexrope.grasp import Gripper
from convexrope.io import documents

PARTS = {"yoke": YOKE, "hook": HOOK, "bracket": BRACKET}
GRIPPERS = [Gripper(), Gripper(min_opening=5, max_opening=60, finger_length=30)]


def _scaled(g: Gripper, s: float) -> Gripper:
    return Gripper(min_opening=g.min_opening * s, max_opening=g.max_opening * s,
                   finger_length=g.finger_length * s, mu=g.mu)


@pytest.mark.parametrize("k", [-1014, -400, -200, -1, 1, 200, 400, 512, 1000])
@pytest.mark.parametrize("part", sorted(PARTS))
def test_grasps_scale_exactly(part, k):
    s = 2.0**k
    P = PARTS[part]
    for grip in GRIPPERS:
        ref = convexrope.grasps(P, grip)
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # no overflow or underflow on the way
            got = convexrope.grasps(P * s, _scaled(grip, s))
            documents.dumps(documents.grasp_records(got))
        assert len(got) == len(ref) > 0
        for a, b in zip(got, ref, strict=True):
            assert (a.kind, a.score, a.force_closure) == (b.kind, b.score, b.force_closure)
            assert a.width == b.width * s and a.center == tuple(c * s for c in b.center)
            assert a.depth == tuple(d * s for d in b.depth)
            assert [c.vertices for c in a.contacts] == [c.vertices for c in b.contacts]


@pytest.mark.parametrize("size", [4e154, 1e300, 1e-200, 5e-324 * 2**40])
def test_the_issues_rectangles(size, tmp_path):
    rect = [(0, 0), (size, 0), (size, size / 2), (0, size / 2)]
    gs = convexrope.grasps(rect)
    assert len(gs) == 4 and {g.width for g in gs} == {size / 2, size}
    path = tmp_path / "rect.xy"
    path.write_text("".join(f"{x!r} {y!r}\n" for x, y in rect))
    res = CliRunner().invoke(main, ["grasps", str(path), "--json"])
    assert res.exit_code == 0, res.output
    assert res.stderr == "" or "Warning" not in res.stderr
    widths = [g["width"] for g in json.loads(res.stdout)["results"][0]["grasps"]]
    assert np.isclose(max(widths), size)
