"""Exact triangulation of a simple polygon in O(n log n), worst case.

The shortest path trees of :mod:`convexrope.core.spm` run the funnel
algorithm over a triangulation of each pocket of the hull.  This module
gives that triangulation with the textbook two steps (M. de Berg et al.,
*Computational Geometry*, ch. 3; Garey, Johnson, Preparata and Tarjan 1978):

1. :func:`_monotone_diagonals`: a sweep in the lexicographic order of the
   vertices, by ``(x, y)`` (a vertical sweep line tilted by an
   infinitesimal angle, so no two vertices are swept at once), adds a
   diagonal at every split and merge vertex, which cuts the polygon into
   pieces monotone in that order.  The sweep status holds the edges with the
   interior just above them, ordered from below to above, in a scapegoat
   tree: deterministic, O(log n) amortized per operation with plain binary
   search tree code, and no rotations (:func:`_sg_insert`,
   :func:`_sg_delete`, :func:`_sg_below`).
2. :func:`_monotone_triangles`: each piece, traced from the diagonals
   sorted by angle around their vertices, is triangulated by the stack
   algorithm in linear time.

Why by hand: the funnel algorithm needs the triangles inside a numba
kernel, on the exact predicates of :mod:`convexrope.core.predicates`, with
a worst-case bound.  shapely's ``constrained_delaunay_triangles`` (GEOS)
and ``mapbox_earcut`` clip ears (quadratic in the worst case, floating
point), and Shewchuk's Triangle inserts segments incrementally (no
O(n log n) bound for a polygon's edges) and cannot be called from a kernel.

Every decision is the exact sign of an orientation or a comparison of raw
coordinates; the vertices must be distinct points of a simple polygon in
counterclockwise order, with positive area (which the pockets of a simple
ring are).  Kernels take arrays and never validate, but a broken input
(clockwise, self-crossing) gives rows of -1 or triangles the tests' exact
check refuses, never a crash or a hang; the tests check every result
exactly (`tests/core/test_triangulate.py`).
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from .predicates import orient_xy
from .simple import _lex_order

# vertex types of the sweep (de Berg et al., sec. 3.2), in the lexicographic
# order: both neighbours later (start: convex, split: reflex), both earlier
# (end: convex, merge: reflex), one of each (regular)
_START = 0
_SPLIT = 1
_END = 2
_MERGE = 3
_REGULAR = 4


# ---------------------------------------------------------------------------
# The sweep status: a scapegoat tree of edges (node k is edge k)
# ---------------------------------------------------------------------------


@jit
def _sg_above(px, py, e, v):
    """Whether vertex ``v`` lies above status edge ``e`` (from ``e`` to
    ``e + 1``, which runs left to right in the sweep order)."""
    f = e + 1 if e + 1 < px.shape[0] else 0
    return orient_xy(px[e], py[e], px[f], py[f], px[v], py[v]) > 0


@jit
def _sg_size(node, left, right, stack):
    """Number of nodes in the subtree of ``node``."""
    if node < 0:
        return 0
    top = 0
    stack[0] = node
    top = 1
    count = 0
    while top > 0:
        top -= 1
        u = stack[top]
        count += 1
        if left[u] >= 0:
            stack[top] = left[u]
            top += 1
        if right[u] >= 0:
            stack[top] = right[u]
            top += 1
    return count


@jit
def _sg_rebuild(node, left, right, par, root, flat, stack):
    """Rebuild the subtree of ``node`` perfectly balanced; returns the root
    of the whole tree."""
    up = par[node]
    side = 0 if up < 0 or left[up] == node else 1
    # in order into flat
    k = 0
    top = 0
    u = node
    while top > 0 or u >= 0:
        if u >= 0:
            stack[top] = u
            top += 1
            u = left[u]
        else:
            top -= 1
            u = stack[top]
            flat[k] = u
            k += 1
            u = right[u]
    # rebuild from ranges (lo, hi, parent, side), four slots each
    stack[0] = 0
    stack[1] = k - 1
    stack[2] = up
    stack[3] = side
    top = 4
    first = -1
    while top > 0:
        top -= 4
        lo = stack[top]
        hi = stack[top + 1]
        p = stack[top + 2]
        sd = stack[top + 3]
        if lo > hi:
            continue
        mid = (lo + hi) // 2
        w = flat[mid]
        if first < 0:
            first = w
        par[w] = p
        left[w] = -1
        right[w] = -1
        if p >= 0:
            if sd == 0:
                left[p] = w
            else:
                right[p] = w
        stack[top] = lo
        stack[top + 1] = mid - 1
        stack[top + 2] = w
        stack[top + 3] = 0
        stack[top + 4] = mid + 1
        stack[top + 5] = hi
        stack[top + 6] = w
        stack[top + 7] = 1
        top += 8
    return first if up < 0 else root


@jit
def _sg_insert(px, py, e, v, left, right, par, root, count, flat, stack):
    """Insert edge ``e`` at the place of its left end ``v`` (which lies on
    no status edge); returns the new root.  ``count`` is the number of
    nodes after the insertion."""
    left[e] = -1
    right[e] = -1
    if root < 0:
        par[e] = -1
        return e
    u = root
    depth = 1
    while True:
        if _sg_above(px, py, u, v):
            if right[u] < 0:
                right[u] = e
                break
            u = right[u]
        else:
            if left[u] < 0:
                left[u] = e
                break
            u = left[u]
        depth += 1
    par[e] = u
    # ``depth`` edges below the root: deeper than log base 3/2 of the size,
    # rebuild the subtree of the lowest ancestor holding more than 2/3 of
    # its subtree on one side (there is one, else the depth would be less)
    if depth <= np.log(count) / np.log(1.5):
        return root
    child = e
    size_c = 1
    p = par[child]
    while p >= 0:
        other = right[p] if left[p] == child else left[p]
        size_p = size_c + 1 + _sg_size(other, left, right, stack)
        if 3 * size_c > 2 * size_p:
            return _sg_rebuild(p, left, right, par, root, flat, stack)
        child = p
        size_c = size_p
        p = par[p]
    return root  # pragma: no cover - a too deep node has a scapegoat


@jit
def _sg_transplant(u, w, left, right, par, root):
    """Put the subtree of ``w`` where the subtree of ``u`` was."""
    p = par[u]
    if p < 0:
        root = w
    elif left[p] == u:
        left[p] = w
    else:
        right[p] = w
    if w >= 0:
        par[w] = p
    return root


@jit
def _sg_delete(z, left, right, par, root):
    """Remove node ``z`` (by handle; no comparison); returns the root."""
    if left[z] < 0:
        return _sg_transplant(z, right[z], left, right, par, root)
    if right[z] < 0:
        return _sg_transplant(z, left[z], left, right, par, root)
    w = right[z]
    while left[w] >= 0:
        w = left[w]
    if par[w] != z:
        root = _sg_transplant(w, right[w], left, right, par, root)
        right[w] = right[z]
        par[right[w]] = w
    root = _sg_transplant(z, w, left, right, par, root)
    left[w] = left[z]
    par[left[w]] = w
    return root


@jit
def _sg_below(px, py, v, left, right, root):
    """The status edge directly below vertex ``v`` (-1 if none)."""
    best = -1
    u = root
    while u >= 0:
        if _sg_above(px, py, u, v):
            best = u
            u = right[u]
        else:
            u = left[u]
    return best


# ---------------------------------------------------------------------------
# Step 1: diagonals that cut the polygon into monotone pieces
# ---------------------------------------------------------------------------


@jit
def _monotone_diagonals(px, py, order):
    """Diagonals (``(k, 2)`` vertex pairs) that cut the CCW simple polygon
    ``px, py`` into pieces monotone in the sweep order ``order``
    (de Berg et al., algorithm MakeMonotone, with the sweep running left
    to right: their "left of" is our "below"); ``(diagonals, ok)``, ``ok``
    false when the input cannot be a CCW simple polygon (no edge below a
    vertex that needs one, or too many diagonals)."""
    m = px.shape[0]
    rank = np.empty(m, np.int64)
    for k in range(m):
        rank[order[k]] = k
    kind = np.empty(m, np.int64)
    for v in range(m):
        a = v - 1 if v > 0 else m - 1
        b = v + 1 if v + 1 < m else 0
        turn = orient_xy(px[a], py[a], px[v], py[v], px[b], py[b])
        if rank[a] > rank[v] and rank[b] > rank[v]:
            kind[v] = _START if turn > 0 else _SPLIT
        elif rank[a] < rank[v] and rank[b] < rank[v]:
            kind[v] = _END if turn > 0 else _MERGE
        else:
            kind[v] = _REGULAR
    left = np.full(m, -1, np.int64)
    right = np.full(m, -1, np.int64)
    par = np.full(m, -1, np.int64)
    helper = np.full(m, -1, np.int64)
    flat = np.empty(m, np.int64)
    stack = np.empty(4 * m + 8, np.int64)
    diag = np.empty((m, 2), np.int64)
    nd = 0
    root = -1
    count = 0
    peak = 0
    for q in range(m):
        v = order[q]
        a = v - 1 if v > 0 else m - 1  # edge a is (a, v)
        t = kind[v]
        if t == _END or t == _MERGE or (t == _REGULAR and rank[a] < rank[v]):
            # the edge (a, v) leaves the status
            if helper[a] < 0 or nd + 1 >= m:
                return diag[:0].copy(), False
            if kind[helper[a]] == _MERGE:
                diag[nd, 0] = v
                diag[nd, 1] = helper[a]
                nd += 1
            root = _sg_delete(a, left, right, par, root)
            count -= 1
            if 3 * count < 2 * peak and count > 0:
                root = _sg_rebuild(root, left, right, par, root, flat, stack)
                peak = count
        if t == _SPLIT or t == _MERGE or (t == _REGULAR and rank[a] > rank[v]):
            # v's region is bounded below by the edge directly below it
            e = _sg_below(px, py, v, left, right, root)
            if e < 0 or nd + 1 >= m:
                return diag[:0].copy(), False
            if t == _SPLIT or kind[helper[e]] == _MERGE:
                diag[nd, 0] = v
                diag[nd, 1] = helper[e]
                nd += 1
            helper[e] = v
        if t == _START or t == _SPLIT or (t == _REGULAR and rank[a] < rank[v]):
            # the edge (v, v + 1) enters the status
            count += 1
            if count > peak:
                peak = count
            root = _sg_insert(px, py, v, v, left, right, par, root, count, flat, stack)
            helper[v] = v
    return diag[:nd].copy(), True


# ---------------------------------------------------------------------------
# Step 2: trace the pieces and triangulate each
# ---------------------------------------------------------------------------


@jit
def _angle_before(px, py, v, a, b):
    """Whether the direction from ``v`` to ``a`` comes before the direction
    to ``b`` counterclockwise from the positive x axis (exact)."""
    ha = 0 if (py[a] > py[v] or (py[a] == py[v] and px[a] > px[v])) else 1
    hb = 0 if (py[b] > py[v] or (py[b] == py[v] and px[b] > px[v])) else 1
    if ha != hb:
        return ha < hb
    return orient_xy(px[v], py[v], px[a], py[a], px[b], py[b]) > 0


@jit
def _emit(px, py, tri, k, a, b, c):
    """Store triangle ``(a, b, c)`` counterclockwise in row ``k``; returns
    ``k + 1``, or ``-1`` for a degenerate triangle (a broken input)."""
    s = orient_xy(px[a], py[a], px[b], py[b], px[c], py[c])
    if s == 0 or k < 0 or k >= tri.shape[0]:
        return -1
    tri[k, 0] = a
    if s > 0:
        tri[k, 1] = b
        tri[k, 2] = c
    else:
        tri[k, 1] = c
        tri[k, 2] = b
    return k + 1


@jit
def _monotone_triangles(px, py, rank, piece, p, tri, k, seq, chain, stack):
    """Triangulate the monotone piece ``piece[:p]`` (its vertices in CCW
    order) into rows ``k, k+1, ...`` of ``tri`` (de Berg et al., algorithm
    TriangulateMonotonePolygon); returns the next free row (-1 on a
    degenerate triangle).  ``seq``, ``chain`` and ``stack`` are scratch."""
    lo = 0
    hi = 0
    for i in range(p):
        if rank[piece[i]] < rank[piece[lo]]:
            lo = i
        if rank[piece[i]] > rank[piece[hi]]:
            hi = i
    # merge the two chains by rank: counterclockwise from lo to hi is the
    # lower chain (0), clockwise the upper one (1); hi comes last
    nl = (hi - lo) % p
    seq[0] = piece[lo]
    chain[0] = 0
    i = (lo + 1) % p
    j = (lo - 1) % p
    left_l = nl - 1
    left_u = p - 1 - nl
    for q in range(1, p - 1):
        if left_u == 0 or (left_l > 0 and rank[piece[i]] < rank[piece[j]]):
            seq[q] = piece[i]
            chain[q] = 0
            i = (i + 1) % p
            left_l -= 1
        else:
            seq[q] = piece[j]
            chain[q] = 1
            j = (j - 1) % p
            left_u -= 1
    seq[p - 1] = piece[hi]
    chain[p - 1] = 0
    stack[0] = 0
    stack[1] = 1
    top = 2
    for q in range(2, p - 1):
        if chain[q] != chain[stack[top - 1]]:
            while top > 1:
                top -= 1
                k = _emit(px, py, tri, k, seq[q], seq[stack[top]], seq[stack[top - 1]])
            stack[0] = q - 1
            stack[1] = q
            top = 2
        else:
            top -= 1
            last = stack[top]
            while top > 0:
                b = seq[stack[top - 1]]
                c = seq[last]
                s = orient_xy(px[b], py[b], px[c], py[c], px[seq[q]], py[seq[q]])
                if not (s > 0 if chain[q] == 0 else s < 0):
                    break
                k = _emit(px, py, tri, k, b, c, seq[q])
                top -= 1
                last = stack[top]
            stack[top] = last
            stack[top + 1] = q
            top += 2
    q = p - 1
    while top > 1:
        top -= 1
        k = _emit(px, py, tri, k, seq[q], seq[stack[top]], seq[stack[top - 1]])
    return k


@jit
def _failed(m):
    """The answer of :func:`triangulate` for an input it cannot
    triangulate: ``m - 2`` rows of -1."""
    return np.full((m - 2, 3), -1, np.int64)


@jit(nogil=True)
def triangulate(px, py):
    """Triangles of the CCW simple polygon ``px, py`` (distinct points,
    positive area): an ``(m - 2, 3)`` array of vertex indices, each row
    counterclockwise.  O(m log m) in the worst case, exact.  Rows of -1
    (never for a valid input) mark a failure."""
    m = px.shape[0]
    tri = np.full((m - 2, 3), -1, np.int64)
    order = _lex_order(px, py)
    rank = np.empty(m, np.int64)
    for k in range(m):
        rank[order[k]] = k
    diag, ok = _monotone_diagonals(px, py, order)
    if not ok:
        return _failed(m)
    nd = diag.shape[0]
    # every vertex's neighbours (its two polygon neighbours and its
    # diagonals) counterclockwise by direction, as CSR lists; slot i is the
    # half-edge from owner[i] to nbr[i].  Insertion sort: the sweep gives a
    # vertex at most four diagonals (at most two as the helper it was made,
    # at most two as a split or merge vertex).
    deg = np.full(m, 2, np.int64)
    for d in range(nd):
        deg[diag[d, 0]] += 1
        deg[diag[d, 1]] += 1
    start = np.zeros(m + 1, np.int64)
    for v in range(m):
        start[v + 1] = start[v] + deg[v]
    h = start[m]
    nbr = np.empty(h, np.int64)
    owner = np.empty(h, np.int64)
    fill = start[:m].copy()
    for v in range(m):
        nbr[fill[v]] = v + 1 if v + 1 < m else 0
        nbr[fill[v] + 1] = v - 1 if v > 0 else m - 1
        fill[v] += 2
    for d in range(nd):
        a = diag[d, 0]
        b = diag[d, 1]
        nbr[fill[a]] = b
        fill[a] += 1
        nbr[fill[b]] = a
        fill[b] += 1
    for v in range(m):
        for i in range(start[v], start[v + 1]):
            owner[i] = v
        for i in range(start[v] + 1, start[v + 1]):
            w = nbr[i]
            j = i - 1
            while j >= start[v] and _angle_before(px, py, v, w, nbr[j]):
                nbr[j + 1] = nbr[j]
                j -= 1
            nbr[j + 1] = w
    # trace the pieces: after the half-edge (a, b) comes (b, c), c the
    # neighbour of b just clockwise of a.  The half-edges (v, v-1) run
    # along the outside.
    used = np.zeros(h, np.bool_)
    for v in range(m):
        for i in range(start[v], start[v + 1]):
            if nbr[i] == (v - 1 if v > 0 else m - 1):
                used[i] = True
    piece = np.empty(m, np.int64)
    seq = np.empty(m, np.int64)
    chain = np.empty(m, np.int64)
    stack = np.empty(m, np.int64)
    k = 0
    for i0 in range(h):
        if used[i0]:
            continue
        i = i0
        p = 0
        while True:
            if used[i] or p >= m:
                return _failed(m)
            used[i] = True
            a = owner[i]
            b = nbr[i]
            piece[p] = a
            p += 1
            r = start[b]
            while r < start[b + 1] and nbr[r] != a:
                r += 1
            if r == start[b + 1]:
                return _failed(m)
            i = r - 1 if r > start[b] else start[b + 1] - 1
            if i == i0:
                break
        if p < 3:
            return _failed(m)
        k = _monotone_triangles(px, py, rank, piece, p, tri, k, seq, chain, stack)
        if k < 0:
            return _failed(m)
    if k != m - 2:
        return _failed(m)
    return tri
