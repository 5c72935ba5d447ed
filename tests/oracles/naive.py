"""Exact brute-force oracle for external visibility, obstructing vertices and
shadow rays of a simple polygon.

Independent of ``convexrope``: pure Python, exact arithmetic only.

Every input coordinate is converted with ``Fraction(value)`` (exact for ints,
floats and Fractions).  Internally all coordinates are multiplied by the least
common multiple of their denominators, so every geometric predicate is
evaluated with Python integers; a uniform positive scaling does not change any
direction, orientation, incidence or ray parameter.  Output coordinates and
squared distances are given back as Fractions in the caller's units.  No
float is used for any decision.

Public API
----------
``oracle(points, check_simple=False) -> dict``   (see ``oracle.__doc__``)
``is_simple(points) -> bool``
``orientation(points) -> +1 | -1``
"""

import numbers
from fractions import Fraction
from math import gcd

__all__ = ["oracle", "is_simple", "orientation", "to_fractions"]


# --------------------------------------------------------------------------
# exact input handling
# --------------------------------------------------------------------------

def _frac(v):
    """Exact Fraction with Python-int numerator/denominator (numpy scalars
    would otherwise leak fixed-width integers into the arithmetic)."""
    if isinstance(v, numbers.Integral):
        return Fraction(int(v))
    try:
        f = Fraction(v)
    except TypeError:
        # e.g. numpy.float32, which is neither a float nor numbers.Rational
        f = Fraction(float(v))
    if type(f.numerator) is not int or type(f.denominator) is not int:
        f = Fraction(int(f.numerator), int(f.denominator))
    return f


def to_fractions(points):
    """List of (Fraction, Fraction) for the input points."""
    return [(_frac(x), _frac(y)) for x, y in points]


def _scaled(F):
    """Integer coordinates = F * L, L = lcm of all denominators."""
    L = 1
    for x, y in F:
        for d in (x.denominator, y.denominator):
            if L % d:
                L = L // gcd(L, d) * d
    X = [x.numerator * (L // x.denominator) for x, _ in F]
    Y = [y.numerator * (L // y.denominator) for _, y in F]
    return X, Y, L


def _area2(X, Y):
    n = len(X)
    s = 0
    for i in range(n):
        k = (i + 1) % n
        s += X[i] * Y[k] - X[k] * Y[i]
    return s


def orientation(points):
    """+1 if the ring is counterclockwise (positive signed area), -1 if
    clockwise.  Raises ValueError for zero signed area."""
    X, Y, _ = _scaled(to_fractions(points))
    a = _area2(X, Y)
    if a == 0:
        raise ValueError("zero signed area")
    return 1 if a > 0 else -1


# --------------------------------------------------------------------------
# simplicity
# --------------------------------------------------------------------------

def _orient(ax, ay, bx, by, cx, cy):
    v = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    return (v > 0) - (v < 0)


def _on_seg(ax, ay, bx, by, cx, cy):
    """c on closed segment ab, given that a, b, c are collinear."""
    return min(ax, bx) <= cx <= max(ax, bx) and min(ay, by) <= cy <= max(ay, by)


def _seg_intersect(ax, ay, bx, by, cx, cy, dx, dy):
    """Closed segments ab and cd share at least one point."""
    o1 = _orient(ax, ay, bx, by, cx, cy)
    o2 = _orient(ax, ay, bx, by, dx, dy)
    o3 = _orient(cx, cy, dx, dy, ax, ay)
    o4 = _orient(cx, cy, dx, dy, bx, by)
    if o1 != o2 and o3 != o4 and o1 * o2 <= 0 and o3 * o4 <= 0:
        if o1 != 0 or o2 != 0:
            return True
    if o1 == 0 and _on_seg(ax, ay, bx, by, cx, cy):
        return True
    if o2 == 0 and _on_seg(ax, ay, bx, by, dx, dy):
        return True
    if o3 == 0 and _on_seg(cx, cy, dx, dy, ax, ay):
        return True
    if o4 == 0 and _on_seg(cx, cy, dx, dy, bx, by):
        return True
    return False


def _is_simple_int(X, Y):
    n = len(X)
    if n < 3:
        return False
    for i in range(n):
        k = (i + 1) % n
        if X[i] == X[k] and Y[i] == Y[k]:
            return False
    # adjacent edges (i-1, i) and (i, i+1) must meet only at vertex i
    for i in range(n):
        a, c = (i - 1) % n, (i + 1) % n
        ux, uy = X[a] - X[i], Y[a] - Y[i]
        vx, vy = X[c] - X[i], Y[c] - Y[i]
        if ux * vy - uy * vx == 0 and ux * vx + uy * vy > 0:
            return False
    # bounding boxes for a cheap prefilter
    bb = []
    for i in range(n):
        k = (i + 1) % n
        bb.append((min(X[i], X[k]), max(X[i], X[k]), min(Y[i], Y[k]), max(Y[i], Y[k])))
    for i in range(n):
        i1 = (i + 1) % n
        x0, x1, y0, y1 = bb[i]
        ax, ay, bx, by = X[i], Y[i], X[i1], Y[i1]
        # edges k > i+1, excluding the edge adjacent through the wrap
        kmax = n - 1 if i == 0 else n
        for k in range(i + 2, kmax):
            u0, u1, v0, v1 = bb[k]
            if u0 > x1 or u1 < x0 or v0 > y1 or v1 < y0:
                continue
            k1 = (k + 1) % n
            if _seg_intersect(ax, ay, bx, by, X[k], Y[k], X[k1], Y[k1]):
                return False
    return True


def is_simple(points):
    """Exact brute-force simplicity test: at least 3 vertices, no zero-length
    edge, adjacent edges share only their common vertex, non-adjacent edges
    are disjoint (closed segments)."""
    if len(points) < 3:
        return False
    X, Y, _ = _scaled(to_fractions(points))
    return _is_simple_int(X, Y)


# --------------------------------------------------------------------------
# hull
# --------------------------------------------------------------------------

def _strict_hull(X, Y):
    """Andrew's monotone chain, corners only, CCW, starting at the
    lexicographically smallest point."""
    idx = sorted(range(len(X)), key=lambda i: (X[i], Y[i]))

    def cross(o, a, b):
        return (X[a] - X[o]) * (Y[b] - Y[o]) - (Y[a] - Y[o]) * (X[b] - X[o])

    lower = []
    for i in idx:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], i) <= 0:
            lower.pop()
        lower.append(i)
    upper = []
    for i in reversed(idx):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], i) <= 0:
            upper.pop()
        upper.append(i)
    return lower[:-1] + upper[:-1]


# --------------------------------------------------------------------------
# the oracle
# --------------------------------------------------------------------------

_ZERO = (0, 0, 0)   # relative angle 0 (the direction towards the CCW neighbour)
_TOP = (2, 0, 0)    # relative angle 2*pi (the same direction, seen from the other side)


def oracle(points, check_simple=False):
    """Brute-force exact answers for a simple polygon.

    ``points``: list of (x, y), either orientation, open ring.  Indices in the
    result are the caller's vertex numbers; edge k joins vertex k and vertex
    (k + 1) % n.

    Returns a dict:

    * ``n``: number of vertices.
    * ``orientation``: +1 (input CCW) or -1 (input CW).
    * ``ccw_next``, ``cw_next``: lists; the geometric CCW / CW neighbour of
      each vertex (walking the boundary with the interior on the left /
      right).
    * ``hull``: strict convex hull corners, CCW, starting at the
      lexicographically smallest vertex (min x, then min y).
    * ``hull_boundary``: sorted indices of all vertices on the hull boundary.
    * ``visible``: list of bool (external visibility by a ray).
    * ``ccw_source``, ``cw_source``: lists of int, -1 for hidden vertices.
    * ``arc``: list; for visible j the pair (u0, u1) of exact Fraction
      vectors (p_src - p_j), u0 towards ccw_source[j], u1 towards
      cw_source[j]; the free directions are the open CCW arc u0 -> u1.
      None for hidden j.
    * ``shadow``: {'ccw': {j: rec}, 'cw': {j: rec}} for visible j, with
      rec = {'edges': set of edge indices, 'point': (Fraction, Fraction) or
      None, 'clearance2': Fraction or None (None = the ray escapes)}, for the
      ray p_j + t (p_j - p_s), t > 0, s the ccw / cw source of j.
    """
    F = to_fractions(points)
    n = len(F)
    if n < 3:
        raise ValueError("need at least 3 vertices")
    X, Y, _L = _scaled(F)
    if check_simple and not _is_simple_int(X, Y):
        raise ValueError("polygon is not simple")
    a2 = _area2(X, Y)
    if a2 == 0:
        raise ValueError("zero signed area")
    orient = 1 if a2 > 0 else -1
    if orient > 0:
        ccw_next = [(i + 1) % n for i in range(n)]
        cw_next = [(i - 1) % n for i in range(n)]
        ccw_edge = list(range(n))
        cw_edge = [(i - 1) % n for i in range(n)]
    else:
        ccw_next = [(i - 1) % n for i in range(n)]
        cw_next = [(i + 1) % n for i in range(n)]
        ccw_edge = [(i - 1) % n for i in range(n)]
        cw_edge = list(range(n))

    hull = _strict_hull(X, Y)
    h = len(hull)
    on_hull = []
    for k in range(n):
        xk, yk = X[k], Y[k]
        for t in range(h):
            a, b = hull[t], hull[(t + 1) % h]
            ax, ay, bx, by = X[a], Y[a], X[b], Y[b]
            if (bx - ax) * (yk - ay) - (by - ay) * (xk - ax) == 0 and \
                    min(ax, bx) <= xk <= max(ax, bx) and min(ay, by) <= yk <= max(ay, by):
                on_hull.append(k)
                break

    visible = [False] * n
    ccw_source = [-1] * n
    cw_source = [-1] * n
    arc = [None] * n
    shadow = {"ccw": {}, "cw": {}}

    rng_n = range(n)
    for j in rng_n:
        px, py = X[j], Y[j]
        nx_, pv_ = ccw_next[j], cw_next[j]
        rx, ry = X[nx_] - px, Y[nx_] - py
        # rotated frame: a = dot(r, v), b = cross(r, v)
        VX = [X[k] - px for k in rng_n]
        VY = [Y[k] - py for k in rng_n]
        A = [rx * VX[k] + ry * VY[k] for k in rng_n]
        B = [rx * VY[k] - ry * VX[k] for k in rng_n]
        maxb = max(abs(b) for b in B) or 1
        K = 2 * maxb.bit_length() + 2
        key = [None] * n
        for k in rng_n:
            if k == j:
                continue
            a, b = A[k], B[k]
            if b > 0:
                key[k] = (0, 1, (-a << K) // b)
            elif b < 0:
                key[k] = (1, 1, (-a << K) // b)
            elif a > 0:
                key[k] = _ZERO
            else:
                key[k] = (1, 0, 0)

        def dkey(a, b, K=K):
            if b > 0:
                return (0, 1, (-a << K) // b)
            if b < 0:
                return (1, 1, (-a << K) // b)
            return _ZERO if a > 0 else (1, 0, 0)

        # closed blocked intervals of relative angle, [0, 2pi]
        iv = [(_ZERO, _ZERO), (key[pv_], key[pv_])]
        for e in rng_n:
            k1, k2 = e, (e + 1) % n
            if k1 == j or k2 == j:
                continue
            c = VX[k1] * VY[k2] - VY[k1] * VX[k2]
            if c < 0:
                k1, k2 = k2, k1
            s, t = key[k1], key[k2]
            if c == 0:
                iv.append((s, s))
            elif s <= t:
                iv.append((s, t))
            else:
                iv.append((s, _TOP))
                iv.append((_ZERO, t))
        iv.sort()
        reach = iv[0][1]
        gaps = []
        for s, t in iv:
            if s > reach:
                gaps.append((reach, s))
            if t > reach:
                reach = t
        if reach < _TOP:
            gaps.append((reach, _TOP))
        if not gaps:
            continue
        if len(gaps) > 1:
            raise AssertionError(
                f"vertex {j}: free set is not a single arc (polygon not simple?)")
        g0, g1 = gaps[0]
        if g1 == _TOP:
            g1 = _ZERO

        def nearest(gk, j=j, key=key, VX=VX, VY=VY):
            best, bd = -1, None
            for k in rng_n:
                if k != j and key[k] == gk:
                    d = VX[k] * VX[k] + VY[k] * VY[k]
                    if bd is None or d < bd:
                        best, bd = k, d
            return best

        s0, s1 = nearest(g0), nearest(g1)
        visible[j] = True
        ccw_source[j] = s0
        cw_source[j] = s1
        fx, fy = F[j]
        arc[j] = ((F[s0][0] - fx, F[s0][1] - fy), (F[s1][0] - fx, F[s1][1] - fy))

        kprev = key[pv_]
        for sense, s, own_edge in (("ccw", s0, ccw_edge[j]), ("cw", s1, cw_edge[j])):
            dx, dy = -VX[s], -VY[s]
            kd = dkey(-A[s], -B[s])
            if kd <= kprev:
                # into the interior, or along an incident edge
                shadow[sense][j] = {"edges": {own_edge}, "point": F[j],
                                    "clearance2": Fraction(0)}
                continue
            bn = bdn = None
            bedges = []
            for e in rng_n:
                e1 = (e + 1) % n
                if e == j or e1 == j:
                    continue   # incident edges meet the ray only at p_j (t = 0)
                ax, ay = VX[e], VY[e]
                ex, ey = VX[e1] - ax, VY[e1] - ay
                den = dx * ey - dy * ex
                if den:
                    tn = ax * ey - ay * ex
                    un = ax * dy - ay * dx
                    if den < 0:
                        den, tn, un = -den, -tn, -un
                    if tn <= 0 or un < 0 or un > den:
                        continue
                else:
                    if ax * dy - ay * dx:
                        continue
                    ta = ax * dx + ay * dy
                    if ta <= 0:
                        continue   # segment behind p_j (p_j is not on it)
                    tb = VX[e1] * dx + VY[e1] * dy
                    tn = min(ta, tb)
                    den = dx * dx + dy * dy
                if bn is None:
                    bn, bdn, bedges = tn, den, [e]
                else:
                    lhs, rhs = tn * bdn, bn * den
                    if lhs < rhs:
                        bn, bdn, bedges = tn, den, [e]
                    elif lhs == rhs:
                        bedges.append(e)
            if bn is None:
                shadow[sense][j] = {"edges": set(), "point": None, "clearance2": None}
                continue
            t = Fraction(bn, bdn)
            ux, uy = fx - F[s][0], fy - F[s][1]
            shadow[sense][j] = {"edges": set(bedges),
                                "point": (fx + t * ux, fy + t * uy),
                                "clearance2": t * t * (ux * ux + uy * uy)}

    return {
        "n": n,
        "orientation": orient,
        "ccw_next": ccw_next,
        "cw_next": cw_next,
        "hull": hull,
        "hull_boundary": on_hull,
        "visible": visible,
        "ccw_source": ccw_source,
        "cw_source": cw_source,
        "arc": arc,
        "shadow": shadow,
    }
