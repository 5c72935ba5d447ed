"""The planner: candidate pairs of contacts, their evaluation in batches,
and the public entry points :func:`grasps` and :func:`iter_grasps`.

Step (2) of the paper's plan (Sec. I; see :mod:`convexrope.grasp`): "a
surface (j, source_j) is matched with a parallel surface from the opposite
class".  :func:`_candidates` enumerates exactly the pairs with equal palm
directions (from the sorted, grouped directions of the context) and the
(surface, vertex) pairs whose direction lies in the vertex's arc;
:func:`_evaluate` runs the kernels of :mod:`convexrope.grasp._evaluate` on
one batch and hands what the float filters leave open to
:func:`convexrope.grasp.exact.resolve`.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterator
from dataclasses import replace
from typing import NamedTuple

import numpy as np

from ..config import kernel
from . import _evaluate as KE
from . import _tolerance as KT
from . import codes as K
from ._bundles import Candidates, GripperData, envelope_work
from ._context import _as_ropes, _Context, _context, _ss_rows
from ._prune import bounds
from .codes import KINDS
from .exact import resolve
from .gripper import Gripper
from .records import Contact, Grasp, Grasps, _make_grasp
from .surfaces import Surfaces, surfaces

__all__ = [
    "Gripper",
    "Contact",
    "Grasp",
    "Grasps",
    "Surfaces",
    "grasps",
    "iter_grasps",
    "surfaces",
    "KINDS",
]

_DEFAULT_CHUNK = 1 << 17
#: The default gripper: unlimited openings and fingers, mu = 0.5.
_DEFAULT_GRIPPER = Gripper()


def _check_args(gripper, angle_tol, kinds, top):
    """Validated (angle_tol, kinds, top); ValueError or TypeError otherwise."""
    if not isinstance(gripper, Gripper):
        raise TypeError(f"gripper must be a Gripper, got {type(gripper).__name__}")
    if isinstance(angle_tol, bool) or not isinstance(angle_tol, numbers.Real):
        raise ValueError(f"angle_tol must be a number of radians, got {angle_tol!r}")
    angle_tol = float(angle_tol)
    if not 0.0 <= angle_tol < math.pi / 4:
        raise ValueError(f"angle_tol must be in [0, pi/4) radians, got {angle_tol!r}")
    if isinstance(kinds, str):
        kinds = (kinds,)
    kinds = tuple(kinds)
    bad = [k for k in kinds if k not in KINDS]
    if bad or not kinds:
        raise ValueError(f"kinds must be a non-empty subset of {KINDS}, got {kinds!r}")
    if top is not None:
        if isinstance(top, bool) or not isinstance(top, numbers.Integral) or top < 0:
            raise ValueError(f"top must be None or an integer >= 0, got {top!r}")
        top = int(top)
    return angle_tol, kinds, top


def _expand_rows(rows, lo, cnt, target, chunk):
    """Yield (a, b) index arrays for the row-wise pairs (row, target[lo:lo+cnt]),
    about ``chunk`` pairs at a time."""
    k = 0
    R = rows.shape[0]
    csum = np.concatenate([[0], np.cumsum(cnt)])
    while k < R:
        # rows k..e-1 with about chunk pairs, at least one row
        e = int(np.searchsorted(csum, csum[k] + chunk, side="right"))
        e = max(e - 1, k + 1)
        e = min(e, R)
        c = cnt[k:e]
        tot = int(c.sum())
        if tot:
            a = np.repeat(rows[k:e], c)
            start = np.repeat(csum[k:e] - csum[k], c)
            offs = np.arange(tot) - start + np.repeat(lo[k:e], c)
            yield a, target[offs]
        k = e


def _candidates(ctx: _Context, angle_tol: float, chunk: int):
    """Yield (mode, a, b) candidate arrays: mode 'ss' (ccw surface a, cw
    surface b, exactly parallel), 'sv' (surface a, vertex b), 'tol' (ccw a,
    cw b, nearly parallel)."""
    if ctx.m == 0:
        return
    rows, lo, cnt, cw = _ss_rows(ctx)
    for a, b in _expand_rows(rows, lo, cnt, cw, chunk):
        yield "ss", a, b
    if ctx.A.vertex.shape[0]:
        rows, lo, cnt, target, _ = ctx.arc_rows()
        for a, b in _expand_rows(rows, lo, cnt, target, chunk):
            # a: arc index, b: surface -> (surface, vertex), grouped by vertex
            yield "sv", b, ctx.A.vertex[a]
    if angle_tol > 0:
        P, S = ctx.P, ctx.S
        d = np.stack([P.PX[S.source] - P.PX[S.head], P.PY[S.source] - P.PY[S.head]], 1)
        th = np.arctan2(d[:, 1], d[:, 0])
        cwi = np.flatnonzero(S.sense == K.CW)
        cwi = cwi[np.argsort(th[cwi], kind="stable")]
        tc = th[cwi]
        ext_t = np.concatenate([tc - 2 * np.pi, tc, tc + 2 * np.pi])
        ext_i = np.concatenate([cwi, cwi, cwi])
        rws = np.flatnonzero(S.sense == K.CCW)
        lo = np.searchsorted(ext_t, th[rws] - angle_tol, side="left")
        hi = np.searchsorted(ext_t, th[rws] + angle_tol, side="right")
        for a, b in _expand_rows(rws, lo, hi - lo, ext_i, chunk):
            keep = ctx.gid[a] != ctx.gid[b]
            if keep.any():
                yield "tol", a[keep], b[keep]


class _ScaledGripper(NamedTuple):
    """The gripper's lengths in the kernels' scaled units (an overflow to inf
    or an underflow to 0 there decides as the exact comparison would)."""

    min_opening: float
    max_opening: float
    finger_length: float
    mu: float


def _scaled_gripper(gripper: Gripper, scale: tuple) -> _ScaledGripper:
    s1, s2 = scale
    return _ScaledGripper(gripper.min_opening * s1 * s2, gripper.max_opening * s1 * s2,
                          gripper.finger_length * s1 * s2, gripper.mu)


def _gripper_data(gripper: _ScaledGripper, kinds: tuple) -> GripperData:
    """The scalars the kernels read: the (scaled) gripper and the kinds asked for."""
    return GripperData(gripper.min_opening, gripper.max_opening, gripper.finger_length,
                       gripper.mu, KINDS[K.SQUEEZE] in kinds, KINDS[K.EXPANSION] in kinds)


#: Columns of the F table that are lengths or points: scaled back by the shell.
_LENGTH_COLUMNS = np.array([K.F_WIDTH, K.F_MX, K.F_MY, K.F_PX, K.F_PY, K.F_TMIN, K.F_TMAX,
                            K.F_TSTAR, K.F_OVERLAP, K.F_MARGIN,
                            *range(K.F_R0, K.F_R0 + 4), *range(K.F_R1, K.F_R1 + 4)])


def _evaluate(ctx: _Context, gripper: Gripper, kinds: tuple, mode, a, b):
    """The feasible rows (F, IN) of one batch of candidates (see
    :func:`_candidates` for ``mode``, ``a``, ``b``), F in the caller's units."""
    N = a.shape[0]
    F = np.empty((N, K.N_F))
    IN = np.empty((N, K.N_I), np.int64)
    scaled = _scaled_gripper(gripper, ctx.scale)
    G = _gripper_data(scaled, kinds)
    C = Candidates(surface=a, other=b, vertex=np.full(N, mode == "sv"))
    if mode == "tol":
        kernel(KE.evaluate_tol, N)(ctx.P, ctx.S, G, C, F, IN)
    else:
        kernel(KE.evaluate, N)(ctx.P, ctx.S, G, C, envelope_work(ctx.n), F, IN)
        if (IN[:, K.I_STATUS] == K.UNDECIDED).any():
            resolve(ctx, scaled, a, IN)
    keep = IN[:, K.I_STATUS] == K.FEASIBLE
    F, IN = F[keep], IN[keep]
    u1, u2 = ctx.unscale  # exact: powers of two, in two steps
    F[:, _LENGTH_COLUMNS] *= u1
    F[:, _LENGTH_COLUMNS] *= u2
    return F, IN


def _feasible_chunks(ctx, gripper, angle_tol, kinds, chunk):
    """Yield the feasible (F, IN) rows, batch by batch (empty ones skipped)."""
    for mode, a, b in _candidates(ctx, angle_tol, chunk):
        F, IN = _evaluate(ctx, gripper, kinds, mode, a, b)
        if F.shape[0]:
            yield F, IN


def _order(F: np.ndarray, IN: np.ndarray) -> np.ndarray:
    """Best first: score desc, squeeze first, then by contact records."""
    return np.lexsort((IN[:, K.I_REC1], IN[:, K.I_REC0], IN[:, K.I_KIND], -F[:, K.F_SCORE]))


def _check_tol(tol, polygon_or_ropes) -> float:
    """The length tolerance: ``tol`` if given, else the part's own (a
    :class:`~convexrope.io.PolygonRecord` or anything with a ``tol``), else 0."""
    if tol is None:
        tol = getattr(polygon_or_ropes, "tol", 0.0)
    if isinstance(tol, bool) or not isinstance(tol, numbers.Real):
        raise ValueError(f"tol must be a length >= 0 in the part's units, got {tol!r}")
    tol = float(tol)
    if not (math.isfinite(tol) and tol >= 0.0):
        raise ValueError(f"tol must be a finite length >= 0 in the part's units, got {tol!r}")
    return tol


def _tol_gripper(gripper: Gripper, tol: float) -> Gripper:
    """The gripper used under ``tol``: its minimum opening, or by default
    (``min_opening = 0``) :data:`~convexrope.grasp._tolerance.MIN_OPENING_TOLS`
    times ``tol`` (never 0 on rounded data)."""
    if tol > 0.0 and gripper.min_opening == 0.0:
        return replace(gripper, min_opening=KT.MIN_OPENING_TOLS * tol)
    return gripper


def _pair_mode(ctx: _Context, IN: np.ndarray):
    """(mode, a, b) of the reverse candidates of rows ``IN``: the same jaw
    placement approached from the other side (-1 where there is none)."""
    rev = KT.reverse_record(ctx)
    r0, r1 = IN[:, K.I_REC0], IN[:, K.I_REC1]
    m = ctx.m
    out = []
    for x, y in zip(r0.tolist(), r1.tolist(), strict=True):
        if y >= m:  # ccw surface x, vertex y - m
            out.append(("sv", int(rev[x]), y - m))
        elif x >= m:  # vertex x - m, cw surface y
            out.append(("sv", int(rev[y]), x - m))
        else:
            a, b = int(rev[y]), int(rev[x])
            same = a >= 0 and b >= 0 and ctx.gid[a] == ctx.gid[b]
            out.append(("ss" if same else "tol", a, b))
    return out


def _sv_enumerated(ctx: _Context, s: int, v: int) -> bool:
    """Whether the enumeration pairs surface ``s`` with a vertex contact at
    ``v``: ``s``'s direction lies in one of ``v``'s arcs (the cyclic ranges
    of :meth:`_Context.arc_rows`)."""
    rows, lo, cnt, target, _ = ctx.arc_rows()
    pos = np.flatnonzero(target == s)
    for i in np.flatnonzero(ctx.A.vertex[rows] == v).tolist():
        if ((pos >= lo[i]) & (pos < lo[i] + cnt[i])).any():
            return True
    return False


def _evaluate_reverses(ctx, gripper, kinds, IN):
    """The feasible reverse rows (F, IN, which input row each answers) of
    rows ``IN``, each evaluated alone, as the enumeration evaluates it."""
    Fs, Is, who = [], [], []
    for k, (mode, a, b) in enumerate(_pair_mode(ctx, IN)):
        if a < 0 or b < 0:  # a surface with no reverse record
            continue
        if mode == "sv" and not _sv_enumerated(ctx, a, b):
            continue
        F, I2 = _evaluate(ctx, gripper, kinds, mode, np.array([a], np.int64),
                          np.array([b], np.int64))
        if F.shape[0] and I2[0, K.I_KIND] == IN[k, K.I_KIND]:
            Fs.append(F)
            Is.append(I2)
            who.append(k)
    if not Fs:
        return np.zeros((0, K.N_F)), np.zeros((0, K.N_I), np.int64), np.zeros(0, np.int64)
    return np.concatenate(Fs), np.concatenate(Is), np.array(who, np.int64)


def _first_placements(place: np.ndarray, top: int | None) -> np.ndarray:
    """Rows of a list (best first) that open a new jaw placement, the first
    ``top`` of them (all with ``top=None``)."""
    _, first = np.unique(place, return_index=True)
    first = np.sort(first)
    return first if top is None else first[:top]


def grasps(polygon_or_ropes, gripper: Gripper = _DEFAULT_GRIPPER, *, tol: float | None = None,
           angle_tol: float = 0.0, kinds=KINDS, top: int | None = None,
           chunk_size: int = _DEFAULT_CHUNK) -> Grasps:
    """All parallel-jaw grasps of a polygon, best first.

    Parameters
    ----------
    polygon_or_ropes : array_like, shapely geometry, PolygonRecord or Ropes
        Anything :func:`convexrope.ropes` accepts, or its result, or a
        record of :func:`convexrope.io.read` (its ``tol`` is the default).
    gripper : Gripper, default Gripper()
        The gripper model (see :mod:`convexrope.grasp`); lengths in the
        polygon's units.  With ``tol > 0`` and ``min_opening = 0`` the
        minimum opening is 4 ``tol``.
    tol : float, optional
        Length tolerance of the part's coordinates, in its units (see the
        tolerance model in :mod:`convexrope.grasp`).  Default: the record's
        ``tol``, else 0 (exact data: the exact planner's grasps, unmerged).
    angle_tol : float, default 0
        Largest angle, in radians (below pi/4), between two surfaces that are
        still paired.  0: exactly parallel surfaces only (exact decisions).
        Larger: nearly parallel pairs are added, evaluated approximately
        (``misalignment`` > 0).
    kinds : sequence of {'squeeze', 'expansion'} or one of them
        Which grasp kinds to keep.
    top : int, optional
        Keep only the ``top`` best distinct jaw placements: the first grasp
        of each of the first ``top`` placements of the full list, in the
        same order (the other approach direction is its ``reverse``).  With
        ``tol = 0`` candidates are evaluated in decreasing order of an upper
        bound of their score, and the search stops when no candidate left
        can enter (``Grasps.total`` is then None: the full list is not
        counted).
    chunk_size : int
        Candidates evaluated per batch (memory / speed trade-off only).

    Returns
    -------
    Grasps

    Raises
    ------
    InvalidPolygonError
        If the polygon is invalid (see :func:`convexrope.ropes`).
    ValueError, TypeError
        For invalid arguments.

    Examples
    --------
    >>> from convexrope.grasp import grasps
    >>> G = grasps([(0, 0), (4, 0), (4, 2), (0, 2)], top=1)
    >>> len(G), G[0].width, G[0].reverse.approach
    (1, 2.0, (-1.0, 0.0))

    A nearly collinear run under a tolerance: the top of a U whose two arms
    differ in height by 1e-7 is one contact with ``tol = 1e-6``:

    >>> U = [(0, 0), (6, 0), (6, 5), (4, 5 + 1e-7), (4, 1), (2, 1), (2, 5), (0, 5)]
    >>> G = grasps(U, tol=1e-6, angle_tol=1e-4, kinds="squeeze")
    >>> [([c.vertices for c in g.contacts], g.merged) for g in G if 4.9 < g.width < 5.1]
    [([(2, 3, 6, 7), (1, 0)], 5), ([(0, 1), (7, 6, 3, 2)], 6)]
    """
    angle_tol, kinds, top = _check_args(gripper, angle_tol, kinds, top)
    tol = _check_tol(tol, polygon_or_ropes)
    if hasattr(polygon_or_ropes, "tol") and hasattr(polygon_or_ropes, "vertices"):
        polygon_or_ropes = polygon_or_ropes.vertices  # a record: its polygon
    gripper = _tol_gripper(gripper, tol)
    r = _as_ropes(polygon_or_ropes)
    ctx = _context(r)
    chunk = max(1, int(chunk_size))
    if tol > 0.0 or top is None:
        F, IN, total = _all_rows(ctx, gripper, angle_tol, kinds, chunk, tol)
        if tol > 0.0:
            reps, merged, sets = KT.merge(ctx, F, IN, tol, angle_tol)
            F, IN = F[reps], IN[reps]
            rev = KT.tol_reverse(ctx, F, IN, sets, tol, angle_tol)
            total = F.shape[0]
        else:
            merged, sets = None, None
            rev = KT.exact_reverse_rows(ctx, IN)
        place = KT.placement_ids(rev)
        listed = np.arange(F.shape[0]) if top is None else _first_placements(place, top)
        if top is not None:
            place = np.full(F.shape[0], -1, np.int64)
            place[listed] = np.arange(listed.shape[0])
            ok = rev[listed] >= 0
            place[rev[listed][ok]] = np.flatnonzero(ok)
        return Grasps(ctx, gripper, F, IN, total, angle_tol, kinds, tol=tol, merged=merged,
                      sets=sets, listed=listed, rev=rev, place=place)
    # tol = 0 with top: evaluated in decreasing score bound, while a candidate
    # can still enter the first top placements
    F, IN, total = _pruned_rows(ctx, gripper, angle_tol, kinds, chunk, top)
    place = KT.placement_ids(KT.exact_reverse_rows(ctx, IN))
    listed = _first_placements(place, top)
    F, IN = F[listed], IN[listed]
    k = listed.shape[0]
    # reverses: each evaluated alone, as the enumeration evaluates it
    kept_F, kept_I = [F], [IN]
    RF, RI, who = _evaluate_reverses(ctx, gripper, kinds, IN)
    rv = np.full(k, -1, np.int64)
    if RF.shape[0]:
        rv[who] = k + np.arange(RF.shape[0])
        kept_F.append(RF)
        kept_I.append(RI)
    Fall, Iall = np.concatenate(kept_F), np.concatenate(kept_I)
    revall = np.full(Fall.shape[0], -1, np.int64)
    revall[:k] = rv
    ok = rv >= 0
    revall[rv[ok]] = np.flatnonzero(ok)
    placeall = np.full(Fall.shape[0], -1, np.int64)
    placeall[:k] = np.arange(k)
    placeall[rv[ok]] = np.flatnonzero(ok)
    return Grasps(ctx, gripper, Fall, Iall, total, angle_tol, kinds, tol=0.0,
                  listed=np.arange(k), rev=revall, place=placeall)


def _all_rows(ctx, gripper, angle_tol, kinds, chunk, tol):
    """Every feasible row, best first.  With ``tol > 0``, expansions of width
    <= tol are dropped, and so are grasps whose feasible tip depths span
    ``tol`` or less (their existence is below the data's precision)."""
    parts_F, parts_I = [], []
    for F, IN in _feasible_chunks(ctx, gripper, angle_tol, kinds, chunk):
        parts_F.append(F)
        parts_I.append(IN)
    if parts_F:
        F, IN = np.concatenate(parts_F), np.concatenate(parts_I)
    else:
        F, IN = np.zeros((0, K.N_F)), np.zeros((0, K.N_I), np.int64)
    if tol > 0.0:
        keep = F[:, K.F_TMAX] - F[:, K.F_TMIN] > tol
        F, IN = F[keep], IN[keep]
    if tol > 0.0 and gripper.min_opening <= tol:
        keep = np.array([IN[k, K.I_KIND] != K.EXPANSION or KT.width_above(ctx, F[k], IN[k], tol)
                         for k in range(F.shape[0])], bool)
        F, IN = F[keep], IN[keep]
    o = _order(F, IN)
    return F[o], IN[o], F.shape[0]


def _pruned_rows(ctx, gripper, angle_tol, kinds, chunk, top):
    """The feasible rows, best first, that can be among the first ``top`` jaw
    placements of the full list (a superset of their first rows), found by
    evaluating candidates in decreasing score bound (:mod:`._prune`); the
    count of all is not known (None)."""
    parts_F, parts_I = [np.zeros((0, K.N_F))], [np.zeros((0, K.N_I), np.int64)]
    if top == 0:
        return parts_F[0], parts_I[0], None
    if angle_tol > 0:  # nearly parallel pairs: not bounded, all evaluated
        for mode, a, b in _candidates(ctx, angle_tol, chunk):
            if mode == "tol":
                F, IN = _evaluate(ctx, gripper, kinds, mode, a, b)
                parts_F.append(F)
                parts_I.append(IN)
    kth = None

    def kth_score():
        F, IN = np.concatenate(parts_F), np.concatenate(parts_I)
        o = _order(F, IN)
        F, IN = F[o], IN[o]
        parts_F[:], parts_I[:] = [F], [IN]
        place = KT.placement_ids(KT.exact_reverse_rows(ctx, IN))
        first = _first_placements(place, top)
        if first.shape[0] < top:
            return None
        s = float(F[first[-1], K.F_SCORE])
        keep = F[:, K.F_SCORE] >= s  # the others come after the top-th placement
        parts_F[:], parts_I[:] = [F[keep]], [IN[keep]]
        return s

    kth = kth_score()
    B = bounds(ctx, gripper.mu)
    for klo, batches in B.rounds(max(1024, 16 * top)):
        for mode, a, b in batches:
            for k in range(0, a.shape[0], chunk):
                F, IN = _evaluate(ctx, gripper, kinds, mode, a[k:k + chunk], b[k:k + chunk])
                parts_F.append(F)
                parts_I.append(IN)
        kth = kth_score()
        if kth is not None and kth > B.limit(klo):
            break  # every candidate left scores below the top-th placement
    F, IN = np.concatenate(parts_F), np.concatenate(parts_I)
    o = _order(F, IN)
    return F[o], IN[o], None


def iter_grasps(polygon_or_ropes, gripper: Gripper = _DEFAULT_GRIPPER, *, angle_tol: float = 0.0,
                kinds=KINDS, chunk_size: int = _DEFAULT_CHUNK) -> Iterator[Grasp]:
    """The grasps of :func:`grasps`, generated lazily in enumeration order
    (not sorted by score, but deterministic), holding about ``chunk_size``
    candidates in memory at a time: for outputs too large to keep.

    Examples
    --------
    >>> from convexrope.grasp import iter_grasps
    >>> sum(1 for g in iter_grasps([(0, 0), (4, 0), (4, 2), (0, 2)]) if g.width == 2)
    2
    """
    angle_tol, kinds, _ = _check_args(gripper, angle_tol, kinds, None)
    ctx = _context(_as_ropes(polygon_or_ropes))
    for F, IN in _feasible_chunks(ctx, gripper, angle_tol, kinds, max(1, int(chunk_size))):
        for k in range(F.shape[0]):
            yield _make_grasp(ctx, F[k], IN[k])
