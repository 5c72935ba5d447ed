"""Compile only what a call needs (:func:`convexrope.config.kernel`).

The interpreted twin of every kernel must give bit for bit what the compiled
kernel gives (same function, same IEEE doubles): checked on the generators of
the tests for ropes (both engines, with and without the simplicity sweep), the
certificate, and grasps (exact, under a tolerance, and ``top``-pruned).  The
policy itself: small work is interpreted while that is cheaper than
compiling, large work compiles with one notice, and a command-line run on a
cold numba cache answers without compiling anything.
"""

from __future__ import annotations

import dataclasses
import json
import os
import random
import subprocess
import sys
from pathlib import Path

import numpy as np
import polygons as G
import pytest
from results import ropes_differences

import convexrope
from convexrope import config
from convexrope.examples import EXAMPLES
from convexrope.io import to_json
from convexrope.testing import check_ropes

GENERATORS = G.generators(0.65)

FIXED = {
    **{f"fixture_{k}": v for k, v in G.FIXTURES.items()},
    "comb_5_9": G.comb(5, 9),
    "rect_comb_7": G.rect_comb(7),
    "gear": G.gear(),
}


def _ropes_equal(a, b) -> list[str]:
    return ropes_differences(a, b) + (["stats"] if a.stats != b.stats else [])


def _both(fn):
    with config.jit_mode("compiled"):
        a = fn()
    with config.jit_mode("interpreted"):
        b = fn()
    return a, b


def _cases():
    for gen in sorted(GENERATORS):
        for k in range(6):
            R = random.Random(f"jit-{gen}-{k}")
            yield f"{gen}-{k}", G.reorient(R, GENERATORS[gen](R))
    yield from FIXED.items()


CASES = dict(_cases())


@pytest.mark.parametrize("name", sorted(CASES))
def test_twins_give_the_same_ropes(name):
    P = CASES[name]
    for kw in ({}, {"engine": "paper"}, {"validate": False}):
        a, b = _both(lambda kw=kw: convexrope.ropes(P, **kw))
        assert _ropes_equal(a, b) == [], kw


@pytest.mark.parametrize("name", sorted(CASES)[::3])
def test_twins_give_the_same_grasps(name):
    P = CASES[name]
    span = float(np.ptp(np.asarray(P, float), axis=0).max())
    for kw in ({}, {"top": 3}, {"tol": span / 500}):
        a, b = _both(lambda kw=kw: convexrope.grasps(P, **kw))
        assert to_json(a) == to_json(b), kw


@pytest.mark.parametrize("name", sorted(CASES)[::4])
def test_twins_give_the_same_certificate(name):
    r = convexrope.ropes(CASES[name])
    with config.jit_mode("interpreted"):
        check_ropes(r, full=True)
    bad = r.visible.copy()
    bad[r.hull[0]] = False  # a hull vertex reported hidden: both must refuse it
    forged = dataclasses.replace(r, visible=bad)
    msgs = []
    for mode in ("compiled", "interpreted"):
        with config.jit_mode(mode), pytest.raises(convexrope.errors.CertificateError) as e:
            check_ropes(forged, full=True)
        msgs.append(str(e.value))
    assert msgs[0] == msgs[1]


# -- the policy ------------------------------------------------------------
@pytest.fixture
def fresh(monkeypatch):
    """A process state that has interpreted nothing, with a notice recorder
    and a kernel nothing has compiled (no cache: the cold case)."""
    from numba import njit

    from convexrope.core.rings import _crossings_right

    pol = config._Policy()
    pol.mode = "auto"
    notes = []
    pol.notice = notes.append
    monkeypatch.setattr(config, "_POLICY", pol)
    return pol, notes, njit(_crossings_right.py_func)


def test_small_work_runs_interpreted(fresh):
    pol, notes, disp = fresh
    run = config.kernel(disp, 10)
    assert run is not disp
    square = np.array([0.0, 2, 2, 0]), np.array([0.0, 0, 2, 2])
    assert run(1.0, 1.0, *square) % 2 == 1
    assert run(3.0, 1.0, *square) % 2 == 0
    assert disp.overloads == {} and pol.spent > 0 and notes == []


def test_large_work_compiles_with_one_notice(fresh):
    pol, notes, disp = fresh
    big = int(config.INTERPRET_BUDGET_COLD / config.INTERPRETED_SECONDS_PER_WORK) + 1
    assert config.kernel(disp, big) is disp
    assert config.kernel(disp, big) is disp
    assert len(notes) == 1 and "compiling" in notes[0]


def test_the_budget_is_spent_then_compiled(fresh):
    pol, notes, disp = fresh
    assert config.kernel(disp, 1) is not disp
    pol.spent = config.INTERPRET_BUDGET_COLD  # as if it had interpreted that long
    assert config.kernel(disp, 1) is disp
    assert len(notes) == 1


def test_a_compiled_kernel_stays_compiled(fresh):
    pol, notes, disp = fresh
    disp(1.0, 1.0, np.zeros(3), np.zeros(3))  # compiled in this process
    assert config.kernel(disp, 1) is disp and notes == []


def test_modes_are_checked(monkeypatch):
    with pytest.raises(ValueError, match="JIT mode"):
        config.set_jit_mode("fast")
    pol = config._Policy()
    monkeypatch.setattr(config, "_POLICY", pol)
    monkeypatch.setenv(config.JIT_ENV, "sometimes")
    with pytest.raises(convexrope.errors.ConfigurationError, match="CONVEXROPE_JIT"):
        convexrope.ropes([(0, 0), (1, 0), (0, 1)])


def _run(args, cache, **env):
    e = {k: v for k, v in os.environ.items() if k != config.JIT_ENV}
    e.update(NUMBA_CACHE_DIR=str(cache), **env)
    return subprocess.run([sys.executable, "-m", "convexrope", *args], env=e,
                          capture_output=True, text=True, timeout=600)


def _cached_files(cache: Path) -> list:
    return [p for p in cache.rglob("*") if p.suffix in (".nbi", ".nbc")]


@pytest.mark.xdist_group("subprocess")
def test_a_cold_command_compiles_nothing(tmp_path):
    out = _run(["ropes", "--json"], tmp_path)
    assert out.returncode == 0, out.stderr
    assert _cached_files(tmp_path) == []
    assert "compiling" not in out.stderr
    with config.jit_mode("compiled"):
        want = convexrope.ropes(EXAMPLES["bracket"])
    got = json.loads(out.stdout)["results"][0]["ropes"]
    assert got == json.loads(to_json(want))["results"][0]["ropes"]


@pytest.mark.xdist_group("subprocess")
def test_compiled_mode_compiles_with_a_note(tmp_path):
    out = _run(["grasps", "--top", "1"], tmp_path, CONVEXROPE_JIT="interpreted")
    assert out.returncode == 0 and _cached_files(tmp_path) == []
    code = ("import convexrope; from convexrope import config\n"
            "config.set_jit_mode('compiled')\n"
            "from convexrope.core.rings import point_in_ring\n"
            "print(point_in_ring((1, 1), [(0, 0), (2, 0), (2, 2), (0, 2)]))\n")
    e = {k: v for k, v in os.environ.items() if k != config.JIT_ENV}
    p = subprocess.run([sys.executable, "-c", code], env=dict(e, NUMBA_CACHE_DIR=str(tmp_path)),
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0 and p.stdout.strip() == "True", p.stderr
    assert p.stderr.count("compiling") == 1
    assert _cached_files(tmp_path) != []


def test_a_bad_mode_is_a_usage_error_on_the_command_line(tmp_path):
    out = _run(["ropes"], tmp_path, CONVEXROPE_JIT="sometimes")
    assert out.returncode == 2
    assert out.stderr.strip() == ("error: the environment variable CONVEXROPE_JIT='sometimes' "
                                  "must be one of auto, compiled, interpreted")
    assert out.stdout == ""
