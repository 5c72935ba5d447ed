#!/usr/bin/env python
"""Benchmark of :func:`convexrope.ropes` against peers, in one run.

Usage (from the repository root)::

    PYTHONPATH=src python benchmarks/bench_ropes.py [--quick] [--out benchmarks/results.md]

Sections of the Markdown report (see benchmarks/README.md):

1. ns/vertex of ``ropes(P)`` and ``ropes(P, validate=False)`` (JIT warm,
   best of k) on random star and dense wiggly polygons, next to shapely
   (``Polygon(P).convex_hull``) and a numba Melkman hull written here.
2. JIT cold compile / warm-cache start / bare import, in fresh subprocesses.
3. Calls of the paper's CCW(k, j, i) function per vertex (``stats[...]['turns']``)
   on several kinds of random simple polygons, next to the paper's ~8n.
4. Growth on a comb facing a faceted curved surface (the paper's Fig. 10).
5. Peak memory at the largest size, in fresh subprocesses.
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
SRC = ROOT / "src"
if str(SRC) not in sys.path:
    sys.path.insert(0, str(SRC))

import convexrope  # noqa: E402
from convexrope import ropes  # noqa: E402
from convexrope.core.predicates import orient_xy  # noqa: E402
from convexrope.core.simple import find_intersection  # noqa: E402

try:
    import shapely
except ImportError:  # pragma: no cover - shapely is optional for the report
    shapely = None


# ---------------------------------------------------------------------------
# Peer: Melkman's online convex hull of a simple polyline (numba, exact).
# ---------------------------------------------------------------------------


@njit(cache=True)
def melkman(x, y):
    """Strict convex hull corners (CCW) of a simple polygon, by Melkman (1987).

    ``x, y``: the vertices, open ring (first vertex not repeated), simple.
    Exact: every decision is the sign of ``orient_xy``.  O(n) time.
    """
    n = x.shape[0]
    # start at three consecutive non-collinear vertices (exists: simple ring)
    s = 0
    while s < n and orient_xy(x[s], y[s], x[(s + 1) % n], y[(s + 1) % n],
                              x[(s + 2) % n], y[(s + 2) % n]) == 0:
        s += 1
    d = np.empty(2 * n + 3, np.int64)
    bot = n
    top = bot + 3
    v0 = s % n
    v1 = (s + 1) % n
    v2 = (s + 2) % n
    d[bot] = v2
    d[top] = v2
    if orient_xy(x[v0], y[v0], x[v1], y[v1], x[v2], y[v2]) > 0:
        d[bot + 1] = v0
        d[bot + 2] = v1
    else:
        d[bot + 1] = v1
        d[bot + 2] = v0
    for t in range(3, n):
        i = (s + t) % n
        ix = x[i]
        iy = y[i]
        b0 = d[bot]
        b1 = d[bot + 1]
        t0 = d[top - 1]
        t1 = d[top]
        if (orient_xy(x[b0], y[b0], x[b1], y[b1], ix, iy) > 0
                and orient_xy(x[t0], y[t0], x[t1], y[t1], ix, iy) > 0):
            continue
        while True:
            b0 = d[bot]
            b1 = d[bot + 1]
            if orient_xy(x[b0], y[b0], x[b1], y[b1], ix, iy) > 0:
                break
            bot += 1
        bot -= 1
        d[bot] = i
        while True:
            t0 = d[top - 1]
            t1 = d[top]
            if orient_xy(x[t0], y[t0], x[t1], y[t1], ix, iy) > 0:
                break
            top -= 1
        top += 1
        d[top] = i
    return d[bot:top].copy()  # the h corners; d[top] == d[bot] is not repeated


@njit(cache=True)
def _segments_cross(ax, ay, bx, by, cx, cy, dx, dy):
    o1 = orient_xy(ax, ay, bx, by, cx, cy)
    o2 = orient_xy(ax, ay, bx, by, dx, dy)
    o3 = orient_xy(cx, cy, dx, dy, ax, ay)
    o4 = orient_xy(cx, cy, dx, dy, bx, by)
    return o1 * o2 < 0 and o3 * o4 < 0


@njit(cache=True)
def _two_opt_untangle(x, y, perm, max_sweeps):
    """Reverse sub-tours until no two edges of the tour ``perm`` cross
    (random points in general position: no touching or collinear cases)."""
    n = perm.shape[0]
    for _ in range(max_sweeps):
        changed = False
        for i in range(n - 2):
            a = perm[i]
            b = perm[i + 1]
            jmax = n if i > 0 else n - 1
            j = i + 2
            while j < jmax:
                a = perm[i]
                b = perm[i + 1]
                c = perm[j]
                e = perm[(j + 1) % n]
                if _segments_cross(x[a], y[a], x[b], y[b], x[c], y[c], x[e], y[e]):
                    lo = i + 1
                    hi = j
                    while lo < hi:
                        tmp = perm[lo]
                        perm[lo] = perm[hi]
                        perm[hi] = tmp
                        lo += 1
                        hi -= 1
                    changed = True
                j += 1
        if not changed:
            return True
    return False


# ---------------------------------------------------------------------------
# Polygon generators (all verified simple with find_intersection).
# ---------------------------------------------------------------------------


def star(n, rng):
    """Random star polygon: sorted random angles, radii uniform in [0.5, 1]."""
    a = np.sort(rng.uniform(0.0, 2.0 * np.pi, n))
    r = rng.uniform(0.5, 1.0, n)
    return np.column_stack([r * np.cos(a), r * np.sin(a)])


def wiggly(n, rng):
    """Dense wiggly polygon: a circle whose radius oscillates with n/8
    high-frequency bumps (8 vertices a bump) of two frequencies, plus noise.
    Angles strictly increase, so it is star-shaped about 0 and simple."""
    k = np.arange(n)
    th = 2.0 * np.pi * (k + rng.uniform(-0.3, 0.3, n)) / n
    m = max(n // 8, 3)
    r = (1.0 + 0.25 * np.sin(m * th) + 0.08 * np.sin(3.7 * m * th + 1.0)
         + 0.03 * rng.uniform(-1.0, 1.0, n))
    return np.column_stack([r * np.cos(th), r * np.sin(th)])


def space_partition(n, rng):
    """Random simple polygon by space partitioning (Auer & Held's RPG):
    split by a random line through two points, then recursively split each
    side's point set by a random line through a random point that meets the
    current segment.  Every sub-chain stays in its own convex cell."""
    pts = rng.uniform(0.0, 1.0, (n, 2))
    X = pts[:, 0]
    Y = pts[:, 1]
    a, b = rng.choice(n, 2, replace=False)
    rest = np.setdiff1d(np.arange(n), [a, b])

    def side(p, q, idx):
        return (X[q] - X[p]) * (Y[idx] - Y[p]) - (Y[q] - Y[p]) * (X[idx] - X[p])

    s = side(a, b, rest)
    out = []
    # tasks: ("v", vertex) emits; ("c", a, b, idx) expands the chain a -> b
    # (exclusive of both ends) through the points idx.
    stack = [("c", b, a, rest[s < 0]), ("v", b), ("c", a, b, rest[s > 0]), ("v", a)]
    while stack:
        task = stack.pop()
        if task[0] == "v":
            out.append(task[1])
            continue
        _, p, q, idx = task
        if idx.size == 0:
            continue
        if idx.size == 1:
            out.append(int(idx[0]))
            continue
        k = rng.integers(idx.size)
        m = int(idx[k])
        others = np.delete(idx, k)
        t = rng.uniform(0.05, 0.95)
        qx = X[p] + t * (X[q] - X[p])
        qy = Y[p] + t * (Y[q] - Y[p])
        # side of the line (m, (qx, qy)) of the others and of p
        sv = (qx - X[m]) * (Y[others] - Y[m]) - (qy - Y[m]) * (X[others] - X[m])
        sp = (qx - X[m]) * (Y[p] - Y[m]) - (qy - Y[m]) * (X[p] - X[m])
        same = (sv > 0) == (sp > 0)
        stack.append(("c", m, q, others[~same]))
        stack.append(("v", m))
        stack.append(("c", p, m, others[same]))
    return pts[np.array(out)]


def two_opt(n, rng):
    """Random simple polygon: random points, random tour, 2-opt untangled."""
    pts = rng.uniform(0.0, 1.0, (n, 2))
    x = np.ascontiguousarray(pts[:, 0])
    y = np.ascontiguousarray(pts[:, 1])
    perm = rng.permutation(n).astype(np.int64)
    if not _two_opt_untangle(x, y, perm, 10_000):
        raise RuntimeError("2-opt did not converge")
    return pts[perm]


def filleted_comb(teeth, facets, m):
    """The comb of Fig. 10 with U-shaped teeth: each tooth is ``m`` vertices
    on a half ellipse hanging from the bar (filleted teeth, as CAD draws
    them), over a faceted arch of ``facets`` vertices; integer coordinates,
    CCW.  The U's flank stays on the rope while its bottom wraps the arch,
    so the arch is re-walked under a stack that was overwritten far above
    the position it was popped at (``docs/algorithm.md``).
    n = facets + (m + 1) teeth + 6.
    """
    u = (max(1, (facets * facets) // 400 + 1)) * 64
    R = 1000 * u
    pts = [(-1300 * u, -300 * u), (R, -300 * u)]
    for i in range(facets):
        phi = np.pi * i / (facets - 1)
        if i == 0:
            pts.append((R, 0))
        elif i == facets - 1:
            pts.append((-R, 0))
        else:
            pts.append((int(round(R * np.cos(phi))), int(round(R * np.sin(phi)))))
    xs, xe = -1150 * u, 600 * u
    pts.append((xs, 0))
    root_y, tip_y = 1400 * u, 1060 * u
    for k in range(teeth):
        x0 = xs + (xe - xs) * k // teeth
        x1 = xs + (xe - xs) * (k + 1) // teeth
        pts.append((x0, root_y))
        cx, ax, ay = (x0 + x1) / 2, (x1 - x0) / 2 * 0.9, root_y - tip_y
        for t in range(m):
            th = np.pi + np.pi * (t + 0.5) / m
            pts.append((int(round(cx + ax * np.cos(th))), int(round(root_y + ay * np.sin(th)))))
    pts += [(xe, root_y), (xe, 1600 * u), (-1300 * u, 1600 * u)]
    return np.asarray(pts, dtype=np.float64)


def comb(teeth, facets, overhang=False, W=10.0, H=10.0, b=1.0, c=1.0, a=1.0, h=5.0,
         gap=0.05, tips=1):
    """A C-shaped part like the paper's Fig. 10 (CCW, start at (0, 0)).

    The lower arm's upper side is a faceted convex bump (``facets`` edges, a
    sine arch of height ``h``), the upper arm's underside a comb of
    ``teeth`` triangular teeth pointing down at it; the mouth opens to the
    right.  The CCW pass meets the bump (right to left) and then the teeth
    (left to right): every tooth tip's rope wraps the bump and the next
    tooth root's rope unwinds it.  ``overhang=False``: tips on one line
    above the top of the bump (teeth *facing* the surface).
    ``overhang=True``: each tip hangs ``gap`` above the bump, so its rope
    wraps the bump almost down to the tip.  ``tips`` > 1: blunt tips of that
    many vertices (bulging downwards, not with ``overhang``).
    n = facets + (tips + 1) teeth + 4.
    """
    pts = [(0.0, 0.0), (W, 0.0)]
    xs = np.linspace(W, c, facets + 1)
    ys = b + h * np.sin(np.pi * (W - xs) / (W - c))
    pts += list(zip(xs.tolist(), ys.tolist(), strict=True))
    top = H - a
    pts.append((c, top))
    xb = np.linspace(c, W, teeth + 1)
    for k in range(teeth):
        for m in range(tips):
            if tips == 1:
                xt = 0.5 * (xb[k] + xb[k + 1])
            else:
                xt = xb[k] + (0.3 + 0.4 * m / (tips - 1)) * (xb[k + 1] - xb[k])
            if overhang:
                yt = b + h * np.sin(np.pi * (W - xt) / (W - c)) + gap
            else:
                yt = b + h + 0.5 * (top - b - h)
                if tips > 1:
                    yt -= 0.1 * np.sin(np.pi * m / (tips - 1))
            pts.append((xt, yt))
        if k < teeth - 1:
            pts.append((xb[k + 1], top))
    pts += [(W, top), (W, H), (0.0, H)]
    return np.array(pts, dtype=np.float64)


def is_simple(P):
    x = np.ascontiguousarray(P[:, 0])
    y = np.ascontiguousarray(P[:, 1])
    return tuple(int(v) for v in find_intersection(x, y)) == (-1, -1)


def checked(P, what):
    if not is_simple(P):
        raise RuntimeError(f"generator produced a non-simple {what} polygon")
    return P


# ---------------------------------------------------------------------------
# Timing helpers.
# ---------------------------------------------------------------------------


def best_of(fn, budget, kmin=2, kmax=50):
    """Best wall time of k calls, k adaptive: the first call sets k so the
    whole measurement takes about ``budget`` seconds (k in [kmin, kmax])."""
    gc.collect()
    times = []
    t0 = time.perf_counter()
    out = fn()
    times.append(time.perf_counter() - t0)
    del out
    k = int(min(kmax, max(kmin, budget / max(times[0], 1e-9))))
    for _ in range(k - 1):
        gc.collect()
        gc.disable()
        try:
            t0 = time.perf_counter()
            out = fn()
            times.append(time.perf_counter() - t0)
            del out
        finally:
            gc.enable()
    return min(times), len(times)


def fmt(v, nd=0):
    if v is None or (isinstance(v, float) and not np.isfinite(v)):
        return "n/a"
    if nd == 0:
        return f"{v:,.0f}"
    return f"{v:,.{nd}f}"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |",
             "|" + "|".join("---:" if k else ":---" for k in range(len(header))) + "|"]
    for r in rows:
        lines.append("| " + " | ".join(str(c) for c in r) + " |")
    return "\n".join(lines)


def shapely_hull(P):
    return shapely.Polygon(P).convex_hull


def melkman_hull(P):
    # the peer gets the same contiguous-column inputs it needs, timed in
    return melkman(np.ascontiguousarray(P[:, 0]), np.ascontiguousarray(P[:, 1]))


# ---------------------------------------------------------------------------
# Sections.
# ---------------------------------------------------------------------------


def warm_up(log):
    rng = np.random.default_rng(1)
    P = star(64, rng)
    t0 = time.perf_counter()
    ropes(P)
    t1 = time.perf_counter()
    ropes(P, validate=False)
    melkman_hull(P)
    if shapely is not None:
        shapely_hull(P)
    comb(3, 6)
    t2 = time.perf_counter()
    log(f"warm-up: first ropes() in this process {t1 - t0:.2f} s "
        f"(cache load or compile), other peers {t2 - t1:.2f} s")
    return t1 - t0


def _time_hull_methods(P, budget):
    """``best_of`` for each hull method on ``P``: name -> (seconds, runs); shapely is
    (nan, 0) when it is not installed.  The timed closures die with this call, so the
    caller's ``del P`` frees the polygon before the next size is built."""
    res = {}
    for name, fn in (
        ("ropes", lambda: ropes(P)),
        ("ropes_nv", lambda: ropes(P, validate=False)),
        ("shapely", (lambda: shapely_hull(P)) if shapely is not None else None),
        ("melkman", lambda: melkman_hull(P)),
    ):
        if fn is None:
            res[name] = (float("nan"), 0)
            continue
        res[name] = best_of(fn, budget)
    return res


def section_speed(sizes, budget, seed, log):
    out = ["## 1. Speed: ns per vertex (JIT warm, best of k)", ""]
    notes = []
    for fam_name, gen in (("random star", star), ("dense wiggly", wiggly)):
        rows = []
        ratio_rows = []
        for n in sizes:
            rng = np.random.default_rng(seed + n)
            P = np.ascontiguousarray(gen(n, rng))
            t0 = time.perf_counter()
            simple = is_simple(P)
            t_chk = time.perf_counter() - t0
            t_cert = _certificate_time(P, budget / 4)
            if not simple:
                raise RuntimeError(f"{fam_name} n={n} is not simple")
            r = ropes(P, validate=False)
            st = r.stats
            h_ropes = len(r.hull)
            vis = int(r.visible.sum())
            del r
            h_melk = len(melkman_hull(P))
            h_shp = len(shapely_hull(P).exterior.coords) - 1 if shapely is not None else None
            if h_melk != h_ropes or (h_shp is not None and h_shp != h_ropes):
                notes.append(f"{fam_name} n={n}: hull sizes differ: ropes {h_ropes}, "
                             f"Melkman {h_melk}, shapely {h_shp}")
            res = _time_hull_methods(P, budget)
            ns = {k: v[0] / n * 1e9 for k, v in res.items()}
            ks = "/".join(str(res[k][1]) for k in ("ropes", "ropes_nv", "shapely", "melkman"))
            rows.append([
                f"{n:,}", fmt(ns["ropes"]), fmt(ns["ropes_nv"]), fmt(ns["shapely"]),
                fmt(ns["melkman"]), fmt(t_chk / n * 1e9), fmt(t_cert / n * 1e9), ks,
                f"{h_ropes} / {vis:,}",
                fmt((st["ccw"]["turns"] + st["cw"]["turns"]) / n, 2),
                fmt(st["shadow"]["pocket_edges"] / n, 2),
            ])
            ratio_rows.append([
                f"{n:,}", fmt(ns["ropes_nv"] / ns["shapely"], 2),
                fmt(ns["ropes"] / ns["shapely"], 2),
                fmt(ns["ropes_nv"] / ns["melkman"], 1),
            ])
            log(f"  speed {fam_name} n={n}: " + ", ".join(f"{k} {v:.0f}" for k, v in ns.items())
                + " ns/vertex")
            del P
        out += [f"### {fam_name}", "",
                table(["n", "ropes(P)", "ropes(P, validate=False)", "shapely Polygon+convex_hull",
                       "numba Melkman", "find_intersection alone", "certificate alone",
                       "k (runs)",
                       "hull corners / visible", "turns/n (CCW+CW)", "pocket edges/n"],
                      rows), "",
                table(["n", "ropes(validate=False) / shapely", "ropes(P) / shapely",
                       "ropes(validate=False) / Melkman"], ratio_rows), ""]
    out.append("All times in ns per vertex; best of k runs (k adaptive, shown as "
               "ropes/ropes-nv/shapely/Melkman).  `find_intersection alone` is one run of "
               "the exact simplicity check that `validate=True` adds (first call at that "
               "size, so it includes page faults); `certificate alone` is the check that "
               "`validate=False` runs instead (`convexrope.core.consistency`: winding, "
               "hull order, convexity and containment; best of k), included in the "
               "`validate=False` column.  `ropes` runs its two passes on two "
               "threads for n >= 20,000.")
    if notes:
        out += ["", "Notes:", ""] + [f"- {s}" for s in notes]
    out.append("")
    return out


_CHILD_START = r"""
import sys, time, json
t_launch = float(sys.argv[1])
t_py = time.time()
import numpy as np
import convexrope
t_imp = time.time()
mode = sys.argv[2]
res = {"py_start": t_py - t_launch, "import": t_imp - t_launch}
if mode == "ropes":
    r = convexrope.ropes(np.array([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)], float))
    assert r.visible.all()
    res["first"] = time.time() - t_launch
print("RESULT" + json.dumps(res))
"""


def _run_child(code, args, env, timeout=900):
    t_launch = time.time()
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-c", code, repr(t_launch), *args], env=env,
                       capture_output=True, text=True, timeout=timeout, cwd=str(ROOT))
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        raise RuntimeError(f"child failed: {p.stderr[-2000:]}")
    line = [ln for ln in p.stdout.splitlines() if ln.startswith("RESULT")][-1]
    res = json.loads(line[6:])
    res["wall"] = wall
    return res


def _src_state():
    return {str(p.relative_to(ROOT)): p.stat().st_mtime_ns
            for p in sorted((SRC / "convexrope").rglob("*.py"))}


def _cache_files(d):
    return {p.name: p.stat().st_mtime_ns for p in Path(d).rglob("*") if p.is_file()}


def section_startup(cold, log):
    out = ["## 2. Start-up: JIT cold compile, warm cache, import", ""]
    base_env = dict(os.environ)
    base_env["PYTHONPATH"] = str(SRC) + os.pathsep + base_env.get("PYTHONPATH", "")
    rows = []
    notes = []
    # bare interpreter
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", "pass"], check=True)
    t_py = time.perf_counter() - t0
    rows.append(["`python -c pass` (interpreter alone)", fmt(t_py, 2), "", ""])
    src0 = _src_state()
    tmp = tempfile.mkdtemp(prefix="convexrope-numba-cache-")
    try:
        if cold:
            env = dict(base_env, NUMBA_CACHE_DIR=tmp)
            log("  start-up: cold compile (empty NUMBA_CACHE_DIR), this takes a while ...")
            rc = _run_child(_CHILD_START, ["ropes"], env)
            files_cold = _cache_files(tmp)
            rows.append(["(a) empty numba cache: start -> first `ropes()` result",
                         fmt(rc["first"], 2), fmt(rc["import"], 2), fmt(rc["wall"], 2)])
            warm_env = env
            warm_label = "(b) same cache, now warm: start -> first `ropes()` result"
        else:
            files_cold = None
            warm_env = base_env
            warm_label = ("(b) default numba cache (warmed by this process): start -> first "
                          "`ropes()` result")
            rows.append(["(a) empty numba cache", "skipped (--quick; use --cold-compile)", "",
                         ""])
        warm = [_run_child(_CHILD_START, ["ropes"], warm_env) for _ in range(3)]
        if files_cold is not None:
            files_warm = _cache_files(tmp)
            rewritten = [k for k, v in files_warm.items() if files_cold.get(k) != v]
            if rewritten:
                notes.append(f"the warm-cache runs rewrote {len(rewritten)} cache files "
                             "(cache miss: was src/ edited meanwhile?)")
        fw = sorted(w["first"] for w in warm)
        rows.append([warm_label + f" (median of 3; min-max {fw[0]:.2f}-{fw[-1]:.2f})",
                     fmt(statistics.median(fw), 2),
                     fmt(statistics.median(w["import"] for w in warm), 2),
                     fmt(statistics.median(w["wall"] for w in warm), 2)])
        imp = [_run_child(_CHILD_START, ["import"], base_env) for _ in range(3)]
        rows.append(["(c) `import numpy, convexrope` alone (median of 3)",
                     fmt(statistics.median(w["import"] for w in imp), 2), "",
                     fmt(statistics.median(w["wall"] for w in imp), 2)])
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if _src_state() != src0:
        notes.append("src/convexrope/*.py changed during this section: the numbers may "
                     "include recompilation")
    target = statistics.median(fw)
    out += [table(["measurement", "s to result", "s to import done", "process wall s"], rows),
            "",
            f"Target: a fresh process with a warm cache gets its first result in < 1.5 s: "
            f"**{'met' if target < 1.5 else 'NOT met'}** ({target:.2f} s).",
            "",
            "Times are measured from just before the subprocess is launched (wall clock "
            "passed in argv); `process wall` includes interpreter shutdown.  The first "
            "`ropes()` uses `validate=True`, so it also compiles/loads the simplicity check."]
    if notes:
        out += ["", "Notes:", ""] + [f"- {s}" for s in notes]
    out.append("")
    return out


def section_turns(sizes, seed, log, max_trials=20):
    out = ["## 3. Predicate calls per vertex (the paper's CCW(k, j, i) function)", ""]
    kinds = [("random star", star, 10**9), ("space partition", space_partition, 10**9),
             ("2-opt untangled", two_opt, 1000), ("dense wiggly", wiggly, 10**9)]
    rows = []
    for kname, gen, nmax in kinds:
        for n in sizes:
            if n > nmax:
                continue
            trials = int(min(max_trials, max(3, max_trials * 1000 // n)))
            acc = {"ccw": [], "cw": [], "tot": [], "push": [], "patch": [], "tests": []}
            for t in range(trials):
                rng = np.random.default_rng(seed * 1000 + 17 * n + t)
                P = checked(gen(n, rng), kname)
                st = ropes(P, validate=False, engine="paper").stats  # the paper's counts
                c = st["ccw"]["turns"] / n
                w = st["cw"]["turns"] / n
                acc["ccw"].append(c)
                acc["cw"].append(w)
                acc["tot"].append(c + w)
                acc["push"].append((st["ccw"]["pushes"] + st["cw"]["pushes"]) / n)
                acc["patch"].append((st["ccw"]["patches"] + st["cw"]["patches"]) / n)
                acc["tests"].append((st["ccw"]["tests"] + st["cw"]["tests"]) / n)
            m = {k: float(np.mean(v)) for k, v in acc.items()}
            rows.append([kname, f"{n:,}", trials,
                         f"{m['ccw']:.2f} ({min(acc['ccw']):.2f}-{max(acc['ccw']):.2f})",
                         f"{m['cw']:.2f}", f"{m['tot']:.2f}", f"{m['push']:.2f}",
                         f"{m['patch']:.2f}", f"{m['tests']:.3f}"])
        log(f"  turns: {kname} done")
    out += [table(["polygon", "n", "trials", "CCW turns/n mean (min-max)", "CW turns/n",
                   "total turns/n", "pushes/n (both)", "patches/n (both)",
                   "tests/n (both)"], rows), "",
            "Paper (Sec. VII): CCW calls \"consistently close to 8n\" for n = 10..1000; the "
            "paper counts the CCW pass only, so compare with the CCW column.  `turns` counts "
            "every evaluation of the CCW(k, j, i) turn function (cumulative angle, path angle, "
            "right-turn test, patch test), `tests` the other exact predicates of the patch "
            "loop.  Polygons: `space partition` = Auer & Held's random space partitioning on "
            "uniform points; `2-opt untangled` = random tour on uniform points with crossings "
            "removed by 2-opt moves (n <= 1000 only, it is slow).", ""]
    return out


def _certificate_time(P, budget):
    """Best time of the ``validate=False`` certificate alone (internal API)."""
    from convexrope.core import _assemble
    from convexrope.core import rope_pass as K
    from convexrope.core.consistency import ring_fault_kernel
    from convexrope.core.validate import prepare

    prep = prepare(P, validate=False)
    _, hull = K.rope_pass(prep.x, prep.y, np.zeros(K.N_STATS, np.int64))
    corners = hull[_assemble.hull_corners(prep.x, prep.y, hull)]
    t, _ = best_of(lambda: ring_fault_kernel(prep.x, prep.y, corners), budget, kmin=2, kmax=20)
    return t


def _rope_pass_time(P):
    """Time of the CCW rope pass alone (internal API; None if it changed)."""
    try:
        from convexrope.core import rope_pass as K
        from convexrope.core.validate import prepare

        prep = prepare(P, validate=False)
        st = np.zeros(K.N_STATS, np.int64)
        t, _ = best_of(lambda: K.rope_pass(prep.x, prep.y, st), 0.3, kmin=2, kmax=20)
        return t
    except Exception:  # noqa: BLE001 - internal API may change under us
        return None


def section_comb(sizes, budget, log):
    out = ["## 4. Growth on a comb facing a faceted curved surface (Fig. 10)", ""]
    found = []
    for label, overhang in (("teeth facing the surface (tips above its top)", False),
                            ("teeth hanging over the surface (tips just above it)", True)):
        rows = []
        prev = None
        for n_target in sizes:
            teeth = max(2, n_target // 4)
            facets = max(3, n_target - 2 * teeth - 5)
            P = checked(comb(teeth, facets, overhang=overhang), "comb")
            n = len(P)
            r = ropes(P, engine="paper")  # the paper's counts
            st = r.stats
            vis = int(r.visible.sum())
            del r
            t, k = best_of(lambda P=P: ropes(P), budget, kmin=2, kmax=20)
            tr = _rope_pass_time(P)
            ccw = st["ccw"]["turns"]
            pe = st["shadow"]["pocket_edges"]
            grow = ""
            if prev is not None:
                grow = f"{np.log(t / prev[1]) / np.log(n / prev[0]):.2f}"
            prev = (n, t)
            rows.append([f"{n:,}", teeth, facets, f"{t * 1e3:,.2f}", grow,
                         f"{tr * 1e3:,.2f}" if tr is not None else "n/a",
                         f"{ccw:,}", f"{ccw / n:,.1f}", f"{ccw / n**2:.4f}",
                         f"{st['cw']['turns'] / n:.2f}", f"{pe / n:,.1f}", f"{pe / n**2:.4f}",
                         f"{vis:,}"])
            log(f"  comb overhang={overhang} n={n}: {t * 1e3:.1f} ms, CCW turns/n^2 "
                f"{ccw / n**2:.3f}, pocket edges/n^2 {pe / n**2:.3f}")
        found.append((label, rows[-1]))
        out += [f"### {label}", "",
                table(["n", "teeth", "facets", "ropes(P) ms", "time exponent vs previous n",
                       "CCW rope pass alone ms", "CCW turns", "CCW turns/n", "CCW turns/n^2",
                       "CW turns/n", "pocket edges/n", "pocket edges/n^2", "visible"], rows),
                ""]
    out += ["`comb(teeth, facets)`: a C-shaped part; the lower arm carries a faceted sine "
            "arch (`facets` edges), the upper arm `teeth` triangular teeth pointing at it "
            "(teeth ~ n/4, facets ~ n/2 as in the paper).  Simplicity checked with "
            "`find_intersection`.  A constant turns/n^2 column means quadratic growth; the "
            "time exponent is the log-log slope of the total time between consecutive sizes. "
            "`pocket edges` is the work of the shadow ray shooting (`stats['shadow']`), "
            "which is outside the paper's count but is also quadratic here: each visible "
            "contact in the mouth scans a pocket of O(n) edges.", ""]
    return out


_CHILD_MEM = r"""
import sys, json, time, resource, gc, tracemalloc
sys.path.insert(0, sys.argv[4])
import numpy as np
import convexrope
import bench_ropes as B
method = sys.argv[2]
P = np.load(sys.argv[3])
small = B.star(200, np.random.default_rng(0))
fns = {
    "ropes": lambda Q: convexrope.ropes(Q),
    "ropes_nv": lambda Q: convexrope.ropes(Q, validate=False),
    "shapely": lambda Q: B.shapely_hull(Q),
    "melkman": lambda Q: B.melkman_hull(Q),
}
f = fns[method]
f(small); f(small)
gc.collect()
def status_kb(key):
    with open("/proc/self/status") as fh:
        for ln in fh:
            if ln.startswith(key):
                return int(ln.split()[1])
    return None
try:  # reset the peak-RSS watermark (VmHWM), Linux >= 4.0
    with open("/proc/self/clear_refs", "w") as fh:
        fh.write("5")
    hwm = True
except OSError:
    hwm = False
before = status_kb("VmRSS")
peak0 = status_kb("VmHWM") if hwm else resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
t0 = time.perf_counter()
out = f(P)
t = time.perf_counter() - t0
peak1 = status_kb("VmHWM") if hwm else resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
after = status_kb("VmRSS")
del out
gc.collect()
tracemalloc.start()
out = f(P)
cur, tpeak = tracemalloc.get_traced_memory()
tracemalloc.stop()
print("RESULT" + json.dumps({"before_kb": before, "peak0_kb": peak0, "peak_kb": peak1,
      "after_kb": after, "tracemalloc_peak": tpeak, "t": t, "hwm": hwm}))
"""


def section_memory(n, seed, log):
    out = [f"## 5. Peak memory at n = {n:,} (random star, fresh subprocess each)", ""]
    tmp = tempfile.mkdtemp(prefix="convexrope-bench-")
    rows = []
    try:
        P = star(n, np.random.default_rng(seed + n))
        f = os.path.join(tmp, "P.npy")
        np.save(f, P)
        env = dict(os.environ)
        env["PYTHONPATH"] = str(SRC) + os.pathsep + env.get("PYTHONPATH", "")
        methods = [("ropes(P)", "ropes"), ("ropes(P, validate=False)", "ropes_nv"),
                   ("numba Melkman", "melkman")]
        if shapely is not None:
            methods.insert(2, ("shapely Polygon+convex_hull", "shapely"))
        for label, m in methods:
            res = _run_child(_CHILD_MEM, [m, f, str(HERE)], env)
            delta = (res["peak_kb"] - res["before_kb"]) / 1024
            rows.append([label, f"{delta:,.1f}", f"{delta * 2**20 / n:,.0f}",
                         f"{res['tracemalloc_peak'] / 2**20:,.1f}",
                         f"{(res['after_kb'] - res['before_kb']) / 1024:,.1f}",
                         f"{res['t'] * 1e3:,.0f}"])
            log(f"  memory {label}: peak RSS delta {delta:.1f} MiB")
            if res["peak0_kb"] > res["before_kb"] + 1024:
                rows[-1][1] += " (upper bound: the peak before the call was higher)"
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    out += [table(["method", "peak RSS - RSS before (MiB)", "bytes/vertex",
                   "tracemalloc peak (MiB)", "RSS retained with result (MiB)",
                   "first-call ms (cold pages)"], rows), "",
            f"Input: {n:,} x 2 float64 = {P.nbytes / 2**20:.1f} MiB, loaded before the "
            "baseline.  Peak RSS: the peak-RSS watermark `VmHWM` is reset "
            "(`/proc/self/clear_refs`) after the JIT is warmed on a small polygon, and read "
            "after the call, minus `VmRSS` before it (falls back to `ru_maxrss` where the "
            "reset is unavailable).  "
            "tracemalloc (a second call, same process) sees numpy and numba (NRT, through "
            "`PyMem_RawMalloc`) arrays but not GEOS's C/C++ allocations, so for shapely only "
            "the RSS column means anything.", ""]
    return out


def machine_info():
    import numba

    try:
        la = os.getloadavg()
        load = f"{la[0]:.2f} {la[1]:.2f} {la[2]:.2f}"
    except OSError:
        load = "n/a"
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as fh:
            for ln in fh:
                if ln.startswith("model name"):
                    cpu = ln.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return (f"{os.cpu_count()} cores ({cpu}), Python {platform.python_version()}, "
            f"numpy {np.__version__}, numba {numba.__version__}, "
            f"shapely {shapely.__version__ if shapely is not None else 'not installed'}, "
            f"convexrope {convexrope.__version__}, {platform.system()} {platform.release()}, "
            f"load average at start {load}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help="n up to 1e5, fewer repeats, no cold compile (< 1 minute)")
    ap.add_argument("--out", default=str(HERE / "results.md"), help="Markdown report path")
    ap.add_argument("--seed", type=int, default=2024)
    ap.add_argument("--cold-compile", dest="cold", action="store_true", default=None,
                    help="measure the cold JIT compile even with --quick (about a minute)")
    ap.add_argument("--no-cold-compile", dest="cold", action="store_false")
    ap.add_argument("--sections", default="12345", help="which sections to run, e.g. 134")
    args = ap.parse_args(argv)
    quick = args.quick
    cold = (not quick) if args.cold is None else args.cold

    def log(msg):
        print(msg, file=sys.stderr, flush=True)

    t_start = time.perf_counter()
    cmd = " ".join(["python", os.path.relpath(__file__, ROOT), *sys.argv[1:]])
    info = machine_info()
    log(info)
    t_warm = warm_up(log)
    speed_sizes = [10**3, 10**4, 10**5] if quick else [10**3, 10**4, 10**5, 10**6]
    budget = 0.15 if quick else 1.5
    turn_sizes = [10, 30, 100, 300, 1000, 3000, 10**4]
    comb_sizes = [100, 300, 1000, 3000] if quick else [100, 300, 1000, 3000, 10000]
    mem_n = 10**5 if quick else 10**6

    lines = ["# convexrope benchmark", "",
             f"- Machine: {info}",
             f"- Command: `{cmd}` (run from the repository root)",
             f"- Mode: {'quick' if quick else 'full'}; seed {args.seed}; first `ropes()` in "
             f"the benchmark process took {t_warm:.2f} s (numba cache load or compile)",
             ""]
    src0 = _src_state()
    sections = {
        "1": lambda: section_speed(speed_sizes, budget, args.seed, log),
        "2": lambda: section_startup(cold, log),
        "3": lambda: section_turns(turn_sizes, args.seed, log, 5 if quick else 20),
        "4": lambda: section_comb(comb_sizes, budget / 2, log),
        "5": lambda: section_memory(mem_n, args.seed, log),
    }
    spent = []
    for key in "12345":
        if key in args.sections:
            t0 = time.perf_counter()
            lines += sections[key]()
            spent.append(f"{key}: {time.perf_counter() - t0:.0f} s")
            log(f"section {spent[-1]}")
    try:
        la = " ".join(f"{v:.2f}" for v in os.getloadavg())
    except OSError:
        la = "n/a"
    lines += ["---", "",
              f"Total benchmark time {time.perf_counter() - t_start:.0f} s (sections "
              f"{', '.join(spent)}); load average at "
              f"end {la}.  Numbers are from one run on a possibly shared machine: treat them "
              "as preliminary."]
    if _src_state() != src0:
        lines.append("\n**Warning:** src/convexrope changed while the benchmark ran.")
    report = "\n".join(lines) + "\n"
    print(report)
    if args.out:
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(report)
        log(f"report written to {args.out}")


if __name__ == "__main__":
    main()
