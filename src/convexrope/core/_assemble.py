"""Kernels between the caller's polygon and the internal one (no validation).

:func:`scan_input` and :func:`build_internal` serve the validation shell
(:mod:`convexrope.core.validate`); :func:`contacts`, :func:`assemble` and
:func:`hull_corners` map the passes' internal results back to the caller's
numbering for :mod:`convexrope.core.analysis`.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from .predicates import cross_xy, dot_xy, orient_xy


@jit(nogil=True)
def scan_input(px, py):
    """One pass over the caller's coordinates for the validation shell.

    Returns ``(bad, dup, amax, amin_nz, lexmin)``: the first vertex with a
    non-finite coordinate (or -1); the first ``k`` whose successor repeats it
    (or -1); the largest coordinate magnitude; the smallest non-zero one
    (``inf`` if none); the lexicographically smallest vertex (min x, then
    min y; the first such in the caller's order).
    """
    n = px.shape[0]
    bad = -1
    dup = -1
    amax = 0.0
    amin = np.inf
    lex = 0
    for k in range(n):
        xk = px[k]
        yk = py[k]
        if not (np.isfinite(xk) and np.isfinite(yk)):
            if bad < 0:
                bad = k
            continue
        ax = abs(xk)
        ay = abs(yk)
        if ax > amax:
            amax = ax
        if ay > amax:
            amax = ay
        if ax != 0.0 and ax < amin:
            amin = ax
        if ay != 0.0 and ay < amin:
            amin = ay
        if xk < px[lex] or (xk == px[lex] and yk < py[lex]):
            lex = k
        k1 = k + 1 if k + 1 < n else 0
        if dup < 0 and xk == px[k1] and yk == py[k1]:
            dup = k
    return bad, dup, amax, amin, lex


@jit(nogil=True)
def build_internal(px, py, order):
    """The internal CCW polygon (x, y) and its mirrored reversal (xq, yq)
    from the scaled coordinates in the caller's order,
    each of length n + 1 with the closing copy of vertex 0."""
    n = order.shape[0]
    x = np.empty(n + 1)
    y = np.empty(n + 1)
    xq = np.empty(n + 1)
    yq = np.empty(n + 1)
    for t in range(n):
        c = order[t]
        x[t] = px[c]
        y[t] = py[c]
    x[n] = x[0]
    y[n] = y[0]
    for q in range(n):
        t = n - q if q > 0 else 0
        xq[q] = x[t]
        yq[q] = -y[t]
    xq[n] = xq[0]
    yq[n] = yq[0]
    return x, y, xq, yq


@jit(nogil=True)
def contacts(x, y, src_p, src_q):
    """Internal CCW and CW sources (CW ones mapped back from the mirrored
    polygon) and the visible contacts.

    A vertex is visible when it has both sources (Sec. III) *and* its free
    arc is not empty.  The second condition is ours: on degenerate input
    (rope segments running along collinear edges, e.g. on integer grids) the
    algorithm can leave both sources on a hidden vertex with both pointing
    the same way, an empty arc.
    """
    n = src_p.shape[0] - 1
    ccw = np.empty(n, np.int64)
    cw = np.empty(n, np.int64)
    vis = np.zeros(n, np.bool_)
    m = 0
    for t in range(n):
        ccw[t] = src_p[t]
        q = n - t if t > 0 else 0
        sq = src_q[q]
        cw[t] = (n - sq) % n if sq >= 0 else -1
        if ccw[t] >= 0 and cw[t] >= 0:
            a = ccw[t]
            b = cw[t]
            if not (
                cross_xy(x[t], y[t], x[a], y[a], x[t], y[t], x[b], y[b]) == 0
                and dot_xy(x[t], y[t], x[a], y[a], x[t], y[t], x[b], y[b]) > 0
            ):
                vis[t] = True
                m += 1
    js = np.empty(m, np.int64)
    k = 0
    for t in range(n):
        if vis[t]:
            js[k] = t
            k += 1
    return ccw, cw, vis, js


@jit(nogil=True)
def assemble(x, y, px, py, inv1, inv2, order, input_ccw, ccw, cw, vis, js,
             kind_c, idx_c, kind_w, idx_w):
    """Everything in the caller's numbering, from the internal results.

    ``kind_w``/``idx_w`` are the CW-sense shooting results on the mirrored
    polygon; they are mapped back here.  Reported floats (unit vectors, hit
    points, clearances) are computed on the internal, power-of-two scaled
    coordinates ``x, y`` (no overflow or underflow) and scaled back by
    ``inv1 * inv2`` in two exact steps; vertices are reported with the
    caller's own coordinates ``px, py``.
    """
    n = order.shape[0]
    visible = np.zeros(n, np.bool_)
    raw_ccw = np.full(n, -1, np.int64)
    raw_cw = np.full(n, -1, np.int64)
    for t in range(n):
        c = order[t]
        if ccw[t] >= 0:
            raw_ccw[c] = order[ccw[t]]
        if cw[t] >= 0:
            raw_cw[c] = order[cw[t]]
        visible[c] = vis[t]
    ccw_source = np.full(n, -1, np.int64)
    cw_source = np.full(n, -1, np.int64)
    for c in range(n):
        if visible[c]:
            ccw_source[c] = raw_ccw[c]
            cw_source[c] = raw_cw[c]
    arc0 = np.full((n, 2), np.nan)
    arc1 = np.full((n, 2), np.nan)
    sh_edge = np.full((2, n), -1, np.int64)
    sh_vertex = np.full((2, n), -1, np.int64)
    sh_point = np.full((2, n, 2), np.nan)
    sh_clear = np.full((2, n), np.nan)
    for q in range(js.shape[0]):
        t = js[q]
        c = order[t]
        jx = x[t]
        jy = y[t]
        for sense in range(2):
            if sense == 0:
                src = ccw[t]
                kind = kind_c[q]
                idx = idx_c[q]
            else:
                src = cw[t]
                kind = kind_w[q]
                idx = idx_w[q]
                # mirrored polygon index -> internal index
                if kind == 2:
                    idx = (n - idx) % n
                elif kind == 3:
                    idx = (n - idx - 1) % n
                elif kind == 1:
                    idx = (t - 1) % n
            dx = x[src] - jx
            dy = y[src] - jy
            ln = np.sqrt(dx * dx + dy * dy)
            if ln == 0.0:  # only on untrusted non-simple input (validate=False)
                ln = np.nan
            if sense == 0:
                arc0[c, 0] = dx / ln
                arc0[c, 1] = dy / ln
            else:
                arc1[c, 0] = dx / ln
                arc1[c, 1] = dy / ln
            if kind == 0:
                sh_clear[sense, c] = np.inf
                continue
            if kind == 1:
                e = idx
                sh_edge[sense, c] = order[e] if input_ccw else order[(e + 1) % n]
                sh_point[sense, c, 0] = px[c]
                sh_point[sense, c, 1] = py[c]
                sh_clear[sense, c] = 0.0
                continue
            if kind == 2:
                v = order[idx]
                sh_edge[sense, c] = v
                sh_vertex[sense, c] = v
                sh_point[sense, c, 0] = px[v]
                sh_point[sense, c, 1] = py[v]
                hx = x[idx]
                hy = y[idx]
            else:
                e = idx
                e1 = (e + 1) % n
                sh_edge[sense, c] = order[e] if input_ccw else order[e1]
                # intersection of line (src, j) with edge (e, e1), in floats
                sx = x[src]
                sy = y[src]
                ux = jx - sx
                uy = jy - sy
                oa = ux * (y[e] - sy) - uy * (x[e] - sx)
                ob = ux * (y[e1] - sy) - uy * (x[e1] - sx)
                tt = oa / (oa - ob)
                if tt < 0.0:
                    tt = 0.0
                elif tt > 1.0:
                    tt = 1.0
                hx = x[e] + tt * (x[e1] - x[e])
                hy = y[e] + tt * (y[e1] - y[e])
                sh_point[sense, c, 0] = hx * inv1 * inv2
                sh_point[sense, c, 1] = hy * inv1 * inv2
            ddx = hx - jx
            ddy = hy - jy
            sh_clear[sense, c] = np.sqrt(ddx * ddx + ddy * ddy) * inv1 * inv2
    return (
        visible, ccw_source, cw_source, raw_ccw, raw_cw, arc0, arc1,
        sh_edge, sh_vertex, sh_point, sh_clear,
    )


@jit(nogil=True)
def hull_corners(x, y, hull):
    """Mask of the strict corners among the hull-boundary vertices."""
    m = hull.shape[0]
    out = np.ones(m, np.bool_)
    if m < 3:
        return out
    for t in range(m):
        a = hull[t - 1] if t > 0 else hull[m - 1]
        b = hull[t]
        c = hull[t + 1] if t + 1 < m else hull[0]
        out[t] = orient_xy(x[a], y[a], x[b], y[b], x[c], y[c]) != 0
    return out
