"""``top=K`` prunes (score bounds, :mod:`convexrope.grasp._prune`) and still
gives exactly the first K jaw placements of the sorted full list: same
grasps, same order, same reverses, on designed, random and coastline-like
parts and for every gripper option."""

import random

import numpy as np
import polygons
import pytest
from polygons import displaced_coastline, gear, rect_comb

from convexrope.grasp import Gripper, grasps


def coastline(n, seed):
    return displaced_coastline(n, np.random.default_rng(seed))

def _key(g):
    rev = None if g.reverse is None else (g.reverse.kind, [c.vertices for c in g.reverse.contacts],
                                          g.reverse.score)
    return (g.kind, [c.vertices for c in g.contacts], g.score, g.width, g.depth, rev)


def _check(P, gripper=None, Ks=(1, 2, 5, 17), **kw):
    gripper = gripper or Gripper()
    full = grasps(P, gripper, **kw)
    firsts = {}
    for g in full:
        firsts.setdefault(g.placement, g)
    firsts = list(firsts.values())
    for K in Ks:
        T = grasps(P, gripper, top=K, **kw)
        assert [_key(g) for g in T] == [_key(g) for g in firsts[:K]], K


PARTS = {"comb": rect_comb(6), "gear": gear(3, 14), "coast": None, "star": None}


@pytest.mark.parametrize("name", sorted(PARTS))
@pytest.mark.parametrize("gripper", [Gripper(), Gripper(mu=0.0), Gripper(mu=2.0),
                                     Gripper(max_opening=1.2, min_opening=0.3),
                                     Gripper(finger_length=0.4)])
def test_top_equals_the_sorted_full_list(name, gripper):
    if name == "coast":
        P = coastline(512, 3)
    elif name == "star":
        P = np.array(polygons.random_star(random.Random(5), 60, integer=True, radius=100), float)
        P /= 100.0
    else:
        P = np.array(PARTS[name], float) / 10.0
    _check(P, gripper)
    _check(P, gripper, kinds="expansion", Ks=(1, 4))


@pytest.mark.parametrize("seed", range(8))
def test_top_random_polygons_and_angle_tol(seed):
    rng = random.Random(seed)
    gen = [polygons.random_star, polygons.two_opt, polygons.space_partition][seed % 3]
    P = gen(rng, 30 + 5 * seed)
    _check(P)
    _check(P, Gripper(max_opening=300), angle_tol=0.05, Ks=(1, 3))
