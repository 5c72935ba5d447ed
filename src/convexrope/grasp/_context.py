"""The per-polygon context of the grasp planner: everything about one
:class:`~convexrope.core.result.Ropes` that does not depend on the gripper.

Built once per ``Ropes`` (kept in a weak-key cache, so it lives as long as
the ``Ropes`` does): the polygon bundle, the reachable surfaces (Sec. III),
their exactly sorted palm directions, and the single-vertex arcs.
"""

from __future__ import annotations

import math
import weakref

import numpy as np

from ..config import kernel
from ..core.analysis import ropes as _ropes
from ..core.result import Ropes
from . import _order as KO
from . import _surface_kernels as KS
from . import codes as K
from ._bundles import ArcData, PolygonData, ShadowData, SurfaceData
from .codes import CCW, CW, END_AT_HEAD


def _shadow_data(sh, s1: float, s2: float) -> ShadowData:
    """The shadow bundle, clearances in the kernels' scaled units."""
    return ShadowData(
        vertex=np.ascontiguousarray(sh.vertex, dtype=np.int64),
        edge=np.ascontiguousarray(sh.edge, dtype=np.int64),
        clearance=np.ascontiguousarray(sh.clearance, dtype=np.float64) * s1 * s2,
    )


def _polygon_data(r: Ropes) -> tuple[PolygonData, tuple, tuple]:
    """The polygon bundle of ``r``, and the two power-of-two factors ``(s1,
    s2)`` that brought the largest coordinate into [0.5, 1) and their
    inverses.  Everything in the bundle is in those scaled units, the float
    measures (``PX``, ``PY``, centroid, radius, extent) too: no product
    overflows or underflows at any input scale, and since scaling by a power
    of two is exact, every float result is the caller-unit one times
    ``s1 * s2`` exactly (the shell scales results back)."""
    n = r.n
    P = np.ascontiguousarray(r.vertices, dtype=np.float64)
    PX = np.ascontiguousarray(P[:, 0])
    PY = np.ascontiguousarray(P[:, 1])
    amax = float(np.abs(P).max())
    _, e = math.frexp(amax)
    # two exact power-of-two steps, as the engine does (core.validate), so
    # that subnormal input scales up without overflowing the factor
    s1, s2 = math.ldexp(1.0, -e // 2), math.ldexp(1.0, -e - (-e // 2))
    X = PX * s1 * s2
    Y = PY * s1 * s2
    ar = np.arange(n, dtype=np.int64)
    if r.input_ccw:
        nxt, prv = (ar + 1) % n, (ar - 1) % n
    else:
        nxt, prv = (ar - 1) % n, (ar + 1) % n
    pos = np.empty(n, np.int64)
    walk = np.arange(n) if r.input_ccw else (-np.arange(n)) % n
    pos[(r.start + walk) % n] = np.arange(n)  # CCW position, from the start vertex
    order = np.empty(n, np.int64)
    order[pos] = ar
    closed = np.concatenate([order, order[:1]])
    # part centroid and radius (floats), computed on the scaled coordinates
    # (no product overflows or underflows at any input scale) and scaled
    # back exactly
    x0, y0 = X[0], Y[0]
    xs, ys = X - x0, Y - y0
    xn, yn = np.roll(xs, -1), np.roll(ys, -1)
    cr = xs * yn - xn * ys
    area2 = cr.sum()
    inv1, inv2 = 1.0 / s1, 1.0 / s2
    cgx = float(((xs + xn) * cr).sum() / (3.0 * area2) + x0)
    cgy = float(((ys + yn) * cr).sum() / (3.0 * area2) + y0)
    data = PolygonData(
        X=X, Y=Y, PX=X, PY=Y,
        nxt=np.ascontiguousarray(nxt), prv=np.ascontiguousarray(prv),
        visible=np.ascontiguousarray(r.visible),
        src_c=np.ascontiguousarray(r.ccw_source, dtype=np.int64),
        src_w=np.ascontiguousarray(r.cw_source, dtype=np.int64),
        pos=pos, order=order,
        CX=np.ascontiguousarray(X[closed]), CY=np.ascontiguousarray(Y[closed]),
        hull=np.ascontiguousarray(r.hull, dtype=np.int64),
        cgx=cgx, cgy=cgy,
        radius=float(np.hypot(X - cgx, Y - cgy).max()),
        extent=amax * s1 * s2,
    )
    return data, (s1, s2), (inv1, inv2)


class _Context:
    """Everything about one polygon that does not depend on the gripper.

    Attributes
    ----------
    ropes : Ropes
    n, m : int
        Number of vertices and of surfaces.
    P : PolygonData
        In the kernels' scaled units (see :func:`_polygon_data`).
    scale, unscale : (float, float)
        The two power-of-two factors from the caller's units to the scaled
        ones, and back (two steps each, so that neither overflows).
    S : SurfaceData
    A : ArcData
        The single-vertex arcs.
    order : (m,) int
        Surfaces sorted by exact palm direction (head -> source).
    gid : (m,) int
        Direction group of each surface: equal ids, exactly equal directions.
    """

    def __init__(self, r: Ropes):
        self.ropes = r
        self.n = r.n
        self.P, self.scale, self.unscale = _polygon_data(r)
        P = self.P
        s1, s2 = self.scale
        cs, ws = r.ccw_shadow, r.cw_shadow
        build = kernel(KS.build_surfaces, self.n)
        cols = build(P, _shadow_data(cs, s1, s2), _shadow_data(ws, s1, s2))
        sense = cols[2]
        head = cols[0]
        m = head.shape[0]
        self.m = m
        # tip-limit points of the surfaces (floats, for the angle_tol path)
        pt = np.full((m, 2), np.nan)
        for sn, sh in ((CCW, cs), (CW, ws)):
            sel = np.flatnonzero(sense == sn)
            pt[sel] = sh.point[head[sel]] * s1 * s2
        zero = cols[7] == END_AT_HEAD
        pt[zero, 0] = P.PX[head[zero]]
        pt[zero, 1] = P.PY[head[zero]]
        self.S = S = SurfaceData(*cols, tip=np.ascontiguousarray(pt))
        # palm directions (head -> source), exact order and groups
        X, Y = P.X, P.Y
        h, q = S.head, S.source
        fx, fy, tx, ty = X[h], Y[h], X[q], Y[q]
        self.order = kernel(KO.sort_directions, m)(fx, fy, tx, ty, False, 0.0, 0.0, 0.0, 0.0)
        gid = np.empty(m, np.int64)
        gid[self.order] = kernel(KO.direction_groups, m)(fx, fy, tx, ty, self.order)
        self.gid = gid
        self.A = ArcData(*kernel(KS.vertex_arcs, self.n)(P))
        self._arc_rows = None
        self._bounds = {}

    # -- vertex contacts: for each arc, a cyclic range of sorted surfaces ----
    def arc_rows(self):
        """(rows, lo, count, target, count per arc): arc ``rows[i]`` pairs with
        the surfaces ``target[lo[i] : lo[i] + count[i]]`` (a wrapping range is
        split in two rows); rows are grouped by vertex."""
        if self._arc_rows is None:
            S, A = self.S, self.A
            srt = self.order
            srt_c = np.ascontiguousarray(srt[S.sense[srt] == CCW])
            srt_w = np.ascontiguousarray(srt[S.sense[srt] == CW])
            lo, hi, cnt = kernel(KS.arc_ranges, A.sense.shape[0])(self.P, S, A, srt_c, srt_w)
            target = np.concatenate([srt_c, srt_w])
            base = np.where(A.sense == CCW, srt_c.shape[0], 0)  # ccw arc: cw surfaces
            M = np.where(A.sense == CCW, srt_w.shape[0], srt_c.shape[0])
            wrap = A.wraps & (cnt > 0)
            na = A.vertex.shape[0]
            # first piece: [lo, hi) or [lo, M); second piece (wraps): [0, hi)
            r1 = np.arange(na)
            lo1 = base + lo
            c1 = np.where(wrap, M - lo, cnt)
            r2 = r1[wrap]
            lo2 = base[wrap]
            c2 = hi[wrap]
            rows = np.concatenate([r1, r2])
            los = np.concatenate([lo1, lo2])
            cs = np.concatenate([c1, c2])
            o = np.argsort(rows, kind="stable")
            self._arc_rows = (rows[o], los[o], cs[o], target, cnt)
        return self._arc_rows

    # -- record helpers ---------------------------------------------------
    def chain(self, k: int) -> tuple[int, ...]:
        """Vertices of surface record k, from the palm side to the head."""
        S = self.S
        src = self.P.src_c if S.sense[k] == CCW else self.P.src_w
        out = [int(S.head[k])]
        x = int(S.source[k])
        out.append(x)
        for _ in range(int(S.length[k]) - 2):
            x = int(src[x])
            out.append(x)
        return tuple(out[::-1])


_CONTEXTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _context(r: Ropes) -> _Context:
    """The context of ``r``, built on first use."""
    ctx = _CONTEXTS.get(r)
    if ctx is None:
        ctx = _Context(r)
        _CONTEXTS[r] = ctx
    return ctx


def _as_ropes(polygon_or_ropes) -> Ropes:
    """``polygon_or_ropes`` if it is a ``Ropes``, else its ropes (validated
    by :func:`convexrope.ropes`)."""
    if isinstance(polygon_or_ropes, Ropes):
        return polygon_or_ropes
    return _ropes(polygon_or_ropes)


def _ss_rows(ctx: _Context):
    """For each ccw surface: the slice of cw surfaces with exactly the same
    palm direction (the pairing of Sec. III by sorted directions)."""
    sense, gid = ctx.S.sense, ctx.gid
    cw = np.flatnonzero(sense == K.CW)
    cw = cw[np.argsort(gid[cw], kind="stable")]
    ng = int(gid.max()) + 1 if ctx.m else 0
    lo = np.searchsorted(gid[cw], np.arange(ng), side="left")
    hi = np.searchsorted(gid[cw], np.arange(ng), side="right")
    rows = np.flatnonzero(sense == K.CCW)
    return rows, lo[gid[rows]], hi[gid[rows]] - lo[gid[rows]], cw
