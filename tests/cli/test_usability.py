"""Regressions (hardening 8): piped standard input without '-', tables that
never truncate numbers, and a line on stderr while the kernels first compile."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
from paths import EXAMPLES, ROOT

from convexrope.cli._output import Table


def _run(args, stdin=None, env=None, timeout=300):
    return subprocess.run([sys.executable, "-m", "convexrope", *args], input=stdin,
                          capture_output=True, cwd=ROOT, timeout=timeout,
                          env={**os.environ, **(env or {})})


def test_piped_stdin_is_read_without_dash():
    data = (EXAMPLES / "yoke.xy").read_bytes()
    piped = _run(["ropes", "--json"], stdin=data)
    named = _run(["ropes", "-", "--json"], stdin=data)
    assert piped.returncode == 0, piped.stderr
    assert piped.stdout == named.stdout
    assert b"reading standard input" in piped.stderr
    assert _run(["ropes"], stdin=data).stdout == _run(["ropes", "-"], stdin=data).stdout


def test_empty_stdin_still_means_the_builtin_example():
    empty = _run(["ropes"], stdin=b"")
    example = _run(["ropes", "--example", "bracket"])
    assert empty.returncode == 0 and empty.stdout == example.stdout


def test_rich_table_never_truncates_numbers():
    rich = pytest.importorskip("rich.console")
    t = Table(["vertex", "x", "y", "ccw source", "cw source", "arc start", "arc width",
               "clearance ccw", "clearance cw"])
    t.add(0, "-111.8", "12345.678", 3, 4, "-179.99", "359.98", "123456.7", "inf")
    narrow = rich.Console(width=60, force_terminal=True, record=True)
    assert t.rich(narrow) is False and narrow.export_text() == ""  # falls back to text
    wide = rich.Console(width=200, force_terminal=True, record=True)
    assert t.rich(wide) is True
    out = wide.export_text()
    assert "-111.8" in out and "12345.678" in out and "…" not in out
    assert "-111.8" in t.text()


def test_first_compile_says_so_once(tmp_path):
    """A small part on an empty numba cache runs interpreted: nothing is
    compiled and nothing said.  Work that compiles says so once, in one line;
    a warm cache and --quiet say nothing; all give the same output."""
    env = {"NUMBA_CACHE_DIR": str(tmp_path / "numba"), "CONVEXROPE_JIT": "auto"}
    small = _run(["ropes", "--example", "spiral"], env=env)
    assert small.returncode == 0, small.stderr
    assert b"compiling" not in small.stderr
    env["CONVEXROPE_JIT"] = "compiled"
    cold = _run(["ropes", "--example", "spiral"], env=env)
    assert cold.returncode == 0, cold.stderr
    assert cold.stderr.count(b"compiling the numba kernels") == 1
    assert len(cold.stderr.strip().splitlines()) == 1
    warm = _run(["ropes", "--example", "spiral"], env=env)
    assert warm.returncode == 0 and b"compiling" not in warm.stderr
    assert warm.stdout == cold.stdout == small.stdout


def test_quiet_silences_the_compile_notice(monkeypatch):
    from click.testing import CliRunner

    from convexrope import config
    from convexrope.cli import main

    for args, routed in ((["-q", "ropes"], False), (["ropes"], True)):
        monkeypatch.setattr(config, "_POLICY", config._Policy())
        assert CliRunner().invoke(main, args).exit_code == 0
        assert (config._POLICY.notice is not None) == routed


@pytest.mark.parametrize("k", [-400, -60, 0, 60, 400])
def test_tables_stay_narrow_at_any_scale(k, monkeypatch):
    """A part measured in 2^400 (or 2^-400) units prints a table as narrow
    as at unit scale: huge and tiny clearances go to exponent form, and the
    streamed text equals the table built whole."""
    import numpy as np

    import convexrope
    from convexrope.cli import ropes as ropes_cli

    P = np.array(convexrope.examples.BRACKET, dtype=float) * 2.0**k
    r = convexrope.ropes(P)
    for chunk in (ropes_cli.CHUNK_ROWS, 3):
        monkeypatch.setattr(ropes_cli, "CHUNK_ROWS", chunk)
        streamed = "".join(ropes_cli._text_pieces(r))
        whole = ("\n".join(ropes_cli.ropes_summary(r)) + "\n\n"
                 + ropes_cli.ropes_vertex_table(r).text() + "\n")
        assert streamed == whole
    widest = max(len(line) for line in streamed.splitlines())
    assert widest <= 130, widest
