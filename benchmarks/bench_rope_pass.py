#!/usr/bin/env python
"""The rope pass alone: the paper's (``rope_pass``) against the jumping one
(``rope_fast.rope_pass_fast``), and ``ropes()`` with the default engine.

Usage (from the repository root)::

    PYTHONPATH=src python benchmarks/bench_rope_pass.py [--quick] [--max-n N] [--out FILE]

For each family and size: both senses of each pass (the CCW pass and the CW
pass on the mirrored polygon, as ``ropes()`` runs them), median of 3 runs,
JIT warm; stack pushes and patch-loop iterations per vertex (``stats``;
a jump counts as one of each); ``ropes(P)`` (default engine, simplicity
check included), median of 3; log-log growth exponents between consecutive
sizes.  The paper's pass is skipped once its predicted time for 3 runs
(quadratic extrapolation) exceeds 60 s.  Both passes' results are compared
at every size where both run.

Families: the comb of Fig. 10 (``bench_ropes.comb``, teeth n/4, facets n/2),
the same with every tip hanging just above the arch (``overhang=True``) and
with blunt tips of 5 vertices (teeth n/12), with filleted U-shaped teeth of
40 and 100 vertices (``bench_ropes.filleted_comb``, the arch re-walked under
a long overwritten flank),
coastline-like polygons (``bench_engine.coastline``: random midpoint
displacement, star-shaped; once with n base vertices, once with n/8 base
vertices densified x8).
"""

from __future__ import annotations

import argparse
import os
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
from convexrope.core.rope_fast import rope_pass_fast  # noqa: E402
from convexrope.core.rope_pass import N_STATS, STAT_PATCHES, STAT_PUSHES, rope_pass  # noqa: E402
from convexrope.core.validate import prepare  # noqa: E402

FAMILIES = [
    ("comb of Fig. 10", E.comb),
    ("comb of Fig. 10, tips just above the arch",
     lambda n: B.comb(max(2, n // 4), max(3, n - 2 * max(2, n // 4) - 5), overhang=True)),
    ("comb of Fig. 10, blunt tips of 5 vertices",
     lambda n: B.comb(max(2, n // 12), max(3, n // 2), tips=5)),
    ("comb of Fig. 10, filleted U-shaped teeth of 40 vertices (teeth n/43)",
     lambda n: B.filleted_comb(max(1, n // 43), max(3, 2 * (n // 43)), 40)),
    ("comb of Fig. 10, filleted U-shaped teeth of 100 vertices (teeth n/103)",
     lambda n: B.filleted_comb(max(1, n // 103), max(3, 2 * (n // 103)), 100)),
    ("coastline-like, n base vertices",
     lambda n: E.coastline(n, 0, np.random.default_rng(8))),
    ("coastline-like, n/8 base vertices densified x8",
     lambda n: E.coastline(max(8, n // 8), 3, np.random.default_rng(7))),
]


def median_of_3(f):
    ts = []
    for _ in range(3):
        t0 = time.perf_counter()
        out = f()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts)), out


def both_senses(kernel, prep):
    st = np.zeros(N_STATS, np.int64)
    a = kernel(prep.x, prep.y, st)
    b = kernel(prep.xq, prep.yq, st)
    return a, b, st


def same(ra, rb):
    return all(np.array_equal(u, v) for pa, pb in zip(ra, rb, strict=True)
               for u, v in zip(pa, pb, strict=True))


def exponent(rows, k, col):
    if k == 0 or rows[k][col] is None or rows[k - 1][col] is None:
        return ""
    return f"{np.log(rows[k][col] / rows[k - 1][col]) / np.log(rows[k][0] / rows[k - 1][0]):.2f}"


def family(name, make, sizes, log):
    rows = []
    t_paper_prev = None
    n_prev = None
    for n in sizes:
        P = make(n)
        n = len(P)
        prep = prepare(P, validate=False)
        t_new, (a, b, st_new) = median_of_3(lambda prep=prep: both_senses(rope_pass_fast, prep))
        work_new = (st_new[STAT_PUSHES] + st_new[STAT_PATCHES]) / n
        t_old = work_old = None
        agree = "-"
        guess = None if t_paper_prev is None else 3 * t_paper_prev * (n / n_prev) ** 2
        if guess is None or guess < 60.0:
            t_old, (c, d, st_old) = median_of_3(lambda prep=prep: both_senses(rope_pass, prep))
            work_old = (st_old[STAT_PUSHES] + st_old[STAT_PATCHES]) / n
            agree = "yes" if same((a, b), (c, d)) else "NO"
            t_paper_prev, n_prev = t_old, n
        t_ropes, _ = median_of_3(lambda P=P: convexrope.ropes(P))
        log(f"  {name} n={n}: fast {t_new * 1e3:.1f} ms, paper "
            f"{'-' if t_old is None else f'{t_old * 1e3:.1f} ms'}, ropes {t_ropes * 1e3:.1f} ms")
        rows.append([n, t_old, work_old, t_new, work_new, t_ropes, agree])
    body = []
    for k, (n, t_old, w_old, t_new, w_new, t_r, agree) in enumerate(rows):
        body.append([f"{n:,}", "-" if t_old is None else f"{t_old * 1e3:,.1f}",
                     exponent(rows, k, 1), "-" if w_old is None else f"{w_old:.2f}",
                     f"{t_new * 1e3:,.1f}", exponent(rows, k, 3), f"{w_new:.2f}",
                     f"{t_r * 1e3:,.1f}", exponent(rows, k, 5), agree])
    head = ["n", "paper pass ms", "exp.", "paper (pushes+patches)/n", "fast pass ms", "exp.",
            "fast (pushes+patches)/n", "ropes(P) ms", "exp.", "identical"]
    return [f"### {name}", "", B.table(head, body), ""]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="sizes up to 10^5")
    ap.add_argument("--max-n", type=int, default=10**6)
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args(argv)
    log = lambda s: print(s, file=sys.stderr, flush=True)  # noqa: E731
    sizes = [s for s in (10_000, 30_000, 100_000, 300_000, 1_000_000)
             if s <= (100_000 if args.quick else args.max_n)]
    warm = prepare(E.comb(200), validate=False)
    both_senses(rope_pass, warm)
    both_senses(rope_pass_fast, warm)
    convexrope.ropes(E.comb(200))
    load0 = os.getloadavg()
    lines = ["# Rope pass benchmark (`benchmarks/bench_rope_pass.py`)", "",
             f"- Command: `python benchmarks/bench_rope_pass.py"
             f"{' --quick' if args.quick else ''}` (from the repository root)",
             f"- Machine: {B.machine_info()}"]
    body = []
    for name, make in FAMILIES:
        log(name)
        body += family(name, make, sizes, log)
    load1 = os.getloadavg()
    lines += [f"- Load average at the end: {load1[0]:.2f} {load1[1]:.2f} {load1[2]:.2f} "
              f"(at the start {load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f})", "", *body,
              "Pass times: the CCW and the CW pass together, median of 3, JIT warm. "
              "`(pushes+patches)/n`: stack pushes plus patch-loop iterations of both "
              "passes per vertex (a jump of the fast pass counts as one of each). "
              "`identical`: both passes gave the same sources and hull in both senses. "
              "`ropes(P)`: default engine, simplicity check included, median of 3.", ""]
    text = "\n".join(lines)
    if args.out:
        args.out.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
