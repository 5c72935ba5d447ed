#!/usr/bin/env python
"""Benchmark of :func:`convexrope.batch.run`: parts per second against
workers, next to a plain ``multiprocessing.Pool`` loop and a single process,
the per-part overhead above the bare API call, and a large run end to end.

Usage (from the repository root)::

    PYTHONPATH=src python benchmarks/bench_batch.py [--n 10000] [--grasp-n 2000]
        [--big 100000] [--top 10] [--chunk 256] [--seed S] > report.md

Prints a Markdown report to stdout (progress to stderr).

Parts: random simple polygons (half random stars, half wiggly circles),
``--min-v`` to ``--max-v`` vertices (uniform), stored as WKB rows of one
Parquet table (row groups of ``--chunk`` rows), which is how 10^4-10^6
footprints usually come.  Two workloads:

* ``ropes``: :func:`convexrope.ropes` only (``grasps=False``: the external
  visibility a GIS user wants of building footprints);
* ``grasps``: ``ropes`` then :func:`convexrope.grasps` with ``top``.

Every way of running does the same work per part (parse the WKB, analyse):

* ``single``: a loop in this process (the bare API call; also timed
  without the WKB parse);
* ``batch here``: :func:`convexrope.batch.run` in this process
  (``scheduler="none"``): the single loop plus building the rows and
  writing Parquet; its excess over ``single`` is the per-part overhead;
* ``Pool(w)``: ``multiprocessing.Pool`` (spawn, started and warmed before
  the clock starts) mapping the loop over the same chunks, results returned
  as small tuples (nothing written);
* ``dask w``: :func:`convexrope.batch.run` on a ``LocalCluster`` of ``w``
  single-threaded worker processes, started and warmed before the clock
  starts (its start is reported apart).

Numba compilation is excluded everywhere (every process warms first).
The machine is shared: every way of running is timed ``--repeat`` times,
interleaved, and the best time kept; the load average at start and end is
printed.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing as mp
import os
import platform
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
if str(ROOT / "src") not in sys.path:
    sys.path.insert(0, str(ROOT / "src"))

import convexrope  # noqa: E402
from convexrope import batch, grasps, ropes  # noqa: E402
from convexrope import io as cio  # noqa: E402


def log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def polygon(n: int, rng) -> np.ndarray:
    t = (np.arange(n) + rng.uniform(0.0, 0.9, n)) * (2 * np.pi / n)
    if rng.random() < 0.5:
        r = rng.uniform(0.35, 1.0, n)
    else:
        r = 1.0 + 0.1 * np.sin(t * max(n // 8, 3)) + rng.uniform(0.0, 0.02, n)
    return np.stack([r * np.cos(t), r * np.sin(t)], axis=1)


def make_table(path: Path, count: int, lo: int, hi: int, seed: int, chunk: int) -> float:
    """A Parquet table of ``count`` WKB polygons; returns the mean vertex count."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    rng = np.random.default_rng(seed)
    ns = rng.integers(lo, hi + 1, count)
    with pq.ParquetWriter(path, pa.schema([("geometry", pa.binary())])) as w:
        for s in range(0, count, chunk):
            wkb = [cio.dumps([polygon(int(n), rng)], "wkb") for n in ns[s:s + chunk]]
            w.write_table(pa.table({"geometry": pa.array(wkb, pa.binary())}))
    return float(ns.mean())


def read_wkb(path: Path) -> list:
    import pyarrow.parquet as pq

    return pq.read_table(path).column("geometry").to_pylist()


def work(wkbs, top, do_grasps: bool):
    """The bare API loop over WKB rows: (vertices, visible, grasps) per part."""
    out = []
    for b in wkbs:
        v = cio.parse(b, "wkb")[0].vertices
        r = ropes(v)
        g = grasps(r, top=top).total if do_grasps else 0
        out.append((r.n, int(r.visible.sum()), g))
    return out


def _pool_task(args):
    wkbs, top, do_grasps = args
    return work(wkbs, top, do_grasps)


def _warm(_):
    batch.warm_up()
    return os.getpid()


def timed(fn):
    t0 = time.perf_counter()
    res = fn()
    return time.perf_counter() - t0, res


def load() -> str:
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:  # pragma: no cover
        return "?"


def run_workload(name, table, wkbs, top, do_grasps, chunk, clients, pools, tmp, rows,
                 repeat):
    """Every way of running, interleaved ``repeat`` times; the best time of each."""
    n = len(wkbs)
    vs = [cio.parse(b, "wkb")[0].vertices for b in wkbs]
    ref = work(wkbs, top, do_grasps)
    kw = {"top": top, "grasps": do_grasps, "chunk_size": chunk, "overwrite": True}
    chunks = [wkbs[s:s + chunk] for s in range(0, n, chunk)]

    def api():
        for v in vs:
            r = ropes(v)
            if do_grasps:
                grasps(r, top=top)

    def here():
        rep = batch.run([table], tmp / f"{name}-here", scheduler="none", **kw)
        assert rep.parts == n and rep.errors == 0

    def pool_run(pool):
        got = pool.map(_pool_task, [(c, top, do_grasps) for c in chunks], chunksize=1)
        assert [x for c in got for x in c] == ref

    def dask_run(client, w):
        rep = batch.run([table], tmp / f"{name}-dask{w}", client=client, **kw)
        assert rep.parts == n and rep.errors == 0

    ways = {"api": api, "single": lambda: work(wkbs, top, do_grasps), "batch here": here}
    for w, pool in pools.items():
        ways[f"Pool({w})"] = lambda pool=pool: pool_run(pool)
    for w, client in clients.items():
        ways[f"dask {w}"] = lambda client=client, w=w: dask_run(client, w)
    res, cpu = {}, {}
    for k in range(repeat):
        for way, fn in ways.items():
            log(f"[{name}] {way}, {n} parts, round {k + 1} of {repeat}")
            c0 = time.process_time()
            t, _ = timed(fn)
            res[way] = min(res.get(way, math.inf), t)
            if way in ("api", "single", "batch here"):  # this process's CPU time
                cpu[way] = min(cpu.get(way, math.inf), time.process_time() - c0)
    for d in tmp.glob(f"{name}-*"):
        shutil.rmtree(d, ignore_errors=True)
    per = {k: v / n * 1e3 for k, v in res.items()}
    per.update({f"cpu {k}": v / n * 1e3 for k, v in cpu.items()})
    rows.append((name, n, res, per))
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=10_000, help="parts of the ropes workload")
    ap.add_argument("--grasp-n", type=int, default=2_000, help="parts of the grasps workload")
    ap.add_argument("--big", type=int, default=100_000, help="parts of the end-to-end run")
    ap.add_argument("--big-grasp", type=int, default=10_000,
                    help="parts of the end-to-end run with grasps")
    ap.add_argument("--min-v", type=int, default=100)
    ap.add_argument("--max-v", type=int, default=1000)
    ap.add_argument("--big-v", type=int, default=200, help="vertices of the end-to-end parts")
    ap.add_argument("--top", type=int, default=10)
    ap.add_argument("--chunk", type=int, default=256)
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--repeat", type=int, default=3,
                    help="rounds of every way of running (interleaved; best time kept)")
    a = ap.parse_args()

    import dask
    import distributed

    start_load = load()
    tmp = Path(tempfile.mkdtemp(prefix="bench-batch-"))
    batch.warm_up()
    try:
        log("tables")
        t_small = tmp / "small.parquet"
        mean_v = make_table(t_small, max(a.n, a.grasp_n), a.min_v, a.max_v, a.seed, a.chunk)
        all_wkb = read_wkb(t_small)
        t_g = tmp / "grasp.parquet"
        make_table(t_g, a.grasp_n, a.min_v, a.max_v, a.seed, a.chunk)
        clients, cl_start = {}, {}
        stack = []
        for w in (1, 2):
            t0 = time.perf_counter()
            lc = distributed.LocalCluster(n_workers=w, threads_per_worker=1, processes=True,
                                          dashboard_address=None, silence_logs=40)
            c = distributed.Client(lc)
            c.run(batch.warm_up)
            cl_start[w] = time.perf_counter() - t0
            clients[w] = c
            stack.append((c, lc))
        ctx = mp.get_context("spawn")
        pools = {w: ctx.Pool(w) for w in (1, 2)}
        for w, pool in pools.items():
            pool.map(_warm, range(w * 2))
        rows = []
        run_workload("ropes", t_small, all_wkb[:a.n], a.top, False, a.chunk, clients, pools,
                     tmp, rows, a.repeat)
        run_workload("grasps", t_g, read_wkb(t_g), a.top, True, a.chunk, clients, pools, tmp,
                     rows, a.repeat)
        for pool in pools.values():
            pool.close()
            pool.join()
        for c, lc in stack:
            c.close()
            lc.close()
        big = {}
        for label, count, do_g in (("ropes", a.big, False), ("grasps", a.big_grasp, True)):
            if count <= 0:
                continue
            log(f"end to end: {count} parts of ~{a.big_v} vertices ({label})")
            tb = tmp / f"big-{label}.parquet"
            make_table(tb, count, int(a.big_v * 0.8), int(a.big_v * 1.2), a.seed + 1, a.chunk)
            out = tmp / f"big-{label}-out"
            t, rep = timed(lambda tb=tb, out=out, do_g=do_g: batch.run(
                [tb], out, top=a.top, grasps=do_g, chunk_size=a.chunk))
            assert rep.parts == count and rep.errors == 0
            big[label] = (count, t, rep)
            shutil.rmtree(out, ignore_errors=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    print("# convexrope batch benchmark\n")
    print(f"- Machine: {os.cpu_count()} cores, Python {platform.python_version()}, numpy "
          f"{np.__version__}, dask {dask.__version__}, distributed {distributed.__version__}, "
          f"convexrope {convexrope.__version__}; load average at start {start_load}, at end "
          f"{load()}")
    print(f"- Command: `python benchmarks/bench_batch.py --n {a.n} --grasp-n {a.grasp_n} "
          f"--big {a.big} --big-grasp {a.big_grasp} --top {a.top} --chunk {a.chunk} "
          f"--repeat {a.repeat}`; times: the best of {a.repeat} interleaved rounds")
    print(f"- Parts: {a.min_v}-{a.max_v} vertices (mean {mean_v:.0f}); grasps workload "
          f"top={a.top}; partitions of {a.chunk} rows; local cluster start and warm-up: "
          + ", ".join(f"{w} worker{'s' if w > 1 else ''} {t:.1f} s"
                      for w, t in cl_start.items()) + " (not in the times below)\n")
    print("## Parts per second\n")
    cols = ["api", "single", "batch here", "Pool(1)", "Pool(2)", "dask 1", "dask 2"]
    print("| workload | parts | " + " | ".join(cols) + " | dask 2 / dask 1 | Pool(2) / Pool(1) |")
    print("|:---|---:|" + "---:|" * len(cols) + "---:|---:|")
    for name, n, res, _per in rows:
        print(f"| {name} | {n:,} | " + " | ".join(f"{n / res[c]:,.0f}" for c in cols)
              + f" | {res['dask 1'] / res['dask 2']:.2f} | "
              f"{res['Pool(1)'] / res['Pool(2)']:.2f} |")
    print("\n## Milliseconds per part, and the batch's overhead\n")
    print("| workload | " + " | ".join(cols) + " | overhead here - single | "
          "dask 1 - Pool(1) |")
    print("|:---|" + "---:|" * len(cols) + "---:|---:|")
    for name, _n, _res, per in rows:
        print(f"| {name} | " + " | ".join(f"{per[c]:.3f}" for c in cols)
              + f" | {per['batch here'] - per['single']:.3f} | "
              f"{per['dask 1'] - per['Pool(1)']:.3f} |")
    print("\n`api`: the analysis calls alone (polygons parsed beforehand); `single`: with the "
          "WKB parse.\n")
    print("CPU time of this process (insensitive to other work on the machine), ms per part:\n")
    print("| workload | api | single | batch here | overhead (batch here - single) |")
    print("|:---|---:|---:|---:|---:|")
    for name, _n, _res, per in rows:
        print(f"| {name} | {per['cpu api']:.3f} | {per['cpu single']:.3f} | "
              f"{per['cpu batch here']:.3f} | "
              f"{per['cpu batch here'] - per['cpu single']:.3f} |")
    print()
    if big:
        print("## End to end (`batch.run` default engine: a local cluster, its start "
              "included)\n")
        print("| workload | parts | vertices | seconds | parts/s | engine, workers |")
        print("|:---|---:|---:|---:|---:|:---|")
        for label, (count, t, rep) in big.items():
            print(f"| {label} | {count:,} | ~{a.big_v} | {t:.1f} | {count / t:,.0f} | "
                  f"{rep.engine}, {rep.workers} |")


if __name__ == "__main__":
    main()
