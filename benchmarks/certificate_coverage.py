#!/usr/bin/env python
"""How many non-simple rings the ``validate=False`` certificate refuses.

Usage (from the repository root)::

    PYTHONPATH=src python benchmarks/certificate_coverage.py [--trials 300] [--seed 1]

Random stars (n = 8..400) are damaged in one of four ways; a damaged ring
that the exact sweep (``validate=True``) still finds simple is not counted.
For every other one the table says how often ``ropes(P, validate=False)``
raises :class:`~convexrope.InvalidPolygonError` (the certificate of
:mod:`convexrope.core.consistency`) and, when it does not, how often its
visible set differs from what the definition gives on that ring (decided by
the exact brute-force oracle of ``tests/oracles``, for n <= 150).

Damage kinds: ``uniform`` (a ring of uniform random points), ``swap`` (two
neighbours exchanged), ``move`` (one vertex moved to a random place),
``reverse`` (a run of 2..n/4 vertices reversed).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT / "src"), str(ROOT / "tests" / "oracles")]

import convexrope  # noqa: E402

KINDS = ("uniform", "swap", "move", "reverse")


def star(n, rng):
    t = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.5, 1.0, n)
    return np.stack([r * np.cos(t), r * np.sin(t)], axis=1)


def damaged(kind, rng):
    n = int(rng.integers(8, 400))
    if kind == "uniform":
        return rng.uniform(-1, 1, (n, 2))
    P = star(n, rng)
    if kind == "swap":
        i = int(rng.integers(0, n - 1))
        P[[i, i + 1]] = P[[i + 1, i]]
    elif kind == "move":
        P[int(rng.integers(n))] = rng.uniform(-1, 1, 2)
    else:
        i = int(rng.integers(0, n // 2))
        m = int(rng.integers(2, max(3, n // 4)))
        P[i:i + m] = P[i:i + m][::-1].copy()
    return P


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--trials", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args(argv)
    from naive import oracle

    rng = np.random.default_rng(args.seed)
    print("| damage | non-simple rings | refused | passed | of those checked, visible set wrong |")
    print("|---|---:|---:|---:|---:|")
    for kind in KINDS:
        bad = refused = wrong = checked = 0
        for _ in range(args.trials):
            P = damaged(kind, rng)
            try:
                convexrope.ropes(P)
                continue  # still simple
            except convexrope.InvalidPolygonError:
                bad += 1
            try:
                r = convexrope.ropes(P, validate=False)
            except convexrope.InvalidPolygonError:
                refused += 1
                continue
            if len(P) <= 150:
                checked += 1
                o = oracle(P.tolist())
                wrong += bool(np.any(np.asarray(o["visible"], bool) != r.visible))
        passed = bad - refused
        print(f"| {kind} | {bad} | {refused} ({100 * refused / max(bad, 1):.0f} %) | {passed} "
              f"| {wrong} of {checked} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
