"""The box-tree ray search: where it starts never changes what it finds.

:func:`convexrope.core.raycast.first_hit` walks the tree from the root, or
starts at one leaf and climbs (the shadow step starts at the contact's
edge).  Every leaf is searched or skipped by the same safe box test either
way, and hits are ordered exactly, so the answer must be the same for every
start, and the same as a plain scan of the whole boundary.
"""

from __future__ import annotations

import random

import numpy as np
import polygons as G
import pytest

from convexrope.core.raycast import LEAF, build_tree, first_hit
from convexrope.core.shooting import scan_ray
from convexrope.core.validate import prepare

GENERATORS = G.generators()


def _rays(R, x, y, k):
    """``k`` rays from vertices, through other vertices and random points."""
    n = x.shape[0] - 1
    for _ in range(k):
        j = R.randrange(n)
        if R.random() < 0.5:
            h = R.randrange(n)
            if h == j:
                continue
            yield j, x[h], y[h]
        else:
            yield j, x[j] + R.uniform(-1, 1), y[j] + R.uniform(-1, 1)


@pytest.mark.parametrize("gen", sorted(GENERATORS))
def test_every_start_leaf_gives_the_root_walk_answer(gen):
    R = random.Random(f"raycast-{gen}")
    for _ in range(30):
        prep = prepare(GENERATORS[gen](R), validate=False)
        x, y = prep.x, prep.y
        n = prep.n
        box = build_tree(x, y)
        stack = np.empty(2 * 64 + 4, np.int64)
        for j, hx, hy in _rays(R, x, y, 20):
            jp = (j - 1) % n
            ox, oy = x[j], y[j]
            want = first_hit(x, y, box, stack, ox, oy, ox, oy, hx, hy, jp, j)
            # the whole boundary but the two edges at j, scanned edge by edge
            if n > 3:
                k, i, _ = scan_ray(x, y, ox, oy, ox, oy, hx, hy, j + 1, jp)
                if not (k == 2 and i == jp):  # jp starts a skipped edge
                    assert (k, i) == want[:2]
            for start in {j, jp, R.randrange(n), (j + LEAF) % n, 0, n - 1}:
                got = first_hit(x, y, box, stack, ox, oy, ox, oy, hx, hy, jp, j, start)
                assert got[:2] == want[:2], (gen, j, start)
