"""Brute-force exact enumerator of parallel-jaw grasps, for testing.

Independent of ``convexrope`` (it never uses the ropes): pure Python,
integer / Fraction arithmetic for every decision.  It implements the finger
model of ``convexrope.grasps`` directly from its definition:

A finger is a closed half-line F_T = {o + t d : t <= T} on a line L with
approach direction d (from the palm at t = -inf toward the part); T is the
tip.  Walking along L from the palm, the polygon P meets L in components
K_1, K_2, ... (points or segments, in increasing t).  Let tin be the first t
at which L enters the interior of P.  For k = 1, 2, ... the finger that
reaches K_k touches K_1 .. K_k; it is valid while

* K_k starts at or before tin (the finger never enters the interior),
* every touched point with t < tin is touched from one side s of L: P lies
  locally in the closed half-plane on side s (s = +1 left of d: sense
  'ccw'; -1 right: 'cw'), the same s for all,
* (a component that begins exactly at tin counts only if it is a vertex and
  an earlier component fixed s: the tip rests on it.)

Its record: the vertices touched (in t order), the sense, 'edge' (one
component) or 'virtual' (several), and the tip range [start of K_k,
min(start of K_{k+1}, tin)].  Records with one vertex only are single-vertex
contacts; they exist for a continuum of directions, so they are generated
only for the direction of a partner record: vertex v with direction d and
sense s needs both neighbours of v strictly on side s, v convex, and no
point of P before v on L.

Every ordered pair of records of opposite senses with exactly the same
approach direction is then checked against the gripper: the finger lines
differ (width > 0), kind = squeeze when the cw finger lies on the left of the
ccw one, expansion otherwise; min_opening <= width <= max_opening; the tip
ranges overlap: t_min = max(starts) <= t_max = min(ends); with a finite
finger length L, no point of P in the closed strip between the finger lines
lies deeper toward the palm than t_min - L (the palm sweeps that strip).

Public API
----------
``naive_records(points) -> list[dict]``      all surface records
``naive_grasps(points, min_opening=0, max_opening=inf, finger_length=inf,
kinds=('squeeze', 'expansion')) -> list[dict]``
"""

import math
import numbers
from fractions import Fraction
from math import gcd

__all__ = ["naive_records", "naive_grasps", "grasp_key"]


def _frac(v):
    if isinstance(v, numbers.Integral):
        return Fraction(int(v))
    try:
        return Fraction(v)
    except TypeError:
        return Fraction(float(v))


class _Poly:
    """Integer coordinates (the input times the lcm of its denominators)."""

    def __init__(self, points):
        F = [(_frac(x), _frac(y)) for x, y in points]
        L = 1
        for x, y in F:
            for d in (x.denominator, y.denominator):
                L = L // gcd(L, d) * d
        self.S = L
        self.X = [int(x * L) for x, _ in F]
        self.Y = [int(y * L) for _, y in F]
        n = self.n = len(F)
        a2 = sum(self.X[i] * self.Y[(i + 1) % n] - self.X[(i + 1) % n] * self.Y[i]
                 for i in range(n))
        if a2 == 0:
            raise ValueError("zero area")
        self.ori = 1 if a2 > 0 else -1
        if self.ori > 0:
            self.nxt = [(i + 1) % n for i in range(n)]
            self.prv = [(i - 1) % n for i in range(n)]
        else:
            self.nxt = [(i - 1) % n for i in range(n)]
            self.prv = [(i + 1) % n for i in range(n)]

    def p(self, i):
        return self.X[i], self.Y[i]

    def inside(self, px, py):
        """Strict interior test for a rational point not on the boundary."""
        c = False
        n = self.n
        for i in range(n):
            ax, ay = self.X[i], self.Y[i]
            bx, by = self.X[(i + 1) % n], self.Y[(i + 1) % n]
            if (ay > py) != (by > py):
                xi = ax + (py - ay) * Fraction(bx - ax, 1) / (by - ay)
                if xi > px:
                    c = not c
        return c


def _cross(ax, ay, bx, by):
    return ax * by - ay * bx


def _sgn(v):
    return (v > 0) - (v < 0)


def _wedge_in_halfplane(P, v, rx, ry):
    """P near vertex v lies in the closed half-plane of directions making
    an angle in [0, pi] counterclockwise from r."""
    vx, vy = P.p(v)
    a = (P.X[P.nxt[v]] - vx, P.Y[P.nxt[v]] - vy)  # interior wedge: CCW from a to b
    b = (P.X[P.prv[v]] - vx, P.Y[P.prv[v]] - vy)

    def pos(u):
        # 0: along r, 1: strictly inside (0, pi), 2: along -r, 3: outside
        c = _cross(rx, ry, u[0], u[1])
        if c > 0:
            return 1
        if c < 0:
            return 3
        return 0 if rx * u[0] + ry * u[1] > 0 else 2

    pa, pb = pos(a), pos(b)
    if pa == 3 or pb == 3:
        return False
    if pa == 0 or pb == 2:
        return True
    if pa == 2 or pb == 0:
        return False
    return _cross(a[0], a[1], b[0], b[1]) > 0


def _line(P, ox, oy, dx, dy):
    """Components of P on the line o + t d: list of dicts with keys lo, hi
    (Fractions), items [(t, kind, vertex)] with kind 'v' vertex or 'x'
    crossing, gaps [(t0, t1, 'b' boundary side | 'i' interior)]; and tin."""
    n = P.n
    dd = dx * dx + dy * dy
    pts = {}
    segs = []

    def tpar(px, py):
        return Fraction((px - ox) * dx + (py - oy) * dy, dd)

    for e in range(n):
        a, b = e, (e + 1) % n
        ax, ay = P.p(a)
        bx, by = P.p(b)
        ca = _cross(dx, dy, ax - ox, ay - oy)
        cb = _cross(dx, dy, bx - ox, by - oy)
        if ca == 0:
            pts.setdefault(tpar(ax, ay), set()).add(("v", a))
        if cb == 0:
            pts.setdefault(tpar(bx, by), set()).add(("v", b))
        if ca == 0 and cb == 0:
            t0, t1 = tpar(ax, ay), tpar(bx, by)
            # interior lies left of a -> b (ccw polygon); side relative to d
            side = (1 if (bx - ax) * dx + (by - ay) * dy > 0 else -1) * P.ori
            segs.append((min(t0, t1), max(t0, t1), side))
        elif ca * cb < 0:
            s = Fraction(ca, ca - cb)
            xx, yy = ax + s * (bx - ax), ay + s * (by - ay)
            pts.setdefault(tpar(xx, yy), set()).add(("x", e))
    ts = sorted(pts)
    items = []
    for t in ts:
        vs = [v for k, v in pts[t] if k == "v"]
        items.append((t, "v", vs[0]) if vs else (t, "x", None))
    gaps = []
    for i in range(len(ts) - 1):
        t0, t1 = ts[i], ts[i + 1]
        side = None
        for s0, s1, sd in segs:
            if s0 <= t0 and t1 <= s1:
                side = sd
        if side is not None:
            gaps.append((t0, t1, side))
            continue
        tm = (t0 + t1) / 2
        gaps.append((t0, t1, "i" if P.inside(ox + tm * dx, oy + tm * dy) else "o"))
    tin = math.inf
    for t0, _, g in gaps:
        if g == "i":
            tin = t0
            break
    comps = []
    cur = None
    for i, it in enumerate(items):
        if cur is None:
            cur = {"lo": it[0], "hi": it[0], "items": [it], "gaps": []}
        else:
            cur["hi"] = it[0]
            cur["items"].append(it)
        if i < len(gaps) and gaps[i][2] != "o":
            cur["gaps"].append(gaps[i])
        else:
            comps.append(cur)
            cur = None
    return comps, tin


def _side_of_vertex(P, v, dx, dy):
    """Set of sides s in {+1, -1} such that P near v lies in the closed
    half-plane on side s of the line through v with direction d."""
    out = set()
    if _wedge_in_halfplane(P, v, dx, dy):
        out.add(1)
    if _wedge_in_halfplane(P, v, -dx, -dy):
        out.add(-1)
    return out


def _walk(P, ox, oy, dx, dy):
    """Surface records (>= 2 vertices) on the line o + t d, approach d."""
    comps, tin = _line(P, ox, oy, dx, dy)
    recs = []
    sigma = {1, -1}
    verts = []
    for k, c in enumerate(comps):
        if c["lo"] > tin:
            break
        nxt_lo = comps[k + 1]["lo"] if k + 1 < len(comps) else math.inf
        if c["lo"] == tin:
            it = c["items"][0]
            if k == 0 or it[1] != "v" or len(sigma) != 1:
                break
            vs = verts + [it[2]]
            if recs and recs[-1]["end"] == _pt(ox, oy, dx, dy, c["lo"]):
                recs[-1]["end_open"] = True
            recs.append(_rec(P, vs, sigma, k, c["lo"], tin, ox, oy, dx, dy))
            break
        ok = True
        part = []
        for it in c["items"]:
            if it[0] > tin:
                break
            part.append(it)
            if it[0] == tin:
                continue  # the tip may rest there
            if it[1] == "x":
                ok = False
                break
            sigma &= _side_of_vertex(P, it[2], dx, dy)
        if ok:
            for _t0, t1, g in c["gaps"]:
                if t1 > tin:
                    break
                if g == "i":
                    ok = False
                    break
                sigma &= {g}
        if not ok or not sigma:
            break
        verts = verts + [it[2] for it in part if it[1] == "v"]
        if len(verts) >= 2:
            if recs and recs[-1]["end"] == _pt(ox, oy, dx, dy, c["lo"]):
                recs[-1]["end_open"] = True  # this depth belongs to the new record
            recs.append(_rec(P, verts, sigma, k, c["lo"], min(nxt_lo, tin), ox, oy, dx, dy))
        if tin <= c["hi"]:
            break
    return recs


def _pt(ox, oy, dx, dy, t):
    if t == math.inf:
        return None
    return (ox + t * dx, oy + t * dy)


def _rec(P, verts, sigma, k, t0, t1, ox, oy, dx, dy):
    (s,) = sigma
    return {
        "vertices": tuple(verts),
        "sense": "ccw" if s > 0 else "cw",
        "surface": "edge" if k == 0 else "virtual",
        "d": (dx, dy),
        "start": _pt(ox, oy, dx, dy, t0),
        "end": _pt(ox, oy, dx, dy, t1),
        "end_open": False,
        "first": P.p(verts[0]),
        "head": P.p(verts[-1]),
    }


def _records(P):
    seen = set()
    out = []
    for a in range(P.n):
        for b in range(P.n):
            if a == b:
                continue
            dx, dy = P.X[b] - P.X[a], P.Y[b] - P.Y[a]
            g = gcd(abs(dx), abs(dy))
            dx, dy = dx // g, dy // g
            key = (dx, dy, _cross(dx, dy, P.X[a], P.Y[a]))
            if key in seen:
                continue
            seen.add(key)
            out.extend(_walk(P, P.X[a], P.Y[a], dx, dy))
    return out


def naive_records(points):
    """All surface records (contacts of >= 2 vertices), as dicts with keys
    vertices, sense, surface (exact data in integer coordinates too)."""
    return _records(_Poly(points))


def _vertex_record(P, v, dx, dy, s):
    vx, vy = P.p(v)
    for nb in (P.nxt[v], P.prv[v]):
        if s * _cross(dx, dy, P.X[nb] - vx, P.Y[nb] - vy) <= 0:
            return None
    a, b = P.prv[v], P.nxt[v]
    if _cross(vx - P.X[a], vy - P.Y[a], P.X[b] - vx, P.Y[b] - vy) <= 0:  # not convex
        return None
    comps, tin = _line(P, vx, vy, dx, dy)
    if comps[0]["lo"] != 0:
        return None
    t1 = comps[1]["lo"] if len(comps) > 1 else math.inf
    t1 = min(t1, tin)
    end = _pt(vx, vy, dx, dy, t1)
    # open if the finger reaching that depth makes the next record's contact
    nxt = [R for R in _walk(P, vx, vy, dx, dy) if R["start"] == end]
    return {
        "vertices": (v,), "sense": "ccw" if s > 0 else "cw", "surface": "vertex",
        "d": (dx, dy), "start": (vx, vy), "end": end, "end_open": bool(nxt),
        "first": (vx, vy), "head": (vx, vy),
    }


def _dot(p, d):
    return p[0] * d[0] + p[1] * d[1]


def _check_pair(P, A, B, g):
    """A ccw record, B cw record, same direction.  Returns a result dict or
    None."""
    d = A["d"]
    c = _cross(d[0], d[1], B["head"][0] - A["head"][0], B["head"][1] - A["head"][1])
    if c == 0:
        return None
    kind = "squeeze" if c > 0 else "expansion"
    if kind not in g["kinds"]:
        return None
    dd = d[0] * d[0] + d[1] * d[1]
    w2 = Fraction(c * c, dd)  # in integer units squared
    S = P.S
    if w2 < (g["min_opening"] * S) ** 2:
        return None
    if g["max_opening"] != math.inf and w2 > (g["max_opening"] * S) ** 2:
        return None
    tmin = max(_dot(A["start"], d), _dot(B["start"], d))
    ends = [_dot(R["end"], d) for R in (A, B) if R["end"] is not None]
    tmax = min(ends) if ends else math.inf
    if tmin > tmax:
        return None
    for R in (A, B):
        if R["end_open"] and tmin == _dot(R["end"], d):
            return None  # that depth is another grasp
    palm = math.inf
    if g["finger_length"] != math.inf:
        ca = _cross(d[0], d[1], A["head"][0], A["head"][1])
        cb = _cross(d[0], d[1], B["head"][0], B["head"][1])
        lo, hi = min(ca, cb), max(ca, cb)
        lam = None
        for v in range(P.n):
            cv = _cross(d[0], d[1], P.X[v], P.Y[v])
            if lo <= cv <= hi:
                x = _dot(P.p(v), d)
                lam = x if lam is None or x < lam else lam
            w = P.nxt[v]
            cw_ = _cross(d[0], d[1], P.X[w], P.Y[w])
            for bound in (lo, hi):
                if (cv - bound) * (cw_ - bound) < 0:
                    s = Fraction(bound - cv, cw_ - cv)
                    px = P.X[v] + s * (P.X[w] - P.X[v])
                    py = P.Y[v] + s * (P.Y[w] - P.Y[v])
                    x = _dot((px, py), d)
                    lam = x if lam is None or x < lam else lam
        Ld = g["finger_length"] * S  # finger length in integer units
        diff = tmin - lam
        if diff > 0 and diff * diff > Ld * Ld * dd:
            return None
        palm = float(lam) / math.sqrt(dd) + float(Ld)
    ref = min(_dot(A["first"], d), _dot(B["first"], d))
    nd = math.sqrt(dd)
    tmax_f = float(tmax) / nd if tmax != math.inf else math.inf
    tmax_f = min(tmax_f, palm)
    return {
        "kind": kind,
        "width": math.sqrt(float(w2)) / S,
        "depth": (float(tmin - ref) / nd / S, (tmax_f - float(ref) / nd) / S),
        "approach": (d[0] / nd, d[1] / nd),
        "contacts": (A, B),
    }


def grasp_key(c0_vertices, c0_surface, c1_vertices, c1_surface):
    return (tuple(c0_vertices), c0_surface, tuple(c1_vertices), c1_surface)


def naive_grasps(points, min_opening=0, max_opening=math.inf, finger_length=math.inf,
                 kinds=("squeeze", "expansion")):
    """Every grasp, as a dict keyed by :func:`grasp_key` of its contacts
    (contact 0 the ccw one) -> {kind, width, depth, approach, contacts}."""
    P = _Poly(points)
    g = {
        "min_opening": _frac(min_opening),
        "max_opening": math.inf if max_opening == math.inf else _frac(max_opening),
        "finger_length": math.inf if finger_length == math.inf else _frac(finger_length),
        "kinds": tuple(kinds),
    }
    recs = _records(P)
    out = {}

    def add(A, B):
        res = _check_pair(P, A, B, g)
        if res is not None:
            k = grasp_key(A["vertices"], A["surface"], B["vertices"], B["surface"])
            assert k not in out, k
            out[k] = res

    ccw = [R for R in recs if R["sense"] == "ccw"]
    cw = [R for R in recs if R["sense"] == "cw"]
    for A in ccw:
        for B in cw:
            da, db = A["d"], B["d"]
            if _cross(da[0], da[1], db[0], db[1]) == 0 and _dot(da, db) > 0:
                add(A, dict(B, d=da))
    for R in recs:
        s = -1 if R["sense"] == "ccw" else 1
        for v in range(P.n):
            if v in R["vertices"]:
                continue
            V = _vertex_record(P, v, R["d"][0], R["d"][1], s)
            if V is None:
                continue
            if R["sense"] == "ccw":
                add(R, V)
            else:
                add(V, R)
    return out
