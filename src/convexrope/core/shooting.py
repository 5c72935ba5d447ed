"""Exact ray shooting: where a contact's shadow ray first meets the polygon.

The paper's ``shadow`` array (Sec. VI, Fig. 7) is replaced by exact "pocket"
ray shooting on the chain under one of the two lids that the cardioid hull of
the contact closes (see :func:`shoot`).  The chain scan
(:func:`scan_ray`) and the order of two hits along a ray (:func:`before`,
:func:`crossing_first`) are the one ray-shooting engine of the package: the
grasp planner's vertex-contact tip rays and pocket envelopes use them too.

Kernels take arrays and scalars and never validate.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from .predicates import cross_xy, dot_xy, orient_xy
from .rope_pass import STAT_POCKET


@jit
def in_open_arc(jx, jy, ax, ay, sx, sy, bx, by):
    """Whether the direction p_j - p_s lies strictly inside the open arc that
    runs counterclockwise from direction p_a - p_j to direction p_b - p_j."""
    ab = cross_xy(jx, jy, ax, ay, jx, jy, bx, by)
    # s = a (the rope arrives along the edge from a, the common case) makes
    # ad exactly 0; the float filter cannot see that and would take the
    # exact path for it
    ad = 0 if sx == ax and sy == ay else cross_xy(jx, jy, ax, ay, sx, sy, jx, jy)
    if ab > 0:
        return ad > 0 and cross_xy(sx, sy, jx, jy, jx, jy, bx, by) > 0
    if ab < 0:
        # the complement is the closed arc from b to a, shorter than pi
        return not (cross_xy(jx, jy, bx, by, sx, sy, jx, jy) >= 0 and ad <= 0)
    # a and b opposite: the arc is an open half-plane
    return ad > 0


@jit
def crossing_first(jx, jy, ax, ay, bx, by, cx, cy, ex, ey):
    """Whether the ray's crossing with edge (a, b) comes before its crossing
    with edge (c, e).  Both edges cross the ray's line properly and do not
    intersect each other except at a shared endpoint; ``j`` is the ray's
    origin.  Only orient2d is needed: of two segments that do not cross, one
    lies on one side of the other's line."""
    sa = orient_xy(cx, cy, ex, ey, ax, ay)
    sb = orient_xy(cx, cy, ex, ey, bx, by)
    if sa * sb >= 0 and (sa != 0 or sb != 0):
        side = sa if sa != 0 else sb
        return side == orient_xy(cx, cy, ex, ey, jx, jy)
    tc = orient_xy(ax, ay, bx, by, cx, cy)
    te = orient_xy(ax, ay, bx, by, ex, ey)
    side = tc if tc != 0 else te
    return side != orient_xy(ax, ay, bx, by, jx, jy)


@jit
def before(jx, jy, k1, a1x, a1y, b1x, b1y, k2, a2x, a2y, b2x, b2y):
    """Whether hit 1 comes before hit 2 along the ray from j.  A hit is a
    vertex a (kind 2) or a proper crossing of the edge (a, b) (kind 3); both
    lie on the ray beyond j, which fixes its direction.  Degree-2 predicates
    only."""
    if k1 == 2 and k2 == 2:
        # the nearer vertex: dot(q2 - q1, q1 - j) > 0
        return dot_xy(a1x, a1y, a2x, a2y, jx, jy, a1x, a1y) > 0
    if k1 == 2:
        # vertex q before the crossing of (c, e) iff q is on j's side of (c, e)
        return orient_xy(a2x, a2y, b2x, b2y, a1x, a1y) == orient_xy(
            a2x, a2y, b2x, b2y, jx, jy
        )
    if k2 == 2:
        return orient_xy(a1x, a1y, b1x, b1y, a2x, a2y) != orient_xy(
            a1x, a1y, b1x, b1y, jx, jy
        )
    return crossing_first(jx, jy, a1x, a1y, b1x, b1y, a2x, a2y, b2x, b2y)


@jit
def edge_hit(ox, oy, qx, qy, hx, hy, ax, ay, bx, by, oa, ob):
    """How the ray from o with direction h - q meets edge (a, b), given the
    sides ``oa``, ``ob`` of a and b (signs of cross(h - q, p - o)): 2 at
    vertex a (on the line, beyond o), 3 a proper crossing beyond o, else 0.
    The one hit classification of :func:`scan_ray` and of the box-tree
    search (:func:`convexrope.core.raycast.first_hit`)."""
    if oa == 0:
        # vertex a on the line: a hit if beyond o
        if dot_xy(ox, oy, ax, ay, qx, qy, hx, hy) > 0:
            return 2
        return 0
    if oa != ob and ob != 0:
        # proper crossing of the line; beyond o iff orient(a, b, o) and
        # cross(b - a, h - q) have opposite signs
        if orient_xy(ax, ay, bx, by, ox, oy) * cross_xy(ax, ay, bx, by, qx, qy, hx, hy) < 0:
            return 3
    return 0


@jit
def scan_ray(x, y, ox, oy, qx, qy, hx, hy, first, last):
    """First hit, strictly beyond the origin o, of the ray from o with
    direction h - q, with the chain of edges (first, first+1), ...,
    (last-1, last) (indices cyclic; x[n] is vertex 0 again).

    Returns ``(kind, index, examined)``: kind 0 no hit, kind 2 the first hit
    is vertex ``index``, kind 3 it is interior to edge ``(index, index+1)``;
    ``examined`` counts the edges looked at.  The one chain scan of the
    package: :func:`shoot` (the shadow of a contact, Sec. VI) and the
    tip rays of the grasp planner's vertex contacts both run it.  Exact,
    with degree-2 predicates only.
    """
    n = x.shape[0] - 1
    best_kind = 0
    best = -1
    bax = 0.0
    bay = 0.0
    bbx = 0.0
    bby = 0.0
    a = first % n
    ax = x[a]
    ay = y[a]
    # side of each vertex: sign of cross(h - q, p - o)
    oa = cross_xy(qx, qy, hx, hy, ox, oy, ax, ay)
    examined = 0
    stop = last % n
    while True:
        b = a + 1  # x[n] is vertex 0 again
        bx = x[b]
        by = y[b]
        examined += 1
        ob = cross_xy(qx, qy, hx, hy, ox, oy, bx, by)
        kind = edge_hit(ox, oy, qx, qy, hx, hy, ax, ay, bx, by, oa, ob)
        if kind != 0:
            if best_kind == 0 or before(
                ox, oy, kind, ax, ay, bx, by, best_kind, bax, bay, bbx, bby
            ):
                best_kind = kind
                best = a
                bax = ax
                bay = ay
                bbx = bx
                bby = by
        bb = b % n
        if bb == stop:
            # the chain's last vertex
            if ob == 0 and dot_xy(ox, oy, bx, by, qx, qy, hx, hy) > 0:
                if best_kind == 0 or before(
                    ox, oy, 2, bx, by, bx, by, best_kind, bax, bay, bbx, bby
                ):
                    best_kind = 2
                    best = bb
            break
        a = bb
        ax = bx
        ay = by
        oa = ob
        if examined > n:
            break
    return best_kind, best, examined


@jit
def shoot(x, y, j, s, s2):
    """First boundary point on the ray from p_s through p_j, beyond p_j.

    ``s`` is the CCW source of ``j`` and ``s2`` its CW source, in a CCW
    polygon (for the CW sense the shell calls this on the mirrored, reversed
    polygon).

    Returns ``(kind, index, examined)``: kind 0 the ray escapes; kind 1
    clearance 0 (it enters the interior at p_j or runs along an edge at j:
    index is the edge (j, j+1)); kind 2 the first hit is vertex ``index``;
    kind 3 the first hit is interior to edge ``(index, index+1)``.
    ``examined`` counts the pocket edges looked at.

    Why this is exact and local (our replacement for the paper's ``shadow``
    array, Sec. VI and Fig. 7): the ray leaves p_j in the direction d of the
    CCW rope's last segment (s, j).  If d is not inside the polygon's
    exterior wedge at j (CCW from the direction of j-1 to that of j+1) the
    clearance is 0.  If d is in the free arc of j (CCW from the direction of
    s to that of s2; Sec. III, Fig. 4) the ray escapes.  Otherwise the rest
    of the exterior wedge is the corner, at j, of one of the two pockets that
    the cardioid hull of j closes: the pocket of the CCW rope segment (s, j)
    over the chain s, ..., j (when d lies between the directions of j-1 and
    s), or the pocket of the CW rope segment (j, s2) over the chain j, ...,
    s2.  A ray from an end of a lid cannot cross the lid, and no other part
    of the boundary enters a pocket (it would cross the free lid), so the
    first hit is on that chain: :func:`scan_ray` examines its edges with
    exact predicates, from p_j in the direction p_j - p_s.
    (Both cases occur: the chain s..j need not lie on one side of the line
    through s and j.)
    """
    n = x.shape[0] - 1
    jn = j + 1
    jp = j - 1 if j > 0 else n - 1
    jx = x[j]
    jy = y[j]
    sx = x[s]
    sy = y[s]
    if not in_open_arc(jx, jy, x[jp], y[jp], sx, sy, x[jn], y[jn]):
        return 1, j, 0
    # d is antiparallel to the direction of s, so the free arc (from the
    # direction of s CCW to that of s2) contains d exactly when it is wider
    # than pi, and d runs along the lid (j, s2) exactly when it is pi.
    ab = cross_xy(jx, jy, sx, sy, jx, jy, x[s2], y[s2])
    if ab < 0:
        return 0, -1, 0
    if ab == 0:
        # the cardioid is straight at j: the ray runs along the lid to s2
        return 2, s2 % n, 0
    if s % n != jp and in_open_arc(jx, jy, x[jp], y[jp], sx, sy, sx, sy):
        return scan_ray(x, y, jx, jy, sx, sy, jx, jy, s, jp)
    if jn % n == s2 % n:  # pragma: no cover - guard, see the proof above
        return 1, j, 0
    return scan_ray(x, y, jx, jy, sx, sy, jx, jy, jn, s2)


@jit(nogil=True)
def shoot_all(x, y, js, ss, s2s, stats):
    """:func:`shoot` for many contacts; returns (kind, index) arrays."""
    m = js.shape[0]
    kind = np.empty(m, np.int64)
    idx = np.empty(m, np.int64)
    examined = 0
    for q in range(m):
        k, t, e = shoot(x, y, js[q], ss[q], s2s[q])
        kind[q] = k
        idx[q] = t
        examined += e
    stats[STAT_POCKET] += examined
    return kind, idx
