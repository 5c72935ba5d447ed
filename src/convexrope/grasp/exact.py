"""Exact rational fallbacks: the tests the float filters of the evaluation
kernels leave open (status ``UNDECIDED``), decided again with
``fractions.Fraction`` on the caller's own coordinates.

Every decision with ``angle_tol = 0`` is exact (see :mod:`convexrope.grasp`):
depth and width comparisons are made in floats with a static error filter
(:data:`convexrope.grasp._evaluate.FILTER`), and the few candidates it
cannot decide come here.  This is slow, and rare.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from . import codes as K
from ._context import _Context


def _frac_pt(ctx, v):
    """Vertex v, in the caller's coordinates, as Fractions."""
    return Fraction(float(ctx.P.PX[v])), Fraction(float(ctx.P.PY[v]))


def _exact_le_end(ctx, y, ek, ea, eb, o, dq, dh) -> bool:
    """Exact (Fractions) version of :func:`convexrope.grasp._evaluate._le_end`:
    whether depth(y) <= the depth of the end (ek, ea, eb) of a finger record
    whose tip ray starts at o with direction p_dh - p_dq (``<`` for an open
    end)."""
    if ek == K.END_ESCAPES:
        return True
    qx, qy = _frac_pt(ctx, dq)
    hx, hy = _frac_pt(ctx, dh)
    ux, uy = hx - qx, hy - qy
    yx, yy = _frac_pt(ctx, y)
    if ek in (K.END_AT_HEAD, K.END_VERTEX, K.END_OPEN):
        zx, zy = _frac_pt(ctx, o if ek == K.END_AT_HEAD else ea)
        d = (zx - yx) * ux + (zy - yy) * uy
        return d > 0 if ek == K.END_OPEN else d >= 0
    cx, cy = _frac_pt(ctx, ea)
    ex, ey = _frac_pt(ctx, eb)
    ox, oy = _frac_pt(ctx, o)
    bx, by = ex - cx, ey - cy
    t = ((ox - cx) * uy - (oy - cy) * ux) / (bx * uy - by * ux)
    px, py = cx + t * bx, cy + t * by
    return (px - yx) * ux + (py - yy) * uy >= 0


def _exact_palm(ctx, dq, dh, h0, h1, st0, st1, flen) -> bool:
    """Exact palm test: no point of the polygon in the closed strip between
    the finger lines (through h0 and h1, direction p_dh - p_dq) lies more
    than ``flen`` toward the palm from the deeper of the two start depths."""
    qx, qy = _frac_pt(ctx, dq)
    hx, hy = _frac_pt(ctx, dh)
    ux, uy = hx - qx, hy - qy

    def off(p):
        return ux * p[1] - uy * p[0]

    def lam(p):
        return ux * p[0] + uy * p[1]

    P = [_frac_pt(ctx, v) for v in range(ctx.n)]
    a, b = off(P[h0]), off(P[h1])
    lo, hi = min(a, b), max(a, b)
    best = None
    for k in range(ctx.n):
        p, q = P[k], P[(k + 1) % ctx.n]
        op, oq = off(p), off(q)
        cands = [p] if lo <= op <= hi else []
        for c in (lo, hi):
            if (op - c) * (oq - c) < 0:
                s = (c - op) / (oq - op)
                cands.append((p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])))
        for z in cands:
            lz = lam(z)
            if best is None or lz < best:
                best = lz
    tmin = max(lam(P[st0]), lam(P[st1]))
    diff = tmin - best  # |u| times the distance
    L = Fraction(flen)
    return diff <= 0 or diff * diff <= L * L * (ux * ux + uy * uy)


def _rec_tuple(ctx: _Context, rid: int, row: np.ndarray, qs: int, hs: int):
    """(head, dir_from, dir_to, start vertex, end kind, end a, end b) of a
    record id; a vertex contact takes the direction of its surface (qs, hs)
    and the end the kernel shot for it (stored in ``row``)."""
    if rid < ctx.m:
        S = ctx.S
        return (int(S.head[rid]), int(S.source[rid]), int(S.head[rid]), int(S.start[rid]),
                int(S.end_kind[rid]), int(S.end_a[rid]), int(S.end_b[rid]))
    v = rid - ctx.m
    return (v, qs, hs, v, int(row[K.I_VEK]), int(row[K.I_VEA]), int(row[K.I_VEB]))


def resolve(ctx: _Context, gripper, surface: np.ndarray, IN: np.ndarray) -> None:
    """Decide, with Fractions, the tests the float filter left open for the
    rows of ``IN`` whose status is ``UNDECIDED`` (bits ``UNSURE_*`` of
    ``I_UNDECIDED``: the openings, the overlap of the depth ranges, the
    palm); set their status to ``FEASIBLE`` or ``REJECTED``.  ``gripper``
    holds the lengths in the kernels' scaled units, as the coordinates
    (:func:`convexrope.grasp.planner._scaled_gripper`).  ``surface`` is
    the candidates' first surface (it gives a vertex contact its
    direction)."""
    S = ctx.S
    for t in np.flatnonzero(IN[:, K.I_STATUS] == K.UNDECIDED):
        row = IN[t]
        unc = int(row[K.I_UNDECIDED])
        si = int(surface[t])
        hs, qs = int(S.head[si]), int(S.source[si])
        r0 = _rec_tuple(ctx, int(row[K.I_REC0]), row, qs, hs)
        r1 = _rec_tuple(ctx, int(row[K.I_REC1]), row, qs, hs)
        ok = True
        if unc & (K.UNSURE_MIN_OPENING | K.UNSURE_MAX_OPENING):
            qx, qy = _frac_pt(ctx, qs)
            hx, hy = _frac_pt(ctx, hs)
            ux, uy = hx - qx, hy - qy
            ax, ay = _frac_pt(ctx, r0[0])
            bx, by = _frac_pt(ctx, r1[0])
            cr = ux * (by - ay) - uy * (bx - ax)
            w2 = cr * cr / (ux * ux + uy * uy)
            lo = gripper.min_opening  # scaled units: inf when the scaling overflowed,
            if unc & K.UNSURE_MIN_OPENING and (lo == math.inf or w2 < Fraction(lo) ** 2):
                ok = False  # and then no width of this part reaches it
            if unc & K.UNSURE_MAX_OPENING and w2 > Fraction(gripper.max_opening) ** 2:
                ok = False
        if ok and unc & K.UNSURE_END1:
            ok = _exact_le_end(ctx, r0[3], r1[4], r1[5], r1[6], r1[0], r1[1], r1[2])
        if ok and unc & K.UNSURE_END0:
            ok = _exact_le_end(ctx, r1[3], r0[4], r0[5], r0[6], r0[0], r0[1], r0[2])
        if ok and unc & K.UNSURE_PALM:
            ok = _exact_palm(ctx, qs, hs, r0[0], r1[0], r0[3], r1[3], gripper.finger_length)
        row[K.I_STATUS] = K.FEASIBLE if ok else K.REJECTED
