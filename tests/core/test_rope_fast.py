"""The searches of the fast rope pass against brute force (``docs/algorithm.md``).

:mod:`convexrope.core.rope_fast` jumps over stretches of the stack only where
lemmas about *convex runs* (paths turning left or straight on at every
vertex, by less than pi in all) certify the paper pass's decisions; the
searches are in :mod:`convexrope.core._runs`.  Here the run starts, the
lemmas, the soundness and the reach of the galloping search (the fan
search of Lemma 3 included) and the straight stretches are checked
against exact integer brute force on random runs, chains that are not runs
and random query points, lines and case-B marks.  The whole pass is
compared with the paper's in ``test_engines.py``.
"""

from __future__ import annotations

import math
import random

import numpy as np
import pytest

from convexrope.core._runs import _conv_at, _gallop, _last_on_side, _right, _straight


def orient(a, b, c):
    d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (d > 0) - (d < 0)


def cross(a, b, c, d):
    v = (b[0] - a[0]) * (d[1] - c[1]) - (b[1] - a[1]) * (d[0] - c[0])
    return (v > 0) - (v < 0)


def dot(a, b, c, d):
    return (b[0] - a[0]) * (d[0] - c[0]) + (b[1] - a[1]) * (d[1] - c[1])


def is_run(pts):
    """Exact: every interior turn left or straight on, and every segment
    less than pi from the first (so the total turning is below pi)."""
    for k in range(1, len(pts) - 1):
        o = orient(pts[k - 1], pts[k], pts[k + 1])
        if o < 0 or (o == 0 and dot(pts[k - 1], pts[k], pts[k], pts[k + 1]) <= 0):
            return False
    for k in range(2, len(pts)):
        c = cross(pts[0], pts[1], pts[k - 1], pts[k])
        if c < 0 or (c == 0 and dot(pts[0], pts[1], pts[k - 1], pts[k]) <= 0):
            return False
    return True


def arc_run(R, m, span=None, radius=None):
    """A convex run of ``m`` distinct integer points on a circle arc
    (counterclockwise, turning less than pi), or fewer if rounding merged
    some; collinear steps appear when the radius is small."""
    radius = radius or R.choice([6, 40, 10**6])
    span = span or R.uniform(0.2, 0.98) * math.pi
    t0 = R.uniform(0, 2 * math.pi)
    th = sorted(R.uniform(0, span) for _ in range(m))
    pts = []
    for t in th:
        p = (round(radius * math.cos(t0 + t)), round(radius * math.sin(t0 + t)))
        if not pts or p != pts[-1]:
            pts.append(p)
    while len(pts) > 2 and not is_run(pts):
        pts.pop()
    return pts


def arrays(chain, extra=()):
    """Coordinate arrays with the chain as vertices 0.., then ``extra``
    points, and a stack ``hul`` with the chain at positions 1.."""
    pts = list(chain) + list(extra)
    x = np.array([p[0] for p in pts], dtype=np.float64)
    y = np.array([p[1] for p in pts], dtype=np.float64)
    hul = np.array([-1] + list(range(len(chain))) + [0, 0], dtype=np.int64)
    conv = np.zeros(hul.shape[0], np.int64)
    conv[1] = conv[2] = 1
    return x, y, hul, conv


@pytest.mark.parametrize("seed", range(30))
def test_run_starts(seed):
    """``conv[p]`` starts a convex run ending at ``p``; it extends the run of
    ``p - 1`` exactly when that stays a run, and restarts at ``p - 1``
    otherwise (walks that turn past pi, right turns, reversals)."""
    R = random.Random(seed)
    pts = [(0, 0), (R.randint(1, 5), R.randint(-2, 2))]
    while len(pts) < 80:
        a, b = pts[-2], pts[-1]
        d = (b[0] - a[0], b[1] - a[1])
        kind = R.random()
        if kind < 0.6:  # turn left a little
            step = (d[0] - R.randint(0, 2) * d[1] // 3, d[1] + R.randint(0, 2) * d[0] // 3)
        elif kind < 0.75:
            step = d  # straight on
        elif kind < 0.85:
            step = (-d[0], -d[1])  # reversal
        else:
            step = (R.randint(-5, 5), R.randint(-5, 5))
        if step == (0, 0):
            continue
        pts.append((b[0] + step[0], b[1] + step[1]))
    x, y, hul, conv = arrays(pts)
    m = len(pts)
    _conv_at(x, y, hul, conv, m)
    for p in range(2, m + 1):
        b = int(conv[p])
        assert 1 <= b < p
        assert is_run(pts[b - 1:p])
        if p >= 3:
            prev = int(conv[p - 1])
            assert b in (prev, p - 1)
            assert (b == prev) == is_run(pts[prev - 1:p])


@pytest.mark.parametrize("seed", range(40))
def test_lemma1_right_segments_are_consecutive(seed):
    """In a convex run the segments seeing a point strictly on their right
    are consecutive, so a search for the first one is exact."""
    R = random.Random(seed)
    chain = arc_run(R, R.randint(3, 30))
    x, y, hul, _ = arrays(chain, [(0, 0)])
    q = len(chain)
    for _ in range(200):
        pt = (R.randint(-3 * 10**6, 3 * 10**6) if R.random() < 0.5 else R.randint(-80, 80),
              R.randint(-3 * 10**6, 3 * 10**6) if R.random() < 0.5 else R.randint(-80, 80))
        x[q], y[q] = pt
        seen = [p for p in range(2, q + 1) if _right(x, y, hul, p, float(pt[0]), float(pt[1]))]
        assert seen == [p for p in range(2, q + 1)
                        if orient(chain[p - 2], chain[p - 1], pt) < 0]
        if seen:
            assert seen == list(range(seen[0], seen[-1] + 1))


@pytest.mark.parametrize("seed", range(40))
def test_lemma2_last_on_side(seed):
    """``_last_on_side`` finds exactly how far a convex run stays strictly on
    one side of a line (two binary searches, Lemma 2), with a logarithmic
    number of predicates."""
    R = random.Random(seed)
    chain = arc_run(R, R.randint(3, 30), radius=R.choice([40, 1000]))
    n = len(chain)
    x, y, hul, _ = arrays(chain, [(0, 0), (0, 0)])
    h, i = n, n + 1
    checked = 0
    for _ in range(300):
        a = (R.randint(-1200, 1200), R.randint(-1200, 1200))
        b = (R.randint(-1200, 1200), R.randint(-1200, 1200))
        if a == b:
            continue
        x[h], y[h] = a
        x[i], y[i] = b
        for base in range(1, n):
            s = orient(a, b, chain[base - 1])
            if s == 0:
                continue
            want = base
            for q in range(base + 1, n + 1):
                if want == q - 1 and s * orient(a, b, chain[q - 1]) > 0:
                    want = q
                r, tests = _last_on_side(x, y, hul, base, q, h, i, s)
                assert r == want
                assert tests <= 2 * math.ceil(math.log2(q - base + 1)) + 3
                checked += 1
    assert checked > 0


@pytest.mark.parametrize("seed", range(60))
def test_gallop_is_sound(seed):
    """Whatever ``_gallop`` skips, the paper's patch loop would have pushed:
    no segment in the stretch sees ``i`` on its right, no vertex of it meets
    the line ``(i-1, i)``, and no entry is concave (case B); and on runs
    where the walk stops inside, it does skip."""
    R = random.Random(seed)
    chain = arc_run(R, R.randint(8, 60), radius=R.choice([40, 10**6]))
    n = len(chain)
    if n < 4:
        return
    x, y, hul, conv = arrays(chain, [(0, 0), (0, 0)])
    h, i = n, n + 1
    skipped = 0
    full = 0
    for _ in range(150):
        nb = np.zeros(hul.shape[0], np.int64)
        if R.random() < 0.3:
            for k in R.sample(range(2, n + 1), R.randint(1, 3)):
                nb[k:] += 1
        scale = max(abs(c) for p in chain for c in p) * 3
        for p in (h, i):
            x[p], y[p] = R.randint(-scale, scale), R.randint(-scale, scale)
        if (x[h], y[h]) == (x[i], y[i]):
            continue
        a, b = (int(x[h]), int(y[h])), (int(x[i]), int(y[i]))
        base = R.randint(1, max(1, n - 3))
        q, _ = _gallop(x, y, hul, conv, nb, base, n, i)
        assert base <= q <= n
        if q > base:
            skipped += 1
            s = orient(a, b, chain[base - 1])
            assert s != 0
            for p in range(base + 1, q + 1):
                assert orient(chain[p - 2], chain[p - 1], b) >= 0  # case A, not a stop
                assert s * orient(a, b, chain[p - 1]) > 0  # no case C
            assert nb[q] == nb[base]  # no case B
        # and it skips as far as the walk certifiably goes (Lemmas 1-3):
        # to the first segment seeing i, concave entry or vertex off the
        # side of i - 1 (the chain is one run), unless i is on the line of
        # the first segment or hul[base] on the line (i - 1, i)
        s = orient(a, b, chain[base - 1])
        if s != 0 and orient(chain[base - 1], chain[base], b) != 0:
            want = base
            for p in range(base + 1, n + 1):
                if (orient(chain[p - 2], chain[p - 1], b) < 0 or nb[p] != nb[base]
                        or s * orient(a, b, chain[p - 1]) <= 0):
                    break
                want = p
            assert q == want
            full += 1
    assert skipped > 0
    assert full > 0


@pytest.mark.parametrize("seed", range(30))
def test_straight_stretch(seed):
    """``_straight`` finds the last vertex of a straight stretch of the run
    that ``i`` lies on or beyond (on the ray of the first segment)."""
    R = random.Random(seed)
    step = (R.randint(1, 4), R.randint(-3, 3))
    k = R.randint(2, 12)
    line = [(step[0] * t, step[1] * t) for t in range(k)]
    # then turn left and go on as a run
    tail = []
    d = step
    p = line[-1]
    for _ in range(R.randint(0, 6)):
        d = (d[0] - d[1] // 2 - 1 if d[1] >= 0 else d[0] - d[1] // 2, d[1] + max(1, abs(d[0]) // 2))
        p = (p[0] + d[0], p[1] + d[1])
        tail.append(p)
    chain = line + tail
    if not is_run(chain):
        chain = line
    n = len(chain)
    x, y, hul, conv = arrays(chain, [(0, 0)])
    i = n
    for t in range(1, k + 4):
        x[i], y[i] = step[0] * t, step[1] * t
        base = R.randint(1, k - 1)
        if t < base:  # i must be at or beyond hul[base + 1] = chain[base]
            continue
        want = base + 1
        for q in range(base + 1, n + 1):
            pt = chain[q - 1]
            if orient(chain[0], chain[1], pt) == 0 and dot(pt, pt, pt, (x[i], y[i])) >= 0 \
                    and dot(chain[0], chain[1], pt, (x[i], y[i])) >= 0:
                want = q
            else:
                break
        q, _ = _straight(x, y, hul, conv, base, n, i)
        assert q == want


@pytest.mark.parametrize("seed", range(30))
def test_gallop_with_i_behind_on_the_first_line(seed):
    """``i`` on the line of the ghost's first segment, behind its start: no
    segment of the straight stretch sees ``i`` (the paper's turn is +1
    there), and the jump reaches the stretch's end unless case B or C cuts
    it; on the ray beyond the stretch it stops before the first turn."""
    R = random.Random(seed)
    step = (R.randint(1, 4), R.randint(-3, 3))
    k = R.randint(3, 12)
    line = [(step[0] * t, step[1] * t) for t in range(k)]
    d = step
    p = line[-1]
    tail = []
    for _ in range(R.randint(1, 6)):
        d = (d[0] - d[1] // 2 - 1 if d[1] >= 0 else d[0] - d[1] // 2, d[1] + max(1, abs(d[0]) // 2))
        p = (p[0] + d[0], p[1] + d[1])
        tail.append(p)
    chain = line + tail
    while not is_run(chain):
        chain.pop()
    n = len(chain)
    x, y, hul, conv = arrays(chain, [(0, 0), (0, 0)])
    h, i = n, n + 1
    nb = np.zeros(hul.shape[0], np.int64)
    base = 1
    for t in range(1, 6):
        x[i], y[i] = -step[0] * t, -step[1] * t
        x[h], y[h] = x[i] + R.randint(-9, 9), y[i] + R.randint(1, 9)  # line (i-1, i) crosses L at i
        q, _ = _gallop(x, y, hul, conv, nb, base, n, i)
        a, b = (int(x[h]), int(y[h])), (int(x[i]), int(y[i]))
        s = orient(a, b, chain[0])
        want = base
        for pp in range(base + 1, min(k, n) + 1):
            if s * orient(a, b, chain[pp - 1]) <= 0:
                break
            want = pp
        assert q == want
        # on the ray beyond the stretch: never past the first segment that
        # turns off it (that one sees i on its right)
        x[i], y[i] = step[0] * (k + t), step[1] * (k + t)
        q, _ = _gallop(x, y, hul, conv, nb, base, n, i)
        assert q <= min(k, n)
