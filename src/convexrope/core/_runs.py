"""Convex runs of the fast rope pass's stack and the searches on them
(numba kernels, no validation).

:func:`convexrope.core.rope_fast.rope_pass_fast` replaces the paper pass's
one-entry-at-a-time walks by these searches wherever the stretch walked is
a *convex run* (a path that turns left or goes straight at every vertex, by
less than pi in total).  Each is certified by one of the lemmas of
``docs/algorithm.md`` ("The fast engine: the rope pass with jumps"):
Lemma 1 (the segments that see a point on their right are consecutive),
Lemma 2 (a run leaves one side of a line at most once), Lemma 3 (the fan
from the run's first vertex) and Lemma 4 (one vertex's pops meet at most
two runs).  Stack arrays as in ``rope_pass_fast``: ``hul`` the vertices,
``conv`` the run starts (0 until computed), ``nb`` the prefix counts of
concave entries.

Section, step and figure numbers refer to Peshkin and Sanderson 1986.
"""

from __future__ import annotations

from ..config import jit
from .predicates import cross_xy, dot_xy, orient_xy


@jit
def _run_start(x, y, hul, conv, p):
    """Start of the convex run ending at stack position ``p``, from that of
    ``p - 1``: the run ``conv[p] .. p`` turns left or goes straight on at
    every interior vertex, and by less than pi from its first segment to its
    last."""
    if p <= 2:
        return 1
    k = hul[p - 2]
    j = hul[p - 1]
    v = hul[p]
    o = orient_xy(x[k], y[k], x[j], y[j], x[v], y[v])
    if o < 0 or (o == 0 and dot_xy(x[k], y[k], x[j], y[j], x[j], y[j], x[v], y[v]) < 0):
        return p - 1
    b = conv[p - 1]
    if b == p - 2:
        return b  # two segments turning left (or straight on) by less than pi
    a0 = hul[b]
    a1 = hul[b + 1]
    c = cross_xy(x[a0], y[a0], x[a1], y[a1], x[j], y[j], x[v], y[v])
    if c > 0 or (c == 0 and dot_xy(x[a0], y[a0], x[a1], y[a1], x[j], y[j], x[v], y[v]) > 0):
        return b
    return p - 1


@jit
def _conv_at(x, y, hul, conv, p):
    """``conv[p]``, computed on first use (0 marks an entry not yet computed;
    each written entry is computed at most once)."""
    k = p
    while conv[k] == 0:
        k -= 1
    for m in range(k + 1, p + 1):
        conv[m] = _run_start(x, y, hul, conv, m)
    return conv[p]


@jit
def _right(x, y, hul, p, ix, iy):
    """Whether ``i`` lies strictly right of the stack segment ending at ``p``."""
    k = hul[p - 1]
    j = hul[p]
    return orient_xy(x[k], y[k], x[j], y[j], ix, iy) < 0


@jit
def _first_right(x, y, hul, lo, hi, ix, iy):
    """The first position in ``lo + 1 .. hi`` whose segment has ``i`` strictly
    on its right, given that ``lo``'s does not and ``hi``'s does, in a
    stretch where those segments are consecutive (Lemma 1): a binary search.
    Returns ``(position, predicate evaluations)``."""
    tests = 0
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        tests += 1
        if _right(x, y, hul, mid, ix, iy):
            hi = mid
        else:
            lo = mid
    return hi, tests


@jit
def _side(x, y, h, i, v, s):
    """``s`` times the side of vertex ``v`` of the line ``(h, i)``."""
    return s * orient_xy(x[h], y[h], x[i], y[i], x[v], y[v])


@jit
def _inc(x, y, hul, h, i, k, s):
    """``s`` times the sign of the change of that side along segment ``k``."""
    a = hul[k - 1]
    b = hul[k]
    return s * cross_xy(x[h], y[h], x[i], y[i], x[a], y[a], x[b], y[b])


@jit
def _last_on_side(x, y, hul, base, q, h, i, s):
    """The last position ``r`` (``base <= r <= q``) such that every vertex of
    ``hul[base..r]`` (a convex run) lies strictly on side ``s`` of the line
    ``(h, i)``, given that ``hul[base]`` does (Lemma 2: the side changes
    monotonically on each of at most two stretches).  Two binary searches;
    returns ``(r, predicate evaluations)``."""
    if q == base:
        return base, 0
    tests = 1
    if _inc(x, y, hul, h, i, base + 1, s) >= 0:
        # rising (or level) first: it can only fall after its last rise
        tests += 1
        if _inc(x, y, hul, h, i, q, s) >= 0:
            return q, tests  # never falls
        lo = base + 1  # not falling there
        hi = q  # falling there
        while hi - lo > 1:
            mid = (lo + hi) >> 1
            tests += 1
            if _inc(x, y, hul, h, i, mid, s) < 0:
                hi = mid
            else:
                lo = mid
        top = q
        lo = hi - 1  # the last vertex before the fall: above hul[base]
    else:
        # falling first, then level, then rising: only the fall can cross
        tests += 1
        if _inc(x, y, hul, h, i, q, s) <= 0:
            top = q
        else:
            lo = base + 1  # falling there
            hi = q  # rising there
            while hi - lo > 1:
                mid = (lo + hi) >> 1
                tests += 1
                if _inc(x, y, hul, h, i, mid, s) > 0:
                    hi = mid
                else:
                    lo = mid
            top = hi - 1  # the lowest vertex
        lo = base
    # hul[lo] is on side s and the side does not rise along lo .. top
    tests += 1
    if _side(x, y, h, i, hul[top], s) > 0:
        return q, tests  # the lowest point of the stretch is on side s
    hi = top
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        tests += 1
        if _side(x, y, h, i, hul[mid], s) > 0:
            lo = mid
        else:
            hi = mid
    return lo, tests


@jit
def _run_end(x, y, hul, conv, base, top):
    """The last position ``q <= top`` of the convex run through segment
    ``base + 1`` (``conv`` is non-decreasing along the chain)."""
    lo = base + 2
    hi = top
    if _conv_at(x, y, hul, conv, hi) > base:
        while hi - lo > 1:
            mid = (lo + hi) >> 1
            if conv[mid] <= base:
                lo = mid
            else:
                hi = mid
        hi = lo
    return hi


@jit
def _line_end(x, y, hul, base, qrun, ix, iy, before_i):
    """The last position ``q`` in ``base + 1 .. qrun`` (the convex run
    through segment ``base + 1``) such that every vertex of
    ``hul[base + 1 .. q]`` lies on the line of that segment and, with
    ``before_i``, not beyond the point ``i`` along it.  In a convex run the
    vertices on that line, and among them those before ``i``, are a prefix
    (a binary search).  Returns ``(q, predicate evaluations)``."""
    j = hul[base]
    v = hul[base + 1]
    jx = x[j]
    jy = y[j]
    vx = x[v]
    vy = y[v]
    lo = base + 1
    hi = qrun + 1
    tests = 0
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        a = hul[mid]
        tests += 1
        if orient_xy(jx, jy, vx, vy, x[a], y[a]) == 0 and (
                not before_i or dot_xy(jx, jy, vx, vy, x[a], y[a], ix, iy) >= 0):
            lo = mid
        else:
            hi = mid
    return lo, tests


@jit
def _gallop(x, y, hul, conv, nb, base, top, i):
    """The last ghost position ``q`` (``base <= q <= top``) up to which Fig. 9
    case A provably pushes every ghost entry for vertex ``i``; ``base`` when
    nothing can be certified.  Returns ``(q, predicate evaluations)``."""
    ix = x[i]
    iy = y[i]
    tests = 1
    if _conv_at(x, y, hul, conv, base + 2) > base or _right(x, y, hul, base + 1, ix, iy):
        return base, tests  # a run of one segment, or case A stops at once
    qrun = _run_end(x, y, hul, conv, base, top)
    # galloping search for a segment seeing i on its right (Lemma 1)
    prev = base + 1
    t = 2
    found = -1
    while True:
        p = base + t
        if p > qrun:
            p = qrun
        tests += 1
        if _right(x, y, hul, p, ix, iy):
            found = p
            break
        prev = p
        if p == qrun:
            break
        t *= 2
    if found < 0:
        # No probe saw i on its right.  When i lies strictly left of the ray
        # from hul[base] to hul[p], i.e. strictly outside the chord of
        # base .. p, no segment of that stretch sees it unless the last one
        # does (Lemma 1, second part); that holds for a prefix of p (Lemma 3).
        b = hul[base]
        bx = x[b]
        by = y[b]
        c = hul[base + 1]
        tests += 1
        if orient_xy(bx, by, x[c], y[c], ix, iy) == 0:
            # i on the line of the first segment: beyond hul[base + 1] the
            # single step takes the straight stretch (_straight); behind it
            # no segment of the stretch on that line sees i (tv > 0 there),
            # and the walk is certified to the stretch's end (a prefix of
            # the run), then cut for cases B and C as below
            tests += 1
            if dot_xy(bx, by, x[c], y[c], x[c], y[c], ix, iy) >= 0:
                return base, tests
            q, tl = _line_end(x, y, hul, base, qrun, ix, iy, False)
            return _cut(x, y, hul, nb, base, q, i, tests + tl)
        lo = base + 1
        hi = qrun
        a = hul[qrun]
        tests += 1
        if orient_xy(bx, by, x[a], y[a], ix, iy) > 0:
            lo = qrun
        while hi - lo > 1:
            mid = (lo + hi) >> 1
            a = hul[mid]
            tests += 1
            if orient_xy(bx, by, x[a], y[a], ix, iy) > 0:
                lo = mid
            else:
                hi = mid
        ps = lo
        tests += 1
        if _right(x, y, hul, ps, ix, iy):
            # the segments of base .. ps that see i end that stretch
            f, tf = _first_right(x, y, hul, base + 1, ps, ix, iy)
            tests += tf
            q = f - 1
        elif ps == qrun:
            q = qrun  # i strictly outside the chord of the whole run
        else:
            tests += 1
            if _right(x, y, hul, ps + 1, ix, iy):
                q = ps
            else:
                # i is in the closed triangle hul[base], hul[ps], hul[ps + 1],
                # so in the convex polygon run + chord: no segment sees it
                q = qrun
    else:
        f, tf = _first_right(x, y, hul, prev, found, ix, iy)
        tests += tf
        q = f - 1
    return _cut(x, y, hul, nb, base, q, i, tests)


@jit
def _cut(x, y, hul, nb, base, q, i, tests):
    """Cut the stretch ``base + 1 .. q``, which no segment of sees ``i`` on
    its right, before its first concave entry (case B) and before its first
    vertex not strictly on the side of ``hul[base]`` of the line
    ``(i - 1, i)`` (case C).  Returns ``(q, predicate evaluations)``."""
    ix = x[i]
    iy = y[i]
    # case B: no concave entry in base + 1 .. q
    if nb[q] != nb[base]:
        lo = base
        hi = q
        while hi - lo > 1:
            mid = (lo + hi) >> 1
            if nb[mid] == nb[base]:
                lo = mid
            else:
                hi = mid
        q = lo
    if q == base:
        return base, tests
    # case C: every vertex hul[base..q] strictly on the side of hul[base]
    h = i - 1
    s = orient_xy(x[h], y[h], ix, iy, x[hul[base]], y[hul[base]])
    tests += 1
    if s == 0:
        return base, tests
    r, tr = _last_on_side(x, y, hul, base, q, h, i, s)
    return r, tests + tr


@jit
def _straight(x, y, hul, conv, base, top, i):
    """The last position ``q`` (``base < q <= top``) such that ``i`` lies on
    the ray from ``hul[base]`` through ``hul[base + 1]``, at or beyond every
    vertex of ``hul[base + 1 .. q]``, given that it does for ``base + 1``:
    Fig. 9 then pushes all of them as case A with ``tv == 0`` and no other
    test (:func:`_line_end`).  Returns ``(q, predicate evaluations)``."""
    if _conv_at(x, y, hul, conv, base + 2) > base:
        return base + 1, 0  # the run through base + 1 has one segment
    qrun = _run_end(x, y, hul, conv, base, top)
    return _line_end(x, y, hul, base, qrun, x[i], y[i], True)
