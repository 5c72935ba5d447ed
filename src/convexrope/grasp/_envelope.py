"""Where a vertex contact's tip ray first meets the polygon: pocket
envelopes for many rays from one vertex, and a scan for a few.

A finger touching vertex ``v`` alone, approached along ``u``, can push its
tip on until the ray from ``v`` along ``u`` meets the part.  As for a
contact's shadow (Sec. VI, Fig. 7, :func:`convexrope.core.shooting.shoot`),
the ray either escapes through ``v``'s free arc or enters one of the two
pockets that the cardioid hull of ``v`` closes (Fig. 4), and its first hit
is on that pocket's chain.  :func:`vertex_end` answers it by the chain scan
of the core ray engine (:func:`convexrope.core.shooting.scan_ray`), or, when
a vertex has many candidate directions, from a *polar envelope* of each of
its pockets (:func:`vertex_envelopes`), built once in O(c log c) and queried
in O(log c).

Kernels take the bundles of :mod:`convexrope.grasp._bundles` and never
validate; the inner helpers take scalars.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from ..core.predicates import cross_xy
from ..core.shooting import crossing_first, scan_ray
from ._order import rel_cmp, sort_directions
from .codes import END_EDGE, END_ESCAPES, END_VERTEX, NO_ENVELOPE, ON_GROUP


@jit
def _envelope(X, Y, v, ref, chain, grp_of, out_gv, out_seg):
    """Polar envelope, seen from v, of the chain of edges chain[i] ->
    chain[i+1]: the directions v -> (chain vertex), sorted by angle from
    v -> ref and grouped when equal, are written to out_gv, and for each
    group the nearest edge (its start vertex) crossed by every ray just
    after that direction, or -1, to out_seg.  Returns (number of groups,
    nearest edge before the first group).

    Between two consecutive directions no ray meets a chain vertex, so the
    edges it crosses and their order along it are fixed; the chain's edges
    do not cross, so "nearer along the ray" is a fixed order of the edges
    active together: an angular sweep keeps them in an indexed heap."""
    c = chain.shape[0]
    vx = X[v]
    vy = Y[v]
    rx = X[ref]
    ry = Y[ref]
    srt = chain[sort_directions(np.full(c, vx), np.full(c, vy), X[chain], Y[chain],
                                True, vx, vy, rx, ry)]
    G = 0
    for i in range(c):
        x = srt[i]
        if i == 0 or rel_cmp(vx, vy, rx, ry, vx, vy, X[srt[i - 1]], Y[srt[i - 1]],
                             vx, vy, X[x], Y[x]) != 0:
            out_gv[G] = x
            G += 1
        grp_of[x] = G - 1
    # edges: start group, end group (CCW short way as seen from v)
    ne = c - 1
    e_st = np.empty(ne, np.int64)
    e_en = np.empty(ne, np.int64)
    e_wr = np.zeros(ne, np.bool_)
    cnt_in = np.zeros(G + 1, np.int64)
    cnt_out = np.zeros(G + 1, np.int64)
    for i in range(ne):
        a = chain[i]
        b = chain[i + 1]
        cr = cross_xy(vx, vy, X[a], Y[a], vx, vy, X[b], Y[b])
        if cr == 0:
            e_st[i] = -1
            e_en[i] = -1
            continue
        if cr > 0:
            ga = grp_of[a]
            gb = grp_of[b]
        else:
            ga = grp_of[b]
            gb = grp_of[a]
        e_st[i] = ga
        e_en[i] = gb
        e_wr[i] = ga > gb
        cnt_in[ga + 1] += 1
        cnt_out[gb + 1] += 1
    for g in range(G):
        cnt_in[g + 1] += cnt_in[g]
        cnt_out[g + 1] += cnt_out[g]
    ins = np.empty(max(cnt_in[G], 1), np.int64)
    outs = np.empty(max(cnt_out[G], 1), np.int64)
    fi = cnt_in[:G].copy()
    fo = cnt_out[:G].copy()
    for i in range(ne):
        if e_st[i] < 0:
            continue
        ins[fi[e_st[i]]] = i
        fi[e_st[i]] += 1
        outs[fo[e_en[i]]] = i
        fo[e_en[i]] += 1
    # heap of chain positions i (edge chain[i] -> chain[i+1]), nearest first
    heap = np.empty(max(ne, 1), np.int64)
    pos = np.full(max(ne, 1), -1, np.int64)
    size = 0
    for i in range(ne):
        if e_st[i] >= 0 and e_wr[i]:
            heap[size] = i
            pos[i] = size
            size += 1
            _heap_up_pos(X, Y, v, chain, heap, pos, size - 1)
    init = chain[heap[0]] if size > 0 else -1
    for g in range(G):
        for k in range(cnt_out[g], cnt_out[g + 1]):
            i = outs[k]
            p = pos[i]
            if p < 0:
                continue
            size -= 1
            pos[i] = -1
            if p != size:
                moved = heap[size]
                heap[p] = moved
                pos[moved] = p
                _heap_up_pos(X, Y, v, chain, heap, pos, p)
                _heap_down_pos(X, Y, v, chain, heap, pos, pos[moved], size)
        for k in range(cnt_in[g], cnt_in[g + 1]):
            i = ins[k]
            if pos[i] >= 0:
                continue
            heap[size] = i
            pos[i] = size
            size += 1
            _heap_up_pos(X, Y, v, chain, heap, pos, size - 1)
        out_seg[g] = chain[heap[0]] if size > 0 else -1
    for i in range(c):
        grp_of[chain[i]] = -1
    return G, init


@jit(inline="always")
def _nearer_pos(X, Y, v, chain, i1, i2):
    """Whether edge chain[i1] -> chain[i1+1] meets every ray from v that
    crosses both before edge chain[i2] -> chain[i2+1] does."""
    a1 = chain[i1]
    b1 = chain[i1 + 1]
    a2 = chain[i2]
    b2 = chain[i2 + 1]
    return crossing_first(X[v], Y[v], X[a1], Y[a1], X[b1], Y[b1], X[a2], Y[a2], X[b2], Y[b2])


@jit(inline="always")
def _heap_swap(heap, pos, i, k):
    """Swap heap slots i and k, keeping ``pos`` (edge -> slot) in step."""
    e = heap[i]
    heap[i] = heap[k]
    heap[k] = e
    pos[heap[i]] = i
    pos[heap[k]] = k


@jit
def _heap_up_pos(X, Y, v, chain, heap, pos, k):
    """Sift heap[k] up; ``pos`` maps an edge to its heap slot."""
    while k > 0:
        p = (k - 1) >> 1
        if _nearer_pos(X, Y, v, chain, heap[k], heap[p]):
            _heap_swap(heap, pos, k, p)
            k = p
        else:
            break


@jit
def _heap_down_pos(X, Y, v, chain, heap, pos, k, size):
    """Sift heap[k] down among the first ``size`` slots."""
    while True:
        c = 2 * k + 1
        if c >= size:
            break
        if c + 1 < size and _nearer_pos(X, Y, v, chain, heap[c + 1], heap[c]):
            c += 1
        if _nearer_pos(X, Y, v, chain, heap[c], heap[k]):
            _heap_swap(heap, pos, k, c)
            k = c
        else:
            break


@jit
def _walk_chain(nxt, first, last, n, buf):
    """Write the chain first -> nxt[first] -> ... -> last to buf; return its
    length."""
    k = 0
    x = first
    while True:
        buf[k] = x
        k += 1
        if x == last or k > n:
            break
        x = nxt[x]
    return k


@jit
def pocket_length(pos, first, last, n):
    """Number of vertices of the chain first -> ... -> last (CCW walk), from
    the CCW positions ``pos``."""
    return (pos[last] - pos[first]) % n + 1


@jit
def vertex_envelopes(P, v, W):
    """Polar envelopes (see :func:`_envelope`) of both pockets of v, written
    to the work arrays ``W`` (:class:`~convexrope.grasp._bundles.EnvelopeWork`):
    pocket 0 the chain src_c[v] .. prv[v] (closed by the ccw rope segment),
    pocket 1 the chain nxt[v] .. src_w[v].  Directions are measured from
    v -> prv[v].  Returns (G0, init0, G1, init1); G = ``NO_ENVELOPE`` for an
    empty pocket."""
    X = P.X
    Y = P.Y
    nxt = P.nxt
    prv = P.prv
    src_c = P.src_c
    src_w = P.src_w
    chain_buf = W.chain
    n = X.shape[0]
    out = np.full(4, NO_ENVELOPE, np.int64)
    for side in range(2):
        if side == 0:
            f = src_c[v]
            l_ = prv[v]
        else:
            f = nxt[v]
            l_ = src_w[v]
        if f == l_:
            continue
        c = _walk_chain(nxt, f, l_, n, chain_buf)
        if side == 0:
            G, i0 = _envelope(X, Y, v, prv[v], chain_buf[:c], W.group_of, W.dirs0, W.seg0)
        else:
            G, i0 = _envelope(X, Y, v, prv[v], chain_buf[:c], W.group_of, W.dirs1, W.seg1)
        out[2 * side] = G
        out[2 * side + 1] = i0
    return out[0], out[1], out[2], out[3]


@jit
def _pocket_query(X, Y, v, ref, dq, dh, gv, seg, G, init):
    """Nearest chain edge (start vertex) crossed by the ray from v with
    direction p_dh - p_dq, from an envelope with G groups; -2 when the
    direction is exactly a group direction (``ON_GROUP``: the caller scans),
    -1 if none."""
    vx = X[v]
    vy = Y[v]
    rx = X[ref]
    ry = Y[ref]
    a = 0
    b = G
    while a < b:
        mid = (a + b) >> 1
        x = gv[mid]
        if rel_cmp(vx, vy, rx, ry, vx, vy, X[x], Y[x], X[dq], Y[dq], X[dh], Y[dh]) < 0:
            a = mid + 1
        else:
            b = mid
    if a < G:
        x = gv[a]
        if rel_cmp(vx, vy, rx, ry, vx, vy, X[x], Y[x], X[dq], Y[dq], X[dh], Y[dh]) == 0:
            return ON_GROUP
    if a == 0:
        return init
    return seg[a - 1]


@jit(inline="always")
def _scan_pocket(X, Y, CX, CY, pos, order, nxt, v, dq, dh, first, last):
    """First hit of the ray from v (direction p_dh - p_dq) with the chain
    first -> nxt[first] -> ... -> last (a CCW walk, first != last): the core
    ray engine on the CCW-ordered coordinates ``CX, CY`` (positions ``pos``,
    their inverse ``order``).  Returns (kind, a, b): kind ``END_ESCAPES``
    none, ``END_VERTEX`` vertex a, ``END_EDGE`` a proper crossing of edge
    (a, b)."""
    k, t, _ = scan_ray(CX, CY, X[v], Y[v], X[dq], Y[dq], X[dh], Y[dh], pos[first], pos[last])
    if k == END_VERTEX:
        return END_VERTEX, order[t], -1
    if k == END_EDGE:
        a = order[t]
        return END_EDGE, a, nxt[a]
    return END_ESCAPES, -1, -1


@jit(inline="always")
def vertex_end_arrays(X, Y, CX, CY, pos, order, nxt, prv, src_c, src_w, v, dq, dh,
                      gv0, seg0, G0, init0, gv1, seg1, G1, init1):
    """:func:`vertex_end` on the fields of the bundles, for the per-candidate
    loop of :func:`convexrope.grasp._evaluate.evaluate`: the polygon's
    arrays (fields of :class:`~convexrope.grasp._bundles.PolygonData`) and
    each pocket's envelope (``dirs``, ``seg`` of
    :class:`~convexrope.grasp._bundles.EnvelopeWork`, its count and initial
    edge).  Inlined, like :func:`_scan_pocket`: a call that passes many
    arrays costs a reference count taken and dropped on each, once per
    candidate; reading a bundle's field inside the loop costs the same, so
    the hot path reads the fields once and passes the arrays themselves."""
    a = prv[v]
    b = nxt[v]
    s = src_c[v]
    s2 = src_w[v]
    vx = X[v]
    vy = Y[v]
    c0 = rel_cmp(vx, vy, X[a], Y[a], X[dq], Y[dq], X[dh], Y[dh], vx, vy, X[s], Y[s])
    if c0 < 0:
        if G0 >= 0:
            e = _pocket_query(X, Y, v, a, dq, dh, gv0, seg0, G0, init0)
            if e >= 0:
                return END_EDGE, e, nxt[e]
        return _scan_pocket(X, Y, CX, CY, pos, order, nxt, v, dq, dh, s, a)
    if c0 == 0:
        return END_VERTEX, s, -1
    c1 = rel_cmp(vx, vy, X[a], Y[a], X[dq], Y[dq], X[dh], Y[dh], vx, vy, X[s2], Y[s2])
    if c1 < 0:
        return END_ESCAPES, -1, -1
    if c1 == 0:
        return END_VERTEX, s2, -1
    if G1 >= 0:
        e = _pocket_query(X, Y, v, a, dq, dh, gv1, seg1, G1, init1)
        if e >= 0:
            return END_EDGE, e, nxt[e]
    return _scan_pocket(X, Y, CX, CY, pos, order, nxt, v, dq, dh, b, s2)


@jit
def vertex_end(P, v, dq, dh, W, G0, init0, G1, init1):
    """Where the tip of a finger touching vertex v alone, with approach
    direction p_dh - p_dq, first meets the polygon beyond v: (kind, a, b) with
    kind ``END_ESCAPES`` never, ``END_VERTEX`` vertex a, ``END_EDGE`` inside
    edge (a, b).

    The approach lies strictly inside v's exterior wedge; if it lies in v's
    free arc the ray escapes; otherwise it enters one of the two pockets
    closed by the cardioid hull of v (Fig. 4) and its first hit is on that
    pocket's chain (the argument of :func:`convexrope.core.shooting.shoot`):
    looked up in the pocket's envelope in ``W`` when there is one (G0, G1 not
    ``NO_ENVELOPE``: the counts and initial edges :func:`vertex_envelopes`
    returned), else scanned edge by edge (:func:`vertex_end_arrays`)."""
    return vertex_end_arrays(P.X, P.Y, P.CX, P.CY, P.pos, P.order, P.nxt, P.prv, P.src_c,
                             P.src_w, v, dq, dh, W.dirs0, W.seg0, G0, init0, W.dirs1, W.seg1,
                             G1, init1)
