"""The pockets' shortest path trees of :mod:`convexrope.core.spm`.

The funnel algorithm's tree against the brute-force tree of
``tests/oracles/pocket_spt.py`` (visibility graph with exact integer
predicates, then Dijkstra), pocket by pocket, on random polygons in general
position.  That the shadows read from the trees are the exact engines' is
checked by ``tests/core/test_engines.py`` (the ``trees`` runs: every
generator, degenerate sets included, combs, coastlines and hypothesis).
"""

from __future__ import annotations

import random

import numpy as np
import polygons as G
import pytest
from pocket_spt import general_position, pocket_trees

import convexrope
from convexrope.core.spm import pocket_tree, spm_lookup, tree_answers
from convexrope.core.triangulate import triangulate
from convexrope.core.validate import prepare

GENS = {
    "two_opt": lambda R: G.two_opt(R, R.randint(5, 22)),
    "space_partition": lambda R: G.space_partition(R, R.randint(5, 22)),
    "star": lambda R: G.random_star(R, R.randint(5, 22)),
}


def ccw(pts):
    n = len(pts)
    area = sum(pts[k][0] * pts[(k + 1) % n][1] - pts[(k + 1) % n][0] * pts[k][1]
               for k in range(n))
    return pts if area > 0 else pts[::-1]


@pytest.mark.parametrize("gen", sorted(GENS))
def test_funnel_tree_is_the_shortest_path_tree(gen):
    compared = 0
    for k in range(150):
        R = random.Random(f"spt-{gen}-{k}")
        pts = [(int(x), int(y)) for x, y in GENS[gen](R)]
        if not general_position(pts):
            continue
        pts = ccw(pts)
        r = convexrope.ropes(np.array(pts, float))
        for chain, parent in pocket_trees(pts, [int(v) for v in r.hull_boundary]):
            m = len(chain)
            # the pocket counterclockwise: the chain backwards, then the lid
            px = np.array([pts[v][0] for v in chain[::-1]], float)
            py = np.array([pts[v][1] for v in chain[::-1]], float)
            par, order = pocket_tree(px, py, triangulate(px, py), m - 1)
            got = [-1 if par[m - 1 - c] < 0 else m - 1 - par[m - 1 - c] for c in range(m)]
            assert got == parent, (gen, k, chain)
            assert sorted(order.tolist()) == list(range(m))
            seen = set()
            for v in order.tolist():  # parents come first
                assert par[v] < 0 or par[v] in seen
                seen.add(v)
            compared += 1
    assert compared > 200


def test_tree_parents_are_the_rope_sources():
    """Of every visible vertex inside a long pocket, in both senses, the
    tree parent is the rope pass's source (what lets the shadow step use
    the trees' answers), on combs, gears and degenerate sets."""
    R = random.Random("parents")
    polys = [G.comb(13, 40), G.rect_comb(40), G.gear(6, 40, 3, 5), G.c_comb(10, 30, tips=3)]
    polys += [G.degenerate(R, 40) for _ in range(30)]
    checked = 0
    for pts in polys:
        prep = prepare(pts)
        r = convexrope.ropes(pts)
        inv = np.empty(r.n, np.int64)
        inv[prep.order] = np.arange(r.n)
        hb = np.sort(inv[r.hull_boundary])
        par, kind, idx, done = tree_answers(r.n, hb.shape[0])
        for v in np.flatnonzero(r.visible):
            u = inv[v]
            p, _, _ = spm_lookup(prep.x, prep.y, hb, u, par[0], kind[0], idx[0], done[0])
            if p >= 0:
                assert prep.order[p] == r.ccw_source[v]
                checked += 1
    assert checked > 300
