"""The rope pass of :mod:`.rope_pass` with logarithmic jumps (the default engine).

:func:`rope_pass_fast` makes exactly the decisions of
:func:`convexrope.core.rope_pass.rope_pass` (same sources, same hull, same
killed records), but it replaces two of its linear loops by searches when
the stretch they walk is a *convex run*: a path of stack entries that turns
left or goes straight at every vertex, by less than pi in total.

* **Popping.**  "Test for right turn" pops the top while ``i`` lies strictly
  right of the line of the top path segment.  Inside a convex run the
  segments that see ``i`` strictly on their right are consecutive (Lemma 1
  in ``docs/algorithm.md``), so the pops inside one run are found by a
  binary search; one vertex's pops turn by less than pi, so they meet at
  most two runs (Lemma 4).
* **Re-pushing (Fig. 9 case A).**  Every vertex is pushed as ``i`` once,
  on top of its source; case A only pushes the most-CW element of the top's
  list, pushed there before.  So the stack is always a path from vertex 0 in
  the tree of first pushes, and the most-CW chain that case A walks from the
  top stays in the stack's array above the top (a *ghost*), with its path
  windings, run starts and case-B counts.  Along a convex run of the ghost
  the walk is jumped over by a galloping search for the first segment that
  sees ``i`` on its right (case A ends there), after certifying that
  neither case B nor case C can fire on the skipped vertices: case B is a
  property of the entry alone (a prefix count of "concave" entries), case C
  cannot fire when every skipped vertex lies strictly on one side of the
  line ``(i-1, i)``, which inside a convex run is decided exactly from the
  ends and one turning point (Lemma 2).
* **Restoring a chain.**  Pushing ``i`` replaces the chain above the top;
  the replaced one cannot change until case B or C unlinks ``i`` (and what
  was linked after it) from the top's list again (blunt comb tips, filleted
  teeth).  Then the positions written since are rewritten from the list
  heads, found from a log of writes in O(log n): the array holds the whole
  chain again, so no ghost is ever lost.

Whatever cannot be certified is walked one step at a time as the paper
does, so the result is the paper pass's result on every polygon; only the
counters differ (``stats``: a jump counts as one push and one patch
iteration, its predicate evaluations count as tests; a position rewritten
when a chain is restored counts as a push and two turns).

Section, step and figure numbers refer to Peshkin and Sanderson 1986.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from .predicates import cross_xy, dot_xy, orient_xy
from .rope_pass import STAT_PATCHES, STAT_PUSHES, STAT_TESTS, STAT_TURNS, _add_turn, _turn
from .rope_pass import _line_meets_segment as _xs

#: shortest ghost worth a galloping search and shortest run worth a binary
#: pop (the tests also run with 2, so that every search path is exercised)
JUMP_MIN = 6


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
            lo = base + 1
            hi = qrun + 1
            while hi - lo > 1:
                mid = (lo + hi) >> 1
                a = hul[mid]
                tests += 1
                if orient_xy(bx, by, x[c], y[c], x[a], y[a]) == 0:
                    lo = mid
                else:
                    hi = mid
            return _cut(x, y, hul, nb, base, lo, i, tests)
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
            lo = base + 1
            hi = ps
            while hi - lo > 1:
                mid = (lo + hi) >> 1
                tests += 1
                if _right(x, y, hul, mid, ix, iy):
                    hi = mid
                else:
                    lo = mid
            q = lo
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
        lo = prev
        hi = found
        while hi - lo > 1:
            mid = (lo + hi) >> 1
            tests += 1
            if _right(x, y, hul, mid, ix, iy):
                hi = mid
            else:
                lo = mid
        q = lo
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
    test.  In a convex run the vertices on that line, and among them those
    before ``i``, are a prefix (a binary search).  Returns ``(q, predicate
    evaluations)``."""
    if _conv_at(x, y, hul, conv, base + 2) > base:
        return base + 1, 0  # the run through base + 1 has one segment
    qrun = _run_end(x, y, hul, conv, base, top)
    j = hul[base]
    v = hul[base + 1]
    jx = x[j]
    jy = y[j]
    vx = x[v]
    vy = y[v]
    ix = x[i]
    iy = y[i]
    lo = base + 1
    hi = qrun + 1
    tests = 0
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        a = hul[mid]
        tests += 1
        if (orient_xy(jx, jy, vx, vy, x[a], y[a]) == 0
                and dot_xy(jx, jy, vx, vy, x[a], y[a], ix, iy) >= 0):
            lo = mid
        else:
            hi = mid
    return lo, tests


@jit
def _log_write(wt, wp, h, t, p):
    """Record that positions up to ``p`` were written at time ``t`` (later
    than every recorded time) in the write log ``wt[:h], wp[:h]``, and
    return its new length.  The log keeps only the writes no later write
    reaches above: times increase and positions strictly decrease along
    it, so it never holds more entries than there are positions."""
    while h > 0 and wp[h - 1] <= p:
        h -= 1
    wt[h] = t
    wp[h] = p
    return h + 1


@jit
def _written_since(wt, wp, h, t):
    """The highest position written after time ``t`` (0 if none): the
    first entry of the log later than ``t`` (a binary search)."""
    lo = 0
    hi = h
    while lo < hi:
        mid = (lo + hi) >> 1
        if wt[mid] > t:
            hi = mid
        else:
            lo = mid + 1
    return wp[lo] if lo < h else 0


@jit(nogil=True)
def rope_pass_fast(x, y, stats, jump_min=JUMP_MIN):
    """The CCW rope pass with logarithmic pops and re-pushes (module docstring).

    Same parameters and returns as :func:`convexrope.core.rope_pass.rope_pass`,
    and the same values; only the counters added to ``stats`` differ.

    The stack's array holds, at positions ``1 .. et``, the whole most-CW
    chain from vertex 0 (the *chain*, ``docs/algorithm.md``): the stack is
    ``1 .. sp``, the ghost that Fig. 9 case A would re-walk is
    ``sp + 1 .. et``.  Per position ``p`` it keeps the vertex ``hul[p]``,
    the winding ``ang[p]`` of the path segment ending there, ``conv[p]``
    (start of the convex run ending at ``p``, 0 until computed) and
    ``nb[p]`` (how many entries in ``2 .. p`` are concave in the sense of
    Fig. 9 case B: continuing along the boundary edge after them winds more
    than the boundary does).

    ``jump_min`` (at least 2): the shortest ghost worth a galloping search and
    the number of single pops before a binary one.

    Examples
    --------
    >>> import numpy as np
    >>> from convexrope.core.rope_pass import N_STATS, rope_pass
    >>> from convexrope.core.validate import prepare
    >>> p = prepare([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)], validate=False)
    >>> src, hull = rope_pass_fast(p.x, p.y, np.zeros(N_STATS, np.int64))
    >>> hull.tolist()
    [0, 1, 2, 4]
    >>> paper = rope_pass(p.x, p.y, np.zeros(N_STATS, np.int64))
    >>> np.array_equal(src, paper[0]) and np.array_equal(hull, paper[1])
    True
    """
    n = x.shape[0] - 1
    source = np.full(n + 1, -1, np.int64)
    head = np.full(n + 1, -1, np.int64)  # mostcw(j): head node of j's list
    vtx = np.empty(n + 2, np.int64)  # list node -> vertex
    nxt = np.empty(n + 2, np.int64)  # list node -> next node (next most-CW)
    cum = np.zeros(n + 1, np.int64)  # winding of cumangl(i), edge (i-1, i)
    for i in range(2, n + 1):
        cum[i] = _add_turn(cum[i - 1], x, y, i - 2, i - 1, i)
    # The stack is always a path of the tree of first pushes (below), so it
    # never holds more than the n + 2 vertices -1, 0 .. n: no growth.
    cap = n + 4
    hul = np.empty(cap, np.int64)
    ang = np.zeros(cap, np.int64)
    conv = np.zeros(cap, np.int64)  # 0: not computed yet
    nb = np.zeros(cap, np.int64)
    # A vertex displaced from the head of its list by a newer one: where
    # its chain ended then and when (the write clock), so that its chain
    # can be restored once the newer ones are unlinked again.
    saved_end = np.empty(n + 1, np.int64)
    saved_at = np.empty(n + 1, np.int64)
    # the write log (see _log_write)
    wt = np.empty(cap, np.int64)
    wp = np.empty(cap, np.int64)
    nlog = 0
    clock = 0
    turns = n - 1
    tests = 0
    pushes = 2
    patches = 0

    # Sec. V step 2: initialize.
    hul[0] = -1
    hul[1] = 0
    hul[2] = 1
    conv[1] = 1
    conv[2] = 1
    sp = 2
    et = 2
    source[1] = 0
    vtx[0] = 1
    nxt[0] = -1
    head[0] = 0
    nodes = 1

    for i in range(2, n + 1):
        ix = x[i]
        iy = y[i]
        # Test for disagreement (Bykat detection).  The top is i - 1, so this
        # is also Fig. 9 case B's test on the top entry: it completes nb[sp].
        turns += 1
        dis = _add_turn(ang[sp], x, y, hul[sp - 1], hul[sp], i) > cum[i]
        nb[sp] = nb[sp - 1] + (1 if dis else 0)
        if dis:
            sp -= 1
        # Test for right turn; reject stack_sp (a binary search inside a run).
        npop = 0
        while sp > 1:
            k = hul[sp - 1]
            j = hul[sp]
            turns += 1
            if _turn(x[k], y[k], x[j], y[j], ix, iy) >= 0:
                break
            npop += 1
            lo = sp
            if npop > jump_min:
                lo = _conv_at(x, y, hul, conv, sp) + 1  # >= 2: conv >= 1
            if sp - lo >= 2:
                tests += 1
                if _right(x, y, hul, lo, ix, iy):
                    sp = lo - 1
                else:
                    hi = sp
                    while hi - lo > 1:
                        mid = (lo + hi) >> 1
                        tests += 1
                        if _right(x, y, hul, mid, ix, iy):
                            hi = mid
                        else:
                            lo = mid
                    sp = hi - 1
            else:
                sp -= 1
        # Patch up the convex path (Fig. 9), then push i.  The most-CW
        # element of the top's list is the next entry of the chain.
        tried = -1
        while True:
            j = hul[sp]
            m = head[j]
            if m < 0:
                break
            v = vtx[m]
            if sp >= tried and et - sp >= jump_min:
                q, tq = _gallop(x, y, hul, conv, nb, sp, et, i)
                tests += tq
                # a failed search is retried only after as many single
                # steps as it cost, so it never costs more than twice the
                # walk it tried to skip
                tried = q + 1 if q > sp else sp + tq
                if q > sp:
                    sp = q
                    pushes += 1
                    patches += 1
                    continue
            patches += 1
            turns += 1
            jx = x[j]
            jy = y[j]
            vx = x[v]
            vy = y[v]
            tv = _turn(jx, jy, vx, vy, ix, iy)
            if tv < 0:
                break
            if tv > 0:
                tests += 1
                xs = _xs(vx, vy, jx, jy, x[i - 1], y[i - 1], ix, iy)
                rm = False
                if not xs:
                    wv = _add_turn(ang[sp], x, y, hul[sp - 1], j, v)
                    wv1 = _add_turn(wv, x, y, j, v, v + 1)
                    turns += 2
                    rm = wv1 > cum[v + 1]
                if xs or rm:
                    head[j] = nxt[m]
                    kill = i - 1
                    while kill >= v:
                        dead = source[kill]
                        source[kill] = -2 - v
                        if dead < -1:
                            kill = -dead - 2
                        kill -= 1
                    # The chain below j is now that of the next element
                    # of its list, as it was when v displaced it: rewrite
                    # the positions written since.
                    m = head[j]
                    if m < 0:
                        et = sp
                        continue
                    c = vtx[m]
                    et = saved_end[c]
                    top = min(et, _written_since(wt, wp, nlog, saved_at[c]))
                    u = c
                    for p in range(sp + 1, top + 1):
                        if p > sp + 1:
                            u = vtx[head[hul[p - 1]]]
                        w = _add_turn(ang[p - 1], x, y, hul[p - 2], hul[p - 1], u)
                        hul[p] = u
                        ang[p] = w
                        conv[p] = 0
                        bad = 0
                        if u < n and _add_turn(w, x, y, hul[p - 1], u, u + 1) > cum[u + 1]:
                            bad = 1
                        nb[p] = nb[p - 1] + bad
                    if top > sp:
                        turns += 2 * (top - sp)
                        pushes += top - sp
                        clock += 1
                        nlog = _log_write(wt, wp, nlog, clock, top)
                    continue
            # Case A: extend the path through v, the chain's next entry (and
            # through the rest of the straight stretch when i is on its ray:
            # every step there is case A with tv == 0, without tests).
            if tv == 0 and et - sp >= jump_min:
                q, tq = _straight(x, y, hul, conv, sp, et, i)
                tests += tq
                sp = q
            else:
                sp += 1
            pushes += 1
        # Push i at sp + 1 as the most-CW element of the top's list: the
        # chain now ends at i; the one it replaces is saved for a restore.
        j = hul[sp]
        if head[j] >= 0:
            v = vtx[head[j]]
            saved_end[v] = et
            saved_at[v] = clock
        source[i] = j
        vtx[nodes] = i
        nxt[nodes] = head[j]
        head[j] = nodes
        nodes += 1
        p = sp + 1
        turns += 1
        ang[p] = _add_turn(ang[sp], x, y, hul[sp - 1], j, i)
        hul[p] = i
        conv[p] = 0  # computed on first use
        sp = p
        et = p
        pushes += 1
        clock += 1
        nlog = _log_write(wt, wp, nlog, clock, p)

    source[0] = source[n]
    for k in range(n + 1):
        if source[k] < 0:
            source[k] = -1
    stats[STAT_TURNS] += turns
    stats[STAT_TESTS] += tests
    stats[STAT_PUSHES] += pushes
    stats[STAT_PATCHES] += patches
    return source, hul[1:sp].copy()
