"""Shadows from shortest path trees: the worst-case O(n log n) shadow step.

Inside one pocket of the hull (its chain from hull boundary vertex ``ha``
to the next one, ``hz``, closed by the lid), a contact's CCW rope is the
taut path to ``ha``: the shortest path in the pocket, so its CCW source is
its parent in the pocket's shortest path tree from ``ha``
(``docs/algorithm.md``, "Shadows from shortest path trees").  The shadow ray
extends the tree edge (source, contact); the chain vertices beyond it are
exactly the contact's descendants, a run of the chain next to the contact,
so the ray's first hit is

* the contact's child on the ray, if it has one (a vertex hit), else
* the edge just past the run of its descendants (ahead of the contact or
  behind it).

The tree comes from the funnel algorithm (Lee and Preparata 1984; Guibas,
Hershberger, Leven, Sharir and Tarjan 1987) over an exact triangulation of
the pocket (:mod:`convexrope.core.triangulate`), walking the dual tree depth
first with the funnel in one array: a child funnel is a contiguous part of
its parent's plus one new vertex at one end, written on entry and undone on
exit, so each triangle costs one binary search for the tangent.  In all
O(n log n), worst case, with exact orientation tests only.

Kernels take arrays and never validate; the shell (the fast shadow step of
:mod:`convexrope.core.raycast`) uses an answer only where the tree parent is
the rope's source, and the tests compare every answer with the exact
engines.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from .predicates import dot_xy, orient_xy
from .triangulate import triangulate


@jit
def _beyond(px, py, buf, i, v):
    """Whether the funnel edge ``(buf[i], buf[i+1])`` has ``v`` on its right
    or on its line: on the chain from ``buf[lo]`` to the apex the shortest
    path to ``v`` passes ``buf[i]``; on the chain from the apex to
    ``buf[hi]`` it passes ``buf[i+1]`` (with a collinear vertex counted as
    passed: the nearest source, as the rope pass has it)."""
    a = buf[i]
    b = buf[i + 1]
    return orient_xy(px[a], py[a], px[b], py[b], px[v], py[v]) <= 0


@jit
def _tangent(px, py, buf, lo, hi, ap, v):
    """Position in the funnel ``buf[lo..hi]`` (apex at ``ap``) of the vertex
    the shortest path to ``v`` leaves the funnel from.  On the chain
    ``lo..ap`` the edges :func:`_beyond` says pass are a suffix, on the chain
    ``ap..hi`` a prefix (the chains are concave): two binary searches."""
    if ap > lo and _beyond(px, py, buf, ap - 1, v):
        a = lo
        b = ap - 1  # the first passing edge is in [a, b]
        while a < b:
            mid = (a + b) // 2
            if _beyond(px, py, buf, mid, v):
                b = mid
            else:
                a = mid + 1
        return a
    if hi > ap and _beyond(px, py, buf, ap, v):
        a = ap + 1
        b = hi  # the first edge that does not pass is in [a, hi), else hi
        while a < b:
            mid = (a + b) // 2
            if _beyond(px, py, buf, mid, v):
                a = mid + 1
            else:
                b = mid
        return a
    return ap


@jit
def _neighbours(tri, m):
    """For every directed triangle edge (slot ``3 t + k``: from ``tri[t, k]``
    to ``tri[t, k + 1]``), the slot of the same edge in the triangle across
    it, or -1 on the polygon's boundary."""
    nt = tri.shape[0]
    keys = np.empty(3 * nt, np.int64)
    for t in range(nt):
        for k in range(3):
            keys[3 * t + k] = tri[t, k] * m + tri[t, (k + 1) % 3]
    srt = np.argsort(keys, kind="mergesort")
    sk = keys[srt]
    nb = np.full(3 * nt, -1, np.int64)
    for t in range(nt):
        for k in range(3):
            twin = tri[t, (k + 1) % 3] * m + tri[t, k]
            p = np.searchsorted(sk, twin)
            if p < 3 * nt and sk[p] == twin:
                nb[3 * t + k] = srt[p]
    return nb


@jit
def _push(st, sp, typ, a, b, c, d, e, f):
    st[sp, 0] = typ
    st[sp, 1] = a
    st[sp, 2] = b
    st[sp, 3] = c
    st[sp, 4] = d
    st[sp, 5] = e
    st[sp, 6] = f
    return sp + 1


@jit
def pocket_tree(px, py, tri, src):
    """Shortest path tree from vertex ``src`` of the CCW simple polygon
    ``px, py`` with triangles ``tri``: ``(parent, order)``, the parent of
    every vertex (-1 for ``src``) and the vertices in the order found
    (every parent before its children)."""
    m = px.shape[0]
    nb = _neighbours(tri, m)
    parent = np.full(m, -1, np.int64)
    order = np.empty(m, np.int64)
    t0 = 0
    k0 = 0
    for t in range(tri.shape[0]):
        for k in range(3):
            if tri[t, k] == src:
                t0 = t
                k0 = k
    a = tri[t0, (k0 + 1) % 3]
    b = tri[t0, (k0 + 2) % 3]
    parent[a] = src
    parent[b] = src
    order[0] = src
    order[1] = a
    order[2] = b
    found = 3
    buf = np.empty(2 * m + 8, np.int64)
    c0 = m + 4
    # frames: (0, slot, lo, hi, apex, pos, val) enter the triangle of
    # ``slot`` with funnel buf[lo..hi] after writing val at pos;
    # (1, pos, val) undo a write
    st = np.empty((3 * m + 12, 7), np.int64)
    seen = np.zeros(tri.shape[0], np.bool_)
    seen[t0] = True
    for root in range(3):
        sp = 0
        if root == 0:
            s = nb[3 * t0 + (k0 + 1) % 3]  # across (a, b): funnel b, src, a
            if s < 0:
                continue
            buf[c0 - 1] = b
            buf[c0] = src
            buf[c0 + 1] = a
            sp = _push(st, sp, 0, s, c0 - 1, c0 + 1, c0, -1, 0)
        elif root == 1:
            s = nb[3 * t0 + k0]  # across (src, a): funnel a, src
            if s < 0:
                continue
            buf[c0] = a
            buf[c0 + 1] = src
            sp = _push(st, sp, 0, s, c0, c0 + 1, c0 + 1, -1, 0)
        else:
            s = nb[3 * t0 + (k0 + 2) % 3]  # across (b, src): funnel src, b
            if s < 0:
                continue
            buf[c0] = src
            buf[c0 + 1] = b
            sp = _push(st, sp, 0, s, c0, c0 + 1, c0, -1, 0)
        while sp > 0:
            sp -= 1
            if st[sp, 0] == 1:
                buf[st[sp, 1]] = st[sp, 2]
                continue
            slot = st[sp, 1]
            lo = st[sp, 2]
            hi = st[sp, 3]
            ap = st[sp, 4]
            pos = st[sp, 5]
            val = st[sp, 6]
            if pos >= 0:
                # (this frame's row is free now: the undo takes it)
                sp = _push(st, sp, 1, pos, buf[pos], 0, 0, 0, 0)
                buf[pos] = val
            t = slot // 3
            k = slot % 3
            v = tri[t, (k + 2) % 3]
            if seen[t] or found >= m or v == src or parent[v] >= 0:
                # (never for a triangulation; a broken one stops here, so
                # that the arrays are never overrun)
                continue
            seen[t] = True
            ti = _tangent(px, py, buf, lo, hi, ap, v)
            parent[v] = buf[ti]
            order[found] = v
            found += 1
            # the triangle's edge (v, u): the child funnel buf[lo..ti], v
            s1 = nb[3 * t + (k + 2) % 3]
            if s1 >= 0:
                sp = _push(st, sp, 0, s1, lo, ti + 1, ap if ti >= ap else ti, ti + 1, v)
            # its edge (w, v): the child funnel v, buf[ti..hi]
            s2 = nb[3 * t + (k + 1) % 3]
            if s2 >= 0:
                sp = _push(st, sp, 0, s2, ti - 1, hi, ti if ti >= ap else ap, ti - 1, v)
    return parent, order[:found].copy()


@jit
def _pocket_shadows(x, y, ha, m, par, kind, idx):
    """Shadows of the chain vertices of the pocket of ``m`` vertices from
    ``ha`` (indices cyclic in the CCW polygon ``x, y`` of ``n + 1`` rows):
    fills ``par`` (the tree parent), ``kind`` and ``idx`` (2 and the vertex,
    3 and the edge, or -1 where the tree gives no answer) for its inner
    vertices."""
    n = x.shape[0] - 1
    # the pocket counterclockwise: the chain from hz back to ha, then the lid
    px = np.empty(m, np.float64)
    py = np.empty(m, np.float64)
    for i in range(m):
        g = (ha + m - 1 - i) % n
        px[i] = x[g]
        py[i] = y[g]
    tri = triangulate(px, py)
    if tri.shape[0] > 0 and tri[0, 0] < 0:  # pragma: no cover - a simple pocket
        return
    tpar, order = pocket_tree(px, py, tri, m - 1)
    # chain positions: vertex i of the pocket is chain position m - 1 - i
    dmin = np.empty(m, np.int64)
    dmax = np.empty(m, np.int64)
    onray = np.full(m, -1, np.int64)
    for i in range(m):
        dmin[i] = m - 1 - i
        dmax[i] = m - 1 - i
    for q in range(order.shape[0] - 1, 0, -1):
        v = order[q]
        p = tpar[v]
        if dmin[v] < dmin[p]:
            dmin[p] = dmin[v]
        if dmax[v] > dmax[p]:
            dmax[p] = dmax[v]
        pp = tpar[p]
        if pp >= 0 and orient_xy(px[pp], py[pp], px[p], py[p], px[v], py[v]) == 0 and dot_xy(
                px[pp], py[pp], px[p], py[p], px[p], py[p], px[v], py[v]) > 0:
            onray[p] = v
    for c in range(1, m - 1):
        i = m - 1 - c
        g = (ha + c) % n
        par[g] = (ha + m - 1 - tpar[i]) % n
        if onray[i] >= 0:
            kind[g] = 2
            idx[g] = (ha + m - 1 - onray[i]) % n
        elif dmin[i] == c and c < dmax[i] < m - 1:
            kind[g] = 3  # ahead: the edge after the last descendant
            idx[g] = (ha + dmax[i]) % n
        elif dmax[i] == c and 0 < dmin[i] < c:
            kind[g] = 3  # behind: the edge before the first descendant
            idx[g] = (ha + dmin[i] - 1) % n


@jit
def tree_answers(n, h):
    """Empty answer arrays for :func:`spm_lookup`, one row per sense:
    ``(par, kind, idx)``, each ``(2, n)`` and -1, and ``done``, ``(2, h)``
    and false, for a polygon of ``n`` vertices with ``h`` hull boundary
    vertices."""
    par = np.full((2, n), -1, np.int64)
    kind = np.full((2, n), -1, np.int64)
    idx = np.full((2, n), -1, np.int64)
    done = np.zeros((2, h), np.bool_)
    return par, kind, idx, done


@jit
def pocket_of(hb, u, n):
    """The pocket of vertex ``u``: the ``t`` with ``hb[t] <= u < hb[t + 1]``
    (the last pocket runs from ``hb[-1]`` to ``hb[0] + n``, so it also holds
    the vertices before ``hb[0]``)."""
    lo = 0
    hi = hb.shape[0] - 1
    if u < hb[0]:
        return hi
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if hb[mid] <= u:
            lo = mid
        else:
            hi = mid - 1
    return lo


@jit
def spm_lookup(x, y, hb, u, par, kind, idx, done):
    """The shortest-path-tree answer for vertex ``u`` of the CCW polygon
    ``x, y`` (``n + 1`` rows) whose hull boundary is ``hb`` (ascending):
    ``(par, kind, idx)``, the tree parent (-1 for a hull boundary vertex)
    and the hit that the ray from the parent through ``u`` meets first
    (kind 2: vertex ``idx``; 3: inside edge ``idx``; -1: no answer).  The
    pocket of ``u`` is computed on first need, once (``done`` per pocket;
    ``par``, ``kind`` and ``idx`` per vertex, -1 at first: one row of
    :func:`tree_answers`)."""
    n = x.shape[0] - 1
    t = pocket_of(hb, u, n)
    if not done[t]:
        done[t] = True
        ha = hb[t]
        hz = hb[t + 1] if t + 1 < hb.shape[0] else hb[0] + n
        if hz - ha >= 2:
            _pocket_shadows(x, y, ha, hz - ha + 1, par, kind, idx)
    return par[u], kind[u], idx[u]
