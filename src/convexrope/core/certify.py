"""Kernels of the user's certificate :func:`convexrope.testing.check_ropes`.

Every test is an exact predicate (:mod:`convexrope.core.predicates`) on the
result's power-of-two scaled coordinates, in the caller's numbering; the two
"meets no edge" properties are answered by the exact ray shooting of
:mod:`convexrope.core.raycast` on a box tree of the edges, within a budget
of work past which the shortest path trees of the hull's pockets
(:mod:`convexrope.core.spm`, computed here from the polygon alone) answer
them: a rope segment is free when its source is the vertex's parent in
the tree of its sense, and the middle of a free arc when both sources are
the parents (the two shortest paths and the lid bound a funnel that holds
no boundary point), or, at a hull boundary vertex, when it points out of
the hull.  So ``full=True`` is O(n log n) in the worst case.  The logic is the
certificate's own (local conditions that imply the global invariants, see
:func:`convexrope.testing.check_ropes`); it never calls the rope pass.
Kernels take arrays and never validate.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from .predicates import cross_xy, dot_xy, orient_xy
from .raycast import build_tree, first_hit
from .spm import pocket_of, spm_lookup, tree_answers

# fault codes of :func:`certify` (0: none)
OK = 0
HULL_TURN = 1  # a hull corner is not a strict left turn
OUTSIDE = 2  # a vertex lies outside the hull
VIS_SOURCE = 3  # visibility and a source disagree
SELF_SOURCE = 4  # a vertex is its own source
HIDDEN_SOURCE = 5  # a source is not a visible vertex
NOT_MONOTONE = 6  # a source is not before its vertex in the sense's order
WRONG_TURN = 7  # a rope turns the wrong way
CROSSES = 8  # a rope segment meets the polygon before its far end
ENTERS = 9  # a rope segment leaves an end into the interior
FREE_RAY = 10  # the middle of a free arc meets an edge
UNDECIDED = 11  # no float direction strictly inside the arc (checked in Python)


@jit
def _enters(x, y, u, w, ccw):
    """Whether the direction from ``u`` to ``w`` is strictly inside the
    interior wedge of the polygon at ``u``."""
    n = x.shape[0] - 1
    a = (u + 1) % n
    b = (u - 1) % n
    if not ccw:
        a, b = b, a
    ux = x[u]
    uy = y[u]
    ab = cross_xy(ux, uy, x[a], y[a], ux, uy, x[b], y[b])
    ad = cross_xy(ux, uy, x[a], y[a], ux, uy, x[w], y[w])
    db = cross_xy(ux, uy, x[w], y[w], ux, uy, x[b], y[b])
    if ab > 0:
        return ad > 0 and db > 0
    if ab < 0:
        bd = cross_xy(ux, uy, x[b], y[b], ux, uy, x[w], y[w])
        da = cross_xy(ux, uy, x[w], y[w], ux, uy, x[a], y[a])
        return not (bd >= 0 and da >= 0)
    return ad > 0


@jit
def _ccw_index(k, n, ccw):
    """Vertex ``k`` of the caller's numbering in the counterclockwise one
    (and back: the map is its own inverse)."""
    return k if ccw else (n - k) % n


@jit
def _trees_setup(x, y, ccw, on):
    """The counterclockwise polygon (``n + 1`` rows), its hull boundary
    (ascending), its mirrored reversal and that one's hull boundary, and
    :func:`convexrope.core.spm.tree_answers`: the inputs of
    :func:`convexrope.core.spm.spm_lookup` for both senses."""
    n = x.shape[0] - 1
    xc = np.empty(n + 1)
    yc = np.empty(n + 1)
    xq = np.empty(n + 1)
    yq = np.empty(n + 1)
    count = 0
    for k in range(n):
        if on[k]:
            count += 1
    hbc = np.empty(count, np.int64)
    t = 0
    for i in range(n):
        k = _ccw_index(i, n, ccw)
        xc[i] = x[k]
        yc[i] = y[k]
        if on[k]:
            hbc[t] = i
            t += 1
    xc[n] = xc[0]
    yc[n] = yc[0]
    for u in range(n + 1):
        i = (n - u) % n
        xq[u] = xc[i]
        yq[u] = -yc[i]
    hbq = np.sort((n - hbc) % n)
    par, kind, idx, done = tree_answers(n, count)
    return xc, yc, hbc, xq, yq, hbq, par, kind, idx, done


@jit
def _tree_parent(xc, yc, hbc, xq, yq, hbq, par, kind, idx, done, ccw, j, sense):
    """The parent of vertex ``j`` (caller's numbering) in the shortest path
    tree of its pocket for ``sense`` (0: from the pocket's first vertex in
    CCW order, 1: from its last), in the caller's numbering; -1 for a hull
    boundary vertex."""
    n = xc.shape[0] - 1
    jc = _ccw_index(j, n, ccw)
    if sense == 0:
        p, _, _ = spm_lookup(xc, yc, hbc, jc, par[0], kind[0], idx[0], done[0])
        return _ccw_index(p, n, ccw) if p >= 0 else -1
    p, _, _ = spm_lookup(xq, yq, hbq, (n - jc) % n, par[1], kind[1], idx[1], done[1])
    return _ccw_index((n - p) % n, n, ccw) if p >= 0 else -1


@jit
def _hull_neighbour(hbc, j, n, ccw, sense):
    """The hull boundary vertex before (sense 0) or after (sense 1) the hull
    boundary vertex ``j`` in CCW order, in the caller's numbering."""
    t = pocket_of(hbc, _ccw_index(j, n, ccw), n)
    h = hbc.shape[0]
    w = hbc[t - 1] if sense == 0 else hbc[(t + 1) % h]
    return _ccw_index(w, n, ccw)


@jit
def _points_out(x, y, j, a, b, qx, qy, hx, hy):
    """Whether direction ``h - q`` from hull boundary vertex ``j`` points
    strictly out of the hull, whose boundary at ``j`` runs from ``a``
    (before, CCW) to ``b`` (after): not in the closed interior cone from
    ``b - j`` counterclockwise to ``a - j``."""
    jx = x[j]
    jy = y[j]
    turn = cross_xy(jx, jy, x[b], y[b], jx, jy, x[a], y[a])
    c0 = cross_xy(jx, jy, x[b], y[b], qx, qy, hx, hy)
    c1 = cross_xy(qx, qy, hx, hy, jx, jy, x[a], y[a])
    if turn > 0:
        return not (c0 >= 0 and c1 >= 0)
    # collinear on a hull edge: the interior cone is a half-plane
    return c0 < 0


@jit(nogil=True)
def certify(x, y, ccw, hull, visible, src, pos, start, full, budget):
    """The certificate's exact checks; returns ``(code, vertex, sense, on,
    undecided)``.

    ``x, y``: scaled coordinates, caller's numbering, length n + 1 (closing
    copy); ``ccw`` whether that numbering is counterclockwise; ``hull`` the
    strict corners (CCW, from ``start``); ``src`` (2, n) the CCW and CW
    sources; ``pos`` the CCW position of each vertex counted from
    ``start``.  ``on`` marks the vertices on the hull's boundary (for the
    caller to compare with ``hull_boundary``); ``undecided`` the visible
    vertices for which no float direction strictly inside the free arc was
    found (left to the caller's exact rational test); ``sense`` 0 (CCW) or
    1 (CW) for the source checks.  ``budget``: box-tree work (edges examined
    and nodes visited) after which the shortest path trees answer (module
    docstring; negative: from the start).
    """
    n = x.shape[0] - 1
    on = np.zeros(n, np.bool_)
    und = np.zeros(n, np.bool_)
    h = hull.shape[0]
    for t in range(h):
        a = hull[t - 1] if t > 0 else hull[h - 1]
        b = hull[t]
        c = hull[t + 1] if t + 1 < h else hull[0]
        if h >= 3 and orient_xy(x[a], y[a], x[b], y[b], x[c], y[c]) <= 0:
            return HULL_TURN, b, 0, on, und
    # every vertex in the hull (a binary search over the fan from hull[0])
    c0 = hull[0]
    for k in range(n):
        px = x[k]
        py = y[k]
        if h < 3:
            break
        f = hull[1]
        g = hull[h - 1]
        o1 = orient_xy(x[c0], y[c0], x[f], y[f], px, py)
        o2 = orient_xy(x[c0], y[c0], x[g], y[g], px, py)
        if o1 < 0 or o2 > 0:
            return OUTSIDE, k, 0, on, und
        lo = 1
        hi = h - 1
        while hi - lo > 1:
            mid = (lo + hi) // 2
            m = hull[mid]
            if orient_xy(x[c0], y[c0], x[m], y[m], px, py) >= 0:
                lo = mid
            else:
                hi = mid
        a = hull[lo]
        b = hull[hi]
        oe = orient_xy(x[a], y[a], x[b], y[b], px, py)
        if oe < 0:
            return OUTSIDE, k, 0, on, und
        if oe == 0 or (lo == 1 and o1 == 0) or (hi == h - 1 and o2 == 0):
            on[k] = True
    box = np.empty((0, 6))
    stack = np.empty(2 * 64 + 4, np.int64)
    if full:
        box = build_tree(x, y)
    work = 0
    trees = False
    xc, yc, hbc, xq, yq, hbq = x, y, hull, x, y, hull
    par = np.full((2, 0), -1, np.int64)
    tk = par
    ti = par
    done = np.zeros((2, 0), np.bool_)
    for sense in range(2):
        sgn = 1 if sense == 0 else -1
        for j in range(n):
            s = src[sense, j]
            if visible[j] != (s >= 0):
                return VIS_SOURCE, j, sense, on, und
            if s < 0:
                continue
            if s == j:
                return SELF_SOURCE, j, sense, on, und
            if not visible[s]:
                return HIDDEN_SOURCE, j, sense, on, und
            if j == start:
                continue
            pj = pos[j] if sense == 0 else (n - pos[j]) % n
            ps = pos[s] if sense == 0 else (n - pos[s]) % n
            if ps >= pj:
                return NOT_MONOTONE, j, sense, on, und
            if s != start:
                r = src[sense, s]
                if sgn * orient_xy(x[r], y[r], x[s], y[s], x[j], y[j]) < 0:
                    return WRONG_TURN, j, sense, on, und
            jp = (j - 1) % n
            if full and s != jp and s != (j + 1) % n:
                if not trees and work > budget:
                    trees = True
                    xc, yc, hbc, xq, yq, hbq, par, tk, ti, done = _trees_setup(x, y, ccw, on)
                free = False
                if trees:
                    if on[j]:
                        free = on[s] and s == _hull_neighbour(hbc, j, n, ccw, sense)
                    else:
                        free = s == _tree_parent(xc, yc, hbc, xq, yq, hbq, par, tk, ti, done,
                                                 ccw, j, sense)
                if not free:
                    kind, hit, e, visits = first_hit(x, y, box, stack, x[j], y[j], x[j], y[j],
                                                     x[s], y[s], jp, j)
                    work += e + visits
                    if kind != 2 or hit != s:
                        return CROSSES, j, sense, on, und
            if full:
                if _enters(x, y, j, s, ccw) or _enters(x, y, s, j, ccw):
                    return ENTERS, j, sense, on, und
    if full:
        for j in range(n):
            if not visible[j]:
                continue
            a = src[0, j]
            b = src[1, j]
            jx = x[j]
            jy = y[j]
            ab = cross_xy(jx, jy, x[a], y[a], jx, jy, x[b], y[b])
            # aim: toward the midpoint of the sources when the arc is narrower
            # than pi / 2, else along the left normal of u0 (inside any arc
            # wider than pi / 2); the rounded aim is then verified exactly
            qx = jx
            qy = jy
            if ab > 0 and dot_xy(jx, jy, x[a], y[a], jx, jy, x[b], y[b]) > 0:
                hx = 0.5 * (x[a] + x[b])
                hy = 0.5 * (y[a] + y[b])
            else:
                hx = jx - (y[a] - jy)
                hy = jy + (x[a] - jx)
            # strictly inside the open arc from u0 = a - j to u1 = b - j
            c0 = cross_xy(jx, jy, x[a], y[a], qx, qy, hx, hy) > 0
            c1 = cross_xy(qx, qy, hx, hy, jx, jy, x[b], y[b]) > 0
            if ab > 0:
                ok = c0 and c1
            elif ab < 0:
                ok = c0 or c1
            else:
                ok = c0
            if not ok or (hx == qx and hy == qy):
                # no float direction strictly inside the arc: the trees decide
                # (O(1) each), else the caller's rationals (O(n) each)
                if not on[j] and not (ab == 0 and dot_xy(jx, jy, x[a], y[a], jx, jy, x[b], y[b])
                                      > 0):
                    if not trees:
                        trees = True
                        xc, yc, hbc, xq, yq, hbq, par, tk, ti, done = _trees_setup(x, y, ccw, on)
                    if (a == _tree_parent(xc, yc, hbc, xq, yq, hbq, par, tk, ti, done, ccw, j, 0)
                            and b == _tree_parent(xc, yc, hbc, xq, yq, hbq, par, tk, ti, done,
                                                  ccw, j, 1)):
                        continue
                und[j] = True
                continue
            if not trees and work > budget:
                trees = True
                xc, yc, hbc, xq, yq, hbq, par, tk, ti, done = _trees_setup(x, y, ccw, on)
            free = False
            if trees:
                if on[j]:
                    pa = _hull_neighbour(hbc, j, n, ccw, 0)
                    pb = _hull_neighbour(hbc, j, n, ccw, 1)
                    free = a == pa and b == pb and _points_out(x, y, j, pa, pb, qx, qy, hx, hy)
                else:
                    free = (a == _tree_parent(xc, yc, hbc, xq, yq, hbq, par, tk, ti, done,
                                              ccw, j, 0)
                            and b == _tree_parent(xc, yc, hbc, xq, yq, hbq, par, tk, ti, done,
                                                  ccw, j, 1))
            if not free:
                kind, hit, e, visits = first_hit(x, y, box, stack, jx, jy, qx, qy, hx, hy,
                                                 (j - 1) % n, j)
                work += e + visits
                if kind != 0:
                    return FREE_RAY, j, 0, on, und
    return OK, -1, 0, on, und
