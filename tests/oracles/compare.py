"""Compare a :class:`convexrope.Ropes` result with the brute-force oracle."""

from __future__ import annotations

import math

import numpy as np
from naive import oracle


def disagreements(points, r, o=None) -> list[str]:
    """Every field of ``r`` checked against :func:`naive.oracle`; returns the
    list of differences (empty when they agree)."""
    if o is None:
        o = oracle(points)
    out: list[str] = []
    n = o["n"]
    if r.n != n:
        return [f"n {r.n} != {n}"]
    if r.hull.tolist() != list(o["hull"]):
        out.append(f"hull {r.hull.tolist()} != {o['hull']}")
    if sorted(r.hull_boundary.tolist()) != sorted(o["hull_boundary"]):
        out.append(f"hull_boundary {sorted(r.hull_boundary.tolist())} != {o['hull_boundary']}")
    vis = [bool(v) for v in r.visible]
    if vis != list(o["visible"]):
        bad = [j for j in range(n) if vis[j] != o["visible"][j]]
        out.append(f"visible differs at {bad} (engine {[vis[j] for j in bad]})")
    for name in ("ccw_source", "cw_source"):
        mine = getattr(r, name).tolist()
        if mine != list(o[name]):
            bad = [j for j in range(n) if mine[j] != o[name][j]]
            out.append(
                f"{name} differs at {bad}: engine {[mine[j] for j in bad]} "
                f"oracle {[o[name][j] for j in bad]}"
            )
    if out:
        return out
    V = np.asarray(r.vertices, dtype=float)
    scale = float(np.abs(V).max()) or 1.0
    for sense, sh in (("ccw", r.ccw_shadow), ("cw", r.cw_shadow)):
        for j in range(n):
            if not o["visible"][j]:
                if sh.edge[j] != -1 or not math.isnan(sh.clearance[j]):
                    out.append(f"{sense} shadow set for hidden vertex {j}")
                continue
            rec = o["shadow"][sense][j]
            if rec["point"] is None:
                if sh.edge[j] != -1 or not math.isinf(sh.clearance[j]):
                    out.append(
                        f"{sense} shadow of {j}: oracle escapes, engine edge {sh.edge[j]} "
                        f"clearance {sh.clearance[j]}"
                    )
                continue
            if int(sh.edge[j]) not in rec["edges"]:
                out.append(
                    f"{sense} shadow of {j}: engine edge {sh.edge[j]}, "
                    f"oracle {sorted(rec['edges'])}"
                )
                continue
            want = math.sqrt(float(rec["clearance2"]))
            got = float(sh.clearance[j])
            if not math.isclose(got, want, rel_tol=1e-9, abs_tol=1e-12 * scale):
                out.append(f"{sense} clearance of {j}: engine {got}, oracle {want}")
            px, py = float(rec["point"][0]), float(rec["point"][1])
            if not (
                math.isclose(sh.point[j][0], px, rel_tol=1e-9, abs_tol=1e-12 * scale)
                and math.isclose(sh.point[j][1], py, rel_tol=1e-9, abs_tol=1e-12 * scale)
            ):
                out.append(f"{sense} hit point of {j}: engine {sh.point[j]}, oracle {(px, py)}")
    for j in range(n):
        if not o["visible"][j]:
            continue
        u0, u1 = o["arc"][j]
        for got, u in ((r.arc_start[j], u0), (r.arc_end[j], u1)):
            d = np.array([float(u[0]), float(u[1])])
            d /= np.hypot(*d)
            if not np.allclose(got, d, rtol=0, atol=1e-12):
                out.append(f"arc of {j}: engine {got}, oracle {d}")
    return out
