"""Numba kernels of the grasp planner (:mod:`convexrope.grasp`).

Every index here is the caller's vertex number.  Two coordinate sets are
passed around: ``X, Y`` are the caller's coordinates scaled by a power of two
(exact) so that the exact predicates of :mod:`convexrope._predicates` cannot
overflow; they are used for every *decision*.  ``PX, PY`` are the caller's own
coordinates; they are used only for *reported* floats (widths, depths, points,
scores).

A *direction* is always given by two points, ``from -> to``, and compared with
exact predicates: absolute order is "half-plane, then cross sign" with angle
0 (the +x axis) first; relative order around a vertex uses the same rule from
a reference direction.  No float angle takes part in a decision.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from ..core.predicates import cross_xy, dot_xy, orient_xy
from ..core.shooting import crossing_first as _crossing_first

# --------------------------------------------------------------------------
# exact direction order
# --------------------------------------------------------------------------


@jit(inline="always")
def _half(ax, ay, bx, by):
    """0 if the angle of b - a is in [0, pi), 1 if in [pi, 2 pi)."""
    if by > ay:
        return 0
    if by == ay and bx > ax:
        return 0
    return 1


@jit(inline="always")
def dir_cmp(ax, ay, bx, by, cx, cy, dx, dy):
    """Exact comparison of the angles, in [0, 2 pi), of b - a and d - c:
    -1 (first is smaller), 0 (same direction), +1."""
    h1 = _half(ax, ay, bx, by)
    h2 = _half(cx, cy, dx, dy)
    if h1 != h2:
        return -1 if h1 < h2 else 1
    s = cross_xy(ax, ay, bx, by, cx, cy, dx, dy)
    if s > 0:
        return -1
    if s < 0:
        return 1
    return 0


@jit(inline="always")
def _rel_half(rax, ray, rbx, rby, ax, ay, bx, by):
    """0 if the CCW angle from direction rb - ra to b - a is in [0, pi)."""
    c = cross_xy(rax, ray, rbx, rby, ax, ay, bx, by)
    if c > 0:
        return 0
    if c < 0:
        return 1
    if dot_xy(rax, ray, rbx, rby, ax, ay, bx, by) > 0:
        return 0
    return 1


@jit(inline="always")
def rel_cmp(rax, ray, rbx, rby, ax, ay, bx, by, cx, cy, dx, dy):
    """Exact comparison of the CCW angles, measured from the reference
    direction rb - ra, of b - a and d - c: -1, 0, +1."""
    h1 = _rel_half(rax, ray, rbx, rby, ax, ay, bx, by)
    h2 = _rel_half(rax, ray, rbx, rby, cx, cy, dx, dy)
    if h1 != h2:
        return -1 if h1 < h2 else 1
    s = cross_xy(ax, ay, bx, by, cx, cy, dx, dy)
    if s > 0:
        return -1
    if s < 0:
        return 1
    return 0


@jit
def sort_directions(fx, fy, tx, ty, rank):
    """Indices sorting the directions ``(tx - fx, ty - fy)`` by exact angle in
    [0, 2 pi), equal directions by ``rank`` (a stable bottom-up merge sort:
    O(m log m) exact comparisons)."""
    m = fx.shape[0]
    a = np.arange(m).astype(np.int64)
    b = np.empty(m, np.int64)
    width = 1
    while width < m:
        lo = 0
        while lo < m:
            mid = min(lo + width, m)
            hi = min(lo + 2 * width, m)
            i = lo
            j = mid
            k = lo
            while i < mid and j < hi:
                p = a[i]
                q = a[j]
                c = dir_cmp(fx[p], fy[p], tx[p], ty[p], fx[q], fy[q], tx[q], ty[q])
                if c < 0 or (c == 0 and rank[p] <= rank[q]):
                    b[k] = p
                    i += 1
                else:
                    b[k] = q
                    j += 1
                k += 1
            while i < mid:
                b[k] = a[i]
                i += 1
                k += 1
            while j < hi:
                b[k] = a[j]
                j += 1
                k += 1
            lo += 2 * width
        a, b = b, a
        width *= 2
    return a


@jit
def direction_groups(fx, fy, tx, ty, order):
    """Group id (0, 1, ...) of each sorted position: consecutive directions
    that are exactly equal share a group."""
    m = order.shape[0]
    g = np.zeros(m, np.int64)
    cur = 0
    for k in range(1, m):
        p = order[k - 1]
        q = order[k]
        if dir_cmp(fx[p], fy[p], tx[p], ty[p], fx[q], fy[q], tx[q], ty[q]) != 0:
            cur += 1
        g[k] = cur
    return g


# --------------------------------------------------------------------------
# reachable grasping surfaces (Sec. III): the rope segments (j, source_j)
# --------------------------------------------------------------------------


@jit(inline="always")
def _adjacent(a, b, n):
    d = a - b
    return d == 1 or d == -1 or d == n - 1 or d == 1 - n


@jit
def _chain_memo(X, Y, n, visible, src):
    """For every visible x, the collinear run x, src[x], src[src[x]], ...
    along the direction x -> src[x]: its length, its last (farthest) vertex,
    the start of the edge-connected piece that ends at x, and whether every
    consecutive pair is joined by an edge.  Memoised along the source tree,
    O(n) in total."""
    length = np.zeros(n, np.int64)
    last = np.full(n, -1, np.int64)
    estart = np.full(n, -1, np.int64)
    alladj = np.zeros(n, np.bool_)
    cont = np.zeros(n, np.bool_)
    done = np.zeros(n, np.bool_)
    for x in range(n):
        if not visible[x]:
            done[x] = True
            continue
        s = src[x]
        if s >= 0 and visible[s]:
            t = src[s]
            if t >= 0 and t != x:
                if (
                    orient_xy(X[x], Y[x], X[s], Y[s], X[t], Y[t]) == 0
                    and dot_xy(X[x], Y[x], X[s], Y[s], X[s], Y[s], X[t], Y[t]) > 0
                ):
                    cont[x] = True
    stack = np.empty(n + 1, np.int64)
    for x0 in range(n):
        if done[x0]:
            continue
        sp = 0
        x = x0
        guard = 0
        while not done[x] and cont[x] and guard <= n:
            stack[sp] = x
            sp += 1
            x = src[x]
            guard += 1
        if not done[x]:
            s = src[x]
            length[x] = 2
            last[x] = s
            adj = _adjacent(x, s, n)
            estart[x] = s if adj else x
            alladj[x] = adj
            done[x] = True
        while sp > 0:
            sp -= 1
            y = stack[sp]
            s = src[y]
            length[y] = 1 + length[s]
            last[y] = last[s]
            adj = _adjacent(y, s, n)
            estart[y] = estart[s] if adj else y
            alladj[y] = adj and alladj[s]
            done[y] = True
    return length, last, estart, alladj


@jit(inline="always")
def _wedge_left(rqx, rqy, rhx, rhy, jx, jy, ax, ay, bx, by):
    """Whether the polygon's interior wedge at j (CCW from direction a - j to
    direction b - j) lies in the closed half-plane of directions left of
    r = rh - rq."""
    cra = cross_xy(rqx, rqy, rhx, rhy, jx, jy, ax, ay)
    crb = cross_xy(rqx, rqy, rhx, rhy, jx, jy, bx, by)
    if cra < 0 or crb < 0:
        return False
    pa = 1
    if cra == 0:
        pa = 0 if dot_xy(rqx, rqy, rhx, rhy, jx, jy, ax, ay) > 0 else 2
    pb = 1
    if crb == 0:
        pb = 0 if dot_xy(rqx, rqy, rhx, rhy, jx, jy, bx, by) > 0 else 2
    if pa == 0 or pb == 2:
        return True
    if pa == 2 or pb == 0:
        return False
    return cross_xy(jx, jy, ax, ay, jx, jy, bx, by) > 0


@jit
def build_surfaces(X, Y, nxt, prv, visible, src_c, src_w,
                   shv_c, she_c, shc_c, shv_w, she_w, shc_w):
    """The maximal reachable grasping surfaces of both senses.

    One record per visible vertex ``j`` and sense, the rope segment
    ``(j, source_j)`` extended over the collinear run of the rope beyond the
    source; a record whose shadow ray runs on along an edge at ``j`` is part of
    a longer collinear run and is dropped (the run's last vertex carries it).

    A record whose head is isolated (a virtual surface ending at j) and
    leaves room beyond j is dropped unless the part near j lies on the same
    side of the finger line as at the other contacts.

    Returns arrays: head, source, sense (0 ccw, 1 cw), run length, farthest
    (palm-side) vertex, start vertex of the depth range, all-edges flag, end
    kind (0 escapes, 1 clearance 0, 2 hits a vertex, 3 crosses an edge), end
    vertex / edge endpoints, clearance (end kind 4: the vertex hit begins the
    next contact on the same line, the end depth itself is excluded), and the
    status of every (sense, vertex): 0 hidden, 1 record, 2 absorbed into a
    longer run, 3 dropped.
    """
    n = X.shape[0]
    cap = 2 * n
    h = np.empty(cap, np.int64)
    q = np.empty(cap, np.int64)
    sense = np.empty(cap, np.int64)
    ln = np.empty(cap, np.int64)
    far = np.empty(cap, np.int64)
    st = np.empty(cap, np.int64)
    edge = np.empty(cap, np.bool_)
    ek = np.empty(cap, np.int64)
    ea = np.empty(cap, np.int64)
    eb = np.empty(cap, np.int64)
    cl = np.empty(cap, np.float64)
    status = np.zeros(2 * n, np.int64)  # 0 hidden, 1 record, 2 absorbed, 3 dropped
    m = 0
    for sn in range(2):
        src = src_c if sn == 0 else src_w
        shv = shv_c if sn == 0 else shv_w
        she = she_c if sn == 0 else she_w
        shc = shc_c if sn == 0 else shc_w
        length, last, estart, alladj = _chain_memo(X, Y, n, visible, src)
        for j in range(n):
            if not visible[j]:
                continue
            s = src[j]
            along = -1
            for nb in (nxt[j], prv[j]):
                if (
                    orient_xy(X[s], Y[s], X[j], Y[j], X[nb], Y[nb]) == 0
                    and dot_xy(X[s], Y[s], X[j], Y[j], X[j], Y[j], X[nb], Y[nb]) > 0
                ):
                    along = nb
            if along >= 0:
                # the finger line runs on along the edge (j, along): the run
                # continues (and a longer record carries it) when that edge is
                # touched from the same side, i.e. when `along` is visible with
                # source j; otherwise the edge's material is on the other side
                # and no contact is made beyond the tip at j -- this record
                # is then not a contact either (the previous one ends at j)
                if visible[along] and src[along] == j:
                    status[sn * n + j] = 2
                else:
                    status[sn * n + j] = 3
                continue
            c = shc[j]
            if estart[j] == j and c != 0.0:
                # an isolated head with room beyond it must itself be touched
                # from the part's side of the finger line: the rope segment
                # (j, s) can touch s from one side and j from the other when
                # j's free arc is narrower than pi (a finger threading a slot
                # diagonally).  Every other vertex of the run is on the right
                # side, or the free arc could not open next to (j -> s).
                a = nxt[j]
                b = prv[j]
                if sn == 0:
                    ok = _wedge_left(X[s], Y[s], X[j], Y[j], X[j], Y[j], X[a], Y[a], X[b], Y[b])
                else:
                    ok = _wedge_left(X[j], Y[j], X[s], Y[s], X[j], Y[j], X[a], Y[a], X[b], Y[b])
                if not ok:
                    status[sn * n + j] = 3
                    continue
            status[sn * n + j] = 1
            h[m] = j
            q[m] = s
            sense[m] = sn
            ln[m] = length[j]
            far[m] = last[j]
            st[m] = estart[j]
            edge[m] = alladj[j]
            cl[m] = c
            ea[m] = -1
            eb[m] = -1
            if c == np.inf:
                ek[m] = 0
            elif c == 0.0:
                ek[m] = 1
            elif shv[j] >= 0:
                ek[m] = 2
                ea[m] = shv[j]
            else:
                ek[m] = 3
                ea[m] = she[j]
                eb[m] = (she[j] + 1) % n
            m += 1
    # an end that reaches vertex x where the next contact of the same line
    # begins is open (kind 4): x follows the head on its rope and carries a
    # record, or is part of a longer one
    for k in range(m):
        if ek[k] == 2:
            x = ea[k]
            src = src_c if sense[k] == 0 else src_w
            stt = status[sense[k] * n + x]
            if src[x] == h[k] and (stt == 1 or stt == 2):
                ek[k] = 4
    return (h[:m].copy(), q[:m].copy(), sense[:m].copy(), ln[:m].copy(), far[:m].copy(),
            st[:m].copy(), edge[:m].copy(), ek[:m].copy(), ea[:m].copy(), eb[:m].copy(),
            cl[:m].copy(), status)


# --------------------------------------------------------------------------
# single-vertex contacts: the arcs of palm directions at each convex vertex
# --------------------------------------------------------------------------


@jit
def vertex_arcs(X, Y, nxt, prv, visible, src_c, src_w):
    """Open arcs of *palm directions* w (from the contact toward the palm)
    for which a straight finger touches vertex v alone, locally supports the
    polygon there and reaches v from infinity (Sec. III: w inside v's free
    arc).  Per strictly convex visible vertex and sense, one arc (or none):

    * ccw sense (part on the right of w): free arc  n  (dir(v-), -dir(v+)),
    * cw sense  (part on the left of w):  free arc  n  (-dir(v-), dir(v+)),

    where v- / v+ are the CW / CCW neighbours.  Each arc is returned by its
    lower and upper boundary directions, each as a pair of vertex indices
    ``(from, to)``.
    """
    n = X.shape[0]
    cap = 2 * n
    av = np.empty(cap, np.int64)
    asn = np.empty(cap, np.int64)
    l0 = np.empty(cap, np.int64)
    l1 = np.empty(cap, np.int64)
    u0 = np.empty(cap, np.int64)
    u1 = np.empty(cap, np.int64)
    k = 0
    for v in range(n):
        if not visible[v]:
            continue
        a = prv[v]
        b = nxt[v]
        vx = X[v]
        vy = Y[v]
        if orient_xy(X[a], Y[a], vx, vy, X[b], Y[b]) <= 0:
            continue  # reflex or flat: no line supports the polygon at v alone
        s = src_c[v]
        s2 = src_w[v]
        # reference direction dir(v-) = v -> a; all candidates lie in the
        # exterior wedge (dir(v-), dir(v+)), of angle > pi.
        # ccw: lower d0 = v -> s, upper = min(d1 = v -> s2, -dir(v+) = b -> v)
        c = rel_cmp(vx, vy, X[a], Y[a], vx, vy, X[s2], Y[s2], X[b], Y[b], vx, vy)
        if c <= 0:
            hu0, hu1 = v, s2
        else:
            hu0, hu1 = b, v
        if rel_cmp(vx, vy, X[a], Y[a], vx, vy, X[s], Y[s],
                   X[hu0], Y[hu0], X[hu1], Y[hu1]) < 0:
            av[k] = v
            asn[k] = 0
            l0[k] = v
            l1[k] = s
            u0[k] = hu0
            u1[k] = hu1
            k += 1
        # cw: lower = max(d0 = v -> s, -dir(v-) = a -> v), upper d1 = v -> s2
        c = rel_cmp(vx, vy, X[a], Y[a], vx, vy, X[s], Y[s], X[a], Y[a], vx, vy)
        if c >= 0:
            lo0, lo1 = v, s
        else:
            lo0, lo1 = a, v
        if rel_cmp(vx, vy, X[a], Y[a], X[lo0], Y[lo0], X[lo1], Y[lo1],
                   vx, vy, X[s2], Y[s2]) < 0:
            av[k] = v
            asn[k] = 1
            l0[k] = lo0
            l1[k] = lo1
            u0[k] = v
            u1[k] = s2
            k += 1
    return av[:k].copy(), asn[:k].copy(), l0[:k].copy(), l1[:k].copy(), u0[:k].copy(), u1[:k].copy()


@jit
def arc_wraps(X, Y, l0, l1, u0, u1):
    """Whether each arc contains the angle 0 (its lower bound is not before
    its upper bound in absolute order)."""
    k = l0.shape[0]
    out = np.zeros(k, np.bool_)
    for i in range(k):
        out[i] = dir_cmp(X[l0[i]], Y[l0[i]], X[l1[i]], Y[l1[i]],
                         X[u0[i]], Y[u0[i]], X[u1[i]], Y[u1[i]]) >= 0
    return out


@jit(inline="always")
def _count_before(X, Y, srt, s_h, s_q, fx, fy, tx, ty, strict):
    """Number of directions (s_h -> s_q over the sorted ``srt``) before
    direction (t - f): strictly before if ``strict``, else before or equal."""
    a = 0
    b = srt.shape[0]
    while a < b:
        mid = (a + b) >> 1
        k = srt[mid]
        c = dir_cmp(X[s_h[k]], Y[s_h[k]], X[s_q[k]], Y[s_q[k]], fx, fy, tx, ty)
        if c < 0 or (c == 0 and not strict):
            a = mid + 1
        else:
            b = mid
    return a


@jit
def arc_ranges(X, Y, srt_c, srt_w, s_h, s_q, a_sense, l0, l1, u0, u1, wraps):
    """For each vertex arc, the surfaces of the opposite sense whose palm
    direction lies strictly inside it: a cyclic range [lo, hi) of that
    sense's exactly sorted surfaces (``srt_w`` for a ccw arc, ``srt_c`` for a
    cw one); for an arc containing angle 0 the range wraps (lo > hi allowed,
    meaning [lo, M) then [0, hi)).  Returns (lo, hi, count)."""
    k = a_sense.shape[0]
    lo = np.zeros(k, np.int64)
    hi = np.zeros(k, np.int64)
    cnt = np.zeros(k, np.int64)
    for i in range(k):
        srt = srt_w if a_sense[i] == 0 else srt_c
        a = _count_before(X, Y, srt, s_h, s_q, X[l0[i]], Y[l0[i]], X[l1[i]], Y[l1[i]], False)
        b = _count_before(X, Y, srt, s_h, s_q, X[u0[i]], Y[u0[i]], X[u1[i]], Y[u1[i]], True)
        lo[i] = a
        hi[i] = b
        if wraps[i]:
            cnt[i] = srt.shape[0] - a + b
        else:
            cnt[i] = max(b - a, 0)
    return lo, hi, cnt


# --------------------------------------------------------------------------
# ray shooting from a vertex contact into its pocket
# --------------------------------------------------------------------------




@jit(inline="always")
def _hit_before(ox, oy, dqx, dqy, dhx, dhy, k1, a1x, a1y, b1x, b1y, k2, a2x, a2y, b2x, b2y):
    """Along the ray from o with direction dh - dq: whether hit 1 comes before
    hit 2 (kind 2 a vertex a, kind 3 a proper crossing of edge (a, b))."""
    if k1 == 2 and k2 == 2:
        return dot_xy(dqx, dqy, dhx, dhy, a1x, a1y, a2x, a2y) > 0
    if k1 == 2:
        return orient_xy(a2x, a2y, b2x, b2y, a1x, a1y) == orient_xy(a2x, a2y, b2x, b2y, ox, oy)
    if k2 == 2:
        return orient_xy(a1x, a1y, b1x, b1y, a2x, a2y) != orient_xy(a1x, a1y, b1x, b1y, ox, oy)
    return _crossing_first(ox, oy, a1x, a1y, b1x, b1y, a2x, a2y, b2x, b2y)


@jit
def _scan_chain(X, Y, nxt, v, dq, dh, first, last):
    """First hit of the ray from v (direction p_dh - p_dq) with the chain of
    edges first -> nxt[first] -> ... -> last (CCW walk).  Returns (kind, a, b):
    kind 0 none, 2 vertex a, 3 proper crossing of edge (a, b)."""
    n = X.shape[0]
    ox = X[v]
    oy = Y[v]
    qx = X[dq]
    qy = Y[dq]
    hx = X[dh]
    hy = Y[dh]
    bk = 0
    ba = -1
    bb = -1
    a = first
    sa = cross_xy(qx, qy, hx, hy, ox, oy, X[a], Y[a])
    steps = 0
    while True:
        if sa == 0 and dot_xy(qx, qy, hx, hy, ox, oy, X[a], Y[a]) > 0:
            if bk == 0 or _hit_before(ox, oy, qx, qy, hx, hy, 2, X[a], Y[a], X[a], Y[a],
                                      bk, X[ba], Y[ba], X[max(bb, 0)], Y[max(bb, 0)]):
                bk = 2
                ba = a
                bb = -1
        if a == last:
            break
        b = nxt[a]
        sb = cross_xy(qx, qy, hx, hy, ox, oy, X[b], Y[b])
        if sa * sb < 0:
            if orient_xy(ox, oy, X[a], Y[a], X[b], Y[b]) * cross_xy(
                qx, qy, hx, hy, X[a], Y[a], X[b], Y[b]
            ) > 0:
                if bk == 0 or _hit_before(ox, oy, qx, qy, hx, hy, 3, X[a], Y[a], X[b], Y[b],
                                          bk, X[ba], Y[ba], X[max(bb, 0)], Y[max(bb, 0)]):
                    bk = 3
                    ba = a
                    bb = b
        a = b
        sa = sb
        steps += 1
        if steps > n:
            break
    return bk, ba, bb


# --------------------------------------------------------------------------
# polar visibility envelopes of the pockets, for many rays from one vertex
# --------------------------------------------------------------------------


@jit
def _rel_sort(X, Y, v, ref, verts):
    """Stable merge sort of ``verts`` by the CCW angle of v -> x measured
    from v -> ref (exact)."""
    m = verts.shape[0]
    a = verts.copy()
    b = np.empty(m, np.int64)
    vx = X[v]
    vy = Y[v]
    rx = X[ref]
    ry = Y[ref]
    width = 1
    while width < m:
        lo = 0
        while lo < m:
            mid = min(lo + width, m)
            hi = min(lo + 2 * width, m)
            i = lo
            j = mid
            k = lo
            while i < mid and j < hi:
                p = a[i]
                q = a[j]
                if rel_cmp(vx, vy, rx, ry, vx, vy, X[p], Y[p], vx, vy, X[q], Y[q]) <= 0:
                    b[k] = p
                    i += 1
                else:
                    b[k] = q
                    j += 1
                k += 1
            while i < mid:
                b[k] = a[i]
                i += 1
                k += 1
            while j < hi:
                b[k] = a[j]
                j += 1
                k += 1
            lo += 2 * width
        a, b = b, a
        width *= 2
    return a


@jit
def _envelope(X, Y, nxt, v, ref, chain, grp_of, out_gv, out_seg, base):
    """Polar envelope, seen from v, of the chain of edges chain[i] ->
    chain[i+1]: the directions v -> (chain vertex), sorted by angle from
    v -> ref and grouped when equal, are written to out_gv[base:], and for
    each group the nearest edge (its start vertex) crossed by every ray just
    after that direction, or -1, to out_seg[base:].  Returns (number of
    groups, nearest edge before the first group).

    Between two consecutive directions no ray meets a chain vertex, so the
    edges it crosses and their order along it are fixed; the chain's edges
    do not cross, so "nearer along the ray" is a fixed order of the edges
    active together: an angular sweep keeps them in an indexed heap."""
    c = chain.shape[0]
    srt = _rel_sort(X, Y, v, ref, chain)
    vx = X[v]
    vy = Y[v]
    rx = X[ref]
    ry = Y[ref]
    G = 0
    for i in range(c):
        x = srt[i]
        if i == 0 or rel_cmp(vx, vy, rx, ry, vx, vy, X[srt[i - 1]], Y[srt[i - 1]],
                             vx, vy, X[x], Y[x]) != 0:
            out_gv[base + G] = x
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
    # heap of chain positions i (edge chain[i] -> chain[i+1]); comparisons use
    # the start vertex, whose successor in nxt is the edge's other end
    heap = np.empty(max(ne, 1), np.int64)
    pos = np.full(max(ne, 1), -1, np.int64)
    size = 0
    for i in range(ne):
        if e_st[i] >= 0 and e_wr[i]:
            heap[size] = i
            pos[i] = size
            size += 1
            _heap_up_pos(X, Y, nxt, v, chain, heap, pos, size - 1)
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
                _heap_up_pos(X, Y, nxt, v, chain, heap, pos, p)
                _heap_down_pos(X, Y, nxt, v, chain, heap, pos, pos[moved], size)
        for k in range(cnt_in[g], cnt_in[g + 1]):
            i = ins[k]
            if pos[i] >= 0:
                continue
            heap[size] = i
            pos[i] = size
            size += 1
            _heap_up_pos(X, Y, nxt, v, chain, heap, pos, size - 1)
        out_seg[base + g] = chain[heap[0]] if size > 0 else -1
    for i in range(c):
        grp_of[chain[i]] = -1
    return G, init


@jit(inline="always")
def _nearer_pos(X, Y, nxt, v, chain, i1, i2):
    a1 = chain[i1]
    b1 = chain[i1 + 1]
    a2 = chain[i2]
    b2 = chain[i2 + 1]
    return _crossing_first(X[v], Y[v], X[a1], Y[a1], X[b1], Y[b1], X[a2], Y[a2], X[b2], Y[b2])


@jit
def _heap_up_pos(X, Y, nxt, v, chain, heap, pos, k):
    while k > 0:
        p = (k - 1) >> 1
        if _nearer_pos(X, Y, nxt, v, chain, heap[k], heap[p]):
            e = heap[k]
            heap[k] = heap[p]
            heap[p] = e
            pos[heap[k]] = k
            pos[heap[p]] = p
            k = p
        else:
            break


@jit
def _heap_down_pos(X, Y, nxt, v, chain, heap, pos, k, size):
    while True:
        c = 2 * k + 1
        if c >= size:
            break
        if c + 1 < size and _nearer_pos(X, Y, nxt, v, chain, heap[c + 1], heap[c]):
            c += 1
        if _nearer_pos(X, Y, nxt, v, chain, heap[c], heap[k]):
            e = heap[k]
            heap[k] = heap[c]
            heap[c] = e
            pos[heap[k]] = k
            pos[heap[c]] = c
            k = c
        else:
            break


@jit
def _walk_chain(nxt, first, last, n, buf):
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
def pocket_length(nxt, first, last, pos, n):
    """Number of vertices of the chain first -> ... -> last (CCW walk), from
    the CCW positions ``pos``."""
    return (pos[last] - pos[first]) % n + 1


@jit
def vertex_envelopes(X, Y, nxt, prv, src_c, src_w, v, chain_buf, grp_of,
                     gv0, seg0, gv1, seg1):
    """Polar envelopes (see :func:`_envelope`) of both pockets of v: pocket 0
    the chain src_c[v] .. prv[v] (closed by the ccw rope segment), pocket 1
    the chain nxt[v] .. src_w[v].  Directions are measured from v -> prv[v].
    Returns (G0, init0, G1, init1); G = -1 for an empty pocket."""
    n = X.shape[0]
    out = np.full(4, -1, np.int64)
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
            G, i0 = _envelope(X, Y, nxt, v, prv[v], chain_buf[:c], grp_of, gv0, seg0, 0)
        else:
            G, i0 = _envelope(X, Y, nxt, v, prv[v], chain_buf[:c], grp_of, gv1, seg1, 0)
        out[2 * side] = G
        out[2 * side + 1] = i0
    return out[0], out[1], out[2], out[3]


@jit
def _pocket_query(X, Y, v, ref, dq, dh, gv, seg, G, init):
    """Nearest chain edge (start vertex) crossed by the ray from v with
    direction p_dh - p_dq, from an envelope with G groups; -2 when the
    direction is exactly a group direction (the caller scans), -1 if none."""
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
            return -2
    if a == 0:
        return init
    return seg[a - 1]


@jit
def vertex_end(X, Y, nxt, prv, src_c, src_w, v, dq, dh, gv0, seg0, G0, init0,
               gv1, seg1, G1, init1):
    """Where the tip of a finger touching vertex v alone, with approach
    direction p_dh - p_dq, first meets the polygon beyond v: (kind, a, b) with
    kind 0 never, 2 vertex a, 3 inside edge (a, b).

    The approach lies in v's exterior wedge; if it lies in v's free arc the
    ray escapes; otherwise it enters one of the two pockets closed by the
    cardioid hull of v (Fig. 4) and its first hit is on that pocket's chain
    (the argument of ``_kernels.shoot``): looked up in the pocket's envelope
    when there is one (G >= 0), else scanned edge by edge."""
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
                return 3, e, nxt[e]
        return _scan_chain(X, Y, nxt, v, dq, dh, s, a)
    if c0 == 0:
        return 2, s, -1
    c1 = rel_cmp(vx, vy, X[a], Y[a], X[dq], Y[dq], X[dh], Y[dh], vx, vy, X[s2], Y[s2])
    if c1 < 0:
        return 0, -1, -1
    if c1 == 0:
        return 2, s2, -1
    if G1 >= 0:
        e = _pocket_query(X, Y, v, a, dq, dh, gv1, seg1, G1, init1)
        if e >= 0:
            return 3, e, nxt[e]
    return _scan_chain(X, Y, nxt, v, dq, dh, b, s2)


# --------------------------------------------------------------------------
# evaluation of candidate pairs against the gripper model
# --------------------------------------------------------------------------

# float columns
F_WIDTH = 0
F_UX = 1
F_UY = 2
F_CLX = 3
F_CLY = 4
F_MX = 5
F_MY = 6
F_PX = 7
F_PY = 8
F_THETA = 9
F_TMIN = 10
F_TMAX = 11
F_TSTAR = 12
F_OVERLAP = 13
F_COFF = 14
F_MARGIN = 15
F_MISAL = 16
F_SCORE = 17
F_FC = 18
F_R0 = 19  # region of contact 0: x0, y0, x1, y1
F_R1 = 23  # region of contact 1
N_F = 27
# int columns
I_STATUS = 0  # 0 rejected, 1 feasible, 2 undecided by the float filter
I_KIND = 1  # 0 squeeze, 1 expansion
I_REC0 = 2  # record ids: surface index, or m + v for a vertex contact
I_REC1 = 3
I_VEK = 4  # end of the vertex contact (kind, a, b), if any
I_VEA = 5
I_VEB = 6
I_UNC = 7  # undecided tests: 1 min opening, 2 max opening, 4/8 depth overlap, 16 palm
N_I = 8

_FILTER = 1e-12


@jit(inline="always")
def _le_end(X, Y, y, ek, ea, eb, o, dq, dh):
    """Exact test depth(y) <= depth of the end of a finger record whose tip
    ray starts at o with direction p_dh - p_dq (``<`` for an open end, kind
    4).  1 true, 0 false, 2 undecided by the float filter (a crossing end: a
    degree-4 sign)."""
    if ek == 0:
        return 1
    qx = X[dq]
    qy = Y[dq]
    hx = X[dh]
    hy = Y[dh]
    if ek == 1:
        return 1 if dot_xy(X[y], Y[y], X[o], Y[o], qx, qy, hx, hy) >= 0 else 0
    if ek == 2:
        return 1 if dot_xy(X[y], Y[y], X[ea], Y[ea], qx, qy, hx, hy) >= 0 else 0
    if ek == 4:
        return 1 if dot_xy(X[y], Y[y], X[ea], Y[ea], qx, qy, hx, hy) > 0 else 0
    # crossing X of line (o, u) with edge (c, e):
    # sign dot(X - y, u) = sign(N) * sign(cross(e - c, u)),
    # N = dot(c - y, u) cross(e - c, u) + dot(e - c, u) cross(o - c, u)
    ux = hx - qx
    uy = hy - qy
    cx = X[ea]
    cy = Y[ea]
    ex = X[eb]
    ey = Y[eb]
    ax = cx - X[y]
    ay = cy - Y[y]
    bx = ex - cx
    by = ey - cy
    gx = X[o] - cx
    gy = Y[o] - cy
    d1 = ax * ux + ay * uy
    d1a = abs(ax * ux) + abs(ay * uy)
    c1 = bx * uy - by * ux
    c1a = abs(bx * uy) + abs(by * ux)
    d2 = bx * ux + by * uy
    d2a = abs(bx * ux) + abs(by * uy)
    c2 = gx * uy - gy * ux
    c2a = abs(gx * uy) + abs(gy * ux)
    N = d1 * c1 + d2 * c2
    mag = d1a * c1a + d2a * c2a
    if abs(N) <= _FILTER * mag:
        return 2
    sD = cross_xy(cx, cy, ex, ey, qx, qy, hx, hy)
    sN = 1 if N > 0 else -1
    return 1 if sN * sD >= 0 else 0


@jit(inline="always")
def _lam(PX, PY, r, ux, uy, x):
    return (PX[x] - PX[r]) * ux + (PY[x] - PY[r]) * uy


@jit(inline="always")
def _off(PX, PY, r, ux, uy, x):
    return ux * (PY[x] - PY[r]) - uy * (PX[x] - PX[r])


@jit
def _end_lam(PX, PY, r, ux, uy, o, ek, ea, eb, clear):
    """Float depth of a finger record's tip limit (inf if none)."""
    if ek == 0:
        return np.inf
    lo = _lam(PX, PY, r, ux, uy, o)
    if ek == 1:
        return lo
    if ek == 2 or ek == 4:
        return _lam(PX, PY, r, ux, uy, ea)
    if clear >= 0.0:
        return lo + clear
    # crossing of the line through o (direction u) with edge (ea, eb)
    ax = PX[ea] - PX[o]
    ay = PY[ea] - PY[o]
    ex = PX[eb] - PX[ea]
    ey = PY[eb] - PY[ea]
    den = ex * uy - ey * ux
    t = -(ax * uy - ay * ux) / den
    if t < 0.0:
        t = 0.0
    elif t > 1.0:
        t = 1.0
    hx = PX[ea] + t * ex
    hy = PY[ea] + t * ey
    return (hx - PX[r]) * ux + (hy - PY[r]) * uy


@jit
def _palm_min(PX, PY, r, ux, uy, olo, ohi, f0, f1):
    """Smallest depth of the polygon inside the closed strip olo <= offset <=
    ohi (floats).  ``f0``, ``f1``: the first contacts, which lie on the strip's
    boundary lines (included whatever the rounding of their offsets)."""
    n = PX.shape[0]
    best = min(_lam(PX, PY, r, ux, uy, f0), _lam(PX, PY, r, ux, uy, f1))
    for x in range(n):
        o = _off(PX, PY, r, ux, uy, x)
        if olo <= o <= ohi:
            lm = _lam(PX, PY, r, ux, uy, x)
            if lm < best:
                best = lm
    for a in range(n):
        b = a + 1 if a + 1 < n else 0
        oa = _off(PX, PY, r, ux, uy, a)
        ob = _off(PX, PY, r, ux, uy, b)
        for c in (olo, ohi):
            if (oa - c) * (ob - c) < 0.0:
                la = _lam(PX, PY, r, ux, uy, a)
                lb = _lam(PX, PY, r, ux, uy, b)
                lm = la + (c - oa) / (ob - oa) * (lb - la)
                if lm < best:
                    best = lm
    return best


@jit(inline="always")
def _opening_test(w, lim, scale):
    """1 if w >= lim, 0 if w < lim, 2 if the float filter cannot tell."""
    if abs(w - lim) <= _FILTER * (scale + lim):
        return 2
    return 1 if w >= lim else 0


@jit
def _finish(F, IN, t, PX, PY, r, ux, uy, base, offb, sgn, kind, lam_lo0, lam_h0, lam_lo1,
            lam_h1, tmin, tmax, misal, min_o, max_o, mu, cgx, cgy, R):
    """Reported values of one feasible pair (floats only).  Depths and
    offsets are measured from p_r along u and its left normal; contact 0's
    finger line has offset ``base``, contact 1's ``base + offb``."""
    width = abs(offb)
    nx = -uy
    ny = ux
    if tmax < tmin:
        tmax = tmin
    ts = max(tmin, lam_h0, lam_h1)
    if ts > tmax:
        ts = tmax
    hi0 = min(ts, lam_h0)
    hi1 = min(ts, lam_h1)
    lo = max(lam_lo0, lam_lo1)
    hi = min(hi0, hi1)
    ref = min(lam_lo0, lam_lo1)
    overlap = hi - lo
    along = 0.5 * (lo + hi)
    perp = base + 0.5 * offb
    rx = PX[r]
    ry = PY[r]
    F[t, F_WIDTH] = width
    F[t, F_UX] = ux
    F[t, F_UY] = uy
    F[t, F_CLX] = sgn * nx
    F[t, F_CLY] = sgn * ny
    mx = rx + along * ux + perp * nx
    my = ry + along * uy + perp * ny
    F[t, F_MX] = mx
    F[t, F_MY] = my
    F[t, F_PX] = rx + ts * ux + perp * nx
    F[t, F_PY] = ry + ts * uy + perp * ny
    F[t, F_THETA] = np.arctan2(uy, ux)
    F[t, F_TMIN] = tmin - ref
    F[t, F_TMAX] = tmax - ref
    F[t, F_TSTAR] = ts - ref
    F[t, F_OVERLAP] = overlap
    # distance of the grasp line (through the centre, along the closing axis)
    # from the centroid, as a fraction of the part's size R
    coff = abs((mx - cgx) * ux + (my - cgy) * uy)
    coff = coff / R if R > 0.0 else 0.0
    F[t, F_COFF] = coff
    margin = (max_o - width) if kind == 0 else (width - min_o)
    if margin < 0.0:
        margin = 0.0
    F[t, F_MARGIN] = margin
    F[t, F_MISAL] = misal
    gap = -overlap if overlap < 0.0 else 0.0
    fc = mu > 0.0 and (np.arctan2(gap, width) + 0.5 * misal < np.arctan(mu))
    F[t, F_FC] = 1.0 if fc else 0.0
    q_center = 1.0 - coff
    if q_center < 0.0:
        q_center = 0.0
    ov = overlap if overlap > 0.0 else 0.0
    q_overlap = ov / (ov + width)
    q_margin = 1.0 if margin == np.inf else margin / (margin + width)
    slack = tmax - tmin
    q_depth = 1.0 if slack == np.inf else slack / (slack + width)
    q = 0.25 * (q_center + q_overlap + q_margin + q_depth) * np.cos(misal)
    F[t, F_SCORE] = 0.5 * (1.0 if fc else 0.0) + 0.5 * q
    o0 = base
    o1 = base + offb
    F[t, F_R0 + 0] = rx + lam_lo0 * ux + o0 * nx
    F[t, F_R0 + 1] = ry + lam_lo0 * uy + o0 * ny
    F[t, F_R0 + 2] = rx + hi0 * ux + o0 * nx
    F[t, F_R0 + 3] = ry + hi0 * uy + o0 * ny
    F[t, F_R1 + 0] = rx + lam_lo1 * ux + o1 * nx
    F[t, F_R1 + 1] = ry + lam_lo1 * uy + o1 * ny
    F[t, F_R1 + 2] = rx + hi1 * ux + o1 * nx
    F[t, F_R1 + 3] = ry + hi1 * uy + o1 * ny


@jit
def evaluate(X, Y, PX, PY, nxt, prv, src_c, src_w, pos, rec_status,
             s_h, s_q, s_sense, s_far, s_st, s_ek, s_ea, s_eb, s_cl,
             cand_s, cand_o, cand_v, min_o, max_o, flen, mu, allow_sq, allow_ex,
             cgx, cgy, R, scale, hull, F, IN):
    """Check exactly parallel candidate pairs against the gripper model.

    Candidate t pairs surface ``cand_s[t]`` with surface ``cand_o[t]``
    (``cand_v[t]`` False; the first must be the ccw one) or with the vertex
    contact at vertex ``cand_o[t]`` (``cand_v[t]`` True, the vertex takes the
    other sense and the surface's direction).  The cheap exact tests run
    first; a vertex contact's tip ray is shot only for pairs that survive
    them."""
    N = cand_s.shape[0]
    m = s_h.shape[0]
    nv = X.shape[0]
    # per-vertex pocket envelopes, built when a run of candidates of one
    # vertex is long enough to pay for them (candidates come grouped by vertex)
    chain_buf = np.empty(nv + 1, np.int64)
    grp_of = np.full(nv, -1, np.int64)
    gv0 = np.empty(nv + 1, np.int64)
    seg0 = np.empty(nv + 1, np.int64)
    gv1 = np.empty(nv + 1, np.int64)
    seg1 = np.empty(nv + 1, np.int64)
    env_v = -1
    G0 = -1
    i0 = -1
    G1 = -1
    i1 = -1
    for t in range(N):
        for c in range(N_I):
            IN[t, c] = -1
        IN[t, I_STATUS] = 0
        IN[t, I_UNC] = 0
        si = cand_s[t]
        oj = cand_o[t]
        isv = cand_v[t]
        # record 0 / 1 (ccw / cw): head, direction (dq -> dh), far vertex,
        # start vertex, end (kind, a, b, clearance); a vertex's end is shot
        # later (kind -1 until then)
        if isv:
            v = oj
            hs = s_h[si]
            qs = s_q[si]
            if s_sense[si] == 0:
                h0, f0, st0 = hs, s_far[si], s_st[si]
                k0, a0, b0, c0 = s_ek[si], s_ea[si], s_eb[si], s_cl[si]
                h1, f1, st1, k1, a1, b1, c1 = v, v, v, -1, -1, -1, -1.0
                rec0 = si
                rec1 = m + v
            else:
                h0, f0, st0, k0, a0, b0, c0 = v, v, v, -1, -1, -1, -1.0
                h1, f1, st1 = hs, s_far[si], s_st[si]
                k1, a1, b1, c1 = s_ek[si], s_ea[si], s_eb[si], s_cl[si]
                rec0 = m + v
                rec1 = si
            d0q, d0h, d1q, d1h = qs, hs, qs, hs
        else:
            sj = oj
            h0, f0, st0 = s_h[si], s_far[si], s_st[si]
            k0, a0, b0, c0 = s_ek[si], s_ea[si], s_eb[si], s_cl[si]
            h1, f1, st1 = s_h[sj], s_far[sj], s_st[sj]
            k1, a1, b1, c1 = s_ek[sj], s_ea[sj], s_eb[sj], s_cl[sj]
            d0q, d0h, d1q, d1h = s_q[si], s_h[si], s_q[sj], s_h[sj]
            rec0 = si
            rec1 = sj
        IN[t, I_REC0] = rec0
        IN[t, I_REC1] = rec1
        # kind: side of contact 1's line relative to contact 0's (exact)
        o = cross_xy(X[d0q], Y[d0q], X[d0h], Y[d0h], X[h0], Y[h0], X[h1], Y[h1])
        if o == 0:
            continue
        kind = 0 if o > 0 else 1
        IN[t, I_KIND] = kind
        if (kind == 0 and not allow_sq) or (kind == 1 and not allow_ex):
            continue
        # float frame: the longer of the two direction vectors
        ux = PX[d0h] - PX[d0q]
        uy = PY[d0h] - PY[d0q]
        wx = PX[d1h] - PX[d1q]
        wy = PY[d1h] - PY[d1q]
        if wx * wx + wy * wy > ux * ux + uy * uy:
            ux = wx
            uy = wy
        ln = np.sqrt(ux * ux + uy * uy)
        ux /= ln
        uy /= ln
        r = h0
        offb = _off(PX, PY, r, ux, uy, h1)
        width = abs(offb)
        unc = 0
        # openings
        if min_o > 0.0 or max_o < np.inf:
            sep = np.sqrt((PX[h1] - PX[h0]) ** 2 + (PY[h1] - PY[h0]) ** 2) * scale
            if min_o > 0.0:
                tst = _opening_test(width, min_o, sep)
                if tst == 0:
                    continue
                if tst == 2:
                    unc |= 1
            if max_o < np.inf:
                tst = _opening_test(max_o, width, sep)
                if tst == 0:
                    continue
                if tst == 2:
                    unc |= 2
        # depth ranges overlap (exact, except undecided crossing ends):
        # first the test that needs no vertex ray
        if k1 >= 0:
            e1 = _le_end(X, Y, st0, k1, a1, b1, h1, d1q, d1h)
            if e1 == 0:
                continue
            if e1 == 2:
                unc |= 4
        if k0 >= 0:
            e2 = _le_end(X, Y, st1, k0, a0, b0, h0, d0q, d0h)
            if e2 == 0:
                continue
            if e2 == 2:
                unc |= 8
        if isv:
            if v != env_v:
                env_v = v
                G0 = -1
                G1 = -1
                q = 1
                while t + q < N and cand_v[t + q] and cand_o[t + q] == v:
                    q += 1
                c = pocket_length(nxt, src_c[v], prv[v], pos, nv) + pocket_length(
                    nxt, nxt[v], src_w[v], pos, nv)
                if c > 16 and q > 2.0 * np.log2(c):
                    G0, i0, G1, i1 = vertex_envelopes(X, Y, nxt, prv, src_c, src_w, v,
                                                      chain_buf, grp_of, gv0, seg0, gv1, seg1)
            vk, va, vb = vertex_end(X, Y, nxt, prv, src_c, src_w, v, d0q, d0h,
                                    gv0, seg0, G0, i0, gv1, seg1, G1, i1)
            if vk == 2:
                # open if the vertex hit begins the next contact on this line
                sv = 1 - s_sense[si]
                srcv = src_c if sv == 0 else src_w
                stt = rec_status[sv * nv + va]
                if srcv[va] == v and (stt == 1 or stt == 2):
                    vk = 4
            IN[t, I_VEK] = vk
            IN[t, I_VEA] = va
            IN[t, I_VEB] = vb
            if k1 < 0:
                k1, a1, b1 = vk, va, vb
                e1 = _le_end(X, Y, st0, k1, a1, b1, h1, d1q, d1h)
                if e1 == 0:
                    continue
                if e1 == 2:
                    unc |= 4
            else:
                k0, a0, b0 = vk, va, vb
                e2 = _le_end(X, Y, st1, k0, a0, b0, h0, d0q, d0h)
                if e2 == 0:
                    continue
                if e2 == 2:
                    unc |= 8
        lam_st0 = _lam(PX, PY, r, ux, uy, st0)
        lam_st1 = _lam(PX, PY, r, ux, uy, st1)
        tmin = max(lam_st0, lam_st1)
        end0 = _end_lam(PX, PY, r, ux, uy, h0, k0, a0, b0, c0)
        end1 = _end_lam(PX, PY, r, ux, uy, h1, k1, a1, b1, c1)
        tmax = min(end0, end1)
        if flen < np.inf:
            tol = _FILTER * (scale + flen)
            # the palm cannot bind if even the part's nearest hull point (a
            # lower bound of the strip's nearest point) is far enough back
            hmin = np.inf
            for x in hull:
                lx = _lam(PX, PY, r, ux, uy, x)
                if lx < hmin:
                    hmin = lx
            if tmax > hmin + flen - 4.0 * tol:
                palm = _palm_min(PX, PY, r, ux, uy, min(0.0, offb), max(0.0, offb), f0, f1)
                palm += flen
                if tmin > palm + tol:
                    continue
                if abs(tmin - palm) <= tol:
                    unc |= 16
                if palm < tmax:
                    tmax = palm
        IN[t, I_STATUS] = 2 if unc else 1
        IN[t, I_UNC] = unc
        _finish(F, IN, t, PX, PY, r, ux, uy, 0.0, offb, 1.0 if kind == 0 else -1.0, kind,
                _lam(PX, PY, r, ux, uy, f0), _lam(PX, PY, r, ux, uy, h0),
                _lam(PX, PY, r, ux, uy, f1), _lam(PX, PY, r, ux, uy, h1),
                tmin, tmax, 0.0, min_o, max_o, mu, cgx, cgy, R)


@jit
def evaluate_tol(PX, PY, s_h, s_q, s_far, s_st, s_ek, s_ea, s_eb, s_cl, s_pt,
                 cand_a, cand_b, min_o, max_o, flen, mu, allow_sq, allow_ex,
                 cgx, cgy, R, F, IN):
    """Nearly parallel pairs (``angle_tol > 0``): ccw surface ``cand_a[t]``
    and cw surface ``cand_b[t]`` whose directions differ.  Approximate, in
    floats: the frame is the bisector of the two directions, each finger line
    is represented by the mean offset of its run's end vertices."""
    N = cand_a.shape[0]
    for t in range(N):
        for c in range(N_I):
            IN[t, c] = -1
        IN[t, I_STATUS] = 0
        IN[t, I_UNC] = 0
        A = cand_a[t]
        B = cand_b[t]
        IN[t, I_REC0] = A
        IN[t, I_REC1] = B
        ax = PX[s_h[A]] - PX[s_q[A]]
        ay = PY[s_h[A]] - PY[s_q[A]]
        la = np.sqrt(ax * ax + ay * ay)
        ax /= la
        ay /= la
        bx = PX[s_h[B]] - PX[s_q[B]]
        by = PY[s_h[B]] - PY[s_q[B]]
        lb = np.sqrt(bx * bx + by * by)
        bx /= lb
        by /= lb
        misal = np.arctan2(abs(ax * by - ay * bx), ax * bx + ay * by)
        ux = ax + bx
        uy = ay + by
        lu = np.sqrt(ux * ux + uy * uy)
        ux /= lu
        uy /= lu
        r = s_h[A]
        offa = 0.5 * (_off(PX, PY, r, ux, uy, s_h[A]) + _off(PX, PY, r, ux, uy, s_far[A]))
        offb = 0.5 * (_off(PX, PY, r, ux, uy, s_h[B]) + _off(PX, PY, r, ux, uy, s_far[B]))
        d = offb - offa
        if d == 0.0:
            continue
        kind = 0 if d > 0 else 1
        IN[t, I_KIND] = kind
        if (kind == 0 and not allow_sq) or (kind == 1 and not allow_ex):
            continue
        width = abs(d)
        if width < min_o or width > max_o:
            continue
        ends = np.empty(2)
        for z in range(2):
            S = A if z == 0 else B
            if s_ek[S] == 0:
                ends[z] = np.inf
            else:
                ends[z] = (s_pt[S, 0] - PX[r]) * ux + (s_pt[S, 1] - PY[r]) * uy
        tmin = max(_lam(PX, PY, r, ux, uy, s_st[A]), _lam(PX, PY, r, ux, uy, s_st[B]))
        tmax = min(ends[0], ends[1])
        if tmin > tmax:
            continue
        if flen < np.inf:
            palm = _palm_min(PX, PY, r, ux, uy, min(offa, offb), max(offa, offb),
                             s_far[A], s_far[B]) + flen
            if tmin > palm:
                continue
            if palm < tmax:
                tmax = palm
        IN[t, I_STATUS] = 1
        _finish(F, IN, t, PX, PY, r, ux, uy, offa, d, 1.0 if kind == 0 else -1.0, kind,
                _lam(PX, PY, r, ux, uy, s_far[A]), _lam(PX, PY, r, ux, uy, s_h[A]),
                _lam(PX, PY, r, ux, uy, s_far[B]), _lam(PX, PY, r, ux, uy, s_h[B]),
                tmin, tmax, misal, min_o, max_o, mu, cgx, cgy, R)
