#!/usr/bin/env python
"""Benchmark of :func:`convexrope.grasp.grasps`: time and grasps per second.

Usage (from the repository root)::

    PYTHONPATH=src python benchmarks/bench_grasps.py [--quick] [--max-n N] [--seed S]

Prints a Markdown report to stdout (progress to stderr).  JIT compilation is
excluded: every kernel is warmed up on a small part first.

Parts (all simple by construction):

* ``star``     random star polygon: sorted random angles, radii uniform in
  [0.1, 1] (spiky: many single-vertex contacts).
* ``wiggly``   a circle whose radius oscillates with n/8 bumps.
* ``comb``     a bar with n/4 rectangular teeth: every tooth flank is parallel
  to every other, so the number of grasps grows like n^2 / 16.
* ``gear``     a square body with n/16 rectangular teeth on each side
  (4-fold symmetric, exact integer coordinates): collinear tips, parallel
  flanks.
* ``fig10``    the paper's pathological comb over a faceted arc (Fig. 10).
* ``coast``    coastline-like: random midpoint displacement from an octagon
  (8 * 2^k vertices; kept simple: small displacements, checked with
  shapely).  Used for ``top=10`` against the full list.

Columns: n; surfaces m; grasps k (all feasible grasps, counted by streaming
the evaluation, memory bounded); ``ropes`` time; ``grasps(top=100)`` time
(first call on a fresh ``Ropes``: includes the per-polygon set-up:
surfaces, sorted directions, pocket envelopes, score bounds); the same call
again (set-up cached); the full evaluation (streamed count); grasps per
second of the full evaluation.  ``top`` prunes: candidates are evaluated in
decreasing score bound until none left can enter the best placements.
"""

from __future__ import annotations

import argparse
import math
import platform
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
for p in (ROOT / "src", ROOT / "tests" / "support", ROOT / "tests" / "oracles"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

import convexrope  # noqa: E402
from convexrope.grasp import Gripper, grasps, iter_grasps  # noqa: E402


def star(n, rng):
    a = np.sort(rng.uniform(0.0, 2.0 * np.pi, n))
    r = rng.uniform(0.1, 1.0, n)
    return np.column_stack([r * np.cos(a), r * np.sin(a)])


def wiggly(n, rng):
    k = np.arange(n)
    th = 2.0 * np.pi * (k + rng.uniform(-0.3, 0.3, n)) / n
    m = max(n // 8, 3)
    r = 1.0 + 0.25 * np.sin(m * th) + 0.08 * np.sin(3.7 * m * th + 1.0)
    return np.column_stack([r * np.cos(th), r * np.sin(th)])


def comb(n, rng=None):
    import polygons  # tests/support/polygons.py

    return np.array(polygons.rect_comb(max(n // 4, 2)), dtype=float)


def gear(n, rng=None):
    import polygons  # tests/support/polygons.py

    t = max(n // 16, 1)
    return np.array(polygons.gear(t, body=4 * (2 * t + 1), tooth=2, depth=2), dtype=float)


def fig10(n, rng=None):
    import polygons  # tests/support/polygons.py

    teeth = max(n // 4, 1)
    facets = max(n - 6 - 2 * teeth, 2)
    return np.array(polygons.comb(teeth, facets), dtype=float)


def coast(n, rng):
    import polygons  # tests/support/polygons.py

    return polygons.displaced_coastline(n, rng)


def count_all(r):
    """Every feasible grasp, evaluated and counted (memory bounded)."""
    from convexrope.grasp import KINDS
    from convexrope.grasp._context import _context
    from convexrope.grasp.planner import _feasible_chunks

    return sum(F.shape[0] for F, _ in _feasible_chunks(_context(r), Gripper(), 0.0, KINDS,
                                                       1 << 17))


PARTS = {"star": star, "wiggly": wiggly, "comb": comb, "gear": gear, "fig10": fig10}
#: quadratic: comb and gear output (k ~ n^2 / 16); fig10 pockets (the ropes
#: themselves take O(n^2) there, Sec. VI)
QUADRATIC = {"comb", "gear", "fig10"}


def _t(f, *a, **k):
    t0 = time.perf_counter()
    out = f(*a, **k)
    return time.perf_counter() - t0, out


def warm_up():
    for f in PARTS.values():
        P = f(64, np.random.default_rng(0))
        r = convexrope.ropes(P)
        grasps(r, top=5)
        grasps(r, Gripper(min_opening=0.1, max_opening=3, finger_length=2), angle_tol=0.01)
        list(iter_grasps(r))


def fmt_t(s):
    return f"{s * 1e3:.1f} ms" if s < 1 else f"{s:.2f} s"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="sizes up to 1e4")
    ap.add_argument("--max-n", type=int, default=None, help="largest size (default 1e5)")
    ap.add_argument("--max-quadratic-n", type=int, default=10_000,
                    help="largest size for comb and gear (output grows like n^2)")
    ap.add_argument("--seed", type=int, default=2024)
    args = ap.parse_args(argv)
    max_n = args.max_n or (10_000 if args.quick else 100_000)
    sizes = [s for s in (100, 1_000, 10_000, 100_000) if s <= max_n]

    print("warming up the JIT ...", file=sys.stderr)
    warm_up()
    out = []
    out.append("# `grasps()` benchmark\n")
    out.append(f"{platform.python_implementation()} {platform.python_version()}, "
               f"numpy {np.__version__}, {platform.machine()}, "
               f"default Gripper(), top=100 (k counts every feasible grasp)\n")
    out.append("| part | n | surfaces | grasps k | ropes | top=100 (1st) | top=100 (again) "
               "| all (streamed) | grasps/s |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    rows = []
    for name, f in PARTS.items():
        for n in sizes:
            if name in QUADRATIC and n > args.max_quadratic_n:
                continue
            rng = np.random.default_rng(args.seed + n)
            P = f(n, rng)
            print(f"{name} n={len(P)} ...", file=sys.stderr)
            tr, r = _t(convexrope.ropes, P)
            t1, G = _t(grasps, r, top=100)
            t2, _ = _t(grasps, r, top=100)
            t3, k = _t(count_all, r)
            m = len(convexrope.surfaces(r))
            rate = k / t3 if t3 > 0 else math.inf
            rows.append((name, len(P), m, k, tr, t1, t2, rate))
            out.append(f"| {name} | {len(P)} | {m} | {k} | {fmt_t(tr)} | {fmt_t(t1)} "
                       f"| {fmt_t(t2)} | {fmt_t(t3)} | {rate:,.0f} |")
    # top=10 against the full list on coastline-like polygons
    out.append("\n## `grasps(top=10)` against the full list (coastline-like)\n")
    out.append("| n | grasps k | top=10 (fresh Ropes) | top=10 (again) | all, sorted "
               "(`grasps(r)`) | ratio | same 10 |")
    out.append("|---:|---:|---:|---:|---:|---:|---|")
    for n in (1_000, 8_000, 30_000):
        if n > max_n:
            continue
        P = coast(n, np.random.default_rng(args.seed + n))
        print(f"coast n={len(P)} ...", file=sys.stderr)
        r = convexrope.ropes(P)
        t1, T = _t(grasps, r, top=10)
        t2, _ = _t(grasps, r, top=10)
        t3, A = _t(grasps, convexrope.ropes(P))
        firsts = {}
        for g in A:
            firsts.setdefault(g.placement, g)
        same = ([(g.kind, [c.vertices for c in g.contacts], g.score) for g in T]
                == [(g.kind, [c.vertices for c in g.contacts], g.score)
                    for g in list(firsts.values())[:10]])
        out.append(f"| {len(P)} | {len(A)} | {fmt_t(t1)} | {fmt_t(t2)} | {fmt_t(t3)} "
                   f"| {t3 / t1:.0f}x | {'yes' if same else 'NO'} |")
    # options: all vs top vs iterator, finite finger length, angle tolerance
    n = min(10_000, max_n)
    P = star(n, np.random.default_rng(args.seed))
    r = convexrope.ropes(P)
    grasps(r, top=1)
    out.append(f"\n## Options (star, n = {n})\n")
    out.append("| call | grasps | time |")
    out.append("|---|---:|---:|")
    for label, call in (
        ("grasps(r)  (all, sorted)", lambda: len(grasps(r))),
        ("grasps(r, top=100)", lambda: len(grasps(r, top=100))),
        ("sum(1 for _ in iter_grasps(r))", lambda: sum(1 for _ in iter_grasps(r))),
        ("grasps(r, Gripper(finger_length=0.5), top=100)",
         lambda: len(grasps(r, Gripper(finger_length=0.5), top=100))),
        ("grasps(r, Gripper(max_opening=0.3), top=100)",
         lambda: len(grasps(r, Gripper(max_opening=0.3), top=100))),
        ("grasps(r, angle_tol=1e-3, top=100)",
         lambda: len(grasps(r, angle_tol=1e-3, top=100))),
    ):
        t, k = _t(call)
        out.append(f"| `{label}` | {k} | {fmt_t(t)} |")
    out.append("\nThe time of `grasps` is dominated by the evaluation of candidate pairs: "
               "(surface, vertex) pairs whose direction lies in the vertex's contact arc "
               "(spiky stars) and parallel surface pairs (combs, gears: k ~ n^2/16).")
    print("\n".join(out))


if __name__ == "__main__":
    main()
