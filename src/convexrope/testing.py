"""Certificates for :class:`~convexrope.Ropes` results that users can check.

:func:`check_ropes` verifies the invariants the algorithm guarantees, with
exact predicates (:mod:`convexrope.core.predicates`) on the result's
power-of-two scaled coordinates (exact), and exact rationals (``Fraction``
of a float is exact) where a float direction cannot be aimed.  It never runs
the rope pass: each global invariant is checked through local conditions
that imply it (a source before its vertex in the sense's order and itself
visible implies that the source walk reaches ``start``; a turn per tree
edge covers every turn of every rope), and "meets no edge" by exact ray
shooting on a box tree of the edges (:mod:`convexrope.core.certify`),
within a budget of work past which the shortest path trees of the hull's
pockets, computed from the polygon alone, confirm the rope segments and
free arcs instead (and a free arc no float direction can be aimed into).
Cost: O(n log h) for the structural checks, and O(n log n) in the worst
case with ``full=True`` (a free arc the trees do not confirm and no float
direction can be aimed into is checked with rationals, O(n) each: never on
the test generators).

Checked invariants
------------------
1. ``hull`` is convex and every vertex lies left of or on each hull edge;
   ``hull_boundary`` holds exactly the vertices on the hull's boundary.
2. Source tree (Figs. 5-6): every visible vertex has both sources, they are
   other vertices, following ``ccw_source`` from a visible vertex walks
   strictly backward in CCW order through visible vertices and reaches
   ``start``; ``ccw_source[start]`` is the hull-boundary vertex before
   ``start``.
3. Ropes are convex (Sec. III): along every rope each turn is a left turn
   (right for CW ropes) or straight.  With ``full=True`` also external: the
   segment from a vertex toward its source meets the polygon first at the
   source (no crossing, no nearer vertex on the bounding ray), and it
   leaves both of its ends into the polygon's exterior.  (The paper states externality as "every
   vertex between the segment's ends in polygon order lies left of it";
   that holds for the hull but not for ropes into spiral pockets, where the
   chain between can wind around the segment, so we check the geometric
   property itself.)
4. Arcs: ``arc_start``/``arc_end`` point from the vertex to its sources.
5. Shadows: the reported hit point lies on the ray beyond the contact and
   on the reported edge (to float accuracy: points are reported in floats).
6. With ``full=True``: for each visible vertex, the ray along the middle
   of its free arc meets no edge except at the vertex itself (exact).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from .config import kernel
from .core import certify as C
from .core import raycast
from .core.result import Ropes
from .errors import CertificateError

__all__ = ["CertificateError", "check_ropes"]


_WHY = {
    C.HULL_TURN: "hull corner {j} is not a strict left turn",
    C.OUTSIDE: "vertex {j} lies outside the hull",
    C.VIS_SOURCE: "vertex {j}: visibility and {sense} source disagree",
    C.SELF_SOURCE: "vertex {j} is its own {sense} source",
    C.HIDDEN_SOURCE: "vertex {j}: its {sense} source is not a visible vertex",
    C.NOT_MONOTONE: "{sense} rope to {j} is not monotone in {sense} order",
    C.WRONG_TURN: "{sense} rope to {j} turns the wrong way at its source",
    C.CROSSES: "{sense} rope segment to {j} meets the polygon before its source",
    C.ENTERS: "{sense} rope segment to {j} enters the interior at an end",
    C.FREE_RAY: "vertex {j}: the middle of its free arc meets an edge",
}


def check_ropes(r: Ropes, *, full: bool = False) -> None:
    """Raise :class:`CertificateError` unless ``r`` satisfies its invariants.

    O(n log h) for the structural checks, and with ``full=True`` one exact
    ray shot per rope segment and per free arc over a box tree of the edges
    (:mod:`convexrope.core.raycast`) until its work passes
    ``raycast.BUDGET`` times n log2 n, then the pockets' shortest path trees
    (:mod:`convexrope.core.spm`): O(n log n) in the worst case (a
    1e5-vertex result is certified in well under a second).

    Examples
    --------
    >>> import convexrope
    >>> from convexrope.testing import check_ropes
    >>> check_ropes(convexrope.ropes([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)]), full=True)
    """
    n = r.n

    def fail(msg):
        raise CertificateError(msg)

    H = np.asarray(r.hull, dtype=np.int64)
    if H.size == 0 or H[0] != r.start:
        fail(f"hull must start at the start vertex {r.start}")
    hb = np.asarray(r.hull_boundary, dtype=np.int64)
    src = np.stack([np.asarray(r.ccw_source, dtype=np.int64),
                    np.asarray(r.cw_source, dtype=np.int64)])
    if src[0, r.start] != hb[-1]:
        fail("ccw_source[start] must be the hull-boundary vertex before start")
    if src[1, r.start] != hb[1 % len(hb)]:
        fail("cw_source[start] must be the hull-boundary vertex after start")
    if np.any((src < -1) | (src >= n)):
        fail("a source is not a vertex index")
    # CCW order position of each vertex, counted from start
    step = 1 if r.input_ccw else -1
    pos = np.empty(n, np.int64)
    pos[(r.start + step * np.arange(n)) % n] = np.arange(n)
    xs, ys = r._scaled
    x = np.append(xs, xs[:1])
    y = np.append(ys, ys[:1])
    vis = np.ascontiguousarray(r.visible, dtype=np.bool_)
    # the box tree's budget, as in the shadow step (docs/algorithm.md)
    budget = raycast.BUDGET * n * max(1, int(n).bit_length())
    code, where, sense, on, und = kernel(C.certify, n)(x, y, bool(r.input_ccw), H, vis, src, pos,
                                            int(r.start), bool(full), budget)
    if code != C.OK:
        fail(_WHY[int(code)].format(j=int(where), sense=("ccw", "cw")[int(sense)]))
    if set(hb.tolist()) != set(np.flatnonzero(on).tolist()):
        fail("hull_boundary differs from the vertices on the hull boundary")
    js = np.flatnonzero(vis)
    # 4. arcs
    V = np.asarray(r.vertices, float)
    for u, s in ((r.arc_start, src[0]), (r.arc_end, src[1])):
        d = V[s[js]] - V[js]
        d = d / np.hypot(d[:, 0], d[:, 1])[:, None]
        bad = ~np.all(np.abs(np.asarray(u)[js] - d) <= 1e-12, axis=1)
        if bad.any():
            j = int(js[np.argmax(bad)])
            fail(f"vertex {j}: arc vector does not point at its source {int(s[j])}")
    # 5. shadows
    scale = float(np.abs(V).max()) or 1.0
    for sh, s in ((r.ccw_shadow, src[0]), (r.cw_shadow, src[1])):
        c = np.asarray(sh.clearance)[js]
        sel = js[~(np.isinf(c) | (c == 0))]
        hpt = np.asarray(sh.point)[sel]
        d = V[sel] - V[s[sel]]
        w = hpt - V[sel]
        nd = np.hypot(d[:, 0], d[:, 1])
        nw = np.hypot(w[:, 0], w[:, 1])
        off = np.abs(d[:, 0] * w[:, 1] - d[:, 1] * w[:, 0]) > 1e-9 * scale * (nd + nw)
        _first(sel, off, fail, "vertex {j}: shadow point is off the ray")
        # the point is a reported float: "beyond" is judged within the same
        # rounding allowance as "on the ray" (the kernel decided it exactly)
        behind = (np.einsum("ij,ij->i", d, w) <= -1e-9 * scale * nd) | ~np.any(w, axis=1)
        _first(sel, behind, fail, "vertex {j}: shadow point is not beyond the contact")
        e = np.asarray(sh.edge)[sel].astype(np.int64)
        A = V[e]
        ab = V[(e + 1) % n] - A
        ah = hpt - A
        cr = ab[:, 0] * ah[:, 1] - ab[:, 1] * ah[:, 0]
        t = np.einsum("ij,ij->i", ab, ah) / np.einsum("ij,ij->i", ab, ab)
        offe = (np.abs(cr) > 1e-9 * scale * (np.hypot(ab[:, 0], ab[:, 1])
                                             + np.hypot(ah[:, 0], ah[:, 1])))
        offe |= ~((t >= -1e-9) & (t <= 1 + 1e-9))
        if offe.any():
            j = int(sel[np.argmax(offe)])
            fail(f"vertex {j}: shadow point is not on the reported edge {int(e[np.argmax(offe)])}")
    # 6. free rays the kernel could not aim with a float direction: exact rationals
    if full:
        und = np.flatnonzero(und)
        if und.size:
            P = [(Fraction(float(a)), Fraction(float(b))) for a, b in r.vertices]
            for j in und.tolist():
                u0 = (P[src[0, j]][0] - P[j][0], P[src[0, j]][1] - P[j][1])
                u1 = (P[src[1, j]][0] - P[j][0], P[src[1, j]][1] - P[j][1])
                d = _mid_direction(u0, u1)
                for k in range(n):
                    a, b = k, (k + 1) % n
                    if a == j or b == j:
                        continue
                    if _ray_meets_segment(P[j], d, P[a], P[b]):
                        fail(f"vertex {j}: the middle of its free arc meets edge {k}")


def _first(sel, bad, fail, msg):
    if bad.any():
        fail(msg.format(j=int(sel[np.argmax(bad)])))


def _mid_direction(u0, u1):
    """A direction strictly inside the open CCW arc from u0 to u1 (exact)."""
    cr = u0[0] * u1[1] - u0[1] * u1[0]
    if cr > 0:
        return _inside(u0, u1)
    if cr < 0:
        # arc longer than pi: the opposite of a direction inside the short arc
        m = _inside(u1, u0)
        return (-m[0], -m[1])
    return (-u0[1], u0[0])  # half-plane: the left normal of u0


def _inside(u0, u1):
    # u0, u1 with cross > 0: any positive combination lies strictly between
    n0 = u0[0] * u0[0] + u0[1] * u0[1]
    n1 = u1[0] * u1[0] + u1[1] * u1[1]
    return (u0[0] * n1 + u1[0] * n0, u0[1] * n1 + u1[1] * n0)


def _ray_meets_segment(o, d, a, b) -> bool:
    """Whether the ray o + t d, t > 0, meets the closed segment [a, b]."""
    def cross(u, v):
        return u[0] * v[1] - u[1] * v[0]

    oa = (a[0] - o[0], a[1] - o[1])
    ob = (b[0] - o[0], b[1] - o[1])
    ca, cb = cross(d, oa), cross(d, ob)
    if ca > 0 and cb > 0 or ca < 0 and cb < 0:
        return False
    if ca == 0 and cb == 0:
        return (d[0] * oa[0] + d[1] * oa[1]) > 0 or (d[0] * ob[0] + d[1] * ob[1]) > 0
    ab = (b[0] - a[0], b[1] - a[1])
    # t = cross(oa, ab) / cross(d, ab), must be > 0
    num, den = cross(oa, ab), cross(d, ab)
    return num * den > 0
