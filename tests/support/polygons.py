"""Random and hand-made simple polygons for tests.

Independent of ``convexrope``.  Every generator takes ``rng`` as either a
``random.Random`` instance or a seed (anything ``random.Random`` accepts) and
is deterministic given it.  Every generator returns a list of (x, y) tuples
(an open ring, no repeated closing point) that is a SIMPLE polygon according to
the exact test ``naive.is_simple``.

Generators
----------
random_star(rng, n, integer=True, radius=1000, center=(0, 0))       -> CCW
two_opt(rng, n, size=1000)                                           -> either
space_partition(rng, n, size=1000)                                   -> either
grid_walk(rng, n, size=None, extra=0)                                -> CCW
degenerate(rng, n, size=6)                                           -> either
near_degenerate(rng, n, size=6)                                      -> either
paper_random(rng)                                                    -> either
comb(teeth, facets)                                                  -> CCW
c_comb(teeth, facets, overhang=False, gap=0.05, tips=1)              -> CCW
radial_coastline(rng, base, densify=0, rough=0.35)                   -> CCW
reorient(rng, pts)   random start vertex, random orientation

``FIXTURES``: name -> list of points (hand-made cases, see bottom of file).
"""

import math
import random

import numpy as np

try:  # works both as ``tests.polygons`` and with tests/ on sys.path
    from . import naive as _naive
except ImportError:  # pragma: no cover
    import naive as _naive

is_simple = _naive.is_simple

__all__ = [
    "random_star", "two_opt", "space_partition", "grid_walk", "degenerate",
    "near_degenerate", "paper_random", "comb", "c_comb", "radial_coastline", "reorient",
    "FIXTURES",
]


def _rng(rng):
    if isinstance(rng, random.Random):
        return rng
    return random.Random(rng)


def reorient(rng, pts):
    """Same polygon with a random start vertex and a random orientation."""
    rng = _rng(rng)
    pts = list(pts)
    if rng.random() < 0.5:
        pts.reverse()
    k = rng.randrange(len(pts))
    return pts[k:] + pts[:k]


def _distinct_points(rng, n, lo, hi):
    if (hi - lo + 1) ** 2 < n:
        raise ValueError(f"grid too small for {n} distinct points")
    seen = set()
    out = []
    while len(out) < n:
        p = (rng.randint(lo, hi), rng.randint(lo, hi))
        if p not in seen:
            seen.add(p)
            out.append(p)
    return out


# --------------------------------------------------------------------------
# random star
# --------------------------------------------------------------------------

def random_star(rng, n, integer=True, radius=1000, center=(0, 0)):
    """Random angles sorted around ``center``, random radii in
    [radius/10, radius].  CCW.  Integer coordinates (rounded) by default."""
    rng = _rng(rng)
    cx, cy = center
    for _ in range(10000):
        ang = sorted(rng.uniform(0.0, 2.0 * math.pi) for _ in range(n))
        pts = []
        for a in ang:
            r = rng.uniform(0.1 * radius, radius)
            x, y = cx + r * math.cos(a), cy + r * math.sin(a)
            if integer:
                x, y = int(round(x)), int(round(y))
            pts.append((x, y))
        if len(set(pts)) == n and is_simple(pts):
            return pts
    raise RuntimeError("random_star: no simple polygon found")


# --------------------------------------------------------------------------
# 2-opt untangling
# --------------------------------------------------------------------------

def _crossing_pairs(T):
    """All pairs (i, k), i < k, of non-adjacent closed edges of the ring T
    (int64 array n x 2) that share a point."""
    n = len(T)
    A = T
    B = np.roll(T, -1, axis=0)
    ax, ay = A[:, 0][:, None], A[:, 1][:, None]
    bx, by = B[:, 0][:, None], B[:, 1][:, None]
    cx, cy = A[:, 0][None, :], A[:, 1][None, :]
    dx, dy = B[:, 0][None, :], B[:, 1][None, :]
    o1 = np.sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))
    o2 = np.sign((bx - ax) * (dy - ay) - (by - ay) * (dx - ax))
    o3 = np.sign((dx - cx) * (ay - cy) - (dy - cy) * (ax - cx))
    o4 = np.sign((dx - cx) * (by - cy) - (dy - cy) * (bx - cx))
    box = ((np.minimum(ax, bx) <= np.maximum(cx, dx)) & (np.minimum(cx, dx) <= np.maximum(ax, bx)) &
           (np.minimum(ay, by) <= np.maximum(cy, dy)) & (np.minimum(cy, dy) <= np.maximum(ay, by)))
    hit = (o1 * o2 <= 0) & (o3 * o4 <= 0) & box
    hit = np.triu(hit, 2)
    hit[0, n - 1] = False
    ii, kk = np.nonzero(hit)
    return list(zip(ii.tolist(), kk.tolist(), strict=True))


def _untangle(rng, pts, max_moves):
    """2-opt moves on a random tour of pts until no two non-adjacent edges
    meet.  Returns the polygon or None."""
    n = len(pts)
    order = list(range(n))
    rng.shuffle(order)
    P = np.array(pts, dtype=np.int64)
    for _ in range(max_moves):
        cr = _crossing_pairs(P[order])
        if not cr:
            poly = [pts[o] for o in order]
            return poly if is_simple(poly) else None
        i, k = cr[rng.randrange(len(cr))]
        order[i + 1:k + 1] = order[i + 1:k + 1][::-1]
    return None


def two_opt(rng, n, size=1000):
    """Random distinct integer points in [0, size]^2 joined in random order,
    then untangled by random 2-opt moves until simple."""
    rng = _rng(rng)
    for _ in range(1000):
        pts = _distinct_points(rng, n, 0, size)
        poly = _untangle(rng, pts, 20 * n * n + 100)
        if poly is not None:
            return poly
    raise RuntimeError("two_opt: no simple polygon found")


# --------------------------------------------------------------------------
# space partitioning
# --------------------------------------------------------------------------

def _side(a, b, p):
    v = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
    return (v > 0) - (v < 0)


def _sp_chain(rng, S, a, b):
    """Chain from a (exclusive) to b (exclusive) through all points of S,
    which lie in a convex region touching a and b."""
    if not S:
        return []
    if len(S) == 1:
        return list(S)
    c = S[rng.randrange(len(S))]
    # line through c and a random interior point m of segment ab,
    # m = (a*(D-w) + b*w) / D; work with D*(coordinates) to stay exact.
    D = 1 << 20
    w = rng.randint(1, D - 1)
    mx = a[0] * (D - w) + b[0] * w
    my = a[1] * (D - w) + b[1] * w

    def side(p):
        v = (mx - c[0] * D) * (p[1] - c[1]) - (my - c[1] * D) * (p[0] - c[0])
        return (v > 0) - (v < 0)

    sa = side(a)
    SA, SB = [], []
    for p in S:
        if p is c:
            continue
        s = side(p)
        if s == 0:
            s = sa if rng.random() < 0.5 else -sa
        (SA if s == sa else SB).append(p)
    return _sp_chain(rng, SA, a, c) + [c] + _sp_chain(rng, SB, c, b)


def space_partition(rng, n, size=1000):
    """Space-partitioning random polygon (Auer & Held): split the point set
    by the line through two random points, then recursively split each half
    by random lines through a random point, joining the chains."""
    rng = _rng(rng)
    for _ in range(1000):
        pts = _distinct_points(rng, n, 0, size)
        i, k = rng.sample(range(n), 2)
        a, b = pts[i], pts[k]
        left, right = [], []
        ok = True
        for t, p in enumerate(pts):
            if t in (i, k):
                continue
            s = _side(a, b, p)
            if s == 0:
                ok = False
                break
            (left if s > 0 else right).append(p)
        if not ok:
            continue
        poly = [a] + _sp_chain(rng, left, a, b) + [b] + _sp_chain(rng, right, b, a)
        if is_simple(poly):
            return poly
    raise RuntimeError("space_partition: no simple polygon found")


# --------------------------------------------------------------------------
# polyomino boundaries on a grid
# --------------------------------------------------------------------------

# the boundary cycle of a unit cell: corner NE, edge E, corner SE, edge S,
# corner SW, edge W, corner NW, edge N   (clockwise)
_RING = [("c", (1, 1)), ("e", (1, 0)), ("c", (1, -1)), ("e", (0, -1)),
         ("c", (-1, -1)), ("e", (-1, 0)), ("c", (-1, 1)), ("e", (0, 1))]


def _can_add(cells, c):
    """Adding closed unit square c to the closed disk `cells` gives a disk iff
    c meets it in a single arc that contains at least one full edge."""
    x, y = c
    occ = {}
    for _kind, (dx, dy) in _RING:
        occ[(dx, dy)] = (x + dx, y + dy) in cells
    cov = []
    for kind, (dx, dy) in _RING:
        if kind == "e":
            cov.append(occ[(dx, dy)])
        else:
            cov.append(occ[(dx, dy)] or occ[(dx, 0)] or occ[(0, dy)])
    if all(cov) or not any(occ[d] for d in ((1, 0), (0, -1), (-1, 0), (0, 1))):
        return False
    runs = sum(1 for i in range(8) if cov[i] and not cov[i - 1])
    return runs == 1


def _boundary(cells):
    """CCW boundary of a polyomino that is a disk, all lattice points."""
    edges = set()
    for (x, y) in cells:
        for e in (((x, y), (x + 1, y)), ((x + 1, y), (x + 1, y + 1)),
                  ((x + 1, y + 1), (x, y + 1)), ((x, y + 1), (x, y))):
            rev = (e[1], e[0])
            if rev in edges:
                edges.remove(rev)
            else:
                edges.add(e)
    nxt = dict(edges)
    assert len(nxt) == len(edges), "pinch point"
    start = min(nxt)
    ring = [start]
    p = nxt[start]
    while p != start:
        ring.append(p)
        p = nxt[p]
    assert len(ring) == len(edges), "not a single boundary cycle"
    return ring


def _grow(rng, size, perimeter, must=None):
    """Random disk polyomino in the size x size cell grid whose perimeter is
    exactly `perimeter` (even, >= 4).  `must`: optional list of cells that
    are put in first (they must form a disk).  Returns a set or None."""
    if must:
        cells = set(must)
    else:
        cells = {(rng.randrange(size), rng.randrange(size))}
    per = _boundary_len(cells)
    steps = 0
    while per != perimeter:
        steps += 1
        if steps > 50 * size * size:
            return None
        front = set()
        for (x, y) in cells:
            for c in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if 0 <= c[0] < size and 0 <= c[1] < size and c not in cells:
                    front.add(c)
        cand = sorted(c for c in front if _can_add(cells, c))
        if not cand:
            return None
        nb = {c: sum((c[0] + dx, c[1] + dy) in cells
                     for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))) for c in cand}
        if per < perimeter:
            up = [c for c in cand if nb[c] == 1]
            if up and rng.random() < 0.7:
                cand = up
        else:
            down = [c for c in cand if nb[c] >= 2]
            if down:
                cand = down
        c = cand[rng.randrange(len(cand))]
        cells.add(c)
        per += 4 - 2 * nb[c]
    return cells


def _boundary_len(cells):
    per = 0
    for (x, y) in cells:
        per += 4 - sum((x + dx, y + dy) in cells for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)))
    return per


def _remove_vertices(rng, poly, n, keep=None):
    """Randomly delete vertices (joining their neighbours) while the polygon
    stays simple, until it has n vertices.  keep(poly) -> bool is an extra
    invariant.  Returns the polygon or None."""
    poly = list(poly)
    while len(poly) > n:
        order = list(range(len(poly)))
        rng.shuffle(order)
        for i in order:
            q = poly[:i] + poly[i + 1:]
            if is_simple(q) and (keep is None or keep(q)):
                poly = q
                break
        else:
            return None
    return poly


def grid_walk(rng, n, size=None, extra=0):
    """Boundary of a random simply connected polyomino on a size x size cell
    grid (coordinates 0..size), keeping ALL boundary lattice points (many
    collinear runs, axis-parallel edges).  The perimeter of a polyomino is
    even: for odd n (or extra > 0) the polyomino is grown to
    n + extra (+1) boundary points and random vertices are removed while the
    polygon stays simple.  CCW, start at the lexicographically smallest
    point."""
    rng = _rng(rng)
    if n < 4:
        raise ValueError("grid_walk needs n >= 4")
    target = n + extra
    if target % 2:
        target += 1
    if size is None:
        size = max(3, int(math.isqrt(target)) + 2)
    for _ in range(200):
        cells = _grow(rng, size, target)
        if cells is None:
            continue
        ring = _boundary(cells)
        if len(ring) > n:
            ring = _remove_vertices(rng, ring, n)
            if ring is None:
                continue
            k = min(range(len(ring)), key=lambda i: ring[i])
            ring = ring[k:] + ring[:k]
        assert is_simple(ring)
        return ring
    raise RuntimeError(f"grid_walk: could not reach {n} vertices on a {size} grid")


# --------------------------------------------------------------------------
# degenerate and near-degenerate polygons
# --------------------------------------------------------------------------

def _leftmost_ties(poly):
    m = min(p[0] for p in poly)
    return sum(1 for p in poly if p[0] == m)


def degenerate(rng, n, size=6):
    """Small integer coordinates 0..size (default 0..6; size is enlarged
    when (size+1)^2 < 1.5 n, e.g. to 0..9 for n = 58): many collinear runs,
    axis-parallel and diagonal edges, rays through vertices, and always at
    least three vertices on the minimum x.  Random start and orientation.

    Two constructions, chosen at random: a polyomino boundary with all
    lattice points (the leftmost column holds a vertical domino, hence >= 3
    leftmost vertices) thinned by random vertex removals (which creates
    diagonal edges), or 2-opt untangling of random lattice points of which
    three or more lie on x = 0."""
    rng = _rng(rng)
    if n < 4:
        raise ValueError("degenerate needs n >= 4")
    while (size + 1) ** 2 < 1.5 * n:   # too many vertices for the grid
        size += 1
    for _ in range(500):
        if rng.random() < 0.6:
            # polyomino + removals
            target = n + rng.randint(0, max(2, n // 2))
            target += target % 2
            y0 = rng.randrange(size - 1)
            must = [(0, y0), (0, y0 + 1)]
            cells = _grow(rng, size, target, must=must)
            if cells is None:
                continue
            ring = _boundary(cells)
            ring = _remove_vertices(rng, ring, n, keep=lambda q: _leftmost_ties(q) >= 3)
            if ring is None:
                continue
        else:
            if n > (size + 1) ** 2:
                continue
            k = rng.randint(3, min(n, size + 1))
            ys = rng.sample(range(size + 1), k)
            pts = [(0, y) for y in ys]
            seen = set(pts)
            while len(pts) < n:
                p = (rng.randint(1, size), rng.randint(0, size))
                if p not in seen:
                    seen.add(p)
                    pts.append(p)
            ring = _untangle(rng, pts, 20 * n * n + 100)
            if ring is None or _leftmost_ties(ring) < 3:
                continue
        if len(ring) == n and is_simple(ring):
            return reorient(rng, ring)
    raise RuntimeError(f"degenerate: no polygon found for n={n}")


def near_degenerate(rng, n, size=6):
    """A ``degenerate`` polygon mapped to floats x -> 0.5 + x/16 (exact), then
    a random subset of coordinates perturbed by k * 2**-53, k in -3..3: tiny
    perturbations of collinear configurations.  Simplicity is checked
    exactly (Fractions); perturbations that break it are retried."""
    rng = _rng(rng)
    base = degenerate(rng, n, size=size)
    base = [(0.5 + x / 16.0, 0.5 + y / 16.0) for x, y in base]
    eps = 2.0 ** -53
    for _ in range(200):
        pts = []
        for x, y in base:
            if rng.random() < 0.5:
                x = x + rng.randint(-3, 3) * eps
            if rng.random() < 0.5:
                y = y + rng.randint(-3, 3) * eps
            pts.append((x, y))
        if len(set(pts)) == n and is_simple(pts):
            return pts
    return base


# --------------------------------------------------------------------------
# Peshkin & Sanderson style random test polygons
# --------------------------------------------------------------------------

def paper_random(rng):
    """A random simple polygon with 53 or 58 vertices (equal chance), integer
    coordinates in 0..1000: 45% random star, 40% 2-opt, 15% space
    partitioning; random start vertex and orientation."""
    rng = _rng(rng)
    n = rng.choice((53, 58))
    u = rng.random()
    if u < 0.45:
        poly = random_star(rng, n, integer=True, radius=500, center=(500, 500))
    elif u < 0.85:
        poly = two_opt(rng, n, size=1000)
    else:
        poly = space_partition(rng, n, size=1000)
    return reorient(rng, poly)


# --------------------------------------------------------------------------
# the comb of Fig. 10
# --------------------------------------------------------------------------

def _arc_base(facets, u):
    """The base block of :func:`comb` and :func:`filleted_comb` (unit ``u``):
    its bottom corners, the faceted upper half circle of radius 1000 u from
    (R, 0) to (-R, 0), and the foot of the comb's spine."""
    R = 1000 * u
    pts = [(-1300 * u, -300 * u), (R, -300 * u)]
    for i in range(facets):
        phi = math.pi * i / (facets - 1)
        if i == 0:
            pts.append((R, 0))
        elif i == facets - 1:
            pts.append((-R, 0))
        else:
            pts.append((int(round(R * math.cos(phi))), int(round(R * math.sin(phi)))))
    pts.append((-1150 * u, 0))
    return pts


def comb(teeth, facets):
    """Deterministic pathological polygon: a comb of `teeth` triangular teeth
    hanging over a faceted convex circular arc of `facets` vertices.

    Layout (unit u, arc radius R = 1000 u, centre (0, 0)):
    a base block whose top is the faceted upper half circle
    (R, 0) .. (-R, 0); a spine on the left (x in [-1300u, -1150u]) rising to a
    horizontal bar (y in [1400u, 1600u]) that reaches over the arc to
    x = 600u; the teeth hang from the bar's underside with their tips on the
    line y = 1060u, 60u above the top of the arc.  The pocket between comb
    and arc opens to the right.  Every tooth tip sees out through the slit
    between the tip line and the arc: one end of its free arc of directions
    is the next tip (or the bar's end), the other is tangent to the arc, so
    its convex rope wraps onto the faceted surface, while the roots between
    the teeth do not touch it; walking along the comb the rope winds onto and
    unwinds from the arc once per tooth.

    Vertex count: 6 + facets + 2 * teeth.  CCW, integer coordinates; u is
    chosen so that the rounded arc stays strictly convex."""
    if teeth < 1 or facets < 2:
        raise ValueError("need teeth >= 1 and facets >= 2")
    u = max(1, (facets * facets) // 400 + 1)
    pts = _arc_base(facets, u)
    xs, xe = -1150 * u, 600 * u
    root_y, tip_y = 1400 * u, 1060 * u
    for k in range(teeth):
        x0 = xs + (xe - xs) * k // teeth
        x1 = xs + (xe - xs) * (2 * k + 1) // (2 * teeth)
        pts.append((x0, root_y))
        pts.append((x1, tip_y))
    pts.append((xe, root_y))
    pts.append((xe, 1600 * u))
    pts.append((-1300 * u, 1600 * u))
    return pts


# --------------------------------------------------------------------------
# named fixtures
# --------------------------------------------------------------------------

FIXTURES = {
    "triangle": [(0, 0), (4, 0), (0, 3)],
    "square": [(0, 0), (2, 0), (2, 2), (0, 2)],
    "convex_hexagon": [(0, 0), (4, -1), (7, 1), (7, 4), (3, 6), (-1, 3)],
    # vertex 1 lies in the middle of the hull edge (0,0)-(2,0)
    "square_collinear": [(0, 0), (1, 0), (2, 0), (2, 2), (0, 2)],
    # a deep U whose top is narrowed to a slot x in (3,5), y in (4,7) by two
    # lips; vertices 5..8 (the cavity corners under the lips and the inner
    # bottom corners) are hidden.  The ray (1,1)->(3,4)->(5,7) grazes two
    # vertices exactly.
    "U": [(0, 0), (8, 0), (8, 7), (5, 7), (5, 4), (7, 4), (7, 1), (1, 1),
          (1, 4), (3, 4), (3, 7), (0, 7)],
    "L": [(0, 0), (4, 0), (4, 1), (1, 1), (1, 4), (0, 4)],
    # a solid arm of width 1 wound one and a half times; the channel between
    # the coils opens at x = 0, 1 < y < 2.  Vertices 6..13 are hidden.
    "spiral": [(0, 0), (7, 0), (7, 7), (0, 7), (0, 2), (5, 2), (5, 5), (2, 5),
               (2, 4), (4, 4), (4, 3), (1, 3), (1, 6), (6, 6), (6, 1), (0, 1)],
    "counterexample_shadow": [(0, 8), (18, 0), (11, 14), (13, 8), (7, 9), (10, 11)],
    "counterexample_stale_angle": [(29, 4), (17, 15), (26, 22), (23, 16), (29, 26),
                                   (0, 27), (30, 0)],
    # four vertices on x = 0: a notch in the left side
    "leftmost_ties": [(0, 0), (4, 0), (4, 4), (0, 4), (0, 3), (2, 2), (0, 1)],
    "comb_small": comb(3, 6),
}


def gear(teeth_per_side=3, body=14, tooth=2, depth=2):
    """A square body with rectangular teeth on every side, 4-fold symmetric
    (so its tooth tips are collinear and opposite flanks exactly parallel)."""
    h = body // 2
    step = body // (2 * teeth_per_side + 1)
    side = [(-h, -h)]
    for k in range(teeth_per_side):
        x = -h + step * (2 * k + 1)
        side += [(x, -h), (x, -h - depth), (x + tooth, -h - depth), (x + tooth, -h)]
    out = []
    for rot in range(4):
        for x, y in side:
            for _ in range(rot):
                x, y = -y, x
            out.append((x, y))
    return out


def filleted_comb(teeth, facets, m):
    """The arc comb of :func:`comb` with filleted, U-shaped teeth: each tooth
    is ``m`` vertices on a half ellipse hanging from the bar.  The flank of
    a U stays on the rope while its bottom wraps the arc, so the arc's chain
    is re-walked under a stack overwritten far above where it was popped
    (the fast pass restores that chain after the flank is unlinked).

    Vertex count: 6 + facets + (m + 1) * teeth.  CCW, integer coordinates."""
    if teeth < 1 or facets < 2 or m < 1:
        raise ValueError("need teeth >= 1, facets >= 2 and m >= 1")
    u = max(1, (facets * facets) // 400 + 1) * 64
    pts = _arc_base(facets, u)
    xs, xe = -1150 * u, 600 * u
    root_y, tip_y = 1400 * u, 1060 * u
    for k in range(teeth):
        x0 = xs + (xe - xs) * k // teeth
        x1 = xs + (xe - xs) * (k + 1) // teeth
        pts.append((x0, root_y))
        cx, ax, ay = (x0 + x1) / 2, (x1 - x0) / 2 * 0.9, root_y - tip_y
        for t in range(m):
            th = math.pi + math.pi * (t + 0.5) / m
            pts.append((int(round(cx + ax * math.cos(th))),
                        int(round(root_y + ay * math.sin(th)))))
    pts += [(xe, root_y), (xe, 1600 * u), (-1300 * u, 1600 * u)]
    return pts


def rect_comb(teeth, w=2, gap=2, h=6, base=2):
    """A bar [0, L] x [0, base] with ``teeth`` rectangular teeth of width w
    and gaps ``gap`` rising to y = base + h.  CCW."""
    L = teeth * w + (teeth - 1) * gap
    top = []
    for k in range(teeth):
        x0 = k * (w + gap)
        top += [(x0, base + h), (x0 + w, base + h)]
        if k < teeth - 1:
            top += [(x0 + w, base), (x0 + w + gap, base)]
    return [(0, 0), (L, 0)] + top[::-1]


def displaced_coastline(n, rng):
    """A coastline-like polygon of at least ``n`` vertices: random midpoint
    displacement from an octagon, every edge split at its midpoint pushed
    sideways by a clipped normal fraction of the edge (kept simple: redrawn
    until the exact simplicity check accepts it)."""
    import convexrope

    while True:
        th = 2.0 * np.pi * np.arange(8) / 8
        P = np.column_stack([np.cos(th), np.sin(th)])
        while len(P) < n:
            d = np.roll(P, -1, axis=0) - P
            s = np.clip(rng.normal(0.0, 0.1, len(P)), -0.2, 0.2)
            M = 0.5 * (P + np.roll(P, -1, axis=0)) + s[:, None] * np.column_stack(
                [-d[:, 1], d[:, 0]])
            Q = np.empty((2 * len(P), 2))
            Q[0::2], Q[1::2] = P, M
            P = Q
        try:
            convexrope.ropes(P)
        except convexrope.InvalidPolygonError:
            continue
        return P


def c_comb(teeth, facets, overhang=False, gap=0.05, tips=1):
    """The C-shaped part of Fig. 10 (float coordinates, CCW, n = facets +
    (tips + 1) teeth + 4): a lower arm whose upper side is a faceted sine
    arch, an upper arm whose underside carries ``teeth`` teeth pointing at
    it, the mouth open to the right.  ``overhang=False``: the tips near one
    line above the arch; ``overhang=True``: every tip vertex ``gap`` above
    the arch, so its rope wraps the arch almost down to it.  ``tips``
    vertices per tooth tip (a blunt tip bulging downwards; with ``overhang``
    a wide blunt tip can cut the arch: check ``is_simple``).  The CCW pass
    walks the arch (right to left), then the teeth (left to right): every
    tip's rope winds onto the arch and the next root's unwinds it."""
    W, H, b, c, a, h = 10.0, 10.0, 1.0, 1.0, 1.0, 5.0

    def arch(x):
        return b + h * math.sin(math.pi * (W - x) / (W - c))

    pts = [(0.0, 0.0), (W, 0.0)]
    for k in range(facets + 1):
        pts.append((W + (c - W) * k / facets, arch(W + (c - W) * k / facets)))
    top = H - a
    pts.append((c, top))
    for k in range(teeth):
        x0 = c + (W - c) * k / teeth
        x1 = c + (W - c) * (k + 1) / teeth
        for m in range(tips):
            f = 0.5 if tips == 1 else 0.3 + 0.4 * m / (tips - 1)
            xt = x0 + (x1 - x0) * f
            if overhang:
                yt = arch(xt) + gap
            else:
                yt = b + h + 0.5 * (top - b - h)
                if tips > 1:
                    yt -= 0.1 * math.sin(math.pi * m / (tips - 1))
            pts.append((xt, yt))
        if k < teeth - 1:
            pts.append((x1, top))
    return pts + [(W, top), (W, H), (0.0, H)]


def radial_coastline(rng, base, densify=0, rough=0.35):
    """A fractal coastline-like polygon: ``base`` radii (rounded up to a
    power of two) by random midpoint displacement over the angle, star-shaped
    about the origin (so simple), then every edge split at its midpoint
    ``densify`` times (collinear runs).  CCW."""
    R = _rng(rng)
    r = [1.0 + 0.3 * R.uniform(-1.0, 1.0) for _ in range(4)]
    amp = 0.3
    while len(r) < base:
        out = []
        for k, rk in enumerate(r):
            mid = 0.5 * (rk + r[(k + 1) % len(r)]) + amp * R.uniform(-1.0, 1.0)
            out += [rk, max(mid, 0.05)]
        r = out
        amp *= rough * 2**0.5
    m = len(r)
    pts = [(rk * math.cos(2 * math.pi * k / m), rk * math.sin(2 * math.pi * k / m))
           for k, rk in enumerate(r)]
    for _ in range(densify):
        q = []
        for k, p in enumerate(pts):
            o = pts[(k + 1) % len(pts)]
            q += [p, (0.5 * (p[0] + o[0]), 0.5 * (p[1] + o[1]))]
        pts = q
    return pts


def generators(scale: float = 1.0) -> dict:
    """The random generators of the differential tests, by name: each takes a
    ``random.Random`` and draws a polygon; ``scale`` shrinks their largest
    sizes (the interpreted-kernel tests use smaller polygons)."""

    def up_to(lo, hi):
        return lo, max(lo, int(hi * scale))

    return {
        "star": lambda R: random_star(R, R.randint(*up_to(3, 60))),
        "star_float": lambda R: random_star(R, R.randint(*up_to(3, 60)), integer=False),
        "two_opt": lambda R: two_opt(R, R.randint(*up_to(3, 40))),
        "space_partition": lambda R: space_partition(R, R.randint(*up_to(3, 60))),
        "grid_walk": lambda R: grid_walk(R, R.randint(*up_to(4, 80))),
        "degenerate": lambda R: degenerate(R, R.randint(*up_to(4, 40))),
        "near_degenerate": lambda R: near_degenerate(R, R.randint(*up_to(4, 25))),
        "paper": lambda R: paper_random(R),
    }
