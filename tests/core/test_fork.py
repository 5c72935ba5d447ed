"""Regression (hardening 1): a process that ran ``ropes()`` on a large polygon
(which analyses on two threads) can fork, and the child's first ``ropes()``
returns, under every multiprocessing start method."""

from __future__ import annotations

import multiprocessing as mp
import os
import subprocess
import sys
import textwrap

import pytest

from convexrope.config import PARALLEL_MIN_N

_SCRIPT = textwrap.dedent("""
    import multiprocessing as mp, sys
    import numpy as np
    import convexrope

    def star(n, seed):
        rng = np.random.default_rng(seed)
        t = np.sort(rng.uniform(0, 2 * np.pi, n))
        r = rng.uniform(0.5, 1.0, n)
        return np.stack([r * np.cos(t), r * np.sin(t)], axis=1)

    def child(n):
        return int(convexrope.ropes(star(n, 2)).visible.sum())

    if __name__ == "__main__":
        method, n = sys.argv[1], int(sys.argv[2])
        parent = convexrope.ropes(star(n, 1))         # threads started here
        ctx = mp.get_context(method)
        with ctx.Pool(1) as pool:
            got = pool.apply_async(child, (n,)).get(timeout=120)
        with ctx.Pool(1) as pool:                      # and again, after the first child
            again = pool.apply_async(child, (n,)).get(timeout=120)
        assert got == again == child(n), (got, again)
        print("ok", int(parent.visible.sum()), got)
""")


@pytest.mark.parametrize("method", ["fork", "spawn", "forkserver"])
def test_child_processes_do_not_hang(method, tmp_path):
    if method not in mp.get_all_start_methods():
        pytest.skip(f"no {method!r} start method here")
    script = tmp_path / "forked.py"
    script.write_text(_SCRIPT)
    env = dict(os.environ)
    p = subprocess.run([sys.executable, str(script), method, str(PARALLEL_MIN_N + 1000)],
                       capture_output=True, text=True, timeout=300, env=env)
    assert p.returncode == 0, p.stdout + p.stderr
    assert p.stdout.startswith("ok"), p.stdout
