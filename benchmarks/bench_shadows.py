#!/usr/bin/env python
"""The shadow step's two searches side by side: box tree and shortest path trees.

Usage (from the repository root)::

    PYTHONPATH=src python benchmarks/bench_shadows.py [--quick] [--out FILE]

``ropes(P, validate=False)`` as it runs by default (long-pocket shadows on
the box tree; after a budget of ``raycast.BUDGET`` units of box-tree work
per vertex, on the pockets' shortest path trees) and with the budget spent
from the start (every long-pocket shadow from the trees:
``core/spm.py``), paired in one process, JIT warm, best of 3; the growth
exponent of each against the previous size; and per vertex the box-tree
edges examined and the shots the trees answered.  Both runs give identical
results (checked here on every polygon, and by ``tests/core/test_engines.py``).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
if str(ROOT / "src") not in sys.path:
    sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(HERE))

import bench_engine as E  # noqa: E402
import bench_ropes as B  # noqa: E402

import convexrope  # noqa: E402
from convexrope.core import raycast  # noqa: E402


def timed(P, budget):
    raycast.BUDGET = budget
    best = np.inf
    for _ in range(3):
        t = time.perf_counter()
        r = convexrope.ropes(P, validate=False)
        best = min(best, time.perf_counter() - t)
    return best, r


def same(a, b) -> bool:
    return all(np.array_equal(getattr(a, f), getattr(b, f)) for f in ("_sources", "_hit_kind",
                                                                        "_hit_edge", "visible"))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="sizes up to 1e5 only")
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args(argv)
    default = raycast.BUDGET
    sizes = [10_000, 100_000] if args.quick else [10_000, 100_000, 1_000_000]
    rng = np.random.default_rng(11)
    fams = [
        ("random star, float", lambda n: B.star(n, rng)),
        ("dense wiggly", lambda n: B.wiggly(n, rng)),
        ("coastline-like", lambda n: E.coastline(n, 0, np.random.default_rng(8))),
        ("coastline-like densified x8", lambda n: E.coastline(n // 8, 3, np.random.default_rng(7))),
        ("coastline-like, swirled", lambda n: E.swirled_coastline(n, np.random.default_rng(9))),
        ("comb of Fig. 10", E.comb),
        ("comb, filleted teeth", lambda n: B.filleted_comb(max(1, n // 43), max(3, 2 * (n // 43)),
                                                          40)),
    ]
    warm = B.star(2000, np.random.default_rng(0))
    timed(warm, default)
    timed(warm, -1)
    rows = []
    for name, make in fams:
        prev = None
        for n in sizes:
            P = make(n)
            m = len(P)
            tb, rb = timed(P, default)
            tt, rt = timed(P, -1)
            if not same(rb, rt):
                raise SystemExit(f"{name} n={m}: the two searches differ")
            sh_b = rb.stats["shadow"]
            sh_t = rt.stats["shadow"]
            eb = et = ""
            if prev is not None:
                eb = f"{np.log(tb / prev[1]) / np.log(m / prev[0]):.2f}"
                et = f"{np.log(tt / prev[2]) / np.log(m / prev[0]):.2f}"
            prev = (m, tb, tt)
            rows.append([name, f"{m:,}", f"{tb * 1e3:.0f}", eb, f"{tt * 1e3:.0f}", et,
                         f"{tt / tb:.2f}", f"{sh_b['pocket_edges'] / m:.1f}",
                         f"{sh_t['mapped'] / m:.2f}"])
            print(" | ".join(rows[-1]), file=sys.stderr, flush=True)
    raycast.BUDGET = default
    head = ["family", "n", "box tree ms", "exp.", "trees ms", "exp.", "trees / box",
            "box edges / vertex", "trees' shots / vertex"]
    text = "\n".join([
        "# Shadow step: box tree against shortest path trees", "",
        f"- Command: `python benchmarks/bench_shadows.py{' --quick' if args.quick else ''}`",
        f"- Machine: {B.machine_info()}", "",
        B.table(head, rows), "",
        "`ropes(P, validate=False)`, best of 3, JIT warm; `box tree`: the default (no "
        "polygon here spends the budget, so every long-pocket shadow is searched on the "
        "box tree); `trees`: the budget spent from the start, every long-pocket shadow read "
        "from the pockets' shortest path trees (triangulation and funnel per pocket). "
        "`exp.`: log-log growth against the previous size.", ""])
    if args.out:
        args.out.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
