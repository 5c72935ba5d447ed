"""The paper's own test (Sec. VI): random polygons of 53 or 58 sides.

Peshkin and Sanderson ran their algorithm "on 25 000 randomly generated
polygons, each having 53 or 58 sides" and found no errors.  We run the same
number against the exact brute-force oracle (``tests/oracles/naive.py``) and compare
every field: hull, visibility, both sources, arcs, shadow edges, hit points
and clearances.  Each polygon is also checked in reverse order.

Run from the repository root::

    python tests/oracles/paper_test.py            # 25,000 polygons, both cores
    python tests/oracles/paper_test.py --count 2000 --jobs 1

Exit status 0 means zero disagreements.  CI runs 2,000 of them through
``tests/core/test_paper.py``.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
for _p in (HERE, os.path.join(os.path.dirname(HERE), "support")):
    if _p not in sys.path:
        sys.path.insert(0, _p)


def run_range(start: int, stop: int, seed: int = 1986) -> list[str]:
    import random

    import polygons as G
    from compare import disagreements

    import convexrope

    failures = []
    for k in range(start, stop):
        pts = G.paper_random(random.Random(f"{seed}-{k}"))
        for variant in (pts, pts[::-1]):
            d = disagreements(variant, convexrope.ropes(variant))
            if d:
                failures.append(f"polygon {k} ({len(pts)} sides): {d[0]}")
                break
    return failures


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=25_000)
    ap.add_argument("--seed", type=int, default=1986)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    # blocks of at most 250 polygons, so that progress shows every few seconds
    chunk = max(1, min(250, args.count // (max(args.jobs, 1) * 8) or 1))
    ranges = [(a, min(a + chunk, args.count)) for a in range(0, args.count, chunk)]
    failures: list[str] = []
    done = 0

    def report(n_done: int) -> None:
        el = time.perf_counter() - t0
        eta = el / n_done * (args.count - n_done) if n_done else float("nan")
        print(f"  {n_done:,}/{args.count:,} polygons, {len(failures)} disagreements, "
              f"{el:.0f} s elapsed, about {eta:.0f} s to go", file=sys.stderr, flush=True)

    if args.jobs > 1:
        from concurrent.futures import ProcessPoolExecutor, as_completed

        with ProcessPoolExecutor(args.jobs) as ex:
            futs = {ex.submit(run_range, a, b, args.seed): b - a for a, b in ranges}
            for fut in as_completed(futs):
                failures.extend(fut.result())
                done += futs[fut]
                report(done)
    else:
        for a, b in ranges:
            failures.extend(run_range(a, b, args.seed))
            done += b - a
            report(done)
    dt = time.perf_counter() - t0
    for f in failures[:20]:
        print(f)
    print(
        f"{args.count} random 53/58-gons (and their reversals) against the oracle: "
        f"{len(failures)} disagreements in {dt:.1f} s"
    )
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
