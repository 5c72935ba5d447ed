"""Kernels between the caller's polygon and the internal one (no validation).

:func:`scan_input` and :func:`build_internal` serve the validation shell
(:mod:`convexrope.core.validate`); :func:`contacts`, :func:`compact` and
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
def compact(order, input_ccw, ccw, cw, vis, js, kind_c, idx_c, kind_w, idx_w, itype):
    """What the lean result stores, in the caller's numbering, from the
    internal results (``kind_w``/``idx_w`` are the CW-sense shooting results
    on the mirrored polygon, mapped back here).

    Returns ``(visible, sources, partial, hit_kind, hit_edge)``:
    ``sources`` (2, n) the CCW and CW sources of visible vertices (-1
    elsewhere); ``partial`` (m, 3) rows ``(vertex, raw ccw, raw cw)`` for the
    hidden vertices on which the paper's arrays hold a partial rope;
    ``hit_kind`` (2, n) int8 the shooting kind (-1 hidden, 0 escapes, 1
    clearance 0, 2 vertex, 3 inside an edge); ``hit_edge`` (2, n) the
    reported shadow edge (the vertex for kind 2).  Indices have dtype
    ``itype`` (int32 when n allows).  Floats are derived lazily by
    :mod:`convexrope.core.result` from these.
    """
    n = order.shape[0]
    visible = np.zeros(n, np.bool_)
    sources = np.full((2, n), -1, itype)
    hit_kind = np.full((2, n), -1, np.int8)
    hit_edge = np.full((2, n), -1, itype)
    m = 0
    for t in range(n):
        if not vis[t] and (ccw[t] >= 0 or cw[t] >= 0):
            m += 1
    partial = np.empty((m, 3), itype)
    m = 0
    for t in range(n):
        c = order[t]
        if vis[t]:
            visible[c] = True
            sources[0, c] = order[ccw[t]]
            sources[1, c] = order[cw[t]]
        elif ccw[t] >= 0 or cw[t] >= 0:
            partial[m, 0] = c
            partial[m, 1] = order[ccw[t]] if ccw[t] >= 0 else -1
            partial[m, 2] = order[cw[t]] if cw[t] >= 0 else -1
            m += 1
    for q in range(js.shape[0]):
        t = js[q]
        c = order[t]
        for sense in range(2):
            if sense == 0:
                kind = kind_c[q]
                idx = idx_c[q]
            else:
                kind = kind_w[q]
                idx = idx_w[q]
                # mirrored polygon index -> internal index
                if kind == 2:
                    idx = (n - idx) % n
                elif kind == 3:
                    idx = (n - idx - 1) % n
                elif kind == 1:
                    idx = (t - 1) % n
            hit_kind[sense, c] = kind
            if kind == 1 or kind == 3:
                hit_edge[sense, c] = order[idx] if input_ccw else order[(idx + 1) % n]
            elif kind == 2:
                hit_edge[sense, c] = order[idx]
    return visible, sources, partial, hit_kind, hit_edge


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
