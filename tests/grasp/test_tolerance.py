"""The length tolerance of the grasp planner (issue: grasps that survive real
data), tested by property: the grasp set of a part P under ``tol`` equals
that of P + noise (noise <= tol / 10), of P rotated and translated, and of P
extruded, saved as a float32 STL and cut again; with ``tol = 0`` nothing
changes; images give no sub-tol grasp first."""

import math
import random

import numpy as np
import polygons
import pytest
from polygons import rect_comb

from convexrope.grasp import Gripper, grasps
from convexrope.grasp import _tolerance as KT

# --------------------------------------------------------------------------
# the eight designed parts (6-31 exact grasps each)
# --------------------------------------------------------------------------


def _hexagon(r=10.0):
    # opposite sides exactly parallel: the second half is the first negated
    half = [(r * math.cos(k * math.pi / 3), r * math.sin(k * math.pi / 3)) for k in range(3)]
    return half + [(-x, -y) for x, y in half]


PARTS = {
    "U": [(0, 0), (6, 0), (6, 5), (4, 5), (4, 1), (2, 1), (2, 5), (0, 5)],
    "L": [(0, 0), (4, 0), (4, 1), (1, 1), (1, 4), (0, 4)],
    "T": [(0, 0), (2, 0), (2, 3), (4, 3), (4, 4), (-2, 4), (-2, 3), (0, 3)],
    "hook": [(0, 0), (8, 0), (8, 10), (6, 10), (6, 2), (2, 2), (2, 5), (0, 5)],
    "slot": [(0, 0), (10, 0), (10, 4), (5.5, 4), (5.5, 1), (4.5, 1), (4.5, 4), (0, 4)],
    "wedge": [(0, 0), (8, 0), (8, 1), (0, 4)],
    "hex_nut": _hexagon(),
    "comb5": rect_comb(5),
}

ANGLE_TOL = 1e-4


def _size(P) -> float:
    P = np.asarray(P, float)
    return float(np.hypot(*(P.max(0) - P.min(0))))


def _tol(P) -> float:
    return 1e-6 * _size(P)


def _noisy(P, tol, seed):
    rng = np.random.default_rng(seed)
    P = np.asarray(P, float)
    e = np.clip(rng.normal(scale=tol / 30, size=P.shape), -tol / 10, tol / 10)
    return P + e


def _summary(G):
    """Per grasp: kind, both contacts' vertex sets (unordered pair), width,
    approach, regions."""
    out = []
    for g in G:
        out.append((g.kind, frozenset(frozenset(c.vertices) for c in g.contacts), g.width,
                    g.approach, tuple(c.region for c in g.contacts)))
    return out


def _same(A, B, tol, rot=lambda p: p, vec=lambda u: u):
    """The grasps of A and B (vertex numbering shared) pair one to one: same
    kind and contact vertex sets, widths within tol, approaches within 1e-3,
    and contact regions within 2 tol (B mapped back by rot/vec)."""
    a, b = _summary(A), _summary(B)
    assert len(a) == len(b), (len(a), len(b))
    left = list(range(len(b)))
    for kind, sets, w, u, regs in a:
        hit = None
        for j in left:
            k2, s2, w2, u2, r2 = b[j]
            u2 = vec(u2)
            if (k2 == kind and s2 == sets and abs(w - w2) <= tol
                    and u[0] * u2[0] + u[1] * u2[1] > 1 - 1e-6):
                hit = j
                break
        assert hit is not None, (kind, sorted(map(sorted, sets)), w, u)
        left.remove(hit)
        r2 = b[hit][4]
        got = np.array([rot(p) for reg in r2 for p in reg])
        want = np.array([p for reg in regs for p in reg])
        d = np.hypot(*(got[:, None, :] - want[None, :, :]).transpose(2, 0, 1))
        assert d.min(0).max() <= 2 * tol and d.min(1).max() <= 2 * tol, d


@pytest.mark.parametrize("name", sorted(PARTS))
def test_noise_within_a_tenth_of_tol_changes_nothing(name):
    P = PARTS[name]
    tol = _tol(P)
    G = grasps(P, tol=tol, angle_tol=ANGLE_TOL)
    assert 4 <= len(G) <= 40
    for seed in range(4):
        _same(G, grasps(_noisy(P, tol, seed), tol=tol, angle_tol=ANGLE_TOL), tol)


def _rotated(P, theta, shift):
    c, s = math.cos(theta), math.sin(theta)
    P = np.asarray(P, float)
    return np.stack([c * P[:, 0] - s * P[:, 1] + shift[0], s * P[:, 0] + c * P[:, 1] + shift[1]], 1)


@pytest.mark.parametrize("name", sorted(PARTS))
def test_rotation_and_translation_change_nothing(name):
    P = PARTS[name]
    tol = _tol(P)
    G = grasps(P, tol=tol, angle_tol=ANGLE_TOL)
    for theta, shift in ((0.3, (100.0, -40.0)), (2.0, (-1e3, 7.5)), (math.pi / 2, (0.0, 0.0))):
        c, s = math.cos(theta), math.sin(theta)

        def back(p, c=c, s=s, shift=shift):
            x, y = p[0] - shift[0], p[1] - shift[1]
            return (c * x + s * y, -s * x + c * y)

        def vec(u, c=c, s=s):
            return (c * u[0] + s * u[1], -s * u[0] + c * u[1])

        _same(G, grasps(_rotated(P, theta, shift), tol=tol, angle_tol=ANGLE_TOL), tol,
              rot=back, vec=vec)


@pytest.mark.parametrize("seed", range(6))
def test_random_polygons_noise_stable(seed):
    rng = random.Random(seed)
    P = polygons.random_star(rng, 12 + seed, integer=True, radius=100)
    tol = _tol(P)
    G = grasps(P, tol=tol, angle_tol=ANGLE_TOL)
    for k in range(3):
        _same(G, grasps(_noisy(P, tol, 10 * seed + k), tol=tol, angle_tol=ANGLE_TOL), tol)


# --------------------------------------------------------------------------
# what the tolerance does, and what tol = 0 keeps
# --------------------------------------------------------------------------


@pytest.mark.parametrize("name", sorted(PARTS))
def test_tol_zero_is_the_exact_planner(name):
    P = PARTS[name]
    A, B = grasps(P), grasps(P, tol=0.0)
    assert _summary(A) == _summary(B)
    assert all(g.merged == 1 for g in A)
    assert len(A) == A.total


def test_default_minimum_opening_and_no_thin_expansion():
    tol = 0.3
    # a slot 0.25 wide: an expansion of width <= tol is a phantom
    P = [(0, 0), (10, 0), (10, 4), (5.125, 4), (5.125, 1), (4.875, 1), (4.875, 4), (0, 4)]
    exact = grasps(P)
    assert any(g.kind == "expansion" and g.width == 0.25 for g in exact)
    G = grasps(P, tol=tol)
    assert G.gripper.min_opening == KT.MIN_OPENING_TOLS * tol
    assert min(g.width for g in G) >= KT.MIN_OPENING_TOLS * tol
    # an explicit opening below tol still keeps expansions wider than tol only
    G2 = grasps(P, Gripper(min_opening=0.1), tol=tol)
    assert not any(g.kind == "expansion" and g.width <= tol for g in G2)


def test_nearly_collinear_run_is_one_contact():
    U = PARTS["U"]
    P = [list(p) for p in U]
    P[3][1] += 3e-7  # one arm's top 3e-7 higher
    exact = grasps(P, angle_tol=ANGLE_TOL)
    G = grasps(P, tol=1e-6, angle_tol=ANGLE_TOL)
    wide = [g for g in G if abs(g.width - 5) < 1e-3]
    assert len(wide) == 2 and sum(g.merged for g in wide) > 2
    assert {frozenset(c.vertices) for g in wide for c in g.contacts} == \
        {frozenset({0, 1}), frozenset({7, 6, 3, 2})}
    assert len([g for g in exact if abs(g.width - 5) < 1e-3]) > 2
    assert G[0].reverse is not None and G[0].reverse.placement == G[0].placement


def test_top_counts_jaw_placements_under_tol():
    P = _noisy(PARTS["comb5"], 1e-5, 3)
    full = grasps(P, tol=1e-5, angle_tol=ANGLE_TOL)
    for K in (1, 3, 5):
        T = grasps(P, tol=1e-5, angle_tol=ANGLE_TOL, top=K)
        assert len({g.placement for g in T}) == len(T) == K
        firsts = []
        for g in full:
            if g.placement not in {f.placement for f in firsts}:
                firsts.append(g)
        assert _summary(T) == _summary(firsts[:K])


def test_record_tol_is_the_default():
    from convexrope.io import PolygonRecord

    P = _noisy(PARTS["U"], 1e-6, 0)
    rec = PolygonRecord(P, name="U", tol=1e-6)
    assert grasps(rec).tol == 1e-6
    assert _summary(grasps(rec, angle_tol=ANGLE_TOL)) == \
        _summary(grasps(P, tol=1e-6, angle_tol=ANGLE_TOL))
    with pytest.raises(ValueError, match="tol"):
        grasps(P, tol=-1.0)
    with pytest.raises(ValueError, match="tol"):
        grasps(P, tol=math.nan)


def test_exact_within_tol_predicate_on_the_boundary():
    # (0, tol) is exactly tol from the x axis: on it; the next float is not
    P = [(0.0, 0.0), (4.0, 0.0), (4.0, 2.0), (0.0, 2.0)]
    from convexrope.core import ropes
    from convexrope.grasp._context import _context

    ctx = _context(ropes(P + [(2.0, 1.0)][:0]))
    s1, s2 = ctx.scale
    tol = 0.5
    # vertex 3 (0, 2) against the line through 0 along 1 - 0: distance 2
    assert KT._exact_near(ctx, 0, 1, 0, 3, 2.0 * s1 * s2)
    assert not KT._exact_near(ctx, 0, 1, 0, 3, math.nextafter(2.0, 0) * s1 * s2)
    assert not KT._exact_near(ctx, 0, 1, 0, 3, tol * s1 * s2)


# --------------------------------------------------------------------------
# real data: a float32 STL, images
# --------------------------------------------------------------------------


@pytest.mark.parametrize("name", sorted(PARTS))
def test_extruded_float32_stl_section_has_the_profile_grasps(name, tmp_path):
    trimesh = pytest.importorskip("trimesh")
    pytest.importorskip("mapbox_earcut")
    import parts3d
    import shapely.geometry as sg

    from convexrope.parts import mesh as slicing

    P = PARTS[name]
    m = trimesh.creation.extrude_polygon(sg.Polygon(P), height=7.0)
    m, t = parts3d.transformed(m, seed=sorted(PARTS).index(name) + 3)
    path = tmp_path / f"{name}.stl"
    m.export(path)  # binary STL: float32 coordinates
    res = slicing.analyse_mesh(str(path))
    (s,) = res.sections
    tol = s.grasps.tol
    assert 0 < tol < 1e-4 * _size(P)
    G = grasps(P, tol=tol, angle_tol=slicing.DEFAULT_ANGLE_TOL)
    # section vertex -> profile vertex, through the rigid motion
    prof3 = (t[:3, :3] @ np.column_stack([np.asarray(P, float), np.full(len(P), 3.5)]).T).T
    prof3 += t[:3, 3]
    d = np.linalg.norm(s.piece.polygon_3d[:, None, :] - prof3[None, :, :], axis=2)
    vmap = d.argmin(1)
    assert d.min(1).max() < 10 * tol and len(set(vmap.tolist())) == len(P) == len(vmap)

    def summary(gs, f):
        return sorted((g.kind, tuple(sorted(tuple(sorted(int(f[v]) for v in c.vertices))
                                            for c in g.contacts)), g.width,
                       tuple(sorted(math.dist(*c.region) for c in g.contacts))) for g in gs)

    a = summary(G, np.arange(len(P)))
    b = summary(s.grasps, vmap)
    assert len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        assert x[:2] == y[:2]
        assert abs(x[2] - y[2]) <= tol
        assert np.allclose(x[3], y[3], atol=2 * tol, rtol=0)


@pytest.mark.parametrize("image", ["coins", "camera"])
def test_image_contours_rank_no_sub_tol_grasp_first(image):
    data = pytest.importorskip("skimage.data")
    from convexrope.parts.image import analyse_image

    res = analyse_image(getattr(data, image)(), max_contours=6)
    for c in res.contours:
        tol = c.grasps.tol
        assert tol >= 1.0
        if len(c.grasps):
            assert c.grasps[0].width > tol
        for g in c.grasps:
            assert g.width >= KT.MIN_OPENING_TOLS * tol
            assert g.depth[1] - g.depth[0] > tol


@pytest.mark.parametrize("name", sorted(PARTS) + ["yoke", "hook_demo", "bracket"])
def test_top_reverse_is_the_full_lists_partner(name):
    from convexrope.examples import DEMO_PARTS, EXAMPLES

    extra = {"yoke": DEMO_PARTS["yoke"], "hook_demo": DEMO_PARTS["hook"],
             "bracket": EXAMPLES["bracket"]}
    P = extra[name] if name in extra else PARTS[name]
    for gripper in (Gripper(), Gripper(max_opening=60)):
        full = grasps(P, gripper)
        firsts = {}
        for g in full:
            firsts.setdefault(g.placement, g)
        T = grasps(P, gripper, top=len(firsts))
        assert len(T) == len(firsts)
        for t, f in zip(T, firsts.values(), strict=True):
            assert _summary([t]) == _summary([f])
            assert (t.reverse is None) == (f.reverse is None)
            if f.reverse is not None:
                assert _summary([t.reverse]) == _summary([f.reverse])
                assert t.reverse.score == f.reverse.score
