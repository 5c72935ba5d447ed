"""Kernels of the reachable grasping surfaces and the single-vertex arcs.

Sec. III of the paper: a single straight finger reaches vertex ``j`` from
infinity along the rope segment ``(j, source_j)`` (the boundary of ``j``'s
free arc).  :func:`build_surfaces` turns the rope segments of both senses
into maximal surface records; :func:`vertex_arcs` gives, per strictly convex
visible vertex and sense, the open arc of palm directions in which a finger
touches that vertex alone; :func:`arc_ranges` finds, by binary search in
the exactly sorted surface directions, the surfaces each arc can face.

Kernels take the bundles of :mod:`convexrope.grasp._bundles` and never
validate; the inner helpers take scalars.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from ..core.predicates import cross_xy, dot_xy, orient_xy
from ._order import dir_cmp, rel_cmp
from .codes import (
    CCW,
    CW,
    END_AT_HEAD,
    END_EDGE,
    END_ESCAPES,
    END_OPEN,
    END_VERTEX,
    SEG_ABSORBED,
    SEG_DROPPED,
    SEG_RECORD,
)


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
def build_surfaces(P, shadow_c, shadow_w):
    """The maximal reachable grasping surfaces of both senses.

    One record per visible vertex ``j`` and sense, the rope segment
    ``(j, source_j)`` extended over the collinear run of the rope beyond the
    source; a record whose shadow ray runs on along an edge at ``j`` is part of
    a longer collinear run and is dropped (the run's last vertex carries it).

    A record whose head is isolated (a virtual surface ending at j) and
    leaves room beyond j is dropped unless the part near j lies on the same
    side of the finger line as at the other contacts.

    ``P`` is a :class:`~convexrope.grasp._bundles.PolygonData`,
    ``shadow_c`` / ``shadow_w`` the :class:`~convexrope.grasp._bundles.ShadowData`
    of the two senses.  Returns the fields of
    :class:`~convexrope.grasp._bundles.SurfaceData` but ``tip``, in order:
    head, source, sense, run length, farthest (palm-side) vertex, start vertex
    of the depth range, all-edges flag, end kind (``END_*``), end vertex /
    edge endpoints, clearance, and the ``SEG_*`` status of every (sense,
    vertex).
    """
    X = P.X
    Y = P.Y
    nxt = P.nxt
    prv = P.prv
    visible = P.visible
    src_c = P.src_c
    src_w = P.src_w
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
    status = np.zeros(2 * n, np.int64)  # SEG_HIDDEN until decided
    m = 0
    for sn in (CCW, CW):
        src = src_c if sn == CCW else src_w
        sh = shadow_c if sn == CCW else shadow_w
        shv = sh.vertex
        she = sh.edge
        shc = sh.clearance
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
                    status[sn * n + j] = SEG_ABSORBED
                else:
                    status[sn * n + j] = SEG_DROPPED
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
                if sn == CCW:
                    ok = _wedge_left(X[s], Y[s], X[j], Y[j], X[j], Y[j], X[a], Y[a], X[b], Y[b])
                else:
                    ok = _wedge_left(X[j], Y[j], X[s], Y[s], X[j], Y[j], X[a], Y[a], X[b], Y[b])
                if not ok:
                    status[sn * n + j] = SEG_DROPPED
                    continue
            status[sn * n + j] = SEG_RECORD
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
                ek[m] = END_ESCAPES
            elif c == 0.0:
                ek[m] = END_AT_HEAD
            elif shv[j] >= 0:
                ek[m] = END_VERTEX
                ea[m] = shv[j]
            else:
                ek[m] = END_EDGE
                ea[m] = she[j]
                eb[m] = (she[j] + 1) % n
            m += 1
    # an end that reaches vertex x where the next contact of the same line
    # begins is open: x follows the head on its rope and carries a record, or
    # is part of a longer one
    for k in range(m):
        if ek[k] == END_VERTEX:
            x = ea[k]
            src = src_c if sense[k] == CCW else src_w
            stt = status[sense[k] * n + x]
            if src[x] == h[k] and (stt == SEG_RECORD or stt == SEG_ABSORBED):
                ek[k] = END_OPEN
    return (h[:m].copy(), q[:m].copy(), sense[:m].copy(), ln[:m].copy(), far[:m].copy(),
            st[:m].copy(), edge[:m].copy(), ek[:m].copy(), ea[:m].copy(), eb[:m].copy(),
            cl[:m].copy(), status)



# --------------------------------------------------------------------------
# single-vertex contacts: the arcs of palm directions at each convex vertex
# --------------------------------------------------------------------------


@jit
def vertex_arcs(P):
    """Open arcs of *palm directions* w (from the contact toward the palm)
    for which a straight finger touches vertex v alone, locally supports the
    polygon there and reaches v from infinity (Sec. III: w inside v's free
    arc).  Per strictly convex visible vertex and sense, one arc (or none):

    * ccw sense (part on the right of w): free arc  n  (dir(v-), -dir(v+)),
    * cw sense  (part on the left of w):  free arc  n  (-dir(v-), dir(v+)),

    where v- / v+ are the CW / CCW neighbours.  Each arc is returned by its
    lower and upper boundary directions, each as a pair of vertex indices
    ``(from, to)``.  Returns the fields of
    :class:`~convexrope.grasp._bundles.ArcData`, in order.
    """
    X = P.X
    Y = P.Y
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
        if not P.visible[v]:
            continue
        a = P.prv[v]
        b = P.nxt[v]
        vx = X[v]
        vy = Y[v]
        if orient_xy(X[a], Y[a], vx, vy, X[b], Y[b]) <= 0:
            continue  # reflex or flat: no line supports the polygon at v alone
        s = P.src_c[v]
        s2 = P.src_w[v]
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
            asn[k] = CCW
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
            asn[k] = CW
            l0[k] = lo0
            l1[k] = lo1
            u0[k] = v
            u1[k] = s2
            k += 1
    # an arc contains the angle 0 when its lower bound is not before its
    # upper bound in absolute order
    wraps = np.zeros(k, np.bool_)
    for i in range(k):
        wraps[i] = dir_cmp(X[l0[i]], Y[l0[i]], X[l1[i]], Y[l1[i]],
                           X[u0[i]], Y[u0[i]], X[u1[i]], Y[u1[i]]) >= 0
    return (av[:k].copy(), asn[:k].copy(), l0[:k].copy(), l1[:k].copy(), u0[:k].copy(),
            u1[:k].copy(), wraps)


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
def arc_ranges(P, S, A, srt_c, srt_w):
    """For each vertex arc of ``A`` (:class:`~convexrope.grasp._bundles.ArcData`),
    the surfaces of ``S`` of the opposite sense whose palm
    direction lies strictly inside it: a cyclic range [lo, hi) of that
    sense's exactly sorted surfaces (``srt_w`` for a ccw arc, ``srt_c`` for a
    cw one); for an arc containing angle 0 the range wraps (lo > hi allowed,
    meaning [lo, M) then [0, hi)).  Returns (lo, hi, count)."""
    X = P.X
    Y = P.Y
    s_h = S.head
    s_q = S.source
    a_sense = A.sense
    l0 = A.lo_from
    l1 = A.lo_to
    u0 = A.hi_from
    u1 = A.hi_to
    k = a_sense.shape[0]
    lo = np.zeros(k, np.int64)
    hi = np.zeros(k, np.int64)
    cnt = np.zeros(k, np.int64)
    for i in range(k):
        srt = srt_w if a_sense[i] == CCW else srt_c
        a = _count_before(X, Y, srt, s_h, s_q, X[l0[i]], Y[l0[i]], X[l1[i]], Y[l1[i]], False)
        b = _count_before(X, Y, srt, s_h, s_q, X[u0[i]], Y[u0[i]], X[u1[i]], Y[u1[i]], True)
        lo[i] = a
        hi[i] = b
        if A.wraps[i]:
            cnt[i] = srt.shape[0] - a + b
        else:
            cnt[i] = max(b - a, 0)
    return lo, hi, cnt


