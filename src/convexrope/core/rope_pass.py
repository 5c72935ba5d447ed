"""The rope pass of the convex rope algorithm: Sec. V and VI (numba kernels, no validation).

All kernels work on an *internal* polygon: float64 arrays ``x``, ``y`` of
length ``n + 1``, counterclockwise, vertex 0 the lexicographically smallest
vertex (so it is extremal in the negative x direction, as Sec. V, input 2,
requires) and ``x[n], y[n]`` a copy of vertex 0 (Sec. V, input 3).  The
public shell (:mod:`convexrope.core.analysis`) builds that polygon, calls the kernels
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

from ..config import jit
from .predicates import cross_xy, dot_xy, orient_xy

# indices into the ``stats`` array filled by the kernels
STAT_TURNS = 0  # calls of the paper's CCW(k, j, i) function (Sec. V step 1)
STAT_TESTS = 1  # other exact predicate evaluations (patching, shadows)
STAT_PUSHES = 2  # stack pushes
STAT_PATCHES = 3  # iterations of the path-patching loop (Fig. 9)
STAT_POCKET = 4  # edges examined by the shadow ray shooting
STAT_RESTORED = 5  # positions rewritten by chain restores (fast pass; <= 2n)
STAT_MAPPED = 6  # shadows answered by the pockets' shortest path trees (core/spm.py)
N_STATS = 7

# Helpers take coordinates, not arrays: numba compiles small helpers that
# take arrays into markedly slower loops (measured 3-4x).


@jit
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


@jit
def _upper(ax, ay, bx, by):
    """Whether the direction a -> b has its angle in (0, pi]."""
    return by > ay or (by == ay and bx < ax)


@jit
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


@jit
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


@jit(nogil=True)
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


@jit
def _grow_stack(hul, ang, sp):
    cap = 2 * hul.shape[0]
    h2 = np.empty(cap, np.int64)
    a2 = np.zeros(cap, np.int64)
    # element by element: a slice assignment makes numba compile its shape
    # check and error message (about 2.5 s of the first compile)
    for k in range(sp + 1):
        h2[k] = hul[k]
        a2[k] = ang[k]
    return h2, a2, cap
