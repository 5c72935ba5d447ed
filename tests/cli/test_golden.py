"""The command line's documents on ``examples/`` stay byte-identical.

``tests/data/golden/commands.txt`` lists the commands; their outputs were
written by ``make_golden.py``.  Any change of an output is a behaviour change
and must be deliberate (regenerate the files in the same commit).
"""

from __future__ import annotations

import sys

import pytest
from click.testing import CliRunner
from paths import DATA, ROOT

from convexrope.cli import main

GOLDEN = DATA / "golden"
sys.path.insert(0, str(GOLDEN))
from make_golden import commands  # noqa: E402


@pytest.mark.parametrize(("name", "args"), commands(), ids=[c[0] for c in commands()])
def test_output_is_unchanged(name, args, monkeypatch):
    monkeypatch.chdir(ROOT)
    result = CliRunner().invoke(main, ["-q", *args], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    expected = (GOLDEN / f"{name}.out").read_bytes()
    assert result.stdout_bytes == expected, f"{name}: output changed"
