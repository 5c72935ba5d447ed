"""Numba kernels of the convex rope algorithm (no validation here).

All kernels work on an *internal* polygon: float64 arrays ``x``, ``y`` of
length ``n + 1``, counterclockwise, vertex 0 the lexicographically smallest
vertex (so it is extremal in the negative x direction, as Sec. V, input 2,
requires) and ``x[n], y[n]`` a copy of vertex 0 (Sec. V, input 3).  The
public shell (:mod:`convexrope.ropes`) builds that polygon, calls the kernels
and maps every index back to the caller's numbering.

Section, step and figure numbers refer to M. A. Peshkin and A. C. Sanderson,
"Reachable grasps on a polygon: the convex rope algorithm", IEEE Trans.
Robotics and Automation 2(1), 1986.

Exactness
---------
The paper keeps a float *cumulative angle* per polygon edge (``cumangl``) and
per convex-path segment (``pathangl``) and compares them against a
0.1-radian threshold.  Every such comparison is between two angles of the
*same* direction (Sec. VI: both follow the edge ``(i-1, i)``, or both the edge
``(v, v+1)``), so their difference is an exact multiple of 2 pi and only the
number of turns matters.  We therefore store an integer *winding* per angle
and update it exactly: an angle is ``2 pi w + theta`` with ``theta`` in
``(-pi, pi]``; turning by ``tau`` in ``(-pi, pi]`` from direction ``u`` to
direction ``v`` adds one to ``w`` exactly when ``tau > 0``, ``u`` lies in the
upper half ``(0, pi]`` and ``v`` in the lower half ``(-pi, 0]``, and removes
one when ``tau < 0``, ``u`` is lower and ``v`` upper.  Half-plane membership
is a comparison of coordinates and the sign of ``tau`` is an exact
``orient2d``, so no decision depends on rounding.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ._predicates import cross_xy, dot_xy, orient_xy

# indices into the ``stats`` array filled by the kernels
STAT_TURNS = 0  # calls of the paper's CCW(k, j, i) function (Sec. V step 1)
STAT_TESTS = 1  # other exact predicate evaluations (patching, shadows)
STAT_PUSHES = 2  # stack pushes
STAT_PATCHES = 3  # iterations of the path-patching loop (Fig. 9)
STAT_POCKET = 4  # edges examined by the shadow ray shooting
N_STATS = 5

# Helpers take coordinates, not arrays: numba compiles small helpers that
# take arrays into markedly slower loops (measured 3-4x).


@njit(cache=True)
def _turn(kx, ky, jx, jy, ix, iy):
    """Sign of the paper's CCW(k, j, i) in (-pi, pi] (Sec. V step 1).

    +1 for a left turn and for an exact reversal (the C code's
    ``atan2(+0, cos < 0)`` is +pi), 0 for straight ahead, -1 for a right turn.
    """
    s = orient_xy(kx, ky, jx, jy, ix, iy)
    if s != 0:
        return s
    if dot_xy(kx, ky, jx, jy, jx, jy, ix, iy) < 0:
        return 1
    return 0


@njit(cache=True)
def _upper(ax, ay, bx, by):
    """Whether the direction a -> b has its angle in (0, pi]."""
    return by > ay or (by == ay and bx < ax)


@njit(cache=True)
def _add_turn(w, x, y, k, j, i):
    """Winding of direction j -> i reached from direction k -> j with winding w.

    ``k < 0`` is the paper's fake vertex -1: the reference direction is the
    positive x axis (winding 0), and the angle of ``j -> i`` against it lies
    in (-pi, pi], so the winding stays 0.
    """
    if k < 0:
        return w
    kx = x[k]
    ky = y[k]
    jx = x[j]
    jy = y[j]
    ix = x[i]
    iy = y[i]
    t = _turn(kx, ky, jx, jy, ix, iy)
    if t > 0:
        if _upper(kx, ky, jx, jy) and not _upper(jx, jy, ix, iy):
            return w + 1
    elif t < 0:
        if (not _upper(kx, ky, jx, jy)) and _upper(jx, jy, ix, iy):
            return w - 1
    return w


@njit(cache=True)
def _line_meets_segment(vx, vy, jx, jy, hx, hy, ix, iy):
    """The C code's ``xs`` test (Sec. V step 3, Fig. 9 case C).

    Whether the line through ``h = i-1`` and ``i`` meets the closed segment
    ``(v, j)``, or ``v`` lies on that line.  The printed text says
    "segment(i-1, i) intersects segment(stack_sp, v)"; the authors' code tests
    the line, and so do we.  With ``p = cross(p_i - p_v, p_{i-1} - p_i)`` and
    ``q = cross(p_j - p_v, p_{i-1} - p_i)`` the C code asks ``p == 0`` or
    ``0 <= p/q <= 1``; we decide that from the exact signs of ``p``, ``q``
    and ``q - p``.
    """
    sp = orient_xy(vx, vy, ix, iy, hx, hy)
    if sp == 0:
        return True
    sq = cross_xy(vx, vy, jx, jy, ix, iy, hx, hy)
    if sq == 0 or sp != sq:
        return False
    sqp = orient_xy(ix, iy, jx, jy, hx, hy)
    return sqp == 0 or sqp == sq


@njit(cache=True, nogil=True)
def rope_pass(x, y, stats):
    """One pass of the CCW convex rope algorithm (Sec. V).

    Parameters
    ----------
    x, y : float64 arrays of length n + 1
        The internal polygon (see the module docstring).
    stats : int64 array of length N_STATS
        Counters, incremented in place.

    Returns
    -------
    source : int64 array of length n + 1
        ``source[i]`` is the vertex before ``i`` on the CCW convex rope to
        ``i`` (Sec. III), or -1.  As in the paper it may also be set for some
        vertices that are not externally visible (a "partial rope"); the
        shell only reports sources of vertices that have both a CCW and a CW
        source.  ``source[0] = source[n]`` (the looped tree of Fig. 6).
    hull : int64 array
        The final stack without the fake vertex -1 and without the closing
        copy ``n``: every vertex on the convex hull boundary, in CCW order
        from 0 (collinear ones included, see ``right turn`` below).

    Notes
    -----
    Deviations from the printed algorithm, all deliberate:

    * Angles are integer windings (module docstring); the tests
      ``pathangl - cumangl > 0.1`` become ``w_path > w_cum``.
    * "Test for right turn" pops ``stack_sp`` only on a strict right turn.
      The paper pops on ``pathangl_{sp+1} <= pathangl_sp``, i.e. also when
      ``i`` continues straight on; keeping such vertices makes every vertex
      on a bounding ray part of the rope, so the source is the nearest one
      and collinear hull vertices stay on the stack (``hull_boundary``).
    * After the patch loop re-pushes vertices (Fig. 9 case A) the path angle
      toward ``i`` is recomputed before ``i`` is pushed.  The printed code
      reuses the angle computed before the re-push (a stale value), which can
      make the next "test for disagreement" fire falsely.
    * The paper's ``shadow`` output is not computed here: the vertex that pops
      ``j`` is not always on the first segment hit by the ray beyond ``j``.
      See :func:`shoot`.
    * No size limit (the C arrays cap n at 999): arrays are sized from n and
      the stack grows on demand.
    """
    n = x.shape[0] - 1
    source = np.full(n + 1, -1, np.int64)
    head = np.full(n + 1, -1, np.int64)  # mostcw(j): head node of j's list
    vtx = np.empty(n + 2, np.int64)  # list node -> vertex
    nxt = np.empty(n + 2, np.int64)  # list node -> next node (next most-CW)
    cum = np.zeros(n + 1, np.int64)  # winding of cumangl(i), edge (i-1, i)
    cap = n + 4
    hul = np.empty(cap, np.int64)
    ang = np.zeros(cap, np.int64)  # winding of pathangl(sp), path segment
    turns = 0
    tests = 0
    pushes = 2
    patches = 0

    # Sec. V step 2: initialize.
    hul[0] = -1
    hul[1] = 0
    hul[2] = 1
    ang[1] = 0
    ang[2] = 0
    sp = 2
    source[1] = 0
    vtx[0] = 1
    nxt[0] = -1
    head[0] = 0
    nodes = 1
    cum[1] = 0

    # Sec. V step 3: compute.
    for i in range(2, n + 1):
        if sp + 3 >= cap:
            hul, ang, cap = _grow_stack(hul, ang, sp)
        ix = x[i]
        iy = y[i]
        # Update cumangl and pathangl.
        cum[i] = _add_turn(cum[i - 1], x, y, i - 2, i - 1, i)
        ang[sp + 1] = _add_turn(ang[sp], x, y, hul[sp - 1], hul[sp], i)
        turns += 2
        # Test for disagreement (Bykat detection): the path has wound once
        # more than the polygon boundary, so i-1 cannot be on the path.
        if ang[sp + 1] > cum[i]:
            sp -= 1  # reject i-1
        # Test for right turn; reject stack_sp.
        while sp > 1:
            k = hul[sp - 1]
            j = hul[sp]
            turns += 1
            if _turn(x[k], y[k], x[j], y[j], ix, iy) >= 0:
                break
            sp -= 1
        # Patch up the convex path (Fig. 9).  v is the most-CW destination
        # of a rope from j = stack_sp; if i is CCW of v, j is not the source
        # of both.
        while True:
            j = hul[sp]
            m = head[j]
            if m < 0:
                break
            v = vtx[m]
            patches += 1
            turns += 1
            jx = x[j]
            jy = y[j]
            vx = x[v]
            vy = y[v]
            tv = _turn(jx, jy, vx, vy, ix, iy)
            if tv < 0:
                break
            # tv == 0: i lies straight on beyond v, on the ray from j through
            # v, so the rope to i passes through v and v is i's source (the
            # nearest vertex on the bounding ray); the paper stops here and
            # gives i the farther source j.  We extend the path as in case A.
            if tv > 0:
                # Case C: segment (i-1, i) cuts the path segment (j, v).
                tests += 1
                xs = _line_meets_segment(vx, vy, jx, jy, x[i - 1], y[i - 1], ix, iy)
                # Case B: v is concave with respect to j and i: following the
                # path to j, then to v, then along edge (v, v+1) winds once
                # more than the boundary does.
                rm = False
                if not xs:
                    wv = _add_turn(ang[sp], x, y, hul[sp - 1], j, v)
                    wv1 = _add_turn(wv, x, y, j, v, v + 1)
                    turns += 2
                    rm = wv1 > cum[v + 1]
                if xs or rm:
                    # Old most-CW is invalid: v is not externally visible and
                    # neither is any vertex from v to i-1.  Unlink v and cut
                    # the record of sources back to v; a killed entry stores
                    # -2-v' so that runs killed earlier are skipped in one step.
                    head[j] = nxt[m]
                    kill = i - 1
                    while kill >= v:
                        dead = source[kill]
                        source[kill] = -2 - v
                        if dead < -1:
                            kill = -dead - 2
                        kill -= 1
                    continue
            # Case A: stack_sp is wrong; extend the path through v.
            if sp > 2 * n + 8:
                raise ValueError("convex path overflow: the polygon is not simple")
            if sp + 3 >= cap:
                hul, ang, cap = _grow_stack(hul, ang, sp)
            ang[sp + 1] = _add_turn(ang[sp], x, y, hul[sp - 1], j, v)
            turns += 1
            sp += 1
            hul[sp] = v
            pushes += 1
        j = hul[sp]
        source[i] = j
        vtx[nodes] = i
        nxt[nodes] = head[j]
        head[j] = nodes
        nodes += 1
        # Recompute the path angle toward i (the printed code's value may be
        # stale after case A re-pushes).
        ang[sp + 1] = _add_turn(ang[sp], x, y, hul[sp - 1], j, i)
        turns += 1
        sp += 1
        hul[sp] = i
        pushes += 1

    source[0] = source[n]
    for k in range(n + 1):
        if source[k] < 0:
            source[k] = -1
    stats[STAT_TURNS] += turns
    stats[STAT_TESTS] += tests
    stats[STAT_PUSHES] += pushes
    stats[STAT_PATCHES] += patches
    return source, hul[1:sp].copy()


@njit(cache=True)
def _grow_stack(hul, ang, sp):
    cap = 2 * hul.shape[0]
    h2 = np.empty(cap, np.int64)
    a2 = np.zeros(cap, np.int64)
    h2[: sp + 1] = hul[: sp + 1]
    a2[: sp + 1] = ang[: sp + 1]
    return h2, a2, cap


@njit(cache=True)
def _in_open_arc(jx, jy, ax, ay, sx, sy, bx, by):
    """Whether the direction p_j - p_s lies strictly inside the open arc that
    runs counterclockwise from direction p_a - p_j to direction p_b - p_j."""
    ab = cross_xy(jx, jy, ax, ay, jx, jy, bx, by)
    ad = cross_xy(jx, jy, ax, ay, sx, sy, jx, jy)
    if ab > 0:
        return ad > 0 and cross_xy(sx, sy, jx, jy, jx, jy, bx, by) > 0
    if ab < 0:
        # the complement is the closed arc from b to a, shorter than pi
        return not (cross_xy(jx, jy, bx, by, sx, sy, jx, jy) >= 0 and ad <= 0)
    # a and b opposite: the arc is an open half-plane
    return ad > 0


@njit(cache=True)
def _crossing_first(jx, jy, ax, ay, bx, by, cx, cy, ex, ey):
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


@njit(cache=True)
def _before(jx, jy, k1, a1x, a1y, b1x, b1y, k2, a2x, a2y, b2x, b2y):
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
    return _crossing_first(jx, jy, a1x, a1y, b1x, b1y, a2x, a2y, b2x, b2y)


@njit(cache=True)
def _scan_chain(x, y, j, s, first, last):
    """First hit, beyond p_j, of the ray from p_s through p_j with the chain
    of edges (first, first+1), ..., (last-1, last) (indices cyclic; x[n] is
    vertex 0 again).  Returns (kind, index, examined) as :func:`shoot`."""
    n = x.shape[0] - 1
    jx = x[j]
    jy = y[j]
    sx = x[s]
    sy = y[s]
    best_kind = 0
    best = -1
    bax = 0.0
    bay = 0.0
    bbx = 0.0
    bby = 0.0
    a = first % n
    ax = x[a]
    ay = y[a]
    oa = orient_xy(sx, sy, jx, jy, ax, ay)
    examined = 0
    stop = last % n
    while True:
        b = a + 1  # x[n] is vertex 0 again
        bx = x[b]
        by = y[b]
        examined += 1
        ob = orient_xy(sx, sy, jx, jy, bx, by)
        kind = 0
        if oa == 0:
            # vertex a on the line: a hit if beyond j
            if dot_xy(jx, jy, ax, ay, sx, sy, jx, jy) > 0:
                kind = 2
        elif oa != ob and ob != 0:
            # proper crossing of the line; beyond j iff orient(a, b, j) and
            # cross(b - a, j - s) have opposite signs
            if orient_xy(ax, ay, bx, by, jx, jy) * cross_xy(
                ax, ay, bx, by, sx, sy, jx, jy
            ) < 0:
                kind = 3
        if kind != 0:
            if best_kind == 0 or _before(
                jx, jy, kind, ax, ay, bx, by, best_kind, bax, bay, bbx, bby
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
            if ob == 0 and dot_xy(jx, jy, bx, by, sx, sy, jx, jy) > 0:
                if best_kind == 0 or _before(
                    jx, jy, 2, bx, by, bx, by, best_kind, bax, bay, bbx, bby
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


@njit(cache=True)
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
    first hit is on that chain: we examine its edges with exact predicates.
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
    if not _in_open_arc(jx, jy, x[jp], y[jp], sx, sy, x[jn], y[jn]):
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
    if s % n != jp and _in_open_arc(jx, jy, x[jp], y[jp], sx, sy, sx, sy):
        return _scan_chain(x, y, j, s, s, jp)
    if jn % n == s2 % n:  # pragma: no cover - guard, see the proof above
        return 1, j, 0
    return _scan_chain(x, y, j, s, jn, s2)


@njit(cache=True, nogil=True)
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


@njit(cache=True, nogil=True)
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


@njit(cache=True, nogil=True)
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


@njit(cache=True, nogil=True)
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


@njit(cache=True, nogil=True)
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


@njit(cache=True, nogil=True)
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
