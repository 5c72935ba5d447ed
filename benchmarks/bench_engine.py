#!/usr/bin/env python
"""The fast engine against the paper's and against peers, in one run.

Usage (from the repository root)::

    PYTHONPATH=src python benchmarks/bench_engine.py [--quick] [--cold] [--out FILE]

For each polygon family and size: ``ropes(P)`` (fast engine, the default),
``ropes(P, validate=False)``, the paper engine with ``validate=False`` where
it finishes in reasonable time, shapely ``Polygon(P).convex_hull`` (construct
+ hull) and a numba Melkman hull (from ``bench_ropes.py``), all JIT-warm,
best of k; the log-log growth exponent between consecutive sizes; the
result's resident bytes per vertex (tracemalloc, right after the call); and
``check_ropes(r, full=True)``.  ``--cold`` adds the first ``convexrope
ropes`` command on an empty numba cache and on the warm one.

Families: random star (integer coordinates for the seed's C code, which
rounding leaves not star-shaped, and float coordinates, star-shaped) and
dense wiggly (``bench_ropes.py``); a fractal coastline-like polygon (random
midpoint displacement of the radius over the angle, star-shaped about the
origin so simple by construction, then densified x1..x16 by inserting edge
midpoints: collinear runs), and the same swirled about the origin (not
star-shaped); the comb of Fig. 10 (``bench_ropes.comb``, teeth n/4, facets
n/2), and the same with filleted U-shaped teeth of 40 vertices
(``bench_ropes.filleted_comb``).  Star-shaped rings are proven simple in
O(n) (``core.star.star_certificate``), the others by the O(n log n) sweep.
"""

from __future__ import annotations

import argparse
import gc
import os
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
if str(ROOT / "src") not in sys.path:
    sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(HERE))

import bench_ropes as B  # noqa: E402
import seed_c  # noqa: E402

import convexrope  # noqa: E402
from convexrope.testing import check_ropes  # noqa: E402


def coastline(base: int, densify: int, rng) -> np.ndarray:
    """A fractal coastline-like polygon: ``base`` radii by random midpoint
    displacement over the angle (roughness 0.35 per halving), star-shaped
    about the origin, then each edge split at its midpoint ``densify``
    times (``base * 2**densify`` vertices)."""
    r = 1.0 + 0.3 * rng.uniform(-1.0, 1.0, 4)
    amp = 0.3
    while r.size < base:
        mid = 0.5 * (r + np.roll(r, -1)) + amp * rng.uniform(-1.0, 1.0, r.size)
        out = np.empty(2 * r.size)
        out[0::2] = r
        out[1::2] = mid
        r = np.maximum(out, 0.05)
        amp *= 0.35 * 2**0.5
    th = np.linspace(0.0, 2.0 * np.pi, r.size, endpoint=False)
    P = np.column_stack([r * np.cos(th), r * np.sin(th)])
    for _ in range(densify):
        Q = np.empty((2 * len(P), 2))
        Q[0::2] = P
        Q[1::2] = 0.5 * (P + np.roll(P, -1, axis=0))
        P = Q
    return P


def comb(n):
    teeth = max(2, n // 4)
    return B.comb(teeth, max(3, n - 2 * teeth - 5))


def resident_bytes(P) -> float:
    gc.collect()
    tracemalloc.start()
    r = convexrope.ropes(P)
    cur = tracemalloc.get_traced_memory()[0]
    tracemalloc.stop()
    del r
    return cur / len(P)


def growth(rows, col):
    out = [""]
    for a, b in zip(rows, rows[1:], strict=False):
        if a[col] and b[col]:
            out.append(f"{np.log(b[col] / a[col]) / np.log(b[0] / a[0]):.2f}")
        else:
            out.append("")
    return out


def swirled(P: np.ndarray, turn: float = 2.0) -> np.ndarray:
    """``P`` turned about the origin by ``turn`` radians per unit of radius:
    a continuous bijection of the plane, so a dense simple polygon stays
    simple (checked by the caller), but a star-shaped one is no longer
    star-shaped and takes the O(n log n) sweep instead of the O(n)
    certificate."""
    r = np.hypot(P[:, 0], P[:, 1])
    c = np.cos(turn * r)
    s = np.sin(turn * r)
    return np.column_stack([c * P[:, 0] - s * P[:, 1], s * P[:, 0] + c * P[:, 1]])


def swirled_coastline(n, rng):
    """A coastline-like polygon of ``n`` radii, swirled; drawn again in the
    rare case the swirl made it not simple."""
    for _ in range(20):
        P = swirled(coastline(n, 0, rng))
        if B.is_simple(P):
            return P
    raise RuntimeError("no simple swirled coastline")


def int_star(n, rng):
    """A random star with integer coordinates (|x|, |y| < 2**28; the seed's
    C code reads integers), drawn again in the rare case rounding made it
    not simple."""
    for _ in range(20):
        P = np.round(B.star(n, rng) * 2.0**28)
        if B.is_simple(P):
            return P
    raise RuntimeError("no simple integer star")


def family_rows(name, make, sizes, budget, paper_max, log, cprog=None):
    rows = []
    for n in sizes:
        P = make(n)
        n = len(P)
        # at least 3 runs each: a single run of a large polygon pays for
        # its first page faults (about 2 ms per fresh MB here) and the noise
        t_f, _ = B.best_of(lambda P=P: convexrope.ropes(P), budget, kmin=3, kmax=10)
        t_nv, _ = B.best_of(lambda P=P: convexrope.ropes(P, validate=False), budget,
                            kmin=3, kmax=10)
        t_p = None
        if n <= paper_max:
            t_p, _ = B.best_of(lambda P=P: convexrope.ropes(P, validate=False, engine="paper"),
                               budget, kmin=2, kmax=5)
        t_s, _ = B.best_of(lambda P=P: B.shapely_hull(P), budget, kmin=3, kmax=20)
        t_m, _ = B.best_of(lambda P=P: B.melkman_hull(P), budget, kmin=3, kmax=20)
        r = convexrope.ropes(P)
        t0 = time.perf_counter()
        check_ropes(r, full=True)
        t_c = time.perf_counter() - t0
        del r
        bpv = resident_bytes(P)
        t_cc = None
        if cprog is not None:
            t_cc, _ = cprog.time_heart(P, reps=3)
        log(f"  {name} n={n}: ropes {t_f * 1e3:.1f} ms, nv {t_nv * 1e3:.1f} ms, paper "
            f"{'-' if t_p is None else f'{t_p * 1e3:.1f} ms'}, shapely {t_s * 1e3:.2f} ms")
        rows.append([n, t_f, t_nv, t_p, t_s, t_m, t_c, bpv, t_cc])
    return rows


def render(name, rows):
    g_f = growth(rows, 1)
    g_nv = growth(rows, 2)
    g_p = growth(rows, 3)
    head = ["n", "ropes(P) ms", "exp.", "ropes(validate=False) ms", "exp.",
            "paper engine, validate=False ms", "exp.", "shapely construct+hull ms",
            "Melkman ms", "seed C heart() ms", "ropes(validate=False) / shapely",
            "ropes(validate=False) / C", "check_ropes(full) s", "result bytes/vertex"]
    body = []
    for k, (n, t_f, t_nv, t_p, t_s, t_m, t_c, bpv, t_cc) in enumerate(rows):
        body.append([f"{n:,}", f"{t_f * 1e3:,.1f}", g_f[k], f"{t_nv * 1e3:,.1f}", g_nv[k],
                     "-" if t_p is None else f"{t_p * 1e3:,.1f}", g_p[k],
                     f"{t_s * 1e3:,.2f}", f"{t_m * 1e3:,.2f}",
                     "-" if t_cc is None else f"{t_cc * 1e3:,.1f}", f"{t_nv / t_s:.1f}",
                     "-" if t_cc is None else f"{t_nv / t_cc:.2f}", f"{t_c:.2f}", f"{bpv:.0f}"])
    return [f"### {name}", "", B.table(head, body), ""]


_CLI = [sys.executable, "-m", "convexrope", "ropes", str(ROOT / "examples" / "yoke.xy")]


def first_start():
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    out = []
    with tempfile.TemporaryDirectory() as d:
        env["NUMBA_CACHE_DIR"] = d
        for label in ("empty numba cache", "warm numba cache"):
            t0 = time.perf_counter()
            subprocess.run(_CLI, env=env, check=True, capture_output=True)
            out.append((label, time.perf_counter() - t0))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="small sizes only")
    ap.add_argument("--cold", action="store_true", help="measure the first start")
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--seed-text", default=None,
                    help="the paper's text with the authors' C code (or CONVEXROPE_SEED_TEXT)")
    args = ap.parse_args(argv)
    log = lambda s: print(s, file=sys.stderr, flush=True)  # noqa: E731
    B.warm_up(log)
    convexrope.ropes(B.star(500, np.random.default_rng(0)), engine="paper")
    check_ropes(convexrope.ropes(B.star(500, np.random.default_rng(0))), full=True)
    rng = np.random.default_rng(2024)
    big = [10_000, 100_000] if args.quick else [10_000, 100_000, 1_000_000]
    cprog, cnote = seed_c.build(max(big), args.seed_text)
    log(f"seed C: {cnote}")
    fams = [
        ("random star, integer coordinates (with the seed's C code)",
         lambda n: int_star(n, rng), big, 10**6),
        ("random star, float coordinates (star-shaped: simplicity by the O(n) certificate)",
         lambda n: B.star(n, rng), big, 10**6),
        ("dense wiggly", lambda n: B.wiggly(n, rng), big, 10**6),
        ("coastline-like, 8,192 base vertices densified x1..x16",
         lambda n: coastline(8192, int(round(np.log2(n / 8192))), np.random.default_rng(7)),
         [8192 * 2**d for d in range(5 if not args.quick else 3)], 10**6),
        ("coastline-like, not densified",
         lambda n: coastline(n, 0, np.random.default_rng(8)),
         [2**14, 2**17] if args.quick else [2**14, 2**17, 2**20], 10**6),
        ("coastline-like, swirled (not star-shaped: simplicity by the sweep)",
         lambda n: swirled_coastline(n, np.random.default_rng(9)),
         [2**15] if args.quick else [2**15, 2**17, 2**20], 10**6),
        ("comb of Fig. 10", comb,
         [3_000, 10_000] if args.quick else [10_000, 100_000, 1_000_000], 10_000),
        ("comb of Fig. 10 with filleted U-shaped teeth of 40 vertices",
         lambda n: B.filleted_comb(max(1, n // 43), max(3, 2 * (n // 43)), 40),
         [3_000, 10_000] if args.quick else [10_000, 100_000, 1_000_000], 10_000),
    ]
    lines = ["# convexrope engine benchmark", "",
             f"- Command: `python benchmarks/bench_engine.py{' --quick' if args.quick else ''}"
             f"{' --cold' if args.cold else ''}` (from the repository root)",
             f"- Machine: {B.machine_info()}", ""]
    for k, (name, make, sizes, paper_max) in enumerate(fams):
        log(name)
        lines += render(name, family_rows(name, make, sizes, 0.5, paper_max, log,
                                          cprog if k == 0 else None))
    if args.cold:
        lines += ["### first `convexrope ropes examples/yoke.xy`", "",
                  B.table(["numba cache", "process wall s"],
                          [[k, f"{v:.2f}"] for k, v in first_start()]), ""]
    lines += ["Times are best of k (k adaptive, budget 0.5 s, at least 3 runs; 2 for the "
              "paper engine), JIT warm; `exp.` is the "
              "log-log growth exponent against the previous size.  The paper engine is "
              "timed only up to the size where its quadratic cases stay short.  Bytes per "
              "vertex: the result's resident memory right after `ropes(P)` (derived arrays "
              "not yet accessed).  Seed C: the authors' `ccw.c`, `heart.c` and `rope.c` "
              f"extracted from the paper's text at run time ({cnote}); `heart()` runs both "
              "passes with float angles and the paper's shadows (some wrong), timed in the "
              "C program itself, best of 3.", ""]
    text = "\n".join(lines)
    if args.out:
        args.out.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
