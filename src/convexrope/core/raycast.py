"""Exact ray shooting over a static box hierarchy of the polygon's edges.

The fast engine's shadow step (``ropes(..., engine="fast")``, the default).
:func:`convexrope.core.shooting.shoot` proves that the shadow ray of a
contact first meets the polygon on one pocket chain; that chain is part of
the boundary, so the first hit of the ray with the *whole* boundary (the two
edges at the contact left out) is the same hit.  This module finds that hit
without walking the chain:

* :func:`build_tree` bounds runs of :data:`LEAF` consecutive edges by boxes
  and pairs them bottom-up into a complete binary tree (an implicit heap;
  O(n) time, no sorting: consecutive edges of a polygon are near each other).
* :func:`first_hit` walks the tree front to back along the ray, from the
  root or (the shadow step) from the leaf of the contact's edge upwards,
  searching each sibling subtree on the way.  A node is skipped when its
  box lies wholly on one side of the ray's line, wholly behind the origin,
  or wholly beyond the best hit found so far.  Those three
  tests are floating-point, but only ever *keep* too much: each compares a
  computed value with a margin far larger than its rounding error (a relative
  ``2**-40`` of the operands' magnitudes), so an edge the ray meets is never
  skipped.  Every decision about a hit, whether it exists and which of two
  comes first, is the exact predicate of :mod:`convexrope.core.shooting`
  (:func:`~convexrope.core.shooting.before`), so the answer is exactly the
  one of the chain scan.  The margins cost speed only, never exactness.

The "beyond the best hit" bound uses projections onto the ray direction:
a hit inside edge ``(a, b)`` projects between ``a`` and ``b``, so the larger
of their two projections bounds it from above without any division.

Kernels take arrays and never validate.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from .predicates import cross_xy
from .rope_pass import STAT_MAPPED, STAT_POCKET
from .shooting import before, edge_hit, in_open_arc, scan_ray
from .spm import spm_lookup, tree_answers

#: Edges per leaf of the box tree.
LEAF = 4

#: Pocket chains of at most this many edges are scanned, not searched.
LOCAL = 48

#: Box-tree work (edges examined plus tree nodes visited), in units of
#: n log2 n, after which the shadow step answers from the pockets' shortest
#: path trees instead (:func:`shoot_all_fast`): 8 n log2 n is 160 per
#: vertex at 10^6 vertices, where the benchmark families need 2-41.
BUDGET = 8

# relative margin of the floating-point box tests (see the module docstring)
_MARGIN = 2.0**-40
# absolute widening of the boxes (coordinates are scaled below 1 in magnitude)
_ABS = 2.0**-44
# widening of a box in the ray test, far above the test's own rounding
_EXPAND = 2.0**-40


@jit
def _leaf_frame(x, y, a, b):
    """Axis of a leaf's box: the unit direction from vertex ``a`` to the
    vertex of ``a + 1 .. b`` farthest from it."""
    ax = x[a]
    ay = y[a]
    ux = 1.0
    uy = 0.0
    best = 0.0
    for v in range(a + 1, b + 1):
        ex = x[v] - ax
        ey = y[v] - ay
        d = ex * ex + ey * ey
        if d > best:
            best = d
            ux = ex
            uy = ey
    ln = np.sqrt(ux * ux + uy * uy)
    return ux / ln, uy / ln


@jit(nogil=True)
def build_tree(x, y):
    """Oriented boxes of the implicit binary tree over the edges of the
    internal polygon ``x, y`` (length n + 1, ``x[n]`` a copy of vertex 0).

    Returns ``box`` of shape ``(2 M, 6)``: row ``k`` is ``(ux, uy, a0, a1,
    b0, b1)``, the box ``{p : a0 <= p.u <= a1, b0 <= p.u' <= b1}`` with the
    unit axis ``u = (ux, uy)`` and ``u' = (-uy, ux)``.  Node ``k >= 1`` has
    children ``2k`` and ``2k + 1``; leaf ``M + t`` holds the edges ``LEAF t``
    ... ``LEAF t + LEAF - 1``; empty leaves have ``a0 > a1`` (never entered).
    A leaf's axis follows its edges (thin boxes around long thin features,
    where boxes along the coordinate axes would be fat); a node takes the
    axis of its wider child and bounds the children's corners.
    """
    n = x.shape[0] - 1
    m = (n + LEAF - 1) // LEAF
    M = 1
    while M < m:
        M *= 2
    box = np.empty((2 * M, 6))
    for t in range(M):
        k = M + t
        box[k, 0] = 1.0
        box[k, 1] = 0.0
        if t >= m:
            box[k, 2] = np.inf
            box[k, 3] = -np.inf
            box[k, 4] = np.inf
            box[k, 5] = -np.inf
            continue
        a = t * LEAF
        b = min(a + LEAF, n)
        ux, uy = _leaf_frame(x, y, a, b)
        a0 = np.inf
        a1 = -np.inf
        b0 = np.inf
        b1 = -np.inf
        for v in range(a, b + 1):
            pa = x[v] * ux + y[v] * uy
            pb = y[v] * ux - x[v] * uy
            a0 = min(a0, pa)
            a1 = max(a1, pa)
            b0 = min(b0, pb)
            b1 = max(b1, pb)
        box[k, 0] = ux
        box[k, 1] = uy
        box[k, 2] = a0 - _ABS
        box[k, 3] = a1 + _ABS
        box[k, 4] = b0 - _ABS
        box[k, 5] = b1 + _ABS
    for k in range(M - 1, 0, -1):
        c = 2 * k
        wl = box[c, 3] - box[c, 2]
        wr = box[c + 1, 3] - box[c + 1, 2]
        if not wl >= 0.0:
            wl = -1.0
        if not wr >= 0.0:
            wr = -1.0
        w = c if wl >= wr else c + 1
        ux = box[w, 0]
        uy = box[w, 1]
        a0 = np.inf
        a1 = -np.inf
        b0 = np.inf
        b1 = -np.inf
        for ch in range(c, c + 2):
            if not box[ch, 2] <= box[ch, 3]:
                continue
            vx = box[ch, 0]
            vy = box[ch, 1]
            for ca in range(2):
                pa = box[ch, 2 + ca]
                for cb in range(2):
                    pb = box[ch, 4 + cb]
                    # corner pa v + pb v'
                    px = pa * vx - pb * vy
                    py = pa * vy + pb * vx
                    qa = px * ux + py * uy
                    qb = py * ux - px * uy
                    a0 = min(a0, qa)
                    a1 = max(a1, qa)
                    b0 = min(b0, qb)
                    b1 = max(b1, qb)
        # the corners were rebuilt in floats: widen by their rounding
        a0 -= _ABS
        b0 -= _ABS
        a1 += _ABS
        b1 += _ABS
        box[k, 0] = ux
        box[k, 1] = uy
        box[k, 2] = a0
        box[k, 3] = a1
        box[k, 4] = b0
        box[k, 5] = b1
    return box


@jit
def _box_near(box, k, ox, oy, dx, dy, bound):
    """Where the ray ``o + t d``, ``t >= 0``, enters the box of node ``k``
    (``t``, at least 0), or ``inf`` when the box can be skipped: the ray
    misses it, or enters it beyond ``t = bound``.  The box is widened by
    ``_EXPAND`` first, far more than the rounding of this test, so an
    entered box is never skipped (module docstring)."""
    a0 = box[k, 2]
    a1 = box[k, 3]
    if not a0 <= a1:
        return np.inf
    ux = box[k, 0]
    uy = box[k, 1]
    # the ray in the box frame: A(t) = oa + t da, B(t) = ob + t db
    oa = ox * ux + oy * uy
    ob = oy * ux - ox * uy
    da = dx * ux + dy * uy
    db = dy * ux - dx * uy
    t0 = 0.0
    t1 = bound
    lo = a0 - _EXPAND
    hi = a1 + _EXPAND
    if da == 0.0:
        if oa < lo or oa > hi:
            return np.inf
    else:
        ta = (lo - oa) / da
        tb = (hi - oa) / da
        if ta > tb:
            ta, tb = tb, ta
        if ta > t0:
            t0 = ta
        if tb < t1:
            t1 = tb
    lo = box[k, 4] - _EXPAND
    hi = box[k, 5] + _EXPAND
    if db == 0.0:
        if ob < lo or ob > hi:
            return np.inf
    else:
        ta = (lo - ob) / db
        tb = (hi - ob) / db
        if ta > tb:
            ta, tb = tb, ta
        if ta > t0:
            t0 = ta
        if tb < t1:
            t1 = tb
    if t0 > t1:
        return np.inf
    return t0


@jit
def _hit_bound(ox, oy, dx, dy, dd, dl, kind, ax, ay, bx, by):
    """An upper bound, safe against rounding, of the ray parameter ``t`` of
    a hit (``o + t d``): vertex ``a`` (kind 2) or the crossing of edge
    ``(a, b)`` (kind 3).  A crossing lies between the projections of ``a``
    and ``b`` on ``d``; where the quotient ``cross(a - o, e) / cross(d, e)``
    (``e = b - a``) is well conditioned, its error bound gives a tighter
    value (long edges crossed near one end)."""
    pa = dx * (ax - ox) + dy * (ay - oy)
    if kind == 3:
        pb = dx * (bx - ox) + dy * (by - oy)
        if pb > pa:
            pa = pb
    t = pa / dd * (1.0 + _MARGIN) + _MARGIN / dl
    if kind == 3:
        ex = bx - ax
        ey = by - ay
        wx = ax - ox
        wy = ay - oy
        n1 = wx * ey
        n2 = wy * ex
        d1 = dx * ey
        d2 = dy * ex
        num = abs(n1 - n2)
        den = abs(d1 - d2)
        # rounding of the differences and products: a few units in the
        # last place of the terms' magnitudes; 2**-40 covers it many times
        en = (abs(n1) + abs(n2)) * _MARGIN
        ed = (abs(d1) + abs(d2)) * _MARGIN
        if den > 2.0 * ed:
            tq = (num + en) / (den - ed) * (1.0 + _MARGIN)
            if tq < t:
                t = tq
    return t


@jit
def _leaf(x, y, k, M, ox, oy, qx, qy, hx, hy, dx, dy, dd, dl, skip_a, skip_b,
          bk, best, bax, bay, bbx, bby, bound, examined):
    """The edges of leaf ``k`` against the ray, exactly; returns the updated
    search state ``(bk, best, bax, bay, bbx, bby, bound, examined)``: the
    best hit's kind and index, its edge's ends, the rounded-up bound of its
    ray parameter and the count of edges looked at."""
    n = x.shape[0] - 1
    a0 = (k - M) * LEAF
    a1 = min(a0 + LEAF, n)
    for a in range(a0, a1):
        if a == skip_a or a == skip_b:
            continue
        examined += 1
        b = a + 1
        ax = x[a]
        ay = y[a]
        bx = x[b]
        by = y[b]
        oa = cross_xy(qx, qy, hx, hy, ox, oy, ax, ay)
        # ob is not needed when a is on the line (edge_hit decides on a alone)
        ob = 0 if oa == 0 else cross_xy(qx, qy, hx, hy, ox, oy, bx, by)
        kind = edge_hit(ox, oy, qx, qy, hx, hy, ax, ay, bx, by, oa, ob)
        if kind != 0:
            if bk == 0 or before(ox, oy, kind, ax, ay, bx, by, bk, bax, bay, bbx, bby):
                bk = kind
                best = a
                bax = ax
                bay = ay
                bbx = bx
                bby = by
                bound = _hit_bound(ox, oy, dx, dy, dd, dl, kind, ax, ay, bx, by)
    return bk, best, bax, bay, bbx, bby, bound, examined


@jit
def _walk(x, y, box, stack, top, ox, oy, qx, qy, hx, hy, dx, dy, dd, dl, skip_a, skip_b,
          bk, best, bax, bay, bbx, bby, bound, examined):
    """Search the subtree of node ``top`` front to back (nearest box first),
    skipping every box the ray misses or enters beyond the bound; returns the
    updated search state (as :func:`_leaf`) and the number of nodes taken
    from the stack (each costs at most three box tests)."""
    M = box.shape[0] // 2
    if _box_near(box, top, ox, oy, dx, dy, bound) == np.inf:
        return bk, best, bax, bay, bbx, bby, bound, examined, 1
    stack[0] = top
    sp = 1
    visits = 1
    while sp > 0:
        sp -= 1
        visits += 1
        k = stack[sp]
        # re-check against the bound found since the node was pushed
        if _box_near(box, k, ox, oy, dx, dy, bound) == np.inf:
            continue
        if k >= M:
            bk, best, bax, bay, bbx, bby, bound, examined = _leaf(
                x, y, k, M, ox, oy, qx, qy, hx, hy, dx, dy, dd, dl, skip_a, skip_b,
                bk, best, bax, bay, bbx, bby, bound, examined)
            continue
        c = 2 * k
        lc = _box_near(box, c, ox, oy, dx, dy, bound)
        rc = _box_near(box, c + 1, ox, oy, dx, dy, bound)
        # push the farther child first: the nearer one is walked first
        if lc <= rc:
            if rc != np.inf:
                stack[sp] = c + 1
                sp += 1
            if lc != np.inf:
                stack[sp] = c
                sp += 1
        else:
            if lc != np.inf:
                stack[sp] = c
                sp += 1
            if rc != np.inf:
                stack[sp] = c + 1
                sp += 1
    return bk, best, bax, bay, bbx, bby, bound, examined, visits


@jit(nogil=True)
def first_hit(x, y, box, stack, ox, oy, qx, qy, hx, hy, skip_a, skip_b, start=-1):
    """First hit, strictly beyond ``o``, of the ray from ``o`` in direction
    ``h - q`` with the polygon's edges other than ``skip_a`` and ``skip_b``.
    The exact predicates use the points as given; the rounded direction
    ``d = h - q`` only steers the box tests.

    Returns ``(kind, index, examined, visits)``: as
    :func:`convexrope.core.shooting.scan_ray`, kind 0 no hit, 2 the first
    hit is vertex ``index``, 3 it is interior to edge ``(index, index + 1)``,
    and ``examined`` counts the edges looked at; ``visits`` counts the tree
    nodes searched (the cost of the search is O(examined + visits)).  ``stack`` is scratch space of
    at least ``2 log2(M) + 2`` entries.  A vertex is tested as the start of
    its outgoing edge, so a vertex whose outgoing edge is skipped is never
    reported; the shadow step skips the two edges at the contact, whose far
    ends the ray cannot meet (its direction is strictly inside the exterior
    wedge there).

    With ``start = -1`` the tree is walked from the root.  With the index
    of an edge near where the hit is expected (the shadow step passes the
    contact's outgoing edge), the search starts at that edge's leaf and
    climbs: at every level it searches the sibling subtree only if the ray
    enters its box before the best hit so far.  Every leaf is the start
    leaf or in one sibling subtree, and a subtree is skipped only by the
    same safe test, so the answer is the same; hits are distinct points of
    the ray ordered exactly (:func:`~convexrope.core.shooting.before`), so
    it does not depend on the order they are found in.  A near hit found
    first prunes most siblings with one box test each: about one box test
    per level, against three or four from the root.
    """
    M = box.shape[0] // 2
    dx = hx - qx
    dy = hy - qy
    dd = dx * dx + dy * dy
    dl = abs(dx) + abs(dy)
    bk = 0
    best = -1
    bax = 0.0
    bay = 0.0
    bbx = 0.0
    bby = 0.0
    bound = np.inf
    examined = 0
    visits = 0
    if start < 0:
        bk, best, bax, bay, bbx, bby, bound, examined, visits = _walk(
            x, y, box, stack, 1, ox, oy, qx, qy, hx, hy, dx, dy, dd, dl, skip_a, skip_b,
            bk, best, bax, bay, bbx, bby, bound, examined)
    else:
        k = M + start // LEAF
        bk, best, bax, bay, bbx, bby, bound, examined = _leaf(
            x, y, k, M, ox, oy, qx, qy, hx, hy, dx, dy, dd, dl, skip_a, skip_b,
            bk, best, bax, bay, bbx, bby, bound, examined)
        while k > 1:
            bk, best, bax, bay, bbx, bby, bound, examined, w = _walk(
                x, y, box, stack, k ^ 1, ox, oy, qx, qy, hx, hy, dx, dy, dd, dl,
                skip_a, skip_b, bk, best, bax, bay, bbx, bby, bound, examined)
            visits += w
            k >>= 1
    if bk == 2:
        best = best % (x.shape[0] - 1)
    return bk, best, examined, visits


@jit
def _pocket(x, y, j, s, s2):
    """The O(1) cases of :func:`convexrope.core.shooting.shoot`, or the
    pocket chain to search.  Returns ``(kind, index, first, last)``: kind 1
    (clearance 0), 0 (the ray escapes) or 2 (along the lid to ``s2``) with
    ``first = last = -1``; or kind -1 and the chain ``first .. last`` whose
    first hit is the shadow (the same branches as ``shoot``)."""
    n = x.shape[0] - 1
    jn = j + 1
    jp = j - 1 if j > 0 else n - 1
    jx = x[j]
    jy = y[j]
    sx = x[s]
    sy = y[s]
    if not in_open_arc(jx, jy, x[jp], y[jp], sx, sy, x[jn], y[jn]):
        return 1, j, -1, -1
    ab = cross_xy(jx, jy, sx, sy, jx, jy, x[s2], y[s2])
    if ab < 0:
        return 0, -1, -1, -1
    if ab == 0:
        return 2, s2 % n, -1, -1
    if s % n != jp and in_open_arc(jx, jy, x[jp], y[jp], sx, sy, sx, sy):
        return -1, -1, s, jp
    if jn % n == s2 % n:  # pragma: no cover - guard, as in shoot
        return 1, j, -1, -1
    return -1, -1, jn, s2


@jit
def _sense(x, y, xq, yq, t, sj, s2j, sense):
    """The polygon, contact and sources of one sense of contact ``t``
    (internal numbering, CCW source ``sj``, CW source ``s2j``): the CCW
    sense on the internal polygon, the CW sense on its mirrored reversal
    ``xq, yq``, where vertex ``u`` is internal vertex ``(n - u) % n``."""
    n = x.shape[0] - 1
    if sense == 0:
        return x, y, t, sj, s2j
    return xq, yq, (n - t) % n, (n - s2j) % n, (n - sj) % n


@jit
def _tree_shot(x, y, box, stack, t, w, sense):
    """The box-tree search for contact ``t`` with source ``w`` (internal
    numbering) in sense ``sense``; the hit in that sense's numbering, with
    the search's edges examined and nodes visited."""
    n = x.shape[0] - 1
    tp = t - 1 if t > 0 else n - 1
    k, i, e, visits = first_hit(x, y, box, stack, x[t], y[t], x[w], y[w], x[t], y[t], tp, t, t)
    if sense == 1:
        if k == 2:
            i = (n - i) % n
        elif k == 3:
            i = (n - i - 1) % n
    return k, i, e, visits


@jit(nogil=True)
def shoot_all_fast(x, y, xq, yq, js, ss, s2s, local, budget, stats, kind_c, idx_c, kind_w,
                   idx_w):
    """Both senses' shadows of the contacts ``js`` (internal numbering) with
    CCW sources ``ss`` and CW sources ``s2s``, exactly as the paper engine's
    two :func:`~convexrope.core.shooting.shoot_all` calls give them: the CCW
    sense in internal numbering, the CW sense in the numbering of the
    mirrored reversal ``xq, yq``.

    A pocket chain of at most ``local`` edges (:data:`LOCAL`; -1: none) is
    scanned as the paper engine does; a longer one is searched with
    :func:`first_hit` on one box tree of the internal polygon, built on
    first need and shared by both senses (the CW ray is mapped back to the
    internal polygon).  When those searches have cost more than ``budget``
    (edges examined plus tree nodes visited; the shell passes
    :data:`BUDGET` times n log2 n, split between the threads), the call
    stops after the current contact and returns how many contacts it has
    done; :func:`shoot_with_trees` does the rest (a kernel of its own, so
    that the trees are compiled only for a polygon that needs them).

    Fills ``kind_c, idx_c, kind_w, idx_w`` (int64, one entry per contact:
    the hit kind and index of each sense), so that two threads can fill two
    halves of the same arrays.
    """
    n = x.shape[0] - 1
    box = np.empty((0, 6))
    stack = np.empty(2 * 64 + 4, np.int64)
    m = js.shape[0]
    examined = 0
    work = 0
    done = m
    for q in range(m):
        if work > budget:
            done = q
            break
        t = js[q]
        for sense in range(2):
            if sense == 0:
                px = x
                py = y
                u = t
                s = ss[q]
                s2 = s2s[q]
            else:
                # the CW sense on the mirrored reversal (see _sense)
                px = xq
                py = yq
                u = (n - t) % n
                s = (n - s2s[q]) % n
                s2 = (n - ss[q]) % n
            k, i, first, last = _pocket(px, py, u, s, s2)
            if k < 0:
                if (last - first) % n <= local:
                    k, i, e = scan_ray(px, py, px[u], py[u], px[s], py[s], px[u], py[u],
                                       first, last)
                else:
                    if box.shape[0] == 0:
                        box = build_tree(x, y)
                    k, i, e, visits = _tree_shot(x, y, box, stack, t,
                                                 ss[q] if sense == 0 else s2s[q], sense)
                    work += e + visits
                examined += e
            if sense == 0:
                kind_c[q] = k
                idx_c[q] = i
            else:
                kind_w[q] = k
                idx_w[q] = i
    stats[STAT_POCKET] += examined
    return done


@jit(nogil=True)
def shoot_with_trees(x, y, xq, yq, js, ss, s2s, hb, local, stats, kind_c, idx_c, kind_w,
                     idx_w):
    """:func:`shoot_all_fast` with every long-pocket shot answered from the
    pockets' shortest path trees (:func:`convexrope.core.spm.spm_lookup`:
    each pocket of the hull boundary ``hb`` (ascending) that a shot needs,
    once per sense, O(m log m) for m vertices).  With it the shadow step is
    O(n log n) in the worst case: the box-tree searches before it cost at
    most the budget plus one search (O(n)).  A shot whose tree parent is
    not its source (never seen) is searched on the box tree."""
    n = x.shape[0] - 1
    box = np.empty((0, 6))
    stack = np.empty(2 * 64 + 4, np.int64)
    par, tk, ti, done = tree_answers(n, hb.shape[0])
    hbq = np.sort((n - hb) % n)
    m = js.shape[0]
    examined = 0
    mapped = 0
    for q in range(m):
        t = js[q]
        for sense in range(2):
            px, py, u, s, s2 = _sense(x, y, xq, yq, t, ss[q], s2s[q], sense)
            k, i, first, last = _pocket(px, py, u, s, s2)
            if k < 0:
                if (last - first) % n <= local:
                    k, i, e = scan_ray(px, py, px[u], py[u], px[s], py[s], px[u], py[u],
                                       first, last)
                    examined += e
                else:
                    p_, k_, i_ = spm_lookup(px, py, hb if sense == 0 else hbq, u, par[sense],
                                            tk[sense], ti[sense], done[sense])
                    if p_ == s % n and k_ > 0:
                        k = k_
                        i = i_
                        mapped += 1
                    else:  # pragma: no cover - the tree parent is the source
                        if box.shape[0] == 0:
                            box = build_tree(x, y)
                        k, i, e, _ = _tree_shot(x, y, box, stack, t,
                                                ss[q] if sense == 0 else s2s[q], sense)
                        examined += e
            if sense == 0:
                kind_c[q] = k
                idx_c[q] = i
            else:
                kind_w[q] = k
                idx_w[q] = i
    stats[STAT_POCKET] += examined
    stats[STAT_MAPPED] += mapped
