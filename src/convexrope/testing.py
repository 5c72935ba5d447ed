"""Certificates for :class:`~convexrope.Ropes` results that users can check.

:func:`check_ropes` verifies the invariants the algorithm guarantees, with
exact rational arithmetic on the caller's own coordinates (``Fraction`` of a
float is exact).  It is independent of the kernels: it re-derives each
property from its definition.  Cost: O(n * (h + r)) for the structural checks
(h hull size, r the summed lengths of the rope segments' pockets) and O(n^2)
more with ``full=True``.

Checked invariants
------------------
1. ``hull`` is convex and every vertex lies left of or on each hull edge;
   ``hull_boundary`` holds exactly the vertices on the hull's boundary.
2. Source tree (Figs. 5-6): every visible vertex has both sources, they are
   other vertices, following ``ccw_source`` from a visible vertex walks
   strictly backward in CCW order and reaches ``start``; ``ccw_source[start]``
   is the hull-boundary vertex before ``start``.
3. Ropes are convex (Sec. III): along every rope each turn is a left turn
   (right for CW ropes) or straight.  With ``full=True`` also external: no
   rope segment properly crosses an edge, and each leaves both of its ends
   into the polygon's exterior.  (The paper states externality as "every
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

from .core.result import Ropes
from .errors import CertificateError

__all__ = ["CertificateError", "check_ropes"]


def _orient(p, q, r) -> int:
    v = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    return (v > 0) - (v < 0)


def check_ropes(r: Ropes, *, full: bool = False) -> None:
    """Raise :class:`CertificateError` unless ``r`` satisfies its invariants.

    Examples
    --------
    >>> import convexrope
    >>> from convexrope.testing import check_ropes
    >>> check_ropes(convexrope.ropes([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)]), full=True)
    """
    n = r.n
    P = [(Fraction(float(x)), Fraction(float(y))) for x, y in r.vertices]
    # CCW order position of each vertex, counted from start
    step = 1 if r.input_ccw else -1
    pos = np.empty(n, np.int64)
    pos[(r.start + step * np.arange(n)) % n] = np.arange(n)

    def fail(msg):
        raise CertificateError(msg)

    # 1. hull
    H = r.hull.tolist()
    if not H or H[0] != r.start:
        fail(f"hull must start at the start vertex {r.start}")
    h = len(H)
    for t in range(h):
        a, b = H[t], H[(t + 1) % h]
        if h >= 3 and _orient(P[H[t - 1]], P[a], P[b]) <= 0:
            fail(f"hull corner {a} is not a strict left turn")
    on = set()
    for k in range(n):
        for t in range(h):
            a, b = H[t], H[(t + 1) % h]
            o = _orient(P[a], P[b], P[k])
            if o < 0:
                fail(f"vertex {k} lies outside hull edge ({a}, {b})")
            if o == 0:
                on.add(k)
    if set(r.hull_boundary.tolist()) != on:
        fail("hull_boundary differs from the vertices on the hull boundary")

    vis = r.visible
    hb = r.hull_boundary.tolist()
    for sense, src in (("ccw", r.ccw_source), ("cw", r.cw_source)):
        sgn = 1 if sense == "ccw" else -1
        # 2. tree
        for j in range(n):
            if vis[j] != (src[j] >= 0):
                fail(f"vertex {j}: visibility and {sense} source disagree")
            if vis[j] and src[j] == j:
                fail(f"vertex {j} is its own {sense} source")
        if sense == "ccw" and src[r.start] != hb[-1]:
            fail("ccw_source[start] must be the hull-boundary vertex before start")
        if sense == "cw" and src[r.start] != hb[1 % len(hb)]:
            fail("cw_source[start] must be the hull-boundary vertex after start")
        for j in np.flatnonzero(vis).tolist():
            rope = r.rope(j, sense)
            # positions strictly monotone along the rope
            ps = [int(pos[v]) if sgn > 0 else (n - int(pos[v])) % n for v in rope]
            ps[0] = 0
            if any(ps[t] >= ps[t + 1] for t in range(len(ps) - 1)) and len(rope) > 1:
                fail(f"{sense} rope to {j} is not monotone in {sense} order: {rope}")
            # 3. convex and external
            for t in range(1, len(rope) - 1):
                if sgn * _orient(P[rope[t - 1]], P[rope[t]], P[rope[t + 1]]) < 0:
                    fail(f"{sense} rope to {j} turns the wrong way at {rope[t]}")
            if full and len(rope) >= 2:
                _check_external(P, rope[-2], rope[-1], sense, r.input_ccw, fail)
    # 4. arcs
    for j in np.flatnonzero(vis).tolist():
        for u, s in ((r.arc_start[j], r.ccw_source[j]), (r.arc_end[j], r.cw_source[j])):
            d = np.asarray(r.vertices[s] - r.vertices[j], float)
            d = d / np.hypot(*d)
            if not np.allclose(u, d, rtol=0, atol=1e-12):
                fail(f"vertex {j}: arc vector does not point at its source {s}")
    # 5. shadows
    V = np.asarray(r.vertices, float)
    scale = float(np.abs(V).max()) or 1.0
    for sh, src in ((r.ccw_shadow, r.ccw_source), (r.cw_shadow, r.cw_source)):
        for j in np.flatnonzero(vis).tolist():
            c = sh.clearance[j]
            if np.isinf(c) or c == 0:
                continue
            hpt = sh.point[j]
            d = V[j] - V[src[j]]
            w = hpt - V[j]
            if abs(d[0] * w[1] - d[1] * w[0]) > 1e-9 * scale * (np.hypot(*d) + np.hypot(*w)):
                fail(f"vertex {j}: shadow point is off the ray")
            # the point is a reported float: "beyond" is judged within the same
            # rounding allowance as "on the ray" (the kernel decided it exactly)
            if d @ w <= -1e-9 * scale * np.hypot(*d) or not np.any(w):
                fail(f"vertex {j}: shadow point is not beyond the contact")
            e = sh.edge[j]
            a, b = V[e], V[(e + 1) % n]
            ab = b - a
            ah = hpt - a
            cr = ab[0] * ah[1] - ab[1] * ah[0]
            if abs(cr) > 1e-9 * scale * (np.hypot(*ab) + np.hypot(*ah)) or not (
                -1e-9 <= (ab @ ah) / (ab @ ab) <= 1 + 1e-9
            ):
                fail(f"vertex {j}: shadow point is not on the reported edge {e}")
    # 6. free rays
    if full:
        for j in np.flatnonzero(vis).tolist():
            u0 = (P[r.ccw_source[j]][0] - P[j][0], P[r.ccw_source[j]][1] - P[j][1])
            u1 = (P[r.cw_source[j]][0] - P[j][0], P[r.cw_source[j]][1] - P[j][1])
            d = _mid_direction(u0, u1)
            for k in range(n):
                a, b = k, (k + 1) % n
                if a == j or b == j:
                    continue
                if _ray_meets_segment(P[j], d, P[a], P[b]):
                    fail(f"vertex {j}: the middle of its free arc meets edge {k}")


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


def _check_external(P, a, b, sense, ccw, fail):
    """Rope segment (a, b) is in the closure of the exterior (exact)."""
    n = len(P)
    pa, pb = P[a], P[b]
    for k in range(n):
        c, d = P[k], P[(k + 1) % n]
        o1, o2 = _orient(pa, pb, c), _orient(pa, pb, d)
        o3, o4 = _orient(c, d, pa), _orient(c, d, pb)
        if o1 * o2 < 0 and o3 * o4 < 0:
            fail(f"{sense} rope segment ({a}, {b}) crosses edge {k}")
    for u, w in ((a, b), (b, a)):
        prv, nxt = P[(u - 1) % n], P[(u + 1) % n]
        pu, pw = P[u], P[w]
        # interior wedge at u (either orientation): directions strictly
        # between the two incident edges on the interior side
        if _strictly_inside_wedge(pu, prv, nxt, pw, ccw):
            fail(f"{sense} rope segment ({a}, {b}) enters the interior at {u}")


def _strictly_inside_wedge(pu, prv, nxt, pw, ccw):
    if not ccw:
        prv, nxt = nxt, prv
    # polygon CCW: interior wedge runs CCW from direction nxt to direction prv
    def cross(u, v):
        return u[0] * v[1] - u[1] * v[0]

    a = (nxt[0] - pu[0], nxt[1] - pu[1])
    b = (prv[0] - pu[0], prv[1] - pu[1])
    d = (pw[0] - pu[0], pw[1] - pu[1])
    ab = cross(a, b)
    if ab > 0:
        return cross(a, d) > 0 and cross(d, b) > 0
    if ab < 0:
        return not (cross(b, d) >= 0 and cross(d, a) >= 0)
    return cross(a, d) > 0
