"""The result of the convex rope analysis: :class:`Ropes` and :class:`Shadow`.

Typed, immutable, numpy only.  Turning a result into JSON is the business of
:mod:`convexrope.io` (``convexrope.io.to_json(r)``); finding grasping
surfaces on it that of :mod:`convexrope.grasp` (``convexrope.surfaces(r)``).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Literal, NamedTuple

import numpy as np

Sense = Literal["ccw", "cw"]

#: Names of the work counters of one pass, in the order of the kernels'
#: ``stats`` array (:data:`convexrope.core.rope_pass.STAT_TURNS` ...).
STAT_NAMES = ("turns", "tests", "pushes", "patches", "pocket_edges", "restored", "mapped")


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
class Ropes:  # noqa: PLR0904
    """Convex ropes of a simple polygon.  Build with :func:`convexrope.ropes`.

    Every index is the caller's vertex number; every array is read-only.
    Hidden vertices have -1 sources, NaN arcs, -1 shadow edges and NaN
    clearances.  Index arrays are int32 (int64 from 2**31 vertices on).

    The result is lean: it keeps the vertices, the sources, the visibility
    and per sense and vertex what the shadow ray hit (a kind and an index);
    everything else (arcs, hit points, clearances, the paper's raw arrays) is
    derived from those on first access, with the same floating-point
    operations the engine would use, and cached.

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
    hull : (h,) int
        Strict convex hull corners, CCW, starting at ``start``.
    hull_boundary : (b,) int
        All vertices on the hull boundary (corners and vertices collinear on
        hull edges), CCW, starting at ``start``.
    visible : (n,) bool
        Externally visible vertices: some ray from the vertex reaches
        infinity without meeting the polygon anywhere else.
    ccw_source, cw_source : (n,) int
        The vertex before ``j`` on the CCW (resp. CW) convex rope to ``j``
        (Sec. III); -1 for hidden vertices.  The rays from ``j`` toward them
        bound its free arc; with several vertices on a bounding ray, the
        nearest one.  ``ccw_source[start]`` is the hull vertex before
        ``start`` (the looped tree of Fig. 6).
    raw_ccw_source, raw_cw_source : (n,) int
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
        ``tests`` (the other exact predicates of the patch loop, Fig. 9
        case C), ``pushes`` (stack
        pushes), ``patches`` (path-patching iterations, Fig. 9),
        ``pocket_edges`` (edges examined by the shadow ray shooting),
        ``restored`` (stack positions the fast pass rewrote when restoring
        a replaced chain: at most 2n per pass, ``docs/algorithm.md``; 0
        for ``engine="paper"``) and ``mapped`` (shadows read from the
        pockets' shortest path trees once the box-tree search has spent
        its budget; 0 on every polygon measured, see
        ``docs/algorithm.md``).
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
    _sources: np.ndarray = field(repr=False)  # (2, n): ccw, cw sources
    _partial: np.ndarray = field(repr=False)  # (m, 3): hidden vertex, raw ccw, raw cw
    _hit_kind: np.ndarray = field(repr=False)  # (2, n) int8: -1 hidden, 0..3 as shoot
    _hit_edge: np.ndarray = field(repr=False)  # (2, n): reported edge (vertex for kind 2)
    _inv: tuple = field(repr=False)  # caller coordinates = scaled ones * a * b (exact)
    stats: dict = field(repr=False)
    holes_ignored: int = 0

    # -- stored and derived arrays ----------------------------------------
    @property
    def ccw_source(self) -> np.ndarray:
        return self._sources[0]

    @property
    def cw_source(self) -> np.ndarray:
        return self._sources[1]

    def _raw(self, k: int) -> np.ndarray:
        out = self._sources[k].copy()
        p = self._partial
        out[p[:, 0]] = p[:, 1 + k]
        return _ro(out)

    @functools.cached_property
    def raw_ccw_source(self) -> np.ndarray:
        return self._raw(0)

    @functools.cached_property
    def raw_cw_source(self) -> np.ndarray:
        return self._raw(1)

    @functools.cached_property
    def _scaled(self) -> tuple:
        """The vertices in the engine's power-of-two scaled coordinates
        (exact), where every reported float is computed."""
        a, b = self._inv
        s1 = 1.0 / a
        s2 = 1.0 / b
        V = self.vertices
        return (V[:, 0] * s1 * s2, V[:, 1] * s1 * s2)

    def _arc(self, k: int) -> np.ndarray:
        out = np.full((self.n, 2), np.nan)
        js = np.flatnonzero(self.visible)
        src = self._sources[k][js]
        xs, ys = self._scaled
        dx = xs[src] - xs[js]
        dy = ys[src] - ys[js]
        ln = np.sqrt(dx * dx + dy * dy)
        ln[ln == 0.0] = np.nan  # only on untrusted non-simple input (validate=False)
        out[js, 0] = dx / ln
        out[js, 1] = dy / ln
        return _ro(out)

    @functools.cached_property
    def arc_start(self) -> np.ndarray:
        return self._arc(0)

    @functools.cached_property
    def arc_end(self) -> np.ndarray:
        return self._arc(1)

    def _shadow(self, k: int) -> Shadow:
        n = self.n
        kind = self._hit_kind[k]
        edge = self._hit_edge[k]
        vertex = np.where(kind == 2, edge, -1).astype(edge.dtype)
        point = np.full((n, 2), np.nan)
        clear = np.full(n, np.nan)
        a, b = self._inv
        xs, ys = self._scaled
        V = self.vertices
        clear[kind == 0] = np.inf
        c1 = np.flatnonzero(kind == 1)
        point[c1] = V[c1]
        clear[c1] = 0.0
        c2 = np.flatnonzero(kind == 2)
        c3 = np.flatnonzero(kind == 3)
        c23 = np.concatenate([c2, c3])
        hx = np.empty(c23.size)
        hy = np.empty(c23.size)
        v = edge[c2]
        point[c2] = V[v]
        hx[: c2.size] = xs[v]
        hy[: c2.size] = ys[v]
        # a hit inside edge (e, e1), e its CCW-first end: the intersection of
        # the line (source, j) with it, in floats
        e = edge[c3].astype(np.int64)
        e1 = (e + 1) % n
        if not self.input_ccw:
            e, e1 = e1, e
        s = self._sources[k][c3]
        sx = xs[s]
        sy = ys[s]
        ux = xs[c3] - sx
        uy = ys[c3] - sy
        oa = ux * (ys[e] - sy) - uy * (xs[e] - sx)
        ob = ux * (ys[e1] - sy) - uy * (xs[e1] - sx)
        with np.errstate(invalid="ignore", divide="ignore"):
            tt = oa / (oa - ob)
        tt = np.clip(tt, 0.0, 1.0)
        h3x = xs[e] + tt * (xs[e1] - xs[e])
        h3y = ys[e] + tt * (ys[e1] - ys[e])
        point[c3, 0] = h3x * a * b
        point[c3, 1] = h3y * a * b
        hx[c2.size:] = h3x
        hy[c2.size:] = h3y
        ddx = hx - xs[c23]
        ddy = hy - ys[c23]
        clear[c23] = np.sqrt(ddx * ddx + ddy * ddy) * a * b
        return Shadow(edge, _ro(vertex), _ro(point), _ro(clear))

    @functools.cached_property
    def ccw_shadow(self) -> Shadow:
        return self._shadow(0)

    @functools.cached_property
    def cw_shadow(self) -> Shadow:
        return self._shadow(1)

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

    def _sense_sources(self, sense: Sense) -> np.ndarray:
        if sense == "ccw":
            return self.ccw_source
        if sense == "cw":
            return self.cw_source
        raise ValueError(f"sense must be 'ccw' or 'cw', got {sense!r}")

    def shadow(self, sense: Sense) -> Shadow:
        """The :class:`Shadow` of one sense (``'ccw'`` or ``'cw'``)."""
        self._sense_sources(sense)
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
        src = self._sense_sources(sense)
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
        src = self._sense_sources(sense)
        kids = np.flatnonzero(self.visible)
        return np.stack([kids, src[kids]], axis=1)

    @functools.cached_property
    def arc_angles(self) -> np.ndarray:
        """The free arcs as angles in radians, ``(n, 2)``: start in (-pi, pi]
        (the direction of ``ccw_source``) and end = start + width, with the
        width in (0, 2 pi); NaN for hidden vertices."""
        t0 = np.arctan2(self.arc_start[:, 1], self.arc_start[:, 0])
        t1 = np.arctan2(self.arc_end[:, 1], self.arc_end[:, 0])
        out = np.stack([t0, t0 + np.mod(t1 - t0, 2 * np.pi)], axis=1)
        return _ro(out)

    @property
    def hidden(self) -> np.ndarray:
        """Indices of the vertices that are not externally visible."""
        return np.flatnonzero(~self.visible)
