"""The kernels also run as plain Python (NUMBA_DISABLE_JIT=1)."""

import os
import subprocess
import sys
import textwrap

from paths import SHARED, SRC


def test_pure_python_path_agrees_with_oracle():
    code = textwrap.dedent(
        """
        import random, sys
        import numba
        assert numba.config.DISABLE_JIT
        import polygons as G
        from compare import disagreements
        import convexrope
        from convexrope.core import rope_pass as _rp
        assert not hasattr(_rp.rope_pass, "signatures")  # really not compiled
        bad = 0
        for k in range(25):
            R = random.Random(f"nojit-{k}")
            gen = [G.paper_random, lambda R: G.degenerate(R, 14),
                   lambda R: G.grid_walk(R, 20), lambda R: G.near_degenerate(R, 10)][k % 4]
            pts = gen(R)
            d = disagreements(pts, convexrope.ropes(pts))
            bad += bool(d)
        print("disagreements", bad)
        sys.exit(1 if bad else 0)
        """
    )
    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    env["PYTHONPATH"] = os.pathsep.join([*map(str, SHARED), str(SRC), env.get("PYTHONPATH", "")])
    p = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300
    )
    assert p.returncode == 0, p.stdout + p.stderr
    assert "disagreements 0" in p.stdout
