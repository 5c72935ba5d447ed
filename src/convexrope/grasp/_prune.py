"""``top=K`` without evaluating every candidate: an upper bound of each
candidate's score from its contacts' extents alone, and evaluation in
decreasing bound order until no unevaluated candidate can enter the first K
jaw placements.

The bound (see the score in :mod:`convexrope.grasp`), for a candidate whose
contacts span ``[f0, h0]`` and ``[f1, h1]`` along the approach ``u`` (the
regions at the pose lie within them) at width ``w``:

* force closure needs the gap between the regions below ``mu * w``, and the
  gap is at least the gap between the spans;
* the overlap is at most that of the spans, so ``q_o <= ov / (ov + w)``;
* the grasp centre is the midpoint of ``[max(f0, f1), min(e0, e1)]``
  (the overlap of the regions ``[f, e]``, or the gap between them), with
  ``e`` in ``[f, h]``, so it lies in ``[(F + min(f0, f1)) / 2, (F +
  min(h0, h1)) / 2]`` (``F = max(f0, f1)``) and the centroid offset is at
  least the centroid's distance from that interval (along ``u``) over ``R``;
* ``q_m``, ``q_d`` and ``cos(misalignment)`` are at most 1;
* a finger must reach the other's first depth (its tip goes at most its
  clearance past its head): candidates failing that by more than rounding
  are infeasible and skipped.

Bounds are floats with safety margins far above their rounding, binned
into :data:`BINS` bins: they only order and stop the search, and the
candidates left out score strictly below the K-th placement's first grasp,
so the result is exactly the first K placements of the sorted full list.
Two passes over the candidates per round (a histogram of the bins, then the
candidates of the best bins), on arrays laid out in the candidates' order.
Nearly parallel pairs (``angle_tol > 0``) are not bounded (always evaluated).
"""

from __future__ import annotations

import math

import numpy as np

from ..config import jit, kernel
from ._context import _ss_rows

#: Added to every bound (scores are in [0, 1]; their float error is ~1e-15).
MARGIN = 1e-9
#: Bins of the bounds over [0, 1 + 1e-6).
BINS = 1 << 16
_TOP = 1.0 + 1e-6


@jit(inline="always")
def _bin(fc, qo, qc, qd):
    bound = 0.5 * fc + 0.125 * (max(min(qc, 1.0), 0.0) + min(qo, 1.0) + 1.0 + min(qd, 1.0))
    bound += MARGIN
    k = int(bound * (BINS / _TOP))
    return min(k, BINS - 1)


@jit(inline="always")
def _qc(f0, h0, f1, h1, inv_radius):
    F = max(f0, f1)
    a = 0.5 * (F + min(f0, f1))
    b = 0.5 * (F + min(h0, h1))
    d = max(0.0, a, -b) - 1e-9  # the centroid (0) from [a, b]
    return 1.0 - d * inv_radius * (1.0 - 1e-9) + 1e-6


@jit(inline="always")
def _qd(slack, w):
    if slack == np.inf:
        return 1.0
    s = max(slack, 0.0) + 1e-9
    return s / (s + w * (1.0 - 1e-6)) + 1e-6


@jit
def sv_bins(vx, vy, lo, cnt, ux, uy, hx, hy, f0, h0, st, reach, inv_radius, mu, fill, klo,
            khi, bins, hist, out_j, out_i):
    """Surface-vertex candidates: row ``i`` (vertex at ``(vx, vy)``, from the
    centroid) with target positions ``lo[i] : lo[i] + cnt[i]`` (per position:
    the surface's unit direction, head, span, start and reach).  ``fill``
    False: store each candidate's bin in ``bins`` (in loop order; 0 for an
    infeasible one) and count it in ``hist``; True: write the candidates
    with a bin in ``[klo, khi)`` to ``out_j``, ``out_i`` (from ``bins``);
    returns their count."""
    k = 0
    t = 0
    for i in range(lo.shape[0]):
        px, py = vx[i], vy[i]
        for j in range(lo[i], lo[i] + cnt[i]):
            if fill:
                b = bins[t]
                t += 1
                if klo <= b < khi:
                    out_j[k] = j
                    out_i[k] = i
                    k += 1
                continue
            f1 = px * ux[j] + py * uy[j]
            b = 0
            if f1 <= reach[j] + 1e-9:
                w = abs(ux[j] * (py - hy[j]) - uy[j] * (px - hx[j]))
                ov = min(h0[j], f1) - max(f0[j], f1)
                fc = 1.0 if (mu > 0.0 and -ov < mu * w * (1.0 + 1e-6) + 1e-12) else 0.0
                qd = _qd(reach[j] - max(st[j], f1), w)
                b = _bin(fc, 0.0, _qc(f0[j], h0[j], f1, f1, inv_radius), qd)
            bins[t] = b
            t += 1
            hist[b] += 1
    return k


@jit
def ss_bins(rows, lo, cnt, target, ux, uy, hx, hy, f0, h0, st, reach, inv_radius, mu, fill,
            klo, khi, bins, hist, out_j, out_i):
    """Surface pairs: ccw surface ``rows[i]`` with cw surfaces
    ``target[lo[i] : lo[i] + cnt[i]]`` (the same direction), per-surface
    arrays; as :func:`sv_bins` otherwise."""
    k = 0
    t = 0
    for i in range(rows.shape[0]):
        a = rows[i]
        for j in range(lo[i], lo[i] + cnt[i]):
            if fill:
                bn = bins[t]
                t += 1
                if klo <= bn < khi:
                    out_j[k] = j
                    out_i[k] = i
                    k += 1
                continue
            b = target[j]
            bn = 0
            if not (st[b] > reach[a] + 1e-9 or st[a] > reach[b] + 1e-9):
                w = abs(ux[a] * (hy[b] - hy[a]) - uy[a] * (hx[b] - hx[a]))
                ov = min(h0[a], h0[b]) - max(f0[a], f0[b])
                fc = 1.0 if (mu > 0.0 and -ov < mu * w * (1.0 + 1e-6) + 1e-12) else 0.0
                qo = ov / (ov + w * (1.0 - 1e-6)) if ov > 0.0 else 0.0
                qd = _qd(min(reach[a], reach[b]) - max(st[a], st[b]), w)
                bn = _bin(fc, qo, _qc(f0[a], h0[a], f0[b], h0[b], inv_radius), qd)
            bins[t] = bn
            t += 1
            hist[bn] += 1
    return k


def _surface_arrays(ctx):
    """Per surface, from the centroid, in the kernels' units: unit direction,
    head, projections of the far end, head and start, and the reach (head
    plus clearance)."""
    P, S = ctx.P, ctx.S
    X, Y = P.PX - P.cgx, P.PY - P.cgy
    dx, dy = X[S.head] - X[S.source], Y[S.head] - Y[S.source]
    L = np.hypot(dx, dy)
    ux, uy = dx / L, dy / L

    def proj(v):
        return X[v] * ux + Y[v] * uy

    h0 = proj(S.head)
    return (ux, uy, X[S.head], Y[S.head], proj(S.far), h0, proj(S.start), h0 + S.clearance)


class Bounds:
    """The candidates of one context, binned by score bound (built once per
    context and gripper friction)."""

    def __init__(self, ctx, mu: float):
        self.ctx = ctx
        self.mu = float(mu)
        P = ctx.P
        self.radius = float(P.radius)
        srf = _surface_arrays(ctx)
        self.srf = srf
        self.ss = None
        self.sv = None

        if ctx.m:
            rows, lo, cnt, cw = _ss_rows(ctx)
            self.ss = (rows, lo, cnt, cw)
            if ctx.A.vertex.shape[0]:
                rows, lo, cnt, target, _ = ctx.arc_rows()
                v = ctx.A.vertex[rows]
                t = [np.ascontiguousarray(a[target]) for a in srf]
                self.sv = (np.ascontiguousarray(P.PX[v] - P.cgx),
                           np.ascontiguousarray(P.PY[v] - P.cgy), lo, cnt, target, v,
                           (t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7]))
        # the bin of every candidate, in loop order (uint16: BINS <= 2**16)
        self.bins_ss = np.empty(int(self.ss[2].sum()) if self.ss else 0, np.uint16)
        self.bins_sv = np.empty(int(self.sv[3].sum()) if self.sv else 0, np.uint16)
        self.hist = np.zeros(BINS, np.int64)
        self._run(False, 0, 0, self.hist)

    def _run(self, fill, klo, khi, hist, n=0):
        out = []
        e = np.zeros(0, np.int64)
        if self.ss is not None:
            rows, lo, cnt, cw = self.ss
            oj, oi = (np.empty(n, np.int64), np.empty(n, np.int64)) if fill else (e, e)
            bins = kernel(ss_bins, rows.shape[0])
            k = bins(rows, lo, cnt, cw, *self.srf, 1.0 / self.radius, self.mu, fill, klo, khi,
                     self.bins_ss, hist, oj, oi)
            out.append(("ss", rows[oi[:k]], cw[oj[:k]]) if fill else None)
        if self.sv is not None:
            vx, vy, lo, cnt, target, v, t = self.sv
            oj, oi = (np.empty(n, np.int64), np.empty(n, np.int64)) if fill else (e, e)
            bins = kernel(sv_bins, vx.shape[0])
            k = bins(vx, vy, lo, cnt, *t, 1.0 / self.radius, self.mu, fill, klo, khi,
                     self.bins_sv, hist, oj, oi)
            out.append(("sv", target[oj[:k]], v[oi[:k]]) if fill else None)
        return out

    def rounds(self, want: int):
        """Yield ``(bin_lo, batches)``: the candidates with bins in
        ``[bin_lo, previous bin_lo)``, about ``want`` (growing 4x per round),
        as ``[(mode, a, b)]``; every candidate not yet yielded has a bound
        below :meth:`limit` ``(bin_lo)``."""
        khi = BINS
        csum = np.cumsum(self.hist[::-1])  # candidates in the top bins
        taken = 0
        while khi > 1:  # bin 0: infeasible candidates (and bounds below 1 / BINS)
            k = int(np.searchsorted(csum, taken + want))
            klo = max(BINS - 1 - k, 1)
            n = int(self.hist[klo:khi].sum())
            taken += n
            want *= 4
            if n:
                yield klo, self._run(True, klo, khi, self.hist, n)
            khi = klo

    @staticmethod
    def limit(klo: int) -> float:
        """A bound above every candidate of a bin below ``klo``."""
        return klo * (_TOP / BINS) + 1e-12 if klo > 0 else -math.inf


def bounds(ctx, mu: float) -> Bounds:
    """The candidates of ``ctx`` binned by score bound for friction ``mu``,
    built on first use and kept with the context."""
    b = ctx._bounds.get(float(mu))
    if b is None:
        b = ctx._bounds[float(mu)] = Bounds(ctx, mu)
    return b
