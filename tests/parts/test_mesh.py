"""3D parts through cross-sections: convexrope.parts.mesh and ``convexrope mesh``."""

from __future__ import annotations

import json
import math
import os
import warnings

import numpy as np
import pytest

trimesh = pytest.importorskip("trimesh")
pytest.importorskip("mapbox_earcut")  # trimesh's cap triangulation, for the test parts

from paths import EXAMPLES  # noqa: E402

import convexrope  # noqa: E402
from convexrope.io.documents import grasp_records  # noqa: E402
from convexrope.parts import mesh as slicing  # noqa: E402
from convexrope.parts.frames import _signed_area, clean_ring, plane_frame  # noqa: E402

try:
    from . import parts3d as P
except ImportError:  # pragma: no cover
    import parts3d as P

GRIPPER_KW = {"min_opening": 0.5, "max_opening": 60.0}


def _grasps_api():
    from convexrope.grasp import Gripper, grasps

    return Gripper, grasps


# -- helpers ---------------------------------------------------------------


def _match(section_3d, profile_3d, tol):
    """index in profile for every section vertex (a bijection) or fail."""
    d = np.linalg.norm(section_3d[:, None, :] - profile_3d[None, :, :], axis=2)
    idx = d.argmin(axis=1)
    assert np.all(d[np.arange(len(idx)), idx] <= tol), d.min(axis=1).max()
    assert sorted(idx.tolist()) == list(range(len(profile_3d)))
    return idx


def _grasp_key(d, vmap):
    """kind and both contacts' vertices from the palm side to the deepest
    (the order tells the approach direction apart)."""
    return (
        d["kind"],
        frozenset(tuple(int(vmap[v]) for v in c["vertices"]) for c in d["contacts"]),
    )


def _profile_3d(profile, z, t=None):
    p = np.asarray(profile, dtype=float)
    pts = np.column_stack([p, np.full(len(p), z), np.ones(len(p))])
    if t is not None:
        pts = pts @ t.T
    return pts[:, :3]


def _distance_to_mesh(mesh, pts):
    _, dist, _ = trimesh.proximity.closest_point(mesh, np.asarray(pts, dtype=float))
    return dist


def _check_same_as_profile(res, profile, height, t=None, angle_tol=0.0, gripper=None):
    """The single section of an extrusion gives the profile's ropes and grasps.

    ``t`` is None for a part in its own coordinates: the section then has
    the profile's exact coordinates and everything must be identical.  A
    rotated part (rigid motion ``t``) has coordinates rounded in the last
    bit: vertices collinear or edges parallel in the profile are so only to
    rounding, so ties (the nearest of several sources on one ray, merged
    collinear contacts) may resolve differently; then the same vertices are
    visible, every source lies on the same ray, and the grasps give the same
    configurations (kind, approach direction, width).
    """
    Gripper, grasps = _grasps_api()
    gripper = gripper or Gripper(**GRIPPER_KW)
    assert res.mode == "auto-extrusion"
    assert len(res.sections) == 1
    s = res.sections[0]
    scale = float(np.ptp(np.asarray(profile, dtype=float), axis=0).max())
    prof3 = _profile_3d(profile, height / 2, t)
    vmap = _match(s.piece.polygon_3d, prof3, 1e-9 * scale)
    r2 = convexrope.ropes(profile)
    r3 = s.ropes
    assert r3.n == r2.n
    # orientation: the section is CCW in its frame; the profile's vertices in
    # section order are CCW or CW depending on the frame's handedness
    pp = np.asarray(profile, dtype=float)
    mirrored = _signed_area(pp[vmap]) < 0
    assert np.array_equal(r3.visible, r2.visible[vmap])
    ccw2, cw2 = (r2.cw_source, r2.ccw_source) if mirrored else (r2.ccw_source, r2.cw_source)
    vis = np.flatnonzero(r3.visible)
    g2 = grasps(profile, gripper, angle_tol=angle_tol, tol=s.grasps.tol)  # under its tol
    if t is None:
        assert np.array_equal(vmap[r3.ccw_source[vis]], ccw2[vmap][vis])
        assert np.array_equal(vmap[r3.cw_source[vis]], cw2[vmap][vis])
        assert sorted(vmap[r3.hull].tolist()) == sorted(r2.hull.tolist())
        # grasps: the same set, widths, scores and depth intervals
        d2 = {_grasp_key(d, np.arange(r2.n)): d for d in grasp_records(g2)}
        d3 = {_grasp_key(d, vmap): d for d in grasp_records(s.grasps)}
        assert len(d2) == len(g2) and len(d3) == len(s.grasps)
        assert set(d3) == set(d2)
        assert len(d3) > 0
        for k, d in d3.items():
            assert float(d["width"]) == pytest.approx(float(d2[k]["width"]), rel=1e-12)
            assert float(d["score"]) == pytest.approx(float(d2[k]["score"]), rel=1e-9)
            assert [float(x) for x in d["depth"]] == pytest.approx(
                [float(x) for x in d2[k]["depth"]], rel=1e-12)
        return s, vmap
    for src3, src2 in ((r3.ccw_source, ccw2), (r3.cw_source, cw2)):
        for j in vis:
            a = pp[vmap[src3[j]]] - pp[vmap[j]]
            b = pp[src2[vmap[j]]] - pp[vmap[j]]
            assert abs(a[0] * b[1] - a[1] * b[0]) <= 1e-9 * scale**2 and a @ b > 0
    assert set(r2.hull.tolist()) <= set(vmap[r3.hull].tolist())
    assert set(vmap[r3.hull].tolist()) <= set(r2.hull_boundary.tolist())
    R = t[:3, :3]

    def config(approach2, d):
        ang = math.degrees(math.atan2(approach2[1], approach2[0]))
        return (d["kind"], round(ang, 4) % 360.0, round(float(d["width"]), 6))

    c2 = {config(d["approach"], d) for d in grasp_records(g2)}
    c3 = {config((R.T @ s.plane.vector_to_3d(d["approach"]))[:2], d)
          for d in grasp_records(s.grasps)}
    assert c3 == c2 and len(c2) > 0
    return s, vmap


# -- frames, cleaning ------------------------------------------------------


@pytest.mark.parametrize("normal", [(0, 0, 1), (1, 0, 0), (0, 1, 0), (0, 0, -1), (1, 2, -3),
                                    (-0.3, 0.1, 0.05)])
def test_plane_frame_is_orthonormal_right_handed(normal):
    f = plane_frame(normal, origin=(3.0, -2.0, 7.0))
    basis = np.array([f.u, f.v, f.normal])
    assert np.allclose(basis @ basis.T, np.eye(3), atol=1e-15)
    assert np.allclose(np.cross(f.u, f.v), f.normal, atol=1e-15)
    n = np.asarray(normal, float) / np.linalg.norm(normal)
    assert np.allclose(f.normal, n)
    # the stored origin is the plane's point nearest the world origin
    assert np.allclose(f.origin, (np.dot((3.0, -2.0, 7.0), n)) * n)
    xy = np.array([[1.5, -2.0], [0.0, 0.0], [10.0, 3.25]])
    assert np.allclose(f.to_2d(f.to_3d(xy)), xy, atol=1e-12)
    assert np.allclose(f.matrix @ np.array([1.5, -2.0, 0.0, 1.0]), [*f.to_3d(xy[:1])[0], 1.0])


def test_plane_frame_axis_aligned_conventions():
    fz = plane_frame((0, 0, 1), (0, 0, 5))
    assert fz.u.tolist() == [1, 0, 0] and fz.v.tolist() == [0, 1, 0]
    fx = plane_frame((1, 0, 0))
    assert fx.u.tolist() == [0, 1, 0] and fx.v.tolist() == [0, 0, 1]
    fy = plane_frame((0, 1, 0))
    assert fy.u.tolist() == [1, 0, 0] and fy.v.tolist() == [0, 0, -1]
    # exact coordinates for an axis-aligned plane
    p = np.array([[0.1, 0.7, 5.0], [1e-3, 123.456, 5.0]])
    assert fz.to_2d(p).tolist() == p[:, :2].tolist()
    with pytest.raises(ValueError, match="zero vector"):
        plane_frame((0, 0, 0))


def test_clean_ring_removes_collinear_duplicate_and_spike_points():
    ring = [(0, 0), (5, 0), (10, 0), (10, 0), (10, 5), (10, 10), (10.0000001, 10),
            (5, 10 + 1e-9), (0, 10), (0, 10), (0, 0)]
    out = clean_ring(ring, 1e-6)
    assert len(out) == 4
    assert sorted(map(tuple, np.round(out, 5).tolist())) == [(0, 0), (0, 10), (10, 0), (10, 10)]
    # a long run of collinear points goes in one call
    run = [(float(x), 0.0) for x in range(101)] + [(100.0, 1.0), (0.0, 1.0)]
    assert len(clean_ring(run, 1e-9)) == 4
    # a genuine corner stays
    assert len(clean_ring([(0, 0), (1, 0), (1, 1e-3)], 1e-6)) == 3
    # no area at all
    assert len(clean_ring([(0, 0), (1, 0), (2, 0)], 1e-9)) < 3


# -- extrusion detection and plane choice ----------------------------------


def test_detect_extrusions_on_prisms_and_non_prisms():
    for name in P.PROFILES:
        ex = slicing.detect_extrusions(P.extruded(name, 20.0))
        assert len(ex) == 1
        assert ex[0].axis.tolist() == [0, 0, 1]
        assert (ex[0].start, ex[0].end) == (0.0, 20.0)
        assert ex[0].cap_area == pytest.approx(abs(_signed_area(
            np.asarray(P.PROFILES[name], float))))
    box = trimesh.creation.box((30.0, 10.0, 4.0))
    axes = [e.axis.tolist() for e in slicing.detect_extrusions(box)]
    assert axes == [[0, 0, 1], [0, 1, 0], [1, 0, 0]]  # by decreasing cap area
    # a 24-sided cylinder is a prism along its axis
    cyl = trimesh.creation.cylinder(radius=5.0, height=12.0, sections=24)
    assert [e.axis.tolist() for e in slicing.detect_extrusions(cyl)] == [[0, 0, 1]]
    # drafted sides, a sphere: no prism
    assert slicing.detect_extrusions(P.tapered_l()) == []
    assert slicing.detect_extrusions(trimesh.creation.icosphere(subdivisions=2)) == []
    # two boxes of different heights: caps at three levels along z, a prism along y
    ex = slicing.detect_extrusions(P.two_blocks())
    assert [e.axis.tolist() for e in ex] == [[0, 1, 0]]


def test_detect_extrusion_of_a_rotated_part():
    m, t = P.transformed(P.extruded("u_channel", 15.0), seed=3)
    ex = slicing.detect_extrusions(m)
    assert len(ex) == 1
    axis = t[:3, :3] @ np.array([0.0, 0.0, 1.0])
    assert abs(float(ex[0].axis @ axis)) == pytest.approx(1.0, abs=1e-12)
    assert ex[0].length == pytest.approx(15.0, rel=1e-12)


def test_principal_planes_of_a_non_prism():
    m = P.tapered_l()
    planes = slicing.principal_planes(m)
    assert len(planes) == 3
    normals = np.array([p.normal for p in planes])
    assert np.allclose(normals @ normals.T, np.eye(3), atol=1e-9)
    c = m.center_mass
    for p in planes:
        assert float((c - p.origin) @ p.normal) == pytest.approx(0.0, abs=1e-9)
    # increasing principal moments: the first normal is the part's long axis
    inertia = m.moment_inertia
    moments = [float(p.normal @ inertia @ p.normal) for p in planes]
    assert moments == sorted(moments)
    _, ext = slicing.auto_planes(m)
    assert ext is None


# -- sections --------------------------------------------------------------


def test_plate_with_punched_slot_notes_the_hole():
    Gripper, _ = _grasps_api()
    res = slicing.analyse_mesh(P.plate_with_slot(), gripper=Gripper(max_opening=100))
    assert res.mode == "auto-extrusion"
    # the outline section, then (a 3-thick plate is thin) cuts across the thickness
    s, *across = res.sections
    assert s.plane_index == 0 and across and all(a.plane_index > 0 for a in across)
    assert all(min(np.ptp(a.polygon, axis=0)) == pytest.approx(3.0) for a in across)
    assert s.polygon.tolist() == [[0, 0], [50, 0], [50, 30], [0, 30]]
    assert len(s.piece.holes) == 1
    assert sorted(map(tuple, s.piece.holes[0].tolist())) == sorted(P.SLOT)
    assert s.piece.net_area == pytest.approx(50 * 30 - 30 * 10)
    assert s.to_dict()["holes"] == [s.piece.holes[0].tolist()]


def test_two_piece_section():
    res = slicing.analyse_mesh(P.two_blocks())
    assert res.mode == "auto-extrusion"
    assert res.extrusion.axis.tolist() == [0, 1, 0]
    assert len(res.sections) == 2
    areas = [s.piece.area for s in res.sections]
    assert areas == [200.0, 100.0]  # largest first
    assert [s.piece.piece for s in res.sections] == [0, 1]
    for s in res.sections:
        assert s.extrusion is not None
        assert all(g.axis_range == (0.0, 10.0) for g in s.grasps3d)


@pytest.mark.parametrize("name", list(P.PROFILES))
def test_extrusion_section_equals_profile(name):
    Gripper, _ = _grasps_api()
    res = slicing.analyse_mesh(P.extruded(name, 20.0), gripper=Gripper(**GRIPPER_KW),
                               angle_tol=0.0)
    s, _ = _check_same_as_profile(res, P.PROFILES[name], 20.0, angle_tol=0.0)
    # axis-aligned: the section has the profile's exact coordinates
    assert sorted(map(tuple, s.polygon.tolist())) == sorted(P.PROFILES[name])


@pytest.mark.parametrize("name,seed", [("l_bracket", 1), ("u_channel", 2), ("comb", 5)])
def test_rotated_extrusion_section_equals_profile(name, seed):
    Gripper, _ = _grasps_api()
    m, t = P.transformed(P.extruded(name, 20.0), seed)
    res = slicing.analyse_mesh(m, gripper=Gripper(**GRIPPER_KW))
    _check_same_as_profile(res, P.PROFILES[name], 20.0, t,
                           angle_tol=slicing.DEFAULT_ANGLE_TOL)


def test_extrusion_grasps_lift_onto_the_surface():
    Gripper, _ = _grasps_api()
    m, t = P.transformed(P.extruded("u_channel", 20.0), seed=11)
    res = slicing.analyse_mesh(m, gripper=Gripper(**GRIPPER_KW))
    (s,) = res.sections
    kinds = {g.kind for g in s.grasps3d}
    assert kinds == {"squeeze", "expansion"}
    axis = t[:3, :3] @ np.array([0.0, 0.0, 1.0])
    scale = 40.0
    for g in s.grasps3d:
        # fingertips and every contact vertex on the mesh surface
        assert _distance_to_mesh(m, g.finger_points).max() <= 1e-9 * scale
        for c in g.contacts:
            assert _distance_to_mesh(m, c).max() <= 1e-9 * scale
        # the contacts swept along the axis stay on the side faces
        assert len(g.contact_faces) == 2
        for quads in g.contact_faces:
            for f in quads:
                pts = np.vstack([f, f.mean(axis=0)])
                assert _distance_to_mesh(m, pts).max() <= 1e-9 * scale
        if g.on_surface:
            ends = g.pose @ np.array([[-g.width / 2, 0, 0, 1], [g.width / 2, 0, 0, 1]]).T
            assert _distance_to_mesh(m, ends[:3].T).max() <= 1e-9 * scale
            assert np.allclose(ends[:3].T, g.finger_points, atol=1e-9 * scale)
        # pose: orthonormal, right-handed, z = approach, x = closing, y = +-axis
        R = g.pose[:3, :3]
        assert np.allclose(R.T @ R, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0)
        assert np.allclose(R[:, 2], g.approach) and np.allclose(R[:, 0], g.closing)
        assert abs(float(R[:, 1] @ axis)) == pytest.approx(1.0, abs=1e-9)
        assert np.allclose(g.pose[:3, 3], g.center)
        assert np.allclose(g.pose[3], [0, 0, 0, 1])
        # the fingers are width apart along the closing axis, in the plane
        delta = g.finger_points[1] - g.finger_points[0]
        assert abs(float(delta @ g.closing)) == pytest.approx(g.width, rel=1e-9)
        assert abs(float(delta @ axis)) <= 1e-9 * scale
        # the range along the axis over which the grasp holds: the whole part
        lo, hi = g.axis_range
        s_all = m.vertices @ g.axis
        assert lo == pytest.approx(s_all.min()) and hi == pytest.approx(s_all.max())
        assert abs(float(g.axis @ axis)) == pytest.approx(1.0, abs=1e-12)


def test_overlapping_contacts_put_fingers_at_center_plus_minus_half_width():
    Gripper, _ = _grasps_api()
    res = slicing.analyse_mesh(P.extruded("u_channel", 10.0), gripper=Gripper(**GRIPPER_KW),
                               angle_tol=0.0)
    checked = 0
    for g in res.grasps:
        edges = all(c.surface == "edge" for c in g.planar.contacts)
        if g.planar.overlap > 0 and edges:
            assert g.on_surface
            x = g.pose[:3, 0]
            assert np.allclose(g.finger_points[0], g.center - 0.5 * g.width * x, atol=1e-9)
            assert np.allclose(g.finger_points[1], g.center + 0.5 * g.width * x, atol=1e-9)
            checked += 1
    assert checked > 0


def test_non_extruded_solid_through_principal_planes():
    Gripper, _ = _grasps_api()
    m = P.tapered_l()
    res = slicing.analyse_mesh(m, gripper=Gripper(max_opening=60.0))
    assert res.mode == "auto-principal"
    assert res.extrusion is None
    assert len(res.planes) == 3
    assert {s.plane_index for s in res.sections} == {0, 1, 2}
    assert len(res.grasps) > 0
    for s in res.sections:
        assert s.extrusion is None
        # the section polygon lies on the mesh surface and in its plane
        assert _distance_to_mesh(m, s.piece.polygon_3d).max() <= 1e-9 * 50
    for g in res.grasps:
        assert g.axis_range is None and g.contact_faces is None
        assert _distance_to_mesh(m, g.finger_points).max() <= 1e-9 * 50
        assert abs(float(g.approach @ g.normal)) <= 1e-12
    scores = [g.score for g in res.grasps]
    assert scores == sorted(scores, reverse=True)


def test_explicit_plane_and_parallel_planes():
    Gripper, _ = _grasps_api()
    m = P.extruded("l_bracket", 20.0)
    # one plane across the extrusion: same as auto, with the axis range
    res = slicing.analyse_mesh(m, slicing.plane((1, 1, 3), (0, 0, 2)), gripper=Gripper())
    assert res.mode == "plane"
    (s,) = res.sections
    assert s.plane.origin.tolist() == [0, 0, 3]
    assert s.extrusion is not None and s.grasps3d[0].axis_range == (0.0, 20.0)
    # planes along x: the section of the L at x = 2 is the 30 x 20 upright
    # rectangle, at x = 20 the 5 x 20 foot
    planes = slicing.parallel_planes((1, 0, 0), [2.0, 20.0])
    res = slicing.analyse_mesh(m, planes, gripper=Gripper())
    assert res.mode == "planes"
    assert [s.plane_index for s in res.sections] == [0, 1]
    boxes = [np.ptp(s.piece.polygon_3d, axis=0).round(9).tolist() for s in res.sections]
    assert boxes == [[0, 30, 20], [0, 5, 20]]
    assert all(s.extrusion is None for s in res.sections)


def test_planes_that_miss_or_only_touch_warn_and_are_skipped():
    m = P.extruded("l_bracket", 20.0)
    planes = slicing.parallel_planes((0, 0, 1), [-5.0, 10.0, 20.0])
    with pytest.warns(slicing.SectionWarning) as rec:
        res = slicing.analyse_mesh(m, planes)
    texts = [str(w.message) for w in rec]
    assert any("height -5" in t and "does not meet the mesh" in t for t in texts)
    assert any("height 20" in t and "only touches the mesh" in t for t in texts)
    assert list(res.warnings) == texts
    assert [s.plane_index for s in res.sections] == [1]
    # nothing at all: an error naming the planes
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", slicing.SectionWarning)
        with pytest.raises(slicing.SectionError, match=r"height 50.*height 60"):
            slicing.analyse_mesh(m, slicing.parallel_planes((0, 0, 1), [50.0, 60.0]))


def test_open_mesh_gives_a_warning_not_a_crash():
    m = P.extruded("l_bracket", 20.0)
    # remove the side faces of the foot's end (x = 40): the section at
    # mid-height becomes an open chain
    side = (np.abs(m.face_normals[:, 0] - 1) < 1e-12) & (m.triangles_center[:, 0] > 39)
    assert side.sum() == 2
    broken = trimesh.Trimesh(m.vertices.copy(), m.faces[~side].copy(), process=False)
    with pytest.warns(slicing.SectionWarning, match="open chain"):
        with pytest.raises(slicing.SectionError, match="open chain"):
            slicing.analyse_mesh(broken, slicing.plane((0, 0, 10), (0, 0, 1)))
    # two parts, one of them open: the closed one is still analysed
    good = trimesh.creation.box(bounds=[[100, 0, 0], [110, 10, 20]])
    both = trimesh.util.concatenate([broken, good])
    with pytest.warns(slicing.SectionWarning, match=r"height 10 .*open chains ending at"):
        res = slicing.analyse_mesh(both, slicing.parallel_planes((0, 0, 1), [10.0]))
    assert len(res.sections) == 1
    assert res.sections[0].piece.polygon_3d[:, 0].min() == 100


def test_touching_pieces_are_reported_not_guessed():
    # two boxes sharing an edge: the section is two squares touching at the
    # corner (10, 10, 5); trimesh's own loop finder joins them wrongly, the
    # section builder reports the vertex and skips those pieces
    a = trimesh.creation.box(bounds=[[0, 0, 0], [10, 10, 10]])
    b = trimesh.creation.box(bounds=[[10, 10, 0], [20, 20, 10]])
    c = trimesh.creation.box(bounds=[[40, 0, 0], [50, 10, 10]])
    m = trimesh.util.concatenate([a, b, c])
    with pytest.warns(slicing.SectionWarning, match=r"touch or branch at \(10, 10, 5\)"):
        res = slicing.analyse_mesh(m, slicing.plane((0, 0, 5), (0, 0, 1)))
    # the third, separate box is still analysed
    (s,) = res.sections
    assert sorted(map(tuple, s.polygon.tolist())) == [(40, 0), (40, 10), (50, 0), (50, 10)]
    with pytest.warns(slicing.SectionWarning), pytest.raises(
            slicing.SectionError, match=r"plane through \(0, 0, 5\)"):
        slicing.analyse_mesh(trimesh.util.concatenate([a, b]),
                             slicing.plane((0, 0, 5), (0, 0, 1)))


# -- files -----------------------------------------------------------------


@pytest.mark.parametrize("ext", ["stl", "obj", "ply", "off", "glb", "gltf", "3mf"])
def test_load_every_mesh_format(tmp_path, ext):
    if ext == "3mf":
        pytest.importorskip("lxml")
    m = P.extruded("l_bracket", 8.0)
    path = tmp_path / f"bracket.{ext}"
    m.export(path)
    res = slicing.analyse_mesh(str(path))
    assert res.info["source"] == str(path)
    assert res.mode == "auto-extrusion"
    (s,) = res.sections
    assert sorted(map(tuple, np.round(s.piece.polygon_3d[:, :2], 5).tolist())) == sorted(
        map(tuple, np.asarray(P.L_BRACKET, float).tolist()))


def test_load_errors(tmp_path):
    with pytest.raises(slicing.MeshError, match="no such file"):
        slicing.load_mesh(tmp_path / "missing.stl")
    bad = tmp_path / "bad.stl"
    bad.write_bytes(b"solid nothing\nthis is not an stl\n")
    with pytest.raises(slicing.MeshError, match="bad.stl"):
        slicing.load_mesh(bad)
    with pytest.raises(slicing.MeshError, match="is a directory"):
        slicing.load_mesh(tmp_path)
    noext = tmp_path / "part"
    noext.write_bytes(b"x")
    with pytest.raises(slicing.MeshError, match="extension"):
        slicing.load_mesh(noext)
    empty = tmp_path / "empty.obj"
    empty.write_text("# nothing\n")
    with pytest.raises(slicing.MeshError, match="empty.obj"):
        slicing.load_mesh(empty)


def test_exports_json_and_arrays(tmp_path):
    Gripper, _ = _grasps_api()
    res = slicing.analyse_mesh(P.extruded("u_channel", 10.0), gripper=Gripper(max_opening=40),
                               top=4)
    d = json.loads(json.dumps(res.to_dict()))
    assert d["kind"] == "mesh" and d["mode"] == "auto-extrusion"
    assert len(d["grasps"]) == len(res.grasps) > 0
    g0 = d["grasps"][0]
    assert set(g0) >= {"rank", "kind", "pose", "width", "finger_points", "approach", "closing",
                       "axis_range", "contacts", "grasp_2d", "section"}
    assert np.allclose(np.array(g0["pose"]), res.grasps[0].pose)
    assert d["sections"][0]["plane"]["matrix"] == res.sections[0].plane.matrix.tolist()
    assert d["options"]["gripper"]["max_opening"] == 40
    arr = res.to_arrays()
    k = len(res.grasps)
    assert arr["pose"].shape == (k, 4, 4) and arr["width"].shape == (k,)
    assert arr["finger_points"].shape == (k, 2, 3)
    assert np.array_equal(arr["score"], np.array([g.score for g in res.grasps]))
    assert arr["axis_range"].tolist() == [[0.0, 10.0]] * k
    path = tmp_path / "g.npz"
    res.save_npz(path)
    with np.load(path) as z:
        assert np.array_equal(z["pose"], arr["pose"])
        assert z["kind"].tolist() == [g.kind for g in res.grasps]


def test_section_figure(tmp_path):
    pytest.importorskip("matplotlib")
    Gripper, _ = _grasps_api()
    res = slicing.analyse_mesh(P.extruded("l_bracket", 10.0), gripper=Gripper(max_opening=50))
    from convexrope import plotting

    fig = plotting.mesh_figure(res, top=2)
    axes = fig.get_axes()
    assert len(axes) == 2 and axes[1].name == "3d"
    gids = {a.get_gid() for a in axes[1].get_children()}
    assert {"mesh", "section", "jaw", "palm"} <= gids
    assert any(a.get_gid() == "jaw" for a in axes[0].findobj())
    out = tmp_path / "f.png"
    fig.savefig(out)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# -- command line ----------------------------------------------------------


@pytest.fixture
def bracket_stl(tmp_path):
    p = tmp_path / "bracket.stl"
    P.extruded("l_bracket", 20.0).export(p)
    return str(p)


def _run(args):
    from click.testing import CliRunner

    from convexrope.cli.parts import mesh_cmd

    return CliRunner().invoke(mesh_cmd, args)


def test_cli_mesh_auto_json(bracket_stl, tmp_path):
    npz = tmp_path / "g.npz"
    r = _run([bracket_stl, "--auto", "--json", "--max-opening", "50", "--top", "3",
              "--npz", str(npz)])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert d["kind"] == "mesh" and d["mode"] == "auto-extrusion"
    assert d["mesh"]["source"] == bracket_stl
    assert len(d["sections"]) == 1 and len(d["sections"][0]["grasps"]) == 3
    assert all(float(g["width"]) <= 50 for g in d["grasps"])
    assert d["extrusion"]["axis"] == [0, 0, 1]
    with np.load(npz) as z:
        assert z["pose"].shape == (3, 4, 4)


def test_cli_mesh_table_plane_heights_and_plot(bracket_stl, tmp_path):
    r = _run([bracket_stl, "--origin", "0", "0", "5", "--normal", "0", "0", "1"])
    assert r.exit_code == 0, r.output
    assert "section 0" in r.stdout and "holds along the axis from 0 to 20" in r.stdout
    assert "squeeze" in r.stdout
    r = _run([bracket_stl, "--heights", "2:20:2", "--normal", "1", "0", "0", "--kind",
              "squeeze"])
    assert r.exit_code == 0, r.output
    assert "section 1" in r.stdout and "expansion" not in r.stdout
    png = tmp_path / "m.png"
    r = _run([bracket_stl, "--plot", str(png), "--top", "2"])
    assert r.exit_code == 0, r.output
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_cli_mesh_errors(bracket_stl, tmp_path):
    r = _run([str(tmp_path / "nope.stl")])
    assert r.exit_code == 1 and "no such file" in r.output and "Traceback" not in r.output
    r = _run([bracket_stl, "--heights", "100,200"])
    assert r.exit_code == 1
    assert "does not meet the mesh" in r.output and "Traceback" not in r.output
    r = _run([bracket_stl, "--auto", "--normal", "0", "0", "1"])
    assert r.exit_code == 2
    r = _run([bracket_stl, "--heights", "a,b"])
    assert r.exit_code == 2
    r = _run([bracket_stl, "--plot", str(tmp_path / "x.gif")])
    assert r.exit_code == 2
    r = _run([bracket_stl, "--min-opening", "10", "--max-opening", "5"])
    assert r.exit_code in (1, 2) and "Traceback" not in r.output


def test_example_files_are_small_and_work():
    here = str(EXAMPLES)
    stl = os.path.join(here, "bracket.stl")
    assert os.path.getsize(stl) < 200_000
    res = slicing.analyse_mesh(stl)
    assert res.mode == "auto-extrusion"
    from convexrope.examples import BRACKET

    (s,) = res.sections
    got = sorted(map(tuple, np.round(s.piece.polygon_3d[:, :2], 4).tolist()))
    assert got == sorted(map(tuple, BRACKET.tolist()))
    assert not math.isnan(res.grasps[0].width)


# -- JSON schema -------------------------------------------------------------


def _mesh_cases():
    from convexrope.grasp import Gripper

    plate = P.plate_with_slot()
    rot, _ = P.transformed(P.extruded("u_channel", 10.0), 3)
    return [
        ("extrusion", P.extruded("u_channel", 10.0), "auto", {"top": 3}),
        ("holes", plate, "auto", {"gripper": Gripper(max_opening=40.0, finger_length=8.0)}),
        ("principal", P.tapered_l(), "auto", {}),
        ("two pieces", P.two_blocks(), slicing.plane((0, 5, 0), (0, 1, 0)), {}),
        ("rotated", rot, "auto", {"kinds": ("squeeze",)}),
        ("skipped planes", P.extruded("l_bracket", 20.0),
         slicing.parallel_planes((0, 0, 1), [-5.0, 10.0, 20.0]), {}),
    ]


@pytest.mark.parametrize("i", range(6), ids=["extrusion", "holes", "principal", "two pieces",
                                              "rotated", "skipped planes"])
def test_to_dict_is_a_schema_document(i):
    pytest.importorskip("jsonschema")
    from convexrope.io import documents as _json

    _, mesh, planes, kw = _mesh_cases()[i]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", slicing.SectionWarning)
        res = slicing.analyse_mesh(mesh, planes, **kw)
    d = json.loads(_json.dumps(res.to_dict()))
    _json.validate(d)
    assert d["schema_version"] == _json.SCHEMA_VERSION and d["kind"] == "mesh"
    assert d["warnings"] == list(res.warnings)
    assert len(d["sections"]) == len(res.sections) and len(d["grasps"]) == len(res.grasps)
    for s, sd in zip(res.sections, d["sections"], strict=True):
        assert sd["ropes"] == json.loads(_json.dumps(_json.ropes_record(s.ropes)))
        assert len(sd["holes"]) == len(s.piece.holes)
    for g, gd in zip(res.grasps, d["grasps"], strict=True):
        assert np.array_equal(np.array(gd["pose"]), g.pose)
    assert [r.n for r in _json.from_json(d)] == [s.ropes.n for s in res.sections]


def test_parts_never_import_plotting():
    import subprocess
    import sys

    code = ("import sys; import convexrope.parts.mesh, convexrope.parts.image; "
            "print([m for m in sys.modules "
            "if m.startswith(('convexrope.plotting', 'matplotlib'))])")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_auto_mode_also_cuts_a_thin_plate_across_its_thickness():
    """A 60 x 40 plate 3.175 thick: the outline's grasps all need an opening
    of 40 or more; squeezing across the thickness needs 3.175."""
    from convexrope.grasp import Gripper

    plate = P.extruded([(0, 0), (60, 0), (60, 40), (0, 40)], 3.175)
    planes, ext = slicing.auto_planes(plate)
    assert ext is not None and len(planes) == 3
    assert all("across the thickness" in p.label for p in planes[1:])
    res = slicing.analyse_mesh(plate, gripper=Gripper(max_opening=30.0))
    widths = [g.width for s in res.sections for g in s.grasps]
    assert widths and min(widths) == pytest.approx(3.175, abs=1e-9)
    # a thick block keeps the one outline section
    planes, _ = slicing.auto_planes(P.extruded([(0, 0), (60, 0), (60, 40), (0, 40)], 8.0))
    assert len(planes) == 1


def test_wrong_kind_of_input_points_to_the_right_command(tmp_path):
    from paths import DATA

    with pytest.raises(convexrope.errors.MeshError, match=r"2D outlines.*convexrope grasps"):
        slicing.load_mesh(DATA / "parts.dxf")
    with pytest.raises(convexrope.errors.MeshError, match=r"an image.*convexrope image"):
        slicing.load_mesh(EXAMPLES / "bracket.png")
    r = _run([str(DATA / "parts.dxf")])
    assert r.exit_code != 0 and "convexrope grasps" in r.output


def test_step_goes_through_cascadio(tmp_path):
    pytest.importorskip("cascadio")
    bad = tmp_path / "part.step"
    bad.write_text("ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n")
    with pytest.raises((convexrope.errors.MeshError, convexrope.ConvexRopeError)) as info:
        slicing.load_mesh(bad)
    assert "pip install" not in str(info.value)  # the reader is there; the file is empty
