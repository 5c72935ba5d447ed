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
  chain again, so no ghost is ever lost.  All restores of a pass rewrite
  at most 2n positions (``docs/algorithm.md``, "Restores cost O(n)").

Whatever cannot be certified is walked one step at a time as the paper
does, so the result is the paper pass's result on every polygon; only the
counters differ (``stats``: a jump counts as one push and one patch
iteration, its predicate evaluations count as tests; a position rewritten
when a chain is restored counts as a push and two turns).

The searches on convex runs are in :mod:`convexrope.core._runs`.

Section, step and figure numbers refer to Peshkin and Sanderson 1986.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from ._runs import _conv_at, _first_right, _gallop, _right, _straight
from .rope_pass import (
    STAT_PATCHES,
    STAT_PUSHES,
    STAT_RESTORED,
    STAT_TESTS,
    STAT_TURNS,
    _add_turn,
    _turn,
)
from .rope_pass import _line_meets_segment as _xs

#: shortest ghost worth a galloping search and shortest run worth a binary
#: pop (the tests also run with 2, so that every search path is exercised)
JUMP_MIN = 6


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
    restored = 0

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
                    f, tf = _first_right(x, y, hul, lo, sp, ix, iy)
                    tests += tf
                    sp = f - 1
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
                # Fig. 9 cases C and B and the cut of the record of sources,
                # exactly as in rope_pass and repeated inline: as helpers
                # shared by both passes they made the paper's pass 1.3-1.5x
                # slower on combs (paired runs; see rope_pass's note on
                # helpers that take arrays)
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
                        restored += top - sp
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
    stats[STAT_RESTORED] += restored
    return source, hul[1:sp].copy()
