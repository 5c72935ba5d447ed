"""First start: how long the first result takes, and what running a kernel
interpreted costs against running it compiled.

Part 1 runs whole commands in fresh processes (median of ``--runs``), each
with an empty numba cache ("cold") or with a cache filled beforehand
("warm"), under the default policy (``auto``: kernels not yet compiled run
interpreted while that is cheaper, see :func:`convexrope.config.kernel`) and
under ``CONVEXROPE_JIT=compiled`` (always compile: what 0.1 did).

Part 2 times ``ropes()`` and ``grasps()`` in one process, interpreted and
compiled (warm), on random stars, and prints microseconds per vertex: the
rates behind ``config.INTERPRETED_SECONDS_PER_WORK``.

    python benchmarks/bench_start.py [--runs 3] [--compiled-runs 1] [--quick]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

COMMANDS = {
    "convexrope ropes": ["ropes"],
    "convexrope grasps --top 5": ["grasps", "--top", "5"],
    "convexrope demo": ["demo", "-o", "{tmp}/demo.png"],
}
LIBRARY = ("import time; t = time.perf_counter(); import convexrope; "
           "from convexrope.examples import EXAMPLES; t1 = time.perf_counter(); "
           "convexrope.ropes(EXAMPLES['bracket']); print(t1 - t, time.perf_counter() - t1)")


def _env(cache: str, mode: str | None) -> dict:
    # byte-compiled modules, as pip installs them
    env = {k: v for k, v in os.environ.items()
           if k not in ("CONVEXROPE_JIT", "PYTHONDONTWRITEBYTECODE")}
    env["NUMBA_CACHE_DIR"] = cache
    env["PYTHONPATH"] = str(ROOT / "src")
    if mode:
        env["CONVEXROPE_JIT"] = mode
    return env


def _time(argv, env) -> float:
    t0 = time.perf_counter()
    subprocess.run(argv, env=env, check=True, capture_output=True, timeout=1200)
    return time.perf_counter() - t0


def commands(runs: int, quick: bool, compiled_runs: int) -> list[tuple]:
    rows = []
    cmds = dict(list(COMMANDS.items())[:1]) if quick else COMMANDS
    for label, args in cmds.items():
        for mode in (None, "compiled"):
            cold, warm = [], []
            for _ in range(runs if mode is None else compiled_runs):
                with tempfile.TemporaryDirectory() as tmp:
                    argv = [sys.executable, "-m", "convexrope",
                            *(a.format(tmp=tmp) for a in args)]
                    env = _env(tmp, mode)
                    cold.append(_time(argv, env))
                    if mode is None:  # fill the cache, as a long run would
                        _time(argv, _env(tmp, "compiled"))
                    warm.append(_time(argv, env))
            rows.append((label, mode or "auto", statistics.median(cold),
                         statistics.median(warm)))
            print(f"  {label:28s} {mode or 'auto':9s} cold {rows[-1][2]:6.2f} s  "
                  f"warm {rows[-1][3]:6.2f} s", flush=True)
    return rows


def library(runs: int) -> list[tuple]:
    rows = []
    for mode in (None, "compiled"):
        imports, firsts = [], []
        for _ in range(runs):
            with tempfile.TemporaryDirectory() as tmp:
                subprocess.run([sys.executable, "-c", LIBRARY], env=_env(tmp, "compiled"),
                               check=True, capture_output=True)
                p = subprocess.run([sys.executable, "-c", LIBRARY], env=_env(tmp, mode),
                                   check=True, capture_output=True, text=True)
                t_import, t_first = map(float, p.stdout.split())
                imports.append(t_import)
                firsts.append(t_first)
        rows.append((mode or "auto", statistics.median(imports), statistics.median(firsts)))
        print(f"  warm numba cache, {mode or 'auto'}: import convexrope {rows[-1][1]:.3f} s, "
              f"first ropes() {rows[-1][2]:.3f} s", flush=True)
    return rows


def _star(n, seed=1):
    rng = np.random.default_rng(seed)
    th = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.5, 1.0, n)
    return np.c_[r * np.cos(th), r * np.sin(th)]


def rates(quick: bool) -> list[tuple]:
    sys.path.insert(0, str(ROOT / "src"))
    import convexrope
    from convexrope import config

    rows = []
    sizes = (100, 1000) if quick else (100, 300, 1000, 3000)
    for n in sizes:
        P = _star(n)
        out = [n]
        for call in (lambda P=P: convexrope.ropes(P), lambda P=P: convexrope.grasps(P, top=10)):
            best = {}
            for mode in ("interpreted", "compiled"):
                with config.jit_mode(mode):
                    call()  # compile / first use outside the timing
                    ts = []
                    for _ in range(3):
                        t0 = time.perf_counter()
                        call()
                        ts.append(time.perf_counter() - t0)
                best[mode] = min(ts)
            out += [best["interpreted"] / n * 1e6, best["compiled"] / n * 1e6]
        rows.append(tuple(out))
        print("  n = {:5d}: ropes {:7.1f} / {:5.2f} us per vertex, grasps top 10 {:7.1f} / "
              "{:5.2f} (interpreted / compiled)".format(*out), flush=True)
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--compiled-runs", type=int, default=1,
                    help="runs under CONVEXROPE_JIT=compiled (each compiles for tens of seconds)")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--skip-commands", action="store_true", help="only the library parts")
    args = ap.parse_args(argv)
    print(f"load average {os.getloadavg()[0]:.2f}")
    subprocess.run([sys.executable, "-m", "compileall", "-q", str(ROOT / "src")], check=True)
    print("whole commands, median of", args.runs, "(seconds):")
    cmd_rows = [] if args.skip_commands else commands(args.runs, args.quick,
                                                      args.compiled_runs)
    print("library:")
    lib_rows = library(args.runs)
    print("interpreted against compiled:")
    rate_rows = rates(args.quick)
    print()
    print("| command | policy | empty numba cache | warm cache |")
    print("| :--- | :--- | ---: | ---: |")
    for label, mode, cold, warm in cmd_rows:
        print(f"| `{label}` | {mode} | {cold:.2f} s | {warm:.2f} s |")
    print()
    for mode, ti, t in lib_rows:
        print(f"warm numba cache, {mode}: `import convexrope` {ti * 1e3:.0f} ms, "
              f"first `ropes()` {t * 1e3:.1f} ms")
    print()
    print("| n | ropes interpreted | ropes compiled | grasps top 10 interpreted | compiled |")
    print("| ---: | ---: | ---: | ---: | ---: |")
    for n, a, b, c, d in rate_rows:
        print(f"| {n:,} | {a:.0f} us/v | {b:.2f} us/v | {c:.0f} us/v | {d:.2f} us/v |")
    print(f"\nload average {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
