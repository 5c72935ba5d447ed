"""Exact simplicity test for a closed polygon ring (Shamos–Hoey sweep line).

A ring of ``n >= 3`` vertices ``p_0 .. p_{n-1}`` has the edges
``e_k = [p_k, p_{(k+1) % n}]``.  It is *simple* when no two edges meet,
except consecutive edges ``e_k, e_{k+1}``, and those only at their shared
vertex.  :func:`find_intersection` decides this exactly in ``O(n log n)``
time in the worst case and, when the ring is not simple, names two edges that meet
illegally.  :func:`convexrope.core.star.star_certificate` proves a
star-shaped ring simple in ``O(n)`` first (the shell skips the sweep then).

Exactness
---------
Every geometric decision is the exact sign of an orientation
(:func:`convexrope._predicates.orient`, or :func:`~convexrope._predicates.
diffprod_sign` on the same coordinates); the only other decisions compare raw
coordinates (``x[i] < x[j]``, ``x[i] == x[j]``), which is exact too.  No
intersection point is ever computed, and there is no epsilon.

Algorithm
---------
1. A degenerate edge (``p_k == p_{k+1}``) is reported as ``(k, k+1)``.
2. The vertices are sorted lexicographically by ``(x, y)``.  Two equal
   neighbours ``u, w`` in that order are non-consecutive vertices at the same
   point, so the edges ``u`` and ``w`` meet there; that pair is reported.  From
   here on all vertices are distinct points: the lexicographic *rank* of a
   vertex is a strict total order of points, which along any line is the
   order along the line.
3. The vertices are swept in rank order.  This is a vertical sweep line tilted
   by an infinitesimal counter-clockwise angle, so vertical edges need no
   special case.  The *start* of an edge is its endpoint of lower rank, its
   *stop* the other one.  The *status* holds the edges that the sweep line
   currently cuts, ordered from below to above, in a treap (array-backed, with
   fixed pseudo-random priorities and an in-order linked list) that turns
   into a scapegoat tree if its work passes ``4 n log2 n + 16 n`` (see
   ``_ALPHA_NUM``), so the sweep is ``O(n log n)`` in the worst case.  At
   vertex
   ``v`` the edges ``e_in = (v-1, v)`` and ``e_out = (v, v+1)`` each start or
   stop:

   * one stops, one starts (a *pass-through* vertex): the starting edge takes
     the status slot of the stopping one, in ``O(1)``;
   * both stop: both are deleted (by handle; no comparison needed);
   * both start: the first is placed by a binary search whose comparator is
     ``orient(start[e], stop[e], v)`` for status edges ``e``; a zero there means
     that ``v`` touches ``e`` and is reported.  The second goes right beside
     the first, above or below as ``orient(v, stop[e_in], stop[e_out])`` says;
     a zero means that the two fold back onto each other and is reported.

   Every pair of edges that becomes adjacent in the status is tested exactly
   for an illegal meeting (:func:`_meet_illegally`); the first one found is
   returned.

Correctness (sketch)
--------------------
Let ``p`` be the lexicographically smallest point where two edges meet
illegally.  By induction over the events before ``p``: no status edge passes
through an event vertex ``v < p`` (that would be an illegal meeting at ``v``),
so every placement above is the geometric one, the status order is the order
along the sweep line, and every adjacent pair of the status has been tested.
Now the events at ``p``:

* ``p`` is no vertex: the edges through ``p`` form a contiguous block of the
  status just before ``p`` (nothing else gets arbitrarily close to ``p``).  Two
  of them are adjacent, and meet illegally at ``p``: already reported.
* ``p`` is the vertex ``v``: the status edges that pass through ``v`` or stop
  at ``v`` again form a contiguous block just before ``v``.  Any two of them
  meet illegally, except ``e_in, e_out`` when they do not fold back; so if
  the block has two or more edges, an adjacent pair of it is illegal and was
  already reported, unless the block is exactly ``{e_in, e_out}`` and they
  are legal, in which case ``v`` is no illegal point.  Otherwise the block
  is empty or one edge.  If it is one stopping edge, the meeting at ``v``
  would need another edge through ``v``: impossible.  If it is one edge ``g``
  through ``v`` and both edges start at ``v``, the binary search for the first
  one meets ``g`` (a search in a consistently ordered tree meets the element
  that compares equal to the key, if any) and reports the touch.  If the block
  is empty, both edges start at ``v`` and the only possible illegal meeting is
  their fold-back, which is reported.

So the first illegal meeting is found no later than at the events of ``p``,
before any decision on an inconsistent status could be taken.  Whatever the
comparator answered, the treap operations are purely structural and always
terminate.

Everything here is plain ``@jit`` code (:func:`convexrope.config.jit`) over
NumPy arrays (no closures, no ``fastmath``), and it runs unchanged as Python
with ``NUMBA_DISABLE_JIT=1``.

Why one file: the sweep and its treap share one node layout and one
comparator (the exact "which edge is above" order at the sweep position),
and the treap's operations are only correct under the sweep's invariants
(no two stored edges cross, so the order is consistent).  Apart, each half
would be unreadable without the other; the docstring above is a fifth of the
file.
"""

from __future__ import annotations

import numpy as np

from ..config import jit
from .predicates import diffprod_sign, orient_xy

# Treap priorities come from a linear congruential generator modulo 2**31
# (glibc's constants).  All its products stay below 2**62, so the arithmetic is
# identical in numba's int64 and in Python's unbounded ints, and the period
# 2**31 makes all priorities distinct.
_LCG_MUL = 1103515245
_LCG_ADD = 12345
_LCG_MASK = 2**31 - 1
_LCG_SEED = 20240607

# One row of the status table per *slot*, 64 bytes, so that one step of the
# binary search touches a single cache line.  A slot holds one status edge at
# a time: ``edge`` is its index, ``sx, sy`` and ``tx, ty`` the coordinates of
# its start and stop vertex; ``lo`` / ``hi`` the child subtrees below / above,
# ``par`` the parent, ``prev`` / ``next`` the slots just below / above (-1 for
# none); ``prio`` the heap priority (a parent's is larger than its
# children's).  At a pass-through vertex the starting edge takes over the
# stopping edge's slot in place (only that row is written), and a slot freed
# by a deletion is reused, so the rows touched are as many as the status
# ever holds at once, not n.
_NODE = np.dtype(
    [
        ("sx", np.float64),
        ("sy", np.float64),
        ("tx", np.float64),
        ("ty", np.float64),
        ("lo", np.int32),
        ("hi", np.int32),
        ("par", np.int32),
        ("prio", np.int32),
        ("prev", np.int32),
        ("next", np.int32),
        ("edge", np.int32),
        ("pad", np.int32),
    ],
    align=True,
)

# Links are int32.
_MAX_N = 2**31 - 1

# The status starts as a treap and turns into a scapegoat tree (Galperin and
# Rivest 1993) if the treap's work (search steps and rotations) passes
# 4 n log2 n + 16 n, about three times what random priorities give: the
# whole tree is rebuilt balanced then, and from there a node inserted deeper
# than log base 3/2 of the size has the subtree of its lowest ancestor with
# more than 2/3 of its subtree on one side rebuilt balanced (and the whole
# tree is rebuilt when the size falls below half its peak).  So the sweep is
# O(n log n) in the worst case, whatever the input knows of the priorities,
# at the treap's speed on every input measured (the scapegoat tree alone is
# 20-60 % slower on random stars, whose status edges arrive in runs).
_ALPHA_NUM = 2
_ALPHA_DEN = 3

# Fields of the ``root`` array that the status helpers update in place.
_ROOT = 0  # the root slot (-1: empty)
_SIZE = 1  # edges in the status
_PEAK = 2  # largest size since the last rebuild of the whole tree
_WORK = 3  # treap search steps and rotations so far
_MODE = 4  # 0 treap, 1 scapegoat tree
_BUDGET = 5  # treap work after which the mode turns to 1


# ---------------------------------------------------------------------------
# Ordering of the vertices
# ---------------------------------------------------------------------------


@jit
def _lex_order(x, y):
    """Indices that sort the points lexicographically by ``(x, y)``.

    Parameters
    ----------
    x, y : ndarray of float64
        Vertex coordinates.

    Returns
    -------
    ndarray of int64
        Permutation ``order`` with ``(x, y)[order]`` lexicographically
        non-decreasing.

    Notes
    -----
    A merge sort by ``x``, then every run of equal ``x`` is sorted by ``y``.
    Only exact comparisons of raw coordinates are involved, and the time is
    ``O(n log n)`` whatever the ties.
    """
    n = x.shape[0]
    order = np.argsort(x, kind="mergesort").astype(np.int64)
    i = 0
    while i < n:
        j = i + 1
        xi = x[order[i]]
        while j < n and x[order[j]] == xi:
            j += 1
        if j - i > 1:
            run = order[i:j].copy()
            sub = np.argsort(y[run], kind="mergesort")
            for k in range(j - i):
                order[i + k] = run[sub[k]]
        i = j
    return order


def lex_order(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The order :func:`_lex_order` computes (by ``(x, y)``, ties by index),
    in numpy, for the shell.

    ``np.argsort`` on one float64 key is vectorised (about 30 ms at 10^6,
    against about 250 ms for ``np.lexsort((y, x))``); its order among equal
    ``x`` is arbitrary, so every run of equal ``x`` is then sorted again by
    ``(y, index)``.  Only exact comparisons of raw coordinates, and the
    result is the unique order by ``(x, y, index)``: exactly the stable
    lexicographic order.
    """
    order = np.argsort(x)
    xs = x[order]
    tie = xs[1:] == xs[:-1]
    if not tie.any():
        return order
    k = np.flatnonzero(tie)
    inrun = np.zeros(x.shape[0], dtype=bool)
    inrun[k] = True
    inrun[k + 1] = True
    pos = np.flatnonzero(inrun)
    # run number of every position: the breaks (x changes) before it
    run = np.concatenate(([0], np.cumsum(~tie)))[pos]
    sub = order[pos]
    order[pos] = sub[np.lexsort((sub, y[sub], run))]
    return order


# ---------------------------------------------------------------------------
# Exact pair test
# ---------------------------------------------------------------------------


@jit
def _lex_less(ax, ay, bx, by):
    """Whether point a comes before point b lexicographically by (x, y)."""
    return ax < bx or (ax == bx and ay < by)


@jit
def _meet_illegally(tree, n, p, q):
    """Whether the edges in status slots ``p`` and ``q`` meet although a
    simple ring forbids it.

    Parameters
    ----------
    tree : ndarray of ``_NODE``
        Status table; each slot holds its edge's index and the coordinates
        of its start (lexicographically smaller) and stop vertex.
    n : int
        Number of vertices.
    p, q : int
        Slots.  All vertices must be distinct points, so that along any line
        the lexicographic order is the order on the line.

    Returns
    -------
    bool
        For consecutive edges: whether they overlap in more than their shared
        vertex (collinear and folding back).  For all other pairs: whether the
        closed segments meet at all (crossing, touching or overlapping).

    Notes
    -----
    Only the slots' rows are read, which the caller has just touched (the
    coordinates are where the search reads them); the orientation tests do
    not depend on which end of an edge comes first, and positions along a
    common line are compared lexicographically.
    """
    P = tree[p]
    Q = tree[q]
    e = P["edge"]
    f = Q["edge"]
    if e == f:
        return False
    ax = P["sx"]
    ay = P["sy"]
    bx = P["tx"]
    by = P["ty"]
    cx = Q["sx"]
    cy = Q["sy"]
    dx = Q["tx"]
    dy = Q["ty"]
    e1 = e + 1 if e + 1 < n else 0
    f1 = f + 1 if f + 1 < n else 0
    if e1 == f or f1 == e:
        # Consecutive edges: shared vertex s (the one point they have in
        # common, as all vertices are distinct), far ends u and w.
        if (ax == cx and ay == cy) or (ax == dx and ay == dy):
            sx, sy, ux, uy = ax, ay, bx, by
        else:
            sx, sy, ux, uy = bx, by, ax, ay
        if cx == sx and cy == sy:
            wx, wy = dx, dy
        else:
            wx, wy = cx, cy
        if orient_xy(ux, uy, sx, sy, wx, wy) != 0:
            return False
        # Collinear: they overlap iff u and w lie on the same side of s.
        return _lex_less(sx, sy, ux, uy) == _lex_less(sx, sy, wx, wy)
    # General pair of closed segments [a, b] and [c, d].
    o1 = orient_xy(ax, ay, bx, by, cx, cy)
    o2 = orient_xy(ax, ay, bx, by, dx, dy)
    if o1 == o2 and o1 != 0:
        return False  # c and d strictly on the same side of line ab
    o3 = orient_xy(cx, cy, dx, dy, ax, ay)
    o4 = orient_xy(cx, cy, dx, dy, bx, by)
    if o3 == o4 and o3 != 0:
        return False  # a and b strictly on the same side of line cd
    if o1 != 0 or o2 != 0 or o3 != 0 or o4 != 0:
        # The lines are distinct, hence (as neither segment lies strictly on
        # one side of the other's line) not parallel, and each segment reaches
        # the other's line: both contain the common point of the lines.
        return True
    # All four points collinear, each segment from its start to its stop in
    # lexicographic order: they meet iff neither ends before the other starts.
    return not (_lex_less(bx, by, cx, cy) or _lex_less(dx, dy, ax, ay))


# ---------------------------------------------------------------------------
# Sweep status: a treap in a preallocated table (see ``_NODE``)
# ---------------------------------------------------------------------------
#
# ``root`` is a small array so that the helpers can update it in place (the
# fields ``_ROOT`` .. ``_BUDGET`` above); ``flat`` is scratch for rebuilds.


@jit
def _subtree_size(node, tree, flat):
    """Number of slots in the subtree of ``node`` (``flat`` as the stack)."""
    if node == -1:
        return 0
    flat[0] = node
    top = 1
    count = 0
    while top > 0:
        top -= 1
        u = flat[top]
        count += 1
        lo = tree[u]["lo"]
        hi = tree[u]["hi"]
        if lo != -1:
            flat[top] = lo
            top += 1
        if hi != -1:
            flat[top] = hi
            top += 1
    return count


@jit
def _rebuild(node, size, tree, root, flat):
    """Rebuild the subtree of ``node`` (``size`` slots) perfectly balanced.

    Its slots in order are the ``size`` steps of the in-order list from its
    lowest slot; the new shape is built from ranges of them (a stack of at
    most 2 log2(size) + 2 ranges)."""
    up = tree[node]["par"]
    left_side = up != -1 and tree[up]["lo"] == node
    u = node
    while tree[u]["lo"] != -1:
        u = tree[u]["lo"]
    for k in range(size):
        flat[k] = u
        u = tree[u]["next"]
    ranges = np.empty((2 * 64 + 4, 4), np.int64)
    ranges[0, 0] = 0
    ranges[0, 1] = size - 1
    ranges[0, 2] = up
    ranges[0, 3] = 1 if left_side else 0
    top = 1
    first = True
    while top > 0:
        top -= 1
        lo = ranges[top, 0]
        hi = ranges[top, 1]
        p = ranges[top, 2]
        side = ranges[top, 3]
        if lo > hi:
            continue
        mid = (lo + hi) // 2
        w = flat[mid]
        tree[w]["par"] = p
        tree[w]["lo"] = -1
        tree[w]["hi"] = -1
        if first:
            first = False
            if up == -1:
                root[_ROOT] = w
            elif left_side:
                tree[up]["lo"] = w
            else:
                tree[up]["hi"] = w
        elif side == 1:
            tree[p]["lo"] = w
        else:
            tree[p]["hi"] = w
        ranges[top, 0] = lo
        ranges[top, 1] = mid - 1
        ranges[top, 2] = w
        ranges[top, 3] = 1
        ranges[top + 1, 0] = mid + 1
        ranges[top + 1, 1] = hi
        ranges[top + 1, 2] = w
        ranges[top + 1, 3] = 0
        top += 2


@jit
def _balance(f, depth, tree, root, flat):
    """The scapegoat mode's rebalancing after inserting slot ``f`` at
    ``depth`` edges below the root (-1: not known yet): if that is deeper
    than log base 3/2 of the size, rebuild the subtree of the lowest
    ancestor of ``f`` that holds more than 2/3 of its own subtree on one
    side (one exists: a path whose every step keeps at least a third of the
    size off it is shorter)."""
    if depth < 0:
        depth = 0
        u = f
        while tree[u]["par"] != -1:
            u = tree[u]["par"]
            depth += 1
    if depth <= np.log(root[_SIZE]) / np.log(_ALPHA_DEN / _ALPHA_NUM):
        return
    child = f
    size_c = 1
    p = tree[f]["par"]
    while p != -1:
        other = tree[p]["hi"] if tree[p]["lo"] == child else tree[p]["lo"]
        size_p = size_c + 1 + _subtree_size(other, tree, flat)
        if _ALPHA_DEN * size_c > _ALPHA_NUM * size_p:
            _rebuild(p, size_p, tree, root, flat)
            return
        child = p
        size_c = size_p
        p = tree[p]["par"]


@jit
def _transplant(u, w, tree, root):
    """Put the subtree of slot ``w`` (or nothing, -1) where that of ``u`` was."""
    p = tree[u]["par"]
    if p == -1:
        root[_ROOT] = w
    elif tree[p]["lo"] == u:
        tree[p]["lo"] = w
    else:
        tree[p]["hi"] = w
    if w != -1:
        tree[w]["par"] = p


@jit
def _delete_balanced(e, tree, root, flat):
    """:func:`_delete` in the scapegoat mode: the next slot up takes the
    place of a slot with two children; the whole tree is rebuilt when the
    size falls below half its peak.

    Returns
    -------
    below, above : int
        The slots of the former neighbours of ``e``, now adjacent (``-1`` for
        none).
    """
    below = tree[e]["prev"]
    above = tree[e]["next"]
    if below != -1:
        tree[below]["next"] = above
    if above != -1:
        tree[above]["prev"] = below
    lo = tree[e]["lo"]
    hi = tree[e]["hi"]
    if lo == -1:
        _transplant(e, hi, tree, root)
    elif hi == -1:
        _transplant(e, lo, tree, root)
    else:
        # the next slot up takes e's place in the shape
        w = above
        if tree[w]["par"] != e:
            _transplant(w, tree[w]["hi"], tree, root)
            tree[w]["hi"] = hi
            tree[hi]["par"] = w
        _transplant(e, w, tree, root)
        tree[w]["lo"] = lo
        tree[lo]["par"] = w
    tree[e]["par"] = -1
    tree[e]["lo"] = -1
    tree[e]["hi"] = -1
    root[_SIZE] -= 1
    if root[_SIZE] > 0 and 2 * root[_SIZE] < root[_PEAK]:
        _rebuild(root[_ROOT], root[_SIZE], tree, root, flat)
        root[_PEAK] = root[_SIZE]
    elif root[_SIZE] == 0:
        root[_PEAK] = 0
    return below, above


@jit
def _rotate_up(node, tree, root):
    """Rotate ``node`` above its parent, keeping the in-order sequence."""
    root[_WORK] += 1
    p = tree[node]["par"]
    g = tree[p]["par"]
    if tree[p]["lo"] == node:
        # Right rotation: node's upper subtree becomes p's lower subtree.
        t = tree[node]["hi"]
        tree[p]["lo"] = t
        if t != -1:
            tree[t]["par"] = p
        tree[node]["hi"] = p
    else:
        # Left rotation: node's lower subtree becomes p's upper subtree.
        t = tree[node]["lo"]
        tree[p]["hi"] = t
        if t != -1:
            tree[t]["par"] = p
        tree[node]["lo"] = p
    tree[p]["par"] = node
    tree[node]["par"] = g
    if g == -1:
        root[_ROOT] = node
    elif tree[g]["lo"] == p:
        tree[g]["lo"] = node
    else:
        tree[g]["hi"] = node


@jit
def _link_and_lift(f, below, above, depth, tree, root, flat):
    """Finish inserting the new leaf slot ``f`` between slots ``below`` and
    ``above``.

    Threads ``f`` into the in-order list, then (treap) rotates it up until
    the heap order of the priorities holds again, or (scapegoat tree)
    rebalances (:func:`_balance`; ``depth`` edges below the root, -1: not
    known).
    """
    tree[f]["prev"] = below
    tree[f]["next"] = above
    if below != -1:
        tree[below]["next"] = f
    if above != -1:
        tree[above]["prev"] = f
    root[_SIZE] += 1
    if root[_SIZE] > root[_PEAK]:
        root[_PEAK] = root[_SIZE]
    if root[_MODE] == 1:
        _balance(f, depth, tree, root, flat)
        return
    prio = tree[f]["prio"]
    while True:
        p = tree[f]["par"]
        if p == -1 or tree[p]["prio"] >= prio:
            break
        _rotate_up(f, tree, root)


@jit
def _insert(f, tree, root, flat):
    """Insert the edge in slot ``f`` into the status by a binary search.

    Used for the first of two edges starting at a vertex ``c``; then no status
    edge starts or stops at ``c``, so every status edge ``e`` is alive across
    ``c`` (``start[e] < c < stop[e]`` in rank order).  ``f`` is above ``e`` iff
    ``c`` lies left of the directed line ``start[e] -> stop[e]``, which points
    rightwards in the tilted sweep frame.  If ``c`` lies on that line, it lies
    on ``e``: a touch, which is an illegal meeting.

    Parameters
    ----------
    f : int
        Slot of the edge to insert (its row holds the edge and its ends).
    tree : ndarray of ``_NODE``
        Status table.
    root : ndarray of int64
        The status's root slot, size, mode and work (fields ``_ROOT`` ..).
    flat : ndarray of int32
        Scratch for rebuilds.

    Returns
    -------
    hit : int
        The slot of a status edge through ``c`` (then nothing was inserted),
        else ``-1``.
    below, above : int
        The slots of the new neighbours of ``f`` in the status (``-1`` for
        none).
    """
    cx = tree[f]["sx"]
    cy = tree[f]["sy"]
    node = root[_ROOT]
    parent = -1
    below = -1
    above = -1
    go_up = False
    depth = 0
    # The in-order neighbours of the new leaf are the last nodes where the
    # search turned upwards (below) and downwards (above).
    while node != -1:
        depth += 1
        rec = tree[node]
        ax = rec["sx"]
        ay = rec["sy"]
        # Sign of orient(start[node], stop[node], c).
        s = diffprod_sign(rec["tx"], ax, cy, ay, rec["ty"], ay, cx, ax)
        if s == 0:
            return node, -1, -1
        parent = node
        if s > 0:
            below = node
            node = rec["hi"]
            go_up = True
        else:
            above = node
            node = rec["lo"]
            go_up = False
    tree[f]["par"] = parent
    tree[f]["lo"] = -1
    tree[f]["hi"] = -1
    if parent == -1:
        root[_ROOT] = f
    elif go_up:
        tree[parent]["hi"] = f
    else:
        tree[parent]["lo"] = f
    root[_WORK] += depth
    _link_and_lift(f, below, above, depth, tree, root, flat)
    return -1, below, above


@jit
def _insert_beside(anchor, f, up, tree, root, flat):
    """Insert slot ``f`` as the in-order neighbour of slot ``anchor`` (no
    comparisons).

    Used for the second of two edges starting at the same vertex: no other
    status edge passes through that vertex then, so the two are adjacent.

    Parameters
    ----------
    anchor : int
        Slot of an edge already in the status.
    f : int
        Slot of the edge to insert.
    up : bool
        Insert just above ``anchor`` (else just below).
    tree, root, flat : ndarray
        Status table, root fields and scratch (as :func:`_insert`).

    Returns
    -------
    below, above : int
        The slots of the new neighbours of ``f`` (``-1`` for none).
    """
    if up:
        below = anchor
        above = tree[anchor]["next"]
        # Leftmost leaf slot of anchor's upper subtree.
        node = tree[anchor]["hi"]
        if node == -1:
            parent = anchor
            left_slot = False
        else:
            while tree[node]["lo"] != -1:
                node = tree[node]["lo"]
            parent = node
            left_slot = True
    else:
        above = anchor
        below = tree[anchor]["prev"]
        # Rightmost leaf slot of anchor's lower subtree.
        node = tree[anchor]["lo"]
        if node == -1:
            parent = anchor
            left_slot = True
        else:
            while tree[node]["hi"] != -1:
                node = tree[node]["hi"]
            parent = node
            left_slot = False
    if left_slot:
        tree[parent]["lo"] = f
    else:
        tree[parent]["hi"] = f
    tree[f]["par"] = parent
    tree[f]["lo"] = -1
    tree[f]["hi"] = -1
    _link_and_lift(f, below, above, -1, tree, root, flat)
    return below, above


@jit
def _delete(e, tree, root, flat):
    """Remove the edge in slot ``e`` from the status (by handle, no
    comparisons).

    Returns
    -------
    below, above : int
        The slots of the former neighbours of ``e``, now adjacent (``-1`` for
        none).
    """
    if root[_MODE] == 1:
        return _delete_balanced(e, tree, root, flat)
    below = tree[e]["prev"]
    above = tree[e]["next"]
    if below != -1:
        tree[below]["next"] = above
    if above != -1:
        tree[above]["prev"] = below
    root[_SIZE] -= 1
    # Rotate e down to a leaf, always lifting the child of larger priority.
    while True:
        lo = tree[e]["lo"]
        hi = tree[e]["hi"]
        if lo == -1 and hi == -1:
            break
        if lo == -1:
            c = hi
        elif hi == -1:
            c = lo
        elif tree[lo]["prio"] > tree[hi]["prio"]:
            c = lo
        else:
            c = hi
        _rotate_up(c, tree, root)
    p = tree[e]["par"]
    if p == -1:
        root[_ROOT] = -1
    elif tree[p]["lo"] == e:
        tree[p]["lo"] = -1
    else:
        tree[p]["hi"] = -1
    tree[e]["par"] = -1
    return below, above


@jit
def _take_slot(free, nfree, used):
    """A slot for a new status edge: the last one freed, else a row not used
    yet.  Returns ``(slot, nfree, used)``."""
    if nfree > 0:
        return free[nfree - 1], nfree - 1, used
    return used, nfree, used + 1


@jit
def _fresh(slot, prio, tree):
    """Make ``slot`` an unlinked node of priority ``prio``."""
    rec = tree[slot]
    rec["prio"] = prio
    rec["par"] = -1
    rec["lo"] = -1
    rec["hi"] = -1
    rec["prev"] = -1
    rec["next"] = -1


@jit
def _put(slot, e, ax, ay, bx, by, tree):
    """Write edge ``e``, from ``a`` to ``b`` (start and stop), into ``slot``.

    Used on a new slot before it is inserted, and at a vertex where the
    slot's edge stops and ``e`` starts: once the sweep reaches that vertex
    without a detection, no other status edge passes through it (see the
    module docstring), so ``e`` belongs exactly where the stopping edge was,
    with its links and priority.
    """
    rec = tree[slot]
    rec["edge"] = e
    rec["sx"] = ax
    rec["sy"] = ay
    rec["tx"] = bx
    rec["ty"] = by


# ---------------------------------------------------------------------------
# Public entry point
# ---------------------------------------------------------------------------


@jit
def _pair(e, f):
    """The pair ``(e, f)`` as ``(min, max)``."""
    if e < f:
        return e, f
    return f, e


@jit(nogil=True)
def find_intersection(x, y):
    """Find two edges of a closed ring that meet illegally.

    Parameters
    ----------
    x, y : ndarray of float64, shape (n,)
        C-contiguous vertex coordinates, ``n >= 3``.  The ring is open: edge
        ``k`` joins vertex ``k`` and vertex ``(k + 1) % n``; the first vertex
        is not repeated at the end.

    Returns
    -------
    a, b : int
        ``(-1, -1)`` if the ring is simple.  Otherwise two edge indices
        ``a < b`` of edges that meet although they must not: non-consecutive
        edges that cross, touch or overlap, or consecutive edges that overlap
        beyond their shared vertex (a spike folding back).  A degenerate edge
        ``k`` (``p_k == p_{k+1}``) is reported as ``(k, (k + 1) % n)``
        (sorted); these are checked first.

    Raises
    ------
    ValueError
        If ``n < 3``, ``n >= 2**31``, or ``x`` and ``y`` differ in length.

    Notes
    -----
    Shamos–Hoey sweep in ``O(n log n)`` time in the worst case (the status
    is a treap with fixed pseudo-random priorities that turns into a
    scapegoat tree if it works too hard) and ``O(n)`` memory; all decisions
    are exact.  See the module docstring for the algorithm and why it is
    correct.  The pair returned is the first illegal pair met by the sweep,
    which need not be the first in any other sense.
    """
    if x.shape[0] < 3:
        raise ValueError("find_intersection needs at least 3 vertices")
    if y.shape[0] != x.shape[0]:
        raise ValueError("x and y must have the same length")
    return find_intersection_ordered(x, y, _lex_order(x, y))


@jit(nogil=True)
def find_intersection_ordered(x, y, order, budget=-1):
    """:func:`find_intersection`, given the lexicographic order of the
    vertices (:func:`lex_order`, which is :func:`_lex_order`'s stable
    order).  The shell computes that order with numpy, so that a first
    compile does not compile numba's merge sort (about 3 s).  ``budget``:
    the treap work after which the status turns into a scapegoat tree (-1:
    ``4 n log2 n + 16 n``; 0 from the start)."""
    n = x.shape[0]
    if n < 3:
        raise ValueError("find_intersection needs at least 3 vertices")
    if n > _MAX_N:
        raise ValueError("find_intersection supports fewer than 2**31 vertices")
    if y.shape[0] != n or order.shape[0] != n:
        raise ValueError("x, y and order must have the same length")

    # 1. Degenerate (zero-length) edges.
    for k in range(n):
        k1 = k + 1 if k + 1 < n else 0
        if x[k] == x[k1] and y[k] == y[k1]:
            return _pair(k, k1)

    # 2. Lexicographic order.  Coincident vertices u, w are not consecutive
    #    (step 1), so edges u and w are not consecutive either, and both
    #    contain the common point.  From here on the lexicographic order of
    #    the vertices is a strict order of points.
    u = order[0]
    for t in range(1, n):
        v = order[t]
        if x[u] == x[v] and y[u] == y[v]:
            return _pair(u, v)
        u = v

    # The status table and the slot of every edge in it.  Rows are written
    # when a slot is first used (np.empty touches no memory before that).
    tree = np.empty(n, dtype=_NODE)
    slot_of = np.empty(n, dtype=np.int32)
    free = np.empty(n, dtype=np.int32)  # slots freed by deletions, reused first
    nfree = 0
    used = 0
    state = _LCG_SEED
    root = np.zeros(6, dtype=np.int64)
    root[_ROOT] = -1
    if budget < 0:
        budget = 4 * n * np.int64(np.ceil(np.log2(n))) + 16 * n
    root[_BUDGET] = budget
    flat = np.empty(n, dtype=np.int32)  # scratch for the scapegoat mode

    # 3. Sweep the vertices in rank order.  At vertex v, edge e_in = (v-1, v)
    #    and edge e_out = (v, v+1) each start or stop: an edge stops at v when
    #    its other end comes first lexicographically.
    for t in range(n):
        if root[_MODE] == 0 and root[_WORK] > root[_BUDGET]:
            # the treap has worked too hard: balance it, go on as a
            # scapegoat tree
            if root[_SIZE] > 0:
                _rebuild(root[_ROOT], root[_SIZE], tree, root, flat)
            root[_PEAK] = root[_SIZE]
            root[_MODE] = 1
        v = order[t]
        vp = v - 1 if v > 0 else n - 1
        vn = v + 1 if v + 1 < n else 0
        vx = x[v]
        vy = y[v]
        px = x[vp]
        py = y[vp]
        qx = x[vn]
        qy = y[vn]
        e_in = vp
        e_out = v
        in_stops = _lex_less(px, py, vx, vy)
        out_stops = _lex_less(qx, qy, vx, vy)
        if in_stops != out_stops:
            # Pass-through vertex: the starting edge takes the slot of the
            # stopping one (the two meet at v only, legally).
            if in_stops:
                f = e_out
                k = slot_of[e_in]
                _put(k, e_out, vx, vy, qx, qy, tree)
            else:
                f = e_in
                k = slot_of[e_out]
                _put(k, e_in, vx, vy, px, py, tree)
            slot_of[f] = k
            below = tree[k]["prev"]
            above = tree[k]["next"]
            if below != -1 and _meet_illegally(tree, n, below, k):
                return _pair(tree[below]["edge"], f)
            if above != -1 and _meet_illegally(tree, n, k, above):
                return _pair(f, tree[above]["edge"])
        elif in_stops:
            # Both stop here: delete both, testing each new adjacency.
            for e in (e_in, e_out):
                k = slot_of[e]
                below, above = _delete(k, tree, root, flat)
                free[nfree] = k
                nfree += 1
                if below != -1 and above != -1:
                    if _meet_illegally(tree, n, below, above):
                        return _pair(tree[below]["edge"], tree[above]["edge"])
        else:
            # Both start here.  The first is placed by a binary search, which
            # also catches a status edge through v (a touch).
            k, nfree, used = _take_slot(free, nfree, used)
            k2, nfree, used = _take_slot(free, nfree, used)
            state = (state * _LCG_MUL + _LCG_ADD) & _LCG_MASK
            _fresh(k, state, tree)
            state = (state * _LCG_MUL + _LCG_ADD) & _LCG_MASK
            _fresh(k2, state, tree)
            _put(k, e_in, vx, vy, px, py, tree)
            _put(k2, e_out, vx, vy, qx, qy, tree)
            slot_of[e_in] = k
            slot_of[e_out] = k2
            hit, below, above = _insert(k, tree, root, flat)
            if hit != -1:
                return _pair(tree[hit]["edge"], e_in)
            if below != -1 and _meet_illegally(tree, n, below, k):
                return _pair(tree[below]["edge"], e_in)
            if above != -1 and _meet_illegally(tree, n, k, above):
                return _pair(e_in, tree[above]["edge"])
            # The second goes right beside the first, on the side its
            # direction says; collinear directions mean a fold-back.
            side = orient_xy(vx, vy, px, py, qx, qy)
            if side == 0:
                return _pair(e_in, e_out)
            below, above = _insert_beside(k, k2, side > 0, tree, root, flat)
            if below != -1 and _meet_illegally(tree, n, below, k2):
                return _pair(tree[below]["edge"], e_out)
            if above != -1 and _meet_illegally(tree, n, k2, above):
                return _pair(e_out, tree[above]["edge"])
    return -1, -1
