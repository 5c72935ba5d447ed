"""The shortest-path-map view of the shadows (``docs/algorithm.md``, "Not
proven: a worst-case bound for the shadows"), against the exact engine.

In a pocket of the hull, a contact's CCW rope is the shortest path to the
pocket's first hull vertex, so its CCW source is its parent in that
pocket's shortest path tree; and its shadow ray, the extension of the last
edge, ends on the boundary edge next to the chain interval of its
descendants in the tree.  Checked on random integer polygons in general
position (no three vertices collinear), in both senses (the CW sense as the
CCW sense of the mirror image), with the tree from a brute-force
visibility graph (``tests/oracles/pocket_spt.py``).
"""

from __future__ import annotations

import random

import numpy as np
import polygons as G
import pytest
from pocket_spt import general_position, pocket_trees

import convexrope


def spm_differences(pts) -> tuple[list, int]:
    """Where the engine's CCW sources and edge shadows (kind 3: inside an
    edge) differ from the shortest-path-tree prediction; and how many
    shadows were compared."""
    n = len(pts)
    area = sum(pts[k][0] * pts[(k + 1) % n][1] - pts[(k + 1) % n][0] * pts[k][1]
               for k in range(n))
    if area < 0:
        pts = pts[::-1]
    r = convexrope.ropes(np.array(pts, float))
    sh = r.ccw_shadow
    bad = []
    compared = 0
    for chain, parent in pocket_trees(pts, [int(v) for v in r.hull_boundary]):
        pos = {v: k for k, v in enumerate(chain)}
        m = len(chain)
        for jp in range(1, m - 1):
            j = chain[jp]
            if not r.visible[j]:
                continue
            s = int(r.ccw_source[j])
            if pos.get(s) != parent[jp]:
                bad.append(("source", pts, j))
                continue
            if sh.vertex[j] >= 0 or sh.edge[j] < 0 or not 0 < sh.clearance[j] < np.inf:
                continue
            desc = []
            for q in range(m):
                a = q
                while a >= 0 and a != jp:
                    a = parent[a]
                if a == jp and q != jp:
                    desc.append(q)
            compared += 1
            if not desc or desc != list(range(desc[0], desc[-1] + 1)):
                bad.append(("descendants", pts, j))
                continue
            if desc[0] == jp + 1:  # the ray runs ahead, over the chain after j
                predicted = chain[desc[-1]]
            elif desc[-1] == jp - 1:  # behind, over the chain before j
                predicted = chain[desc[0] - 1]
            else:
                bad.append(("not next to j", pts, j))
                continue
            if predicted != int(sh.edge[j]):
                bad.append(("edge", pts, j, predicted, int(sh.edge[j])))
    return bad, compared


GENS = {
    "two_opt": lambda R: G.two_opt(R, R.randint(5, 22)),
    "space_partition": lambda R: G.space_partition(R, R.randint(5, 22)),
    "star": lambda R: G.random_star(R, R.randint(5, 22)),
}


@pytest.mark.parametrize("gen", sorted(GENS))
def test_shadow_edge_is_next_to_the_descendants_in_the_pocket_tree(gen):
    bad = []
    compared = 0
    for k in range(200):
        R = random.Random(f"spm-{gen}-{k}")
        pts = [(int(x), int(y)) for x, y in GENS[gen](R)]
        if not general_position(pts):
            continue
        for poly in (pts, [(-x, y) for x, y in pts]):
            b, c = spm_differences(poly)
            bad += b
            compared += c
    assert bad == []
    assert compared > 100  # the claim is exercised, not vacuous
