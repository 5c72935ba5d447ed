"""Pending ghosts of the fast rope pass: their records and dirty marks.

:func:`convexrope.core.rope_fast.rope_pass_fast` keeps up to
:data:`PENDING` ghosts (stretches popped from the stack, still in its array
above the top) for a later re-walk.  A kept ghost is usable while the
positions it relies on hold its entries; this module keeps that true on
every write (:func:`pending_write`) and unlink (:func:`pending_unlink`),
with the first :data:`DIRTY` overwritten positions in the ghost's record
and more in a pool found in O(1) (``docs/algorithm.md``, "Pending ghosts").

Kernels take arrays and never validate.
"""

from __future__ import annotations

import numpy as np

from ..config import jit

#: how many replaced ghosts are kept for a later re-walk (at most 63: the
#: free mark-index slots are found with a 64-bit mask).  More is not better:
#: every write checks every kept ghost, and with 62 the pass took 1.1-1.4x
#: the time on coastline-like polygons and Fig. 10 combs (paired runs) for
#: flat step counts on filleted teeth of 100 vertices.
PENDING = 16
#: dirty positions kept in a pending ghost's own record (found by a scan);
#: more go to the mark pool (found in O(1)), and a ghost with more than
#: this many is dropped once over half of it is dirty
DIRTY = 8
# columns of the pending-ghost records: kept (1) or dropped (0), base, top,
# whether the entry at base + 1 was overwritten and that entry (vertex,
# winding, run start, case-B count), how many dirty positions are recorded
# in the row and in the pool, the record's slot in the mark index and its
# unique id; then DIRTY (position, vertex) pairs
_OK, _PB, _PT, _PLOST, _PLV, _PLA, _PLC, _PLN, _PDN, _PDP, _PSLOT, _PUID = range(12)
_PM0 = 12
_COLS = _PM0 + 2 * DIRTY
# columns of the mark pool: position, the ghost's vertex there, record id,
# whether the mark is still open
_MP, _MV, _MID, _MOPEN = range(4)


@jit
def pending_write(pg, npd, p, u, hul, ang, conv, nb, mk, pool, npool):
    """Vertex ``u`` is about to be written at stack position ``p``: keep
    every pending ghost's record true (module docstring of ``rope_fast``).

    A pending ghost stays usable while the positions below its base keep
    their entries, its own entries above ``pb + 1`` are in place and the
    entry at ``pb + 1`` is kept in its record.  An overwritten position
    makes it *dirty* (unusable) until its vertex is written back there (the
    entry is then the same: it depends on the entries below only).  The
    first ``DIRTY`` marks are kept in the record itself (a scan); more go to
    a pool, found in O(1) from ``mk[slot, p]`` (an index into the pool,
    believed only if the pool entry names the same position and record:
    ``mk`` is never initialised), so a long ghost may wait for any number of
    positions; a ghost with ``DIRTY`` marks or more is dropped once over half
    of it is dirty.  Every write costs O(PENDING DIRTY) (amortised: a full
    pool is compacted in place, :func:`compact_marks`; the pool is never
    reallocated, which keeps numba's code for the pass's loop as fast as
    without it).  Returns the pool's new length."""
    same = u == hul[p]  # then no mark opens or closes (an open mark's
    # vertex is not the one in place)
    for d in range(npd):
        if pg[d, _OK] == 0 or p > pg[d, _PT]:
            continue  # marks are only made at positions up to the ghost's top
        if p == pg[d, _PB] + 1:
            if pg[d, _PLOST] == 0:
                pg[d, _PLOST] = 1
                pg[d, _PLV] = hul[p]
                pg[d, _PLA] = ang[p]
                pg[d, _PLC] = conv[p]
                pg[d, _PLN] = nb[p]
            continue
        if same:
            continue
        di = pg[d, _PDN]
        dp = pg[d, _PDP]
        # an open mark at p in the record?
        k = 0
        while k < di and pg[d, _PM0 + 2 * k] != p:
            k += 1
        if k < di:
            if u == pg[d, _PM0 + 2 * k + 1]:  # written back: drop the mark
                last = _PM0 + 2 * (di - 1)
                pg[d, _PM0 + 2 * k] = pg[d, last]
                pg[d, _PM0 + 2 * k + 1] = pg[d, last + 1]
                pg[d, _PDN] = di - 1
            continue
        # in the pool?
        sl = pg[d, _PSLOT]
        uid = pg[d, _PUID]
        mine = False
        m = -1
        if dp > 0:
            m = mk[sl, p]
            mine = 0 <= m < npool and pool[m, _MP] == p and pool[m, _MID] == uid
            if mine and pool[m, _MOPEN] != 0:
                if u == pool[m, _MV]:  # written back: close the mark
                    pool[m, _MOPEN] = 0
                    pg[d, _PDP] = dp - 1
                continue
        # a new dirty position
        if di + dp >= DIRTY and 2 * (di + dp + 1) > pg[d, _PT] - pg[d, _PB]:
            pg[d, _OK] = 0  # dirty over half its length: not worth waiting for
            continue
        if di < DIRTY:
            pg[d, _PM0 + 2 * di] = p
            pg[d, _PM0 + 2 * di + 1] = hul[p]
            pg[d, _PDN] = di + 1
            continue
        if not mine:
            if npool == pool.shape[0]:
                npool = compact_marks(pg, npd, mk, pool, npool)
                if 2 * npool > pool.shape[0]:
                    # still more than half full: drop this ghost, its
                    # chain is then walked one step at a time
                    pg[d, _OK] = 0
                    continue
            m = npool
            npool += 1
            mk[sl, p] = m
            pool[m, _MP] = p
            pool[m, _MID] = uid
        # a closed mark of this ghost at p is opened again in place, so
        # a ghost has at most one pool entry per position
        pool[m, _MV] = hul[p]
        pool[m, _MOPEN] = 1
        pg[d, _PDP] = dp + 1
    return npool


@jit
def compact_marks(pg, npd, mk, pool, npool):
    """Keep only the open marks of kept ghosts (the others can never be read
    again: their record was dropped, or they were closed), moved to the
    front of the pool in place, and point ``mk`` at their new places.
    Returns how many were kept.  The caller drops a ghost instead of marking
    it while the pool stays more than half full, so each compaction frees at
    least half the pool and its cost is amortised over the marks made
    since the last one."""
    k = 0
    for m in range(npool):
        if pool[m, _MOPEN] != 0:
            d = _kept(pg, npd, pool[m, _MID])
            if d:
                for c in range(4):
                    pool[k, c] = pool[m, c]
                mk[pg[d - 1, _PSLOT], pool[k, _MP]] = k
                k += 1
    return k


@jit
def _kept(pg, npd, uid):
    """1 + the row of the kept ghost with id ``uid``, or 0."""
    for d in range(npd):
        if pg[d, _OK] != 0 and pg[d, _PUID] == uid:
            return d + 1
    return 0


@jit
def grow_marks(mk, cap):
    """The mark index widened to ``cap`` positions (its entries need no
    initialisation, see :func:`pending_write`)."""
    out = np.empty((mk.shape[0], cap), np.int32)
    for r in range(mk.shape[0]):
        for c in range(mk.shape[1]):
            out[r, c] = mk[r, c]
    return out


@jit
def free_slot(pg, npd):
    """A mark-index slot no kept record uses."""
    used = 0
    for d in range(npd):
        if pg[d, _OK] != 0:
            used |= 1 << pg[d, _PSLOT]
    sl = 0
    while used & (1 << sl):
        sl += 1
    return sl


@jit
def pending_unlink(pg, npd, sp, v, hul):
    """``v`` is unlinked from the list of the top ``hul[sp]``."""
    for d in range(npd):
        if pg[d, _OK] != 0 and pg[d, _PB] <= sp < pg[d, _PT]:
            if sp == pg[d, _PB] and pg[d, _PLOST] != 0:
                nxt = pg[d, _PLV]
            else:
                nxt = hul[sp + 1]
            if v == nxt:
                pg[d, _OK] = 0
