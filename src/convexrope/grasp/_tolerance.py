"""The length tolerance ``tol`` of the grasp planner: contacts under ``tol``,
merged grasps and jaw placements (the model is described in
:mod:`convexrope.grasp`, section "Tolerance").

The exact planner gives the feasible rows (tables ``F``, ``IN`` of
:mod:`convexrope.grasp.codes`).  Here:

* :func:`placements` pairs each row with the row of the same jaw placement
  approached from the other side (with ``tol = 0``: the record-by-record
  reverse, exactly);
* :func:`merge` (``tol > 0``) extends every contact to the vertices within
  ``tol`` of its finger line (an exact predicate: a float filter, then
  ``fractions.Fraction`` on the scaled coordinates for what it leaves open)
  and merges the rows whose two contact sets lie within those of a more
  complete row of the same kind, approached from the same side.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from ..config import jit, kernel
from . import codes as K
from ._context import _Context

#: Relative margin of the float filter of :func:`near_line`: a comparison
#: closer than this is decided again with Fractions (the filter's rounding
#: error is below 1e-14 relative; the margin only sends cases to the exact
#: path, it never decides one).
FILTER_MARGIN = 1e-12

#: The default minimum jaw opening on rounded data, in units of ``tol``.
MIN_OPENING_TOLS = 4.0


@jit
def near_line(X, Y, A, H, Q, OX, OY, UX, UY, DMAX, tol_s, fill, start, out):
    """For each finger line ``i`` (through vertex ``A[i]``, direction
    ``P[H[i]] - P[Q[i]]``) the vertices within ``tol_s`` of it whose depth
    along ``(UX, UY)`` from ``(OX, OY)`` is at most ``DMAX[i]``.

    With ``fill`` False, ``start[i + 1]`` gets the count of vertex i's
    candidates; with ``fill`` True, ``out[start[i]:start[i + 1]]`` gets them,
    each coded ``v`` (within tol, decided by the filter) or ``-1 - v``
    (undecided by the filter: the caller decides exactly)."""
    n = X.shape[0]
    t2 = tol_s * tol_s
    eps8 = 8.0 * 2.0**-53
    for i in range(A.shape[0]):
        a, h, q = A[i], H[i], Q[i]
        dx = X[h] - X[q]
        dy = Y[h] - Y[q]
        L = dx * dx + dy * dy
        lim_in = t2 * L * (1.0 - FILTER_MARGIN)
        lim_out = t2 * L * (1.0 + FILTER_MARGIN)
        ax, ay = X[a], Y[a]
        k = start[i] if fill else 0
        for v in range(n):
            ex = X[v] - ax
            ey = Y[v] - ay
            p1 = dx * ey
            p2 = dy * ex
            o = abs(p1 - p2)
            e = eps8 * (abs(p1) + abs(p2)) + 1e-300
            lo = o - e
            if lo > 0.0 and lo * lo > lim_out:
                continue
            d = (X[v] - OX[i]) * UX[i] + (Y[v] - OY[i]) * UY[i]
            if not d <= DMAX[i]:
                continue
            hi = o + e
            code = v if hi * hi < lim_in else -1 - v
            if fill:
                out[k] = code
            k += 1
        if not fill:
            start[i + 1] = k


def _exact_near(ctx: _Context, a: int, h: int, q: int, v: int, tol_s: float) -> bool:
    """Whether vertex v is within ``tol_s`` of the line through ``a`` with
    direction ``P[h] - P[q]``: exactly, with Fractions on the scaled
    coordinates (a power-of-two scaling of the caller's, so the answer is
    the caller's)."""
    X, Y = ctx.P.X, ctx.P.Y

    def f(arr, i):
        return Fraction(float(arr[i]))

    dx, dy = f(X, h) - f(X, q), f(Y, h) - f(Y, q)
    o = dx * (f(Y, v) - f(Y, a)) - dy * (f(X, v) - f(X, a))
    t = Fraction(tol_s)
    return o * o <= t * t * (dx * dx + dy * dy)


def finger_lines(ctx: _Context, IN: np.ndarray):
    """(A, H, Q): for each row and finger (row-major, finger 0 first) the
    vertex the finger line passes through and the two vertices whose
    difference is its direction (a vertex contact takes its partner
    surface's direction)."""
    S, m = ctx.S, ctx.m
    r0, r1 = IN[:, K.I_REC0], IN[:, K.I_REC1]
    A = np.empty((IN.shape[0], 2), np.int64)
    H = np.empty_like(A)
    Q = np.empty_like(A)
    for z, (rc, other) in enumerate(((r0, r1), (r1, r0))):
        isv = rc >= m
        s = np.where(isv, other, rc)  # the surface giving the direction
        A[:, z] = np.where(isv, rc - m, S.head[s])
        H[:, z] = S.head[s]
        Q[:, z] = S.source[s]
    return A.ravel(), H.ravel(), Q.ravel()


def contact_sets(ctx: _Context, F: np.ndarray, IN: np.ndarray, tol: float) -> list:
    """For each row, the two contacts under ``tol`` (``F`` in the caller's
    units): per finger a tuple of the exact contact's vertices and those
    within ``tol`` of the finger line at most ``tol`` deeper than the
    deepest feasible tip, from the palm side to the deepest.  Returns a list
    of (vs0, vs1) per row."""
    k = F.shape[0]
    if k == 0:
        return []
    s1, s2 = ctx.scale
    tol_s = tol * s1 * s2
    A, H, Q = finger_lines(ctx, IN)
    ux = np.repeat(F[:, K.F_UX], 2)
    uy = np.repeat(F[:, K.F_UY], 2)
    h = 0.5 * F[:, K.F_WIDTH]
    cx, cy = F[:, K.F_CLX], F[:, K.F_CLY]
    ox = np.stack([F[:, K.F_PX] - h * cx, F[:, K.F_PX] + h * cx], 1).ravel() * s1 * s2
    oy = np.stack([F[:, K.F_PY] - h * cy, F[:, K.F_PY] + h * cy], 1).ravel() * s1 * s2
    dmax = np.repeat((F[:, K.F_TMAX] - F[:, K.F_TSTAR]) + tol, 2) * s1 * s2
    dmax = np.where(np.isnan(dmax), np.inf, dmax)
    X, Y = ctx.P.X, ctx.P.Y
    start = np.zeros(2 * k + 1, np.int64)
    out = np.empty(0, np.int64)
    near = kernel(near_line, ox.shape[0])
    near(X, Y, A, H, Q, ox, oy, ux, uy, dmax, tol_s, False, start, out)
    np.cumsum(start, out=start)
    out = np.empty(int(start[-1]), np.int64)
    near(X, Y, A, H, Q, ox, oy, ux, uy, dmax, tol_s, True, start, out)
    res = []
    m = ctx.m
    for r in range(k):
        pair = []
        for z in range(2):
            i = 2 * r + z
            rc = int(IN[r, K.I_REC0 + z])
            vs = list(ctx.chain(rc)) if rc < m else [rc - m]  # the exact contact
            for c in out[start[i]:start[i + 1]].tolist():
                if c >= 0:
                    vs.append(c)
                else:
                    v = -1 - c
                    if _exact_near(ctx, int(A[i]), int(H[i]), int(Q[i]), v, tol_s):
                        vs.append(v)
            vs = list(set(vs))
            # palm side first: by depth along the approach, then index
            vs.sort(key=lambda v: ((X[v] - ox[i]) * ux[i] + (Y[v] - oy[i]) * uy[i], v))
            pair.append(tuple(vs))
        res.append(tuple(pair))
    return res


def _extent(ctx: _Context, vs: tuple, ux: float, uy: float) -> float:
    """Span of the vertices ``vs`` along the unit direction (ux, uy), caller units."""
    P = ctx.ropes.vertices
    d = [float(P[v, 0]) * ux + float(P[v, 1]) * uy for v in vs]
    return max(d) - min(d) if d else 0.0


def _close_directions(u, w, ext: float, tol: float, angle_tol: float) -> bool:
    """The guard of a merge: the two approaches (or one and the other's
    reverse) differ by at most ``angle_tol`` plus the angle a contact of
    extent ``ext`` leaves free within ``tol`` (2 tol / ext)."""
    s = abs(u[0] * w[1] - u[1] * w[0])
    free = 2.0 * tol / ext if ext > 0 else math.inf
    return s <= math.sin(angle_tol) + free


def merge(ctx: _Context, F: np.ndarray, IN: np.ndarray, tol: float, angle_tol: float):
    """Merge rows (sorted best first) under ``tol``.

    Returns ``(reps, counts, sets)``: the representative rows in list order,
    how many rows each stands for, and each representative's contacts under
    ``tol`` (vs0, vs1).  A row joins the first representative (most
    complete first, then best) of the same kind, approached from the same
    side within the direction guard, whose two contact sets contain the
    row's."""
    k = F.shape[0]
    sets = contact_sets(ctx, F, IN, tol)
    kinds = IN[:, K.I_KIND].tolist()
    U = F[:, [K.F_UX, K.F_UY]].tolist()
    order = sorted(range(k), key=lambda r: (-(len(sets[r][0]) + len(sets[r][1])), r))
    clusters: list = []  # [rep, count, set0, set1, u, ext]
    index: dict = {}  # (kind, vertex in set0) -> cluster ids
    owner = np.empty(k, np.int64)
    for r in order:
        s0, s1 = sets[r]
        u = U[r]
        ext = max(_extent(ctx, s0, *u), _extent(ctx, s1, *u))
        hit = -1
        if s0 and s1:
            for c in index.get((kinds[r], s0[0]), ()):
                cl = clusters[c]
                cu = cl[4]
                if (cu[0] * u[0] + cu[1] * u[1] > 0 and set(s0) <= cl[2] and set(s1) <= cl[3]
                        and _close_directions(u, cu, max(ext, cl[5]), tol, angle_tol)):
                    hit = c
                    break
        if hit < 0:
            hit = len(clusters)
            clusters.append([r, 0, set(s0), set(s1), u, ext])
            for v in s0:
                index.setdefault((kinds[r], v), []).append(hit)
        clusters[hit][1] += 1
        owner[r] = hit
    clusters.sort(key=lambda cl: cl[0])
    reps = np.array([cl[0] for cl in clusters], np.int64)
    counts = np.array([cl[1] for cl in clusters], np.int64)
    return reps, counts, [sets[r] for r in reps.tolist()]


def reverse_record(ctx: _Context) -> np.ndarray:
    """For each record id (surfaces, then ``m + v`` for vertex contacts), the
    record of the same contact approached from the other side: the surface
    of the opposite sense with head and far end swapped (-1 if there is
    none); a vertex contact is its own reverse."""
    S, m, n = ctx.S, ctx.m, ctx.n
    out = np.full(m + n, -1, np.int64)
    out[m:] = np.arange(m, m + n)
    if m:
        key = (S.sense * n + S.far) * n + S.head
        want = ((1 - S.sense) * n + S.head) * n + S.far
        o = np.argsort(key, kind="stable")
        pos = np.searchsorted(key[o], want)
        pos = np.minimum(pos, m - 1)
        ok = key[o][pos] == want
        out[:m] = np.where(ok, o[pos], -1)
    return out


def exact_reverse_rows(ctx: _Context, IN: np.ndarray) -> np.ndarray:
    """For each row, the index of the row of the same jaw placement
    approached from the other side (``-1``: not among the rows), with
    ``tol = 0``: same kind, ccw record = reverse of the cw record and vice
    versa (exact record identity)."""
    k = IN.shape[0]
    if k == 0:
        return np.zeros(0, np.int64)
    rev = reverse_record(ctx)
    M = ctx.m + ctx.n + 1
    kind, r0, r1 = IN[:, K.I_KIND], IN[:, K.I_REC0], IN[:, K.I_REC1]
    key = (kind * M + r0) * M + r1
    a, b = rev[r1], rev[r0]
    want = (kind * M + a) * M + b
    o = np.argsort(key, kind="stable")
    pos = np.minimum(np.searchsorted(key[o], want), k - 1)
    ok = (key[o][pos] == want) & (a >= 0) & (b >= 0)
    return np.where(ok, o[pos], -1)


def tol_reverse(ctx: _Context, F: np.ndarray, IN: np.ndarray, sets: list, tol: float,
                angle_tol: float) -> np.ndarray:
    """For merged representatives (rows ``F``, ``IN`` with their contact sets),
    the index of the representative of the same jaw placement approached
    from the other side, or -1: same kind, opposite side within the
    direction guard, contact sets swapped (one pair containing the other)."""
    k = F.shape[0]
    out = np.full(k, -1, np.int64)
    kinds = IN[:, K.I_KIND].tolist()
    U = F[:, [K.F_UX, K.F_UY]].tolist()
    S = [(set(a), set(b)) for a, b in sets]
    index: dict = {}
    for r in range(k):
        for v in sets[r][1]:
            index.setdefault((kinds[r], v), []).append(r)
    for r in range(k):
        if out[r] >= 0 or not sets[r][0]:
            continue
        s0, s1 = S[r]
        u = U[r]
        for c in index.get((kinds[r], sets[r][0][0]), ()):
            if c == r or out[c] >= 0:
                continue
            w = U[c]
            if u[0] * w[0] + u[1] * w[1] >= 0:
                continue
            c0, c1 = S[c]
            if not ((c0 <= s1 and c1 <= s0) or (s1 <= c0 and s0 <= c1)):
                continue
            ext = max(_extent(ctx, sets[r][0], *u), _extent(ctx, sets[r][1], *u))
            if _close_directions(u, w, ext, tol, angle_tol):
                out[r], out[c] = c, r
                break
    return out


def placement_ids(rev: np.ndarray) -> np.ndarray:
    """Jaw placement of each row of a list (best first) given each row's
    reverse (-1: none): numbered 0, 1, ... in order of first appearance."""
    k = rev.shape[0]
    idx = np.arange(k)
    first = np.where(rev >= 0, np.minimum(idx, rev), idx)
    _, inv = np.unique(first, return_inverse=True)
    return inv.astype(np.int64)


def region(ctx: _Context, vs: tuple, tip, u) -> tuple:
    """The contact region of vertices ``vs`` on the finger line through
    ``tip`` (caller units) along ``u``: from the shallowest to the deepest
    vertex, projected on the line, the deep end clipped at the tip."""
    P = ctx.ropes.vertices
    tx, ty = tip
    d = [(float(P[v, 0]) - tx) * u[0] + (float(P[v, 1]) - ty) * u[1] for v in vs]
    lo, hi = min(d), min(max(d), 0.0)
    lo = min(lo, hi)
    return ((tx + lo * u[0], ty + lo * u[1]), (tx + hi * u[0], ty + hi * u[1]))


def surface_type(ctx: _Context, vs: tuple) -> str:
    """``'vertex'``, ``'edge'`` (every consecutive pair an edge) or ``'virtual'``."""
    if len(vs) == 1:
        return "vertex"
    n = ctx.n
    for a, b in zip(vs[:-1], vs[1:], strict=True):
        if (a - b) % n not in (1, n - 1):
            return "virtual"
    return "edge"


def width_above(ctx: _Context, f: np.ndarray, i: np.ndarray, tol: float) -> bool:
    """Whether the width of a row exceeds ``tol``, exactly for exactly
    parallel contacts (the distance from a point of contact 1 to the line of
    contact 0, with Fractions), in floats for a nearly parallel pair."""
    w = float(f[K.F_WIDTH])
    if w > tol * (1.0 + 1e-9) or float(f[K.F_MISAL]) > 0.0:
        return w > tol
    A, H, Q = finger_lines(ctx, i[None, :])
    s1, s2 = ctx.scale
    return not _exact_near(ctx, int(A[0]), int(H[0]), int(Q[0]), int(A[1]), tol * s1 * s2)
