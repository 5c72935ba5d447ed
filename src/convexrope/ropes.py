"""The public result object of the convex rope analysis."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, NamedTuple

import numpy as np

from . import _kernels as K
from ._validate import Prepared, prepare

Sense = Literal["ccw", "cw"]

_STAT_NAMES = ("turns", "tests", "pushes", "patches", "pocket_edges")


class Shadow(NamedTuple):
    """Where the ray from a contact's source through the contact first meets
    the polygon again (Sec. III, Fig. 7), for one sense, per vertex.

    Attributes
    ----------
    edge : (n,) int64
        Edge ``k`` (vertices ``k``, ``(k+1) % n``) containing the first hit;
        when the hit is a vertex ``v``, the edge reported is ``v`` (the one
        that starts at ``v`` in the caller's numbering).  When the clearance
        is 0 it is the edge from the contact to its CCW neighbour (CCW sense)
        or to its CW neighbour (CW sense).  -1 if the ray escapes or the
        vertex is hidden.
    vertex : (n,) int64
        The hit vertex when the first hit is a vertex, else -1.
    point : (n, 2) float64
        The first hit; NaN if the ray escapes or the vertex is hidden.
    clearance : (n,) float64
        Distance from the contact to the hit; ``inf`` if the ray escapes,
        ``0`` if it enters the polygon at the contact, NaN if hidden.
    """

    edge: np.ndarray
    vertex: np.ndarray
    point: np.ndarray
    clearance: np.ndarray


def _ro(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Ropes:
    """Convex ropes of a simple polygon.  Build with :func:`convexrope.ropes`.

    Every index is the caller's vertex number; every array is read-only.
    Hidden vertices have -1 sources, NaN arcs, -1 shadow edges and NaN
    clearances.

    Attributes
    ----------
    vertices : (n, 2) float64
        The polygon as given (a repeated closing point removed).
    n : int
        Number of vertices.
    input_ccw : bool
        Whether the caller's vertex order is counterclockwise.
    start : int
        The lexicographically smallest vertex (min x, then min y): vertex 0
        of the paper, where every rope starts.
    hull : (h,) int64
        Strict convex hull corners, CCW, starting at ``start``.
    hull_boundary : (b,) int64
        All vertices on the hull boundary (corners and vertices collinear on
        hull edges), CCW, starting at ``start``.
    visible : (n,) bool
        Externally visible vertices: some ray from the vertex reaches
        infinity without meeting the polygon anywhere else.
    ccw_source, cw_source : (n,) int64
        The vertex before ``j`` on the CCW (resp. CW) convex rope to ``j``
        (Sec. III); -1 for hidden vertices.  The rays from ``j`` toward them
        bound its free arc; with several vertices on a bounding ray, the
        nearest one.  ``ccw_source[start]`` is the hull vertex before
        ``start`` (the looped tree of Fig. 6).
    raw_ccw_source, raw_cw_source : (n,) int64
        The paper's source arrays as the algorithm leaves them, including
        the partial ropes it leaves on some hidden vertices.
    arc_start, arc_end : (n, 2) float64
        Unit vectors toward ``ccw_source`` and ``cw_source``: the free
        directions of ``j`` are the open arc running counterclockwise from
        ``arc_start`` to ``arc_end``.
    arc_angles : (n, 2) float64
        The same arc as angles in radians: start in (-pi, pi] and end =
        start + width, with width in (0, 2 pi).
    ccw_shadow, cw_shadow : Shadow
        The shadow of the ray from the CCW (resp. CW) source through ``j``.
    stats : dict
        Work counters per pass (``ccw``, ``cw``, ``shadow``): ``turns``
        (calls of the paper's CCW function; the paper reports about 8n),
        ``predicates`` (exact predicate evaluations), ``pushes`` (stack
        pushes), ``patches`` (path-patching iterations, Fig. 9) and
        ``pocket_edges`` (edges examined by the shadow ray shooting).
    holes_ignored : int
        Interior rings of a shapely Polygon input; holes cannot change what
        is visible or reachable from outside, so they are ignored.
    """

    vertices: np.ndarray
    n: int
    input_ccw: bool
    start: int
    hull: np.ndarray
    hull_boundary: np.ndarray
    visible: np.ndarray
    ccw_source: np.ndarray
    cw_source: np.ndarray
    raw_ccw_source: np.ndarray
    raw_cw_source: np.ndarray
    arc_start: np.ndarray
    arc_end: np.ndarray
    arc_angles: np.ndarray
    ccw_shadow: Shadow
    cw_shadow: Shadow
    stats: dict = field(repr=False)
    holes_ignored: int = 0

    # -- derived views ---------------------------------------------------
    def __repr__(self) -> str:
        return (
            f"Ropes(n={self.n}, hull={len(self.hull)} corners, "
            f"visible={int(self.visible.sum())}/{self.n})"
        )

    def _check_vertex(self, j: int) -> int:
        j = int(j)
        if not -self.n <= j < self.n:
            raise IndexError(f"vertex {j} is out of range for a polygon of {self.n} vertices")
        return j % self.n

    def _sources(self, sense: Sense) -> np.ndarray:
        if sense == "ccw":
            return self.ccw_source
        if sense == "cw":
            return self.cw_source
        raise ValueError(f"sense must be 'ccw' or 'cw', got {sense!r}")

    def shadow(self, sense: Sense) -> Shadow:
        """The :class:`Shadow` of one sense (``'ccw'`` or ``'cw'``)."""
        self._sources(sense)
        return self.ccw_shadow if sense == "ccw" else self.cw_shadow

    def rope(self, j: int, sense: Sense = "ccw") -> list[int]:
        """The convex rope to ``j``: its vertices from ``start`` to ``j``.

        The CCW rope visits vertices in CCW order (Sec. III, Fig. 3); the CW
        rope in CW order.  Raises ``ValueError`` for a hidden vertex.

        Examples
        --------
        >>> import convexrope
        >>> r = convexrope.ropes([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)])
        >>> r.rope(3, "ccw"), r.rope(3, "cw")
        ([0, 1, 2, 3], [0, 4, 3])
        """
        j = self._check_vertex(j)
        src = self._sources(sense)
        if not self.visible[j]:
            raise ValueError(f"vertex {j} is not externally visible: it has no convex rope")
        path = [j]
        while path[-1] != self.start:
            path.append(int(src[path[-1]]))
            if len(path) > self.n + 1:  # pragma: no cover - invariant guard
                raise RuntimeError("source tree has a cycle off the hull")
        return path[::-1]

    def cardioid_hull(self, j: int) -> list[int]:
        """The cardioid hull of ``j`` (Fig. 4): the CCW rope to ``j`` followed by
        the CW rope back to ``start``, as an open ring of vertex indices.  For a
        vertex on the convex hull it is the hull boundary."""
        j = self._check_vertex(j)
        if j == self.start or (j in set(self.hull_boundary.tolist())):
            return self.hull_boundary.tolist()
        ccw = self.rope(j, "ccw")
        cw = self.rope(j, "cw")
        return ccw + cw[::-1][1:-1]

    def tree(self, sense: Sense = "ccw") -> np.ndarray:
        """The looped source tree (Figs. 5-6) as ``(m, 2)`` rows ``(child, parent)``
        for every visible vertex; the loop runs around the hull."""
        src = self._sources(sense)
        kids = np.flatnonzero(self.visible)
        return np.stack([kids, src[kids]], axis=1)

    @property
    def hidden(self) -> np.ndarray:
        """Indices of the vertices that are not externally visible."""
        return np.flatnonzero(~self.visible)

    def to_dict(self) -> dict:
        """A JSON-ready dict (lists, floats; ``None`` for NaN/absent, ``"inf"``
        for an infinite clearance)."""

        def fl(a):
            out = []
            for v in np.asarray(a, dtype=float).ravel().tolist():
                out.append(None if v != v else ("inf" if v == float("inf") else v))
            return out

        def pts(a):
            return [None if np.isnan(p).any() else [float(p[0]), float(p[1])] for p in a]

        d = {
            "n": self.n,
            "input_ccw": self.input_ccw,
            "start": self.start,
            "hull": self.hull.tolist(),
            "hull_boundary": self.hull_boundary.tolist(),
            "visible": self.visible.tolist(),
            "ccw_source": self.ccw_source.tolist(),
            "cw_source": self.cw_source.tolist(),
            "arc_angles": [
                None if np.isnan(a).any() else [float(a[0]), float(a[1])]
                for a in self.arc_angles
            ],
        }
        for name, sh in (("ccw_shadow", self.ccw_shadow), ("cw_shadow", self.cw_shadow)):
            d[name] = {
                "edge": sh.edge.tolist(),
                "vertex": sh.vertex.tolist(),
                "point": pts(sh.point),
                "clearance": fl(sh.clearance),
            }
        d["stats"] = self.stats
        d["holes_ignored"] = self.holes_ignored
        return d


def _stats_dict(a: np.ndarray) -> dict:
    return {name: int(a[k]) for k, name in enumerate(_STAT_NAMES)}


def ropes(vertices, *, validate: bool = True) -> Ropes:
    """Convex ropes, external visibility and shadows of a simple polygon.

    Parameters
    ----------
    vertices : array_like (n, 2), sequence of pairs, or shapely Polygon/LinearRing
        A simple polygon, either orientation, any start vertex, open or
        closed (a repeated first point at the end is dropped).  Of a shapely
        Polygon only the exterior ring is used (holes cannot affect external
        visibility; their number is kept in ``holes_ignored``).
    validate : bool, default True
        Check that the ring is simple (exact, O(n log n)).  With ``False``
        that check is skipped (for trusted input); coercion, finiteness,
        repeated vertices and orientation are always checked.

    Returns
    -------
    Ropes

    Raises
    ------
    InvalidPolygonError
        If the input is not a valid simple polygon; the message names the
        fault and the vertex or edge indices.

    Examples
    --------
    >>> import convexrope
    >>> r = convexrope.ropes([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)])
    >>> r.hull.tolist(), r.visible.tolist()
    ([0, 1, 2, 4], [True, True, True, True, True])
    >>> r.ccw_source.tolist(), r.cw_source.tolist()
    ([4, 0, 1, 2, 0], [1, 2, 0, 4, 3])
    >>> float(r.ccw_shadow.clearance[3])
    0.0
    """
    prep = prepare(vertices, validate=validate)
    return _analyse(prep)


def _analyse(prep: Prepared) -> Ropes:
    n = prep.n
    order = prep.order
    st_ccw = np.zeros(K.N_STATS, np.int64)
    st_cw = np.zeros(K.N_STATS, np.int64)
    st_sh = np.zeros(K.N_STATS, np.int64)
    src_p, hull_p = K.rope_pass(prep.x, prep.y, st_ccw)
    src_q, _ = K.rope_pass(prep.xq, prep.yq, st_cw)

    ar = np.arange(n, dtype=np.int64)
    qi = (n - ar) % n  # internal index p <-> mirrored index q = (n - p) % n
    ccw_i = src_p[:n] % np.int64(max(n, 1))
    ccw_i = np.where(src_p[:n] >= 0, ccw_i, -1)
    cw_raw = src_q[qi]  # Q-index source of Q-vertex q(p)
    cw_i = np.where(cw_raw >= 0, (n - cw_raw) % n, -1)
    vis_i = (ccw_i >= 0) & (cw_i >= 0)

    # caller numbering
    def to_caller_idx(a_int):
        out = np.full(n, -1, np.int64)
        ok = a_int >= 0
        out[order[ok]] = order[a_int[ok]]
        return out

    visible = np.zeros(n, bool)
    visible[order] = vis_i
    raw_ccw = to_caller_idx(ccw_i)
    raw_cw = to_caller_idx(cw_i)
    ccw_source = np.where(visible, raw_ccw, -1)
    cw_source = np.where(visible, raw_cw, -1)

    hb = order[hull_p]
    hp = prep.x[hull_p], prep.y[hull_p]
    m = hull_p.shape[0]
    corner = np.ones(m, bool)
    if m >= 3:
        from ._predicates import orient

        for t in range(m):
            a, b, c = hull_p[t - 1], hull_p[t], hull_p[(t + 1) % m]
            corner[t] = orient(prep.x, prep.y, a, b, c) != 0
    del hp
    hull = hb[corner]

    # arcs
    P = prep.points
    arc_start = np.full((n, 2), np.nan)
    arc_end = np.full((n, 2), np.nan)
    arc_angles = np.full((n, 2), np.nan)
    vj = np.flatnonzero(visible)
    if vj.size:
        u0 = P[ccw_source[vj]] - P[vj]
        u1 = P[cw_source[vj]] - P[vj]
        u0 = u0 / np.hypot(u0[:, 0], u0[:, 1])[:, None]
        u1 = u1 / np.hypot(u1[:, 0], u1[:, 1])[:, None]
        arc_start[vj] = u0
        arc_end[vj] = u1
        t0 = np.arctan2(u0[:, 1], u0[:, 0])
        t1 = np.arctan2(u1[:, 1], u1[:, 0])
        width = np.mod(t1 - t0, 2 * np.pi)
        arc_angles[vj, 0] = t0
        arc_angles[vj, 1] = t0 + width

    # shadows (our exact replacement for the paper's shadow array)
    js = np.flatnonzero(vis_i).astype(np.int64)
    s_ccw = ccw_i[js]
    s_cw = cw_i[js]
    kind_c, idx_c = K.shoot_all(prep.x, prep.y, js, s_ccw, s_cw, st_sh)
    jq = (n - js) % n
    kind_w, idx_w = K.shoot_all(
        prep.xq, prep.yq, jq, (n - s_cw) % n, (n - s_ccw) % n, st_sh
    )
    # map CW results from the mirrored polygon back to internal indices
    idx_w_p = idx_w.copy()
    vmask = kind_w == 2
    idx_w_p[vmask] = (n - idx_w[vmask]) % n
    emask = kind_w == 3
    idx_w_p[emask] = (n - idx_w[emask] - 1) % n
    zmask = kind_w == 1
    idx_w_p[zmask] = (js[zmask] - 1) % n

    def build_shadow(kind, idx, src_int):
        edge = np.full(n, -1, np.int64)
        vertex = np.full(n, -1, np.int64)
        point = np.full((n, 2), np.nan)
        clear = np.full(n, np.nan)
        cj = order[js]  # caller index of each contact
        # internal edge e -> caller edge index
        def cedge(e):
            return order[e] if prep.input_ccw else order[(e + 1) % n]

        k0 = kind == 0
        clear[cj[k0]] = np.inf
        k1 = kind == 1
        edge[cj[k1]] = cedge(idx[k1])
        point[cj[k1]] = P[cj[k1]]
        clear[cj[k1]] = 0.0
        k2 = kind == 2
        hv = order[idx[k2]]
        edge[cj[k2]] = hv
        vertex[cj[k2]] = hv
        point[cj[k2]] = P[hv]
        k3 = kind == 3
        e = idx[k3]
        edge[cj[k3]] = cedge(e)
        if k3.any():
            S = P[order[src_int[k3]]]
            J = P[cj[k3]]
            A = P[order[e]]
            B = P[order[(e + 1) % n]]
            d = J - S
            oa = d[:, 0] * (A[:, 1] - S[:, 1]) - d[:, 1] * (A[:, 0] - S[:, 0])
            ob = d[:, 0] * (B[:, 1] - S[:, 1]) - d[:, 1] * (B[:, 0] - S[:, 0])
            t = np.clip(oa / (oa - ob), 0.0, 1.0)
            point[cj[k3]] = A + t[:, None] * (B - A)
        kk = k2 | k3
        diff = point[cj[kk]] - P[cj[kk]]
        clear[cj[kk]] = np.hypot(diff[:, 0], diff[:, 1])
        return Shadow(_ro(edge), _ro(vertex), _ro(point), _ro(clear))

    ccw_shadow = build_shadow(kind_c, idx_c, s_ccw)
    cw_shadow = build_shadow(kind_w, idx_w_p, s_cw)

    stats = {"ccw": _stats_dict(st_ccw), "cw": _stats_dict(st_cw), "shadow": _stats_dict(st_sh)}
    start = int(order[0])
    return Ropes(
        vertices=prep.points,
        n=n,
        input_ccw=prep.input_ccw,
        start=start,
        hull=_ro(hull.astype(np.int64)),
        hull_boundary=_ro(hb.astype(np.int64)),
        visible=_ro(visible),
        ccw_source=_ro(ccw_source),
        cw_source=_ro(cw_source),
        raw_ccw_source=_ro(raw_ccw),
        raw_cw_source=_ro(raw_cw),
        arc_start=_ro(arc_start),
        arc_end=_ro(arc_end),
        arc_angles=_ro(arc_angles),
        ccw_shadow=ccw_shadow,
        cw_shadow=cw_shadow,
        stats=stats,
        holes_ignored=prep.holes,
    )
