"""Evaluation of candidate pairs against the gripper model.

Step (2) of the paper's plan (Sec. I): a candidate pairs a ``'ccw'`` and a
``'cw'`` contact whose approach directions are exactly equal (or, with
``angle_tol > 0``, nearly so); :func:`evaluate` checks the gripper model's
requirements on it -- kind, openings, overlapping depth ranges, palm -- with
exact predicates and float filters, and :func:`_finish` computes the
reported values and the score, step (3).  One row of the tables ``F``
(floats) and ``IN`` (ints) per candidate; the columns and codes are named in
:mod:`convexrope.grasp.codes`.

Kernels take the bundles of :mod:`convexrope.grasp._bundles` and never
validate; the inner helpers take scalars and coordinate arrays.
"""

from __future__ import annotations

import math

import numpy as np

from ..config import jit
from ..core.predicates import cross_xy, dot_xy
from ._envelope import pocket_length, vertex_end_arrays, vertex_envelopes
from .codes import (
    CCW,
    END_AT_HEAD,
    END_ESCAPES,
    END_OPEN,
    END_PENDING,
    END_VERTEX,
    EXPANSION,
    F_CLX,
    F_CLY,
    F_COFF,
    F_FC,
    F_MARGIN,
    F_MISAL,
    F_MX,
    F_MY,
    F_OVERLAP,
    F_PX,
    F_PY,
    F_R0,
    F_R1,
    F_SCORE,
    F_THETA,
    F_TMAX,
    F_TMIN,
    F_TSTAR,
    F_UX,
    F_UY,
    F_WIDTH,
    FEASIBLE,
    I_KIND,
    I_REC0,
    I_REC1,
    I_STATUS,
    I_UNDECIDED,
    I_VEA,
    I_VEB,
    I_VEK,
    N_I,
    NO_ENVELOPE,
    REJECTED,
    SEG_ABSORBED,
    SEG_RECORD,
    SQUEEZE,
    TEST_FALSE,
    TEST_TRUE,
    TEST_UNSURE,
    UNDECIDED,
    UNSURE_END0,
    UNSURE_END1,
    UNSURE_MAX_OPENING,
    UNSURE_MIN_OPENING,
    UNSURE_PALM,
)

#: Relative error bound of the float filters on depths and widths: a
#: comparison closer than this (relative to the magnitudes involved) is left
#: to the exact fallback of :mod:`convexrope.grasp.exact`.
FILTER = 1e-12


@jit(inline="always")
def _le_end(X, Y, y, ek, ea, eb, o, dq, dh):
    """Exact test depth(y) <= depth of the end of a finger record whose tip
    ray starts at o with direction p_dh - p_dq (``<`` for an open end,
    ``END_OPEN``).  ``TEST_TRUE``, ``TEST_FALSE``, or ``TEST_UNSURE`` when the
    float filter cannot tell (a crossing end: a degree-4 sign)."""
    if ek == END_ESCAPES:
        return TEST_TRUE
    qx = X[dq]
    qy = Y[dq]
    hx = X[dh]
    hy = Y[dh]
    if ek == END_AT_HEAD:
        ok = dot_xy(X[y], Y[y], X[o], Y[o], qx, qy, hx, hy) >= 0
        return TEST_TRUE if ok else TEST_FALSE
    if ek == END_VERTEX:
        ok = dot_xy(X[y], Y[y], X[ea], Y[ea], qx, qy, hx, hy) >= 0
        return TEST_TRUE if ok else TEST_FALSE
    if ek == END_OPEN:
        ok = dot_xy(X[y], Y[y], X[ea], Y[ea], qx, qy, hx, hy) > 0
        return TEST_TRUE if ok else TEST_FALSE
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
    if abs(N) <= FILTER * mag:
        return TEST_UNSURE
    sD = cross_xy(cx, cy, ex, ey, qx, qy, hx, hy)
    sN = 1 if N > 0 else -1
    return TEST_TRUE if sN * sD >= 0 else TEST_FALSE


@jit(inline="always")
def _unsure_bit(test, bit):
    """-1 if a filtered test failed (reject), else the undecided bit it sets:
    ``bit`` if the filter could not tell, 0 if it held."""
    if test == TEST_FALSE:
        return -1
    return bit if test == TEST_UNSURE else 0


@jit(inline="always")
def _lam(PX, PY, r, ux, uy, x):
    """Depth of vertex x along u, from p_r (floats)."""
    return (PX[x] - PX[r]) * ux + (PY[x] - PY[r]) * uy


@jit(inline="always")
def _off(PX, PY, r, ux, uy, x):
    """Offset of vertex x from the line through p_r along u, to its left."""
    return ux * (PY[x] - PY[r]) - uy * (PX[x] - PX[r])


@jit
def _end_lam(PX, PY, r, ux, uy, o, ek, ea, eb, clear):
    """Float depth of a finger record's tip limit (inf if none)."""
    if ek == END_ESCAPES:
        return np.inf
    lo = _lam(PX, PY, r, ux, uy, o)
    if ek == END_AT_HEAD:
        return lo
    if ek == END_VERTEX or ek == END_OPEN:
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
    """Whether w >= lim: ``TEST_TRUE``, ``TEST_FALSE``, or ``TEST_UNSURE``
    if the float filter cannot tell."""
    if abs(w - lim) <= FILTER * (scale + lim):
        return TEST_UNSURE
    return TEST_TRUE if w >= lim else TEST_FALSE


@jit
def _finish(F, t, PX, PY, r, ux, uy, base, offb, sgn, kind, lam_lo0, lam_h0, lam_lo1,
            lam_h1, tmin, tmax, misal, min_o, max_o, mu, cgx, cgy, R):
    """Reported values of one feasible pair (floats only).  Depths and
    offsets are measured from p_r along u and its left normal; contact 0's
    finger line has offset ``base``, contact 1's ``base + offb``.  Step (3)
    of the paper's plan, which it leaves open: the measures and the score of
    the :mod:`convexrope.grasp` docstring."""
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
    F[t, F_THETA] = math.atan2(uy, ux)
    F[t, F_TMIN] = tmin - ref
    F[t, F_TMAX] = tmax - ref
    F[t, F_TSTAR] = ts - ref
    F[t, F_OVERLAP] = overlap
    # distance of the grasp line (through the centre, along the closing axis)
    # from the centroid, as a fraction of the part's size R
    coff = abs((mx - cgx) * ux + (my - cgy) * uy)
    coff = coff / R if R > 0.0 else 0.0
    F[t, F_COFF] = coff
    margin = (max_o - width) if kind == SQUEEZE else (width - min_o)
    if margin < 0.0:
        margin = 0.0
    F[t, F_MARGIN] = margin
    F[t, F_MISAL] = misal
    gap = -overlap if overlap < 0.0 else 0.0
    fc = mu > 0.0 and (math.atan2(gap, width) + 0.5 * misal < math.atan(mu))
    F[t, F_FC] = 1.0 if fc else 0.0
    q_center = 1.0 - coff
    if q_center < 0.0:
        q_center = 0.0
    ov = overlap if overlap > 0.0 else 0.0
    q_overlap = ov / (ov + width)
    q_margin = 1.0 if margin == np.inf else margin / (margin + width)
    slack = tmax - tmin
    q_depth = 1.0 if slack == np.inf else slack / (slack + width)
    q = 0.25 * (q_center + q_overlap + q_margin + q_depth) * math.cos(misal)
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
def evaluate(P, S, G, C, W, F, IN):
    """Check exactly parallel candidate pairs against the gripper model.

    ``P`` the polygon, ``S`` its surfaces, ``G`` the gripper, ``C`` the batch
    of candidates, ``W`` the envelope work arrays (bundles of
    :mod:`convexrope.grasp._bundles`); row t of ``F`` and ``IN`` receives
    candidate t (columns of :mod:`convexrope.grasp.codes`).

    Candidate t pairs surface ``C.surface[t]`` with surface ``C.other[t]``
    (``C.vertex[t]`` False; the first must be the ccw one) or with the vertex
    contact at vertex ``C.other[t]`` (``C.vertex[t]`` True, the vertex takes
    the other sense and the surface's direction).  The cheap exact tests run
    first; a vertex contact's tip ray is shot only for pairs that survive
    them."""
    X = P.X
    Y = P.Y
    PX = P.PX
    PY = P.PY
    nxt = P.nxt
    prv = P.prv
    src_c = P.src_c
    src_w = P.src_w
    pos = P.pos
    order = P.order
    CX = P.CX
    CY = P.CY
    hull = P.hull
    scale = P.extent
    cgx = P.cgx
    cgy = P.cgy
    radius = P.radius
    s_h = S.head
    s_q = S.source
    s_sense = S.sense
    s_far = S.far
    s_st = S.start
    s_ek = S.end_kind
    s_ea = S.end_a
    s_eb = S.end_b
    s_cl = S.clearance
    s_status = S.status
    cand_s = C.surface
    cand_o = C.other
    cand_v = C.vertex
    min_o = G.min_opening
    max_o = G.max_opening
    flen = G.finger_length
    mu = G.mu
    squeeze = G.squeeze
    expansion = G.expansion
    dirs0 = W.dirs0
    seg0 = W.seg0
    dirs1 = W.dirs1
    seg1 = W.seg1
    N = cand_s.shape[0]
    m = s_h.shape[0]
    nv = X.shape[0]
    # per-vertex pocket envelopes, built when a run of candidates of one
    # vertex is long enough to pay for them (candidates come grouped by vertex)
    env_v = -1
    G0 = -1
    i0 = -1
    G1 = -1
    i1 = -1
    for t in range(N):
        for c in range(N_I):
            IN[t, c] = -1
        IN[t, I_STATUS] = REJECTED
        IN[t, I_UNDECIDED] = 0
        si = cand_s[t]
        oj = cand_o[t]
        isv = cand_v[t]
        # record 0 / 1 (ccw / cw): head, direction (dq -> dh), far vertex,
        # start vertex, end (kind, a, b, clearance); a vertex's end is shot
        # later (END_PENDING until then)
        if isv:
            v = oj
            hs = s_h[si]
            qs = s_q[si]
            if s_sense[si] == CCW:
                h0, f0, st0 = hs, s_far[si], s_st[si]
                k0, a0, b0, c0 = s_ek[si], s_ea[si], s_eb[si], s_cl[si]
                h1, f1, st1, k1, a1, b1, c1 = v, v, v, END_PENDING, -1, -1, -1.0
                rec0 = si
                rec1 = m + v
            else:
                h0, f0, st0, k0, a0, b0, c0 = v, v, v, END_PENDING, -1, -1, -1.0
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
        kind = SQUEEZE if o > 0 else EXPANSION
        IN[t, I_KIND] = kind
        if (kind == SQUEEZE and not squeeze) or (kind == EXPANSION and not expansion):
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
                bit = _unsure_bit(_opening_test(width, min_o, sep), UNSURE_MIN_OPENING)
                if bit < 0:
                    continue
                unc |= bit
            if max_o < np.inf:
                bit = _unsure_bit(_opening_test(max_o, width, sep), UNSURE_MAX_OPENING)
                if bit < 0:
                    continue
                unc |= bit
        # depth ranges overlap (exact, except undecided crossing ends):
        # first the test that needs no vertex ray
        if k1 != END_PENDING:
            bit = _unsure_bit(_le_end(X, Y, st0, k1, a1, b1, h1, d1q, d1h), UNSURE_END1)
            if bit < 0:
                continue
            unc |= bit
        if k0 != END_PENDING:
            bit = _unsure_bit(_le_end(X, Y, st1, k0, a0, b0, h0, d0q, d0h), UNSURE_END0)
            if bit < 0:
                continue
            unc |= bit
        if isv:
            if v != env_v:
                env_v = v
                G0 = NO_ENVELOPE
                G1 = NO_ENVELOPE
                q = 1
                while t + q < N and cand_v[t + q] and cand_o[t + q] == v:
                    q += 1
                c = pocket_length(pos, src_c[v], prv[v], nv) + pocket_length(
                    pos, nxt[v], src_w[v], nv)
                if c > 16 and q > 2.0 * math.log2(c):
                    G0, i0, G1, i1 = vertex_envelopes(P, v, W)
            vk, va, vb = vertex_end_arrays(X, Y, CX, CY, pos, order, nxt, prv, src_c, src_w,
                                           v, d0q, d0h, dirs0, seg0, G0, i0, dirs1, seg1,
                                           G1, i1)
            if vk == END_VERTEX:
                # open if the vertex hit begins the next contact on this line
                sv = 1 - s_sense[si]
                srcv = src_c if sv == CCW else src_w
                stt = s_status[sv * nv + va]
                if srcv[va] == v and (stt == SEG_RECORD or stt == SEG_ABSORBED):
                    vk = END_OPEN
            IN[t, I_VEK] = vk
            IN[t, I_VEA] = va
            IN[t, I_VEB] = vb
            if k1 == END_PENDING:
                k1, a1, b1 = vk, va, vb
                bit = _unsure_bit(_le_end(X, Y, st0, k1, a1, b1, h1, d1q, d1h), UNSURE_END1)
            else:
                k0, a0, b0 = vk, va, vb
                bit = _unsure_bit(_le_end(X, Y, st1, k0, a0, b0, h0, d0q, d0h), UNSURE_END0)
            if bit < 0:
                continue
            unc |= bit
        lam_st0 = _lam(PX, PY, r, ux, uy, st0)
        lam_st1 = _lam(PX, PY, r, ux, uy, st1)
        tmin = max(lam_st0, lam_st1)
        end0 = _end_lam(PX, PY, r, ux, uy, h0, k0, a0, b0, c0)
        end1 = _end_lam(PX, PY, r, ux, uy, h1, k1, a1, b1, c1)
        tmax = min(end0, end1)
        if flen < np.inf:
            tol = FILTER * (scale + flen)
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
                    unc |= UNSURE_PALM
                if palm < tmax:
                    tmax = palm
        IN[t, I_STATUS] = UNDECIDED if unc else FEASIBLE
        IN[t, I_UNDECIDED] = unc
        _finish(F, t, PX, PY, r, ux, uy, 0.0, offb, 1.0 if kind == SQUEEZE else -1.0, kind,
                _lam(PX, PY, r, ux, uy, f0), _lam(PX, PY, r, ux, uy, h0),
                _lam(PX, PY, r, ux, uy, f1), _lam(PX, PY, r, ux, uy, h1),
                tmin, tmax, 0.0, min_o, max_o, mu, cgx, cgy, radius)


@jit
def evaluate_tol(P, S, G, C, F, IN):
    """Nearly parallel pairs (``angle_tol > 0``): ccw surface
    ``C.surface[t]`` and cw surface ``C.other[t]`` whose directions differ
    (bundles and tables as :func:`evaluate`).  Approximate, in floats: the
    frame is the bisector of the two directions, each finger line is
    represented by the mean offset of its run's end vertices."""
    PX = P.PX
    PY = P.PY
    s_h = S.head
    s_q = S.source
    s_far = S.far
    s_st = S.start
    s_ek = S.end_kind
    s_pt = S.tip
    cand_a = C.surface
    cand_b = C.other
    min_o = G.min_opening
    max_o = G.max_opening
    flen = G.finger_length
    N = cand_a.shape[0]
    for t in range(N):
        for c in range(N_I):
            IN[t, c] = -1
        IN[t, I_STATUS] = REJECTED
        IN[t, I_UNDECIDED] = 0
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
        misal = math.atan2(abs(ax * by - ay * bx), ax * bx + ay * by)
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
        kind = SQUEEZE if d > 0 else EXPANSION
        IN[t, I_KIND] = kind
        if (kind == SQUEEZE and not G.squeeze) or (kind == EXPANSION and not G.expansion):
            continue
        width = abs(d)
        if width < min_o or width > max_o:
            continue
        ends = np.empty(2)
        for z in range(2):
            K = A if z == 0 else B
            if s_ek[K] == END_ESCAPES:
                ends[z] = np.inf
            else:
                ends[z] = (s_pt[K, 0] - PX[r]) * ux + (s_pt[K, 1] - PY[r]) * uy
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
        IN[t, I_STATUS] = FEASIBLE
        _finish(F, t, PX, PY, r, ux, uy, offa, d, 1.0 if kind == SQUEEZE else -1.0, kind,
                _lam(PX, PY, r, ux, uy, s_far[A]), _lam(PX, PY, r, ux, uy, s_h[A]),
                _lam(PX, PY, r, ux, uy, s_far[B]), _lam(PX, PY, r, ux, uy, s_h[B]),
                tmin, tmax, misal, min_o, max_o, G.mu, P.cgx, P.cgy, P.radius)
