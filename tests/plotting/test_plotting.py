"""The paper's figures: every kind is rendered and the picture itself checked."""

import dataclasses
import importlib.util
import io
import math

import numpy as np
import pytest

pytest.importorskip("matplotlib")

import convexrope  # noqa: E402
from convexrope import plotting  # noqa: E402
from convexrope.examples import (  # noqa: E402
    HOOK,
    SPIRAL,  # noqa: E402
    YOKE,
)
from convexrope.grasp import Contact, Grasp  # noqa: E402

HAS_GRASPS = importlib.util.find_spec("convexrope.grasp") is not None
needs_grasps = pytest.mark.skipif(not HAS_GRASPS, reason="convexrope.grasp not present")


def gid(obj, name):
    return obj.findobj(lambda a: a.get_gid() == name)


def png_info(data: bytes):
    """(width, height, rgb pixel array) of a PNG."""
    from PIL import Image

    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    im = Image.open(io.BytesIO(data))
    rgb = np.asarray(im.convert("RGB")).astype(np.int64)
    return im.size[0], im.size[1], rgb


def count_color(rgb, hexcolor, tol=40):
    c = np.array([int(hexcolor[i:i + 2], 16) for i in (1, 3, 5)])
    return int((np.abs(rgb - c).max(axis=2) <= tol).sum())


@pytest.fixture(scope="module")
def yoke():
    return convexrope.ropes(YOKE)


def test_polygon_panel_draws_polygon_hull_hidden_and_labels(yoke):
    ax = plotting.plot_polygon(yoke)
    (poly,) = gid(ax, "polygon")
    np.testing.assert_array_equal(poly.get_xy()[:-1], YOKE)
    (hull,) = gid(ax, "hull")
    np.testing.assert_array_equal(np.column_stack(hull.get_data()),
                                  YOKE[np.append(yoke.hull, yoke.hull[0])])
    (hidden,) = gid(ax, "hidden")
    np.testing.assert_array_equal(hidden.get_offsets(), YOKE[yoke.hidden])
    labels = gid(ax, "vertex-label")
    assert sorted(int(t.get_text()) for t in labels) == list(range(yoke.n))
    assert ax.get_aspect() == 1.0
    assert {t.get_text() for t in ax.get_legend().get_texts()} >= {"part", "convex hull",
                                                                    "hidden vertex"}


def test_labels_follow_the_option(yoke):
    assert gid(plotting.plot_polygon(yoke, labels=False), "vertex-label") == []
    big = convexrope.ropes([(math.cos(t), math.sin(t)) for t in np.linspace(0, 6, 60)])
    assert gid(plotting.plot_polygon(big), "vertex-label") == []  # auto: too many
    assert len(gid(plotting.plot_polygon(big, labels=True), "vertex-label")) == 60


@pytest.mark.parametrize("sense", ["ccw", "cw"])
def test_tree_panel_has_one_arrow_per_visible_vertex(yoke, sense):
    ax = plotting.plot_tree(yoke, sense)
    arrows = [a for a in gid(ax, f"tree-{sense}") + gid(ax, "hull-loop")
              if hasattr(a, "arrow_patch") and a.arrow_patch is not None]
    assert len(arrows) == int(yoke.visible.sum())
    tree = {(int(c), int(p)) for c, p in yoke.tree(sense)}
    drawn = set()
    for a in arrows:
        q = tuple(a.xy)
        p = tuple(a.xyann)
        c = int(np.flatnonzero((YOKE == q).all(axis=1))[0])
        s = int(np.flatnonzero((YOKE == p).all(axis=1))[0])
        drawn.add((c, s))
    assert drawn == tree
    loop = [a for a in gid(ax, "hull-loop") if hasattr(a, "arrow_patch")]
    assert len(loop) == len(yoke.hull_boundary)


def test_big_tree_uses_a_line_collection():
    t = np.linspace(0, 2 * np.pi, 600, endpoint=False)
    rad = 1 + 0.3 * (np.arange(600) % 2)
    r = convexrope.ropes(np.column_stack([np.cos(t) * rad, np.sin(t) * rad]))
    ax = plotting.plot_tree(r, "ccw")
    (lc,) = [a for a in gid(ax, "tree-ccw") if hasattr(a, "get_segments")]
    assert len(lc.get_segments()) == int(r.visible.sum())
    (loop,) = gid(ax, "hull-loop")
    np.testing.assert_array_equal(np.column_stack(loop.get_data())[:-1],
                                  r.vertices[r.hull_boundary])


def test_vertex_panel_shows_ropes_arc_obstructing_and_shadow(yoke):
    j = 7
    ax = plotting.plot_vertex(yoke, j)
    for sense in ("ccw", "cw"):
        (line,) = gid(ax, f"rope-{sense}")
        np.testing.assert_array_equal(np.column_stack(line.get_data()), YOKE[yoke.rope(j, sense)])
    (card,) = gid(ax, "cardioid")
    np.testing.assert_array_equal(card.get_xy()[:-1], YOKE[yoke.cardioid_hull(j)])
    (wedge,) = gid(ax, "free-arc")
    a0, a1 = np.degrees(yoke.arc_angles[j])
    assert (wedge.theta1, wedge.theta2) == pytest.approx((a0, a1))
    assert tuple(wedge.center) == tuple(YOKE[j])
    (ob,) = [a for a in gid(ax, "obstructing") if hasattr(a, "get_offsets")]
    np.testing.assert_array_equal(ob.get_offsets(), YOKE[[yoke.ccw_source[j], yoke.cw_source[j]]])
    names = sorted(a.get_text() for a in gid(ax, "obstructing") if hasattr(a, "get_text"))
    assert names == ["a", "b"]
    # Fig. 7: the clearance segments end at the shadow points
    pts = np.vstack([p.get_offsets() for p in gid(ax, "shadow-point")])
    want = [yoke.ccw_shadow.point[j], yoke.cw_shadow.point[j]]
    np.testing.assert_allclose(sorted(map(tuple, pts)), sorted(map(tuple, want)))
    texts = [a.get_text() for a in gid(ax, "clearance") if hasattr(a, "get_text")]
    assert f"CCW clearance {yoke.ccw_shadow.clearance[j]:.3g}" in texts
    assert f"CW clearance {yoke.cw_shadow.clearance[j]:.3g}" in texts
    assert len(gid(ax, "shadow-edge")) == 2


def test_vertex_panel_options_leave_parts_out(yoke):
    ax = plotting.plot_vertex(yoke, 7, rope=False, cardioid=False, shadow=False)
    assert gid(ax, "rope-ccw") == gid(ax, "cardioid") == gid(ax, "shadow-ray") == []
    assert len(gid(ax, "free-arc")) == 1


def test_vertex_panel_for_an_escaping_ray_and_a_hidden_vertex(yoke):
    ax = plotting.plot_vertex(yoke, 3)  # the flank notch: both rays escape? one does
    labels = [a.get_text() for a in gid(ax, "clearance") if hasattr(a, "get_text")]
    expect = sum(1 for c in (yoke.ccw_shadow.clearance[3], yoke.cw_shadow.clearance[3])
                 if math.isinf(c))
    assert labels.count("escapes") == expect
    ax = plotting.plot_vertex(yoke, 8)
    assert gid(ax, "rope-ccw") == [] and "hidden" in gid(ax, "target")[-1].get_text()


def test_default_vertex_is_a_pocket_vertex_with_a_shadow():
    for part in (YOKE, HOOK, SPIRAL):
        r = convexrope.ropes(part)
        j = plotting.default_vertex(r)
        assert r.visible[j] and j not in r.hull_boundary
        cl = [r.ccw_shadow.clearance[j], r.cw_shadow.clearance[j]]
        assert any(0 < c < math.inf for c in cl)


def test_arcs_panel_one_wedge_per_visible_vertex(yoke):
    ax = plotting.plot_arcs(yoke)
    (pc,) = [a for a in gid(ax, "arc") if hasattr(a, "get_paths") and len(a.get_paths()) > 1]
    assert len(pc.get_paths()) == int(yoke.visible.sum())
    (hidden,) = gid(ax, "hidden")
    assert len(hidden.get_offsets()) == len(yoke.hidden)


def fake_grasps():
    """Two grasps built by hand, for the drawing alone: a squeeze on the lugs
    (jaws at x = 0 and 80) and an expansion in the slot (jaws at x = 34 and
    42), both coming down from above."""
    def contact(vs, sense):
        pts = tuple(tuple(p) for p in YOKE[vs].tolist())
        return Contact(tuple(vs), pts, sense, "virtual", (pts[0], pts[-1]))

    def g(kind, a, b, pose, width):
        return Grasp(kind=kind, contacts=(contact(a, "ccw"), contact(b, "cw")),
                     approach=(0.0, -1.0), closing=(1.0, 0.0), width=float(width),
                     center=tuple(pose), pose=(*pose, -math.pi / 2, width), depth=(0.0, 10.0),
                     pose_depth=0.0, overlap=20.0, force_closure=True, centroid_offset=0.0,
                     width_margin=1.0, misalignment=0.0, score=1.0)
    return [g("squeeze", [13, 15], [2, 4], [40, 8], 80),
            g("expansion", [10, 11], [6, 7], [38, 12], 8)]


def test_grasps_panel_draws_jaws_palm_contacts_best_first(yoke):
    gs = fake_grasps()
    ax = plotting.plot_grasps(gs, ropes=yoke, top=2)
    jaws = gid(ax, "jaw")
    assert len(jaws) == 4 and len(gid(ax, "palm")) == 2
    contacts = np.vstack([c.get_offsets() for c in gid(ax, "contact")])
    assert {tuple(p) for p in contacts} == {tuple(p) for p in YOKE[[13, 15, 2, 4, 10, 11, 6, 7]]}
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels[0].startswith("#1 squeeze (virtual-virtual)")
    assert labels[1].startswith("#2 expansion")
    thick = 0.025 * 80
    # drawn worst first: the expansion jaws stand inside the slot, against its walls
    exp0, exp1 = (j.get_xy()[:, 0] for j in jaws[:2])
    assert (exp0.min(), exp0.max()) == pytest.approx((34, 34 + thick))
    assert (exp1.min(), exp1.max()) == pytest.approx((42 - thick, 42))
    # the squeeze jaws stand outside the part, on the far side of their contacts
    sq0, sq1 = (j.get_xy()[:, 0] for j in jaws[2:])
    assert (sq0.min(), sq0.max()) == pytest.approx((-thick, 0))
    assert (sq1.min(), sq1.max()) == pytest.approx((80, 80 + thick))
    # fingertips at the pose; the palm behind the part (approach: palm -> part)
    assert jaws[2].get_xy()[:, 1].min() == pytest.approx(8)
    palm = gid(ax, "palm")[-1].get_xy()
    assert palm[:, 1].min() > YOKE[:, 1].max()
    assert len(gid(plotting.plot_grasps(gs, ropes=yoke, top=1), "jaw")) == 2
    # a finite finger length puts the palm that far behind the tips
    ax = plotting.plot_grasps(gs[:1], ropes=yoke, finger_length=20)
    assert gid(ax, "palm")[0].get_xy()[:, 1].min() == pytest.approx(28)


def test_distinct_grasps_drop_the_mirror_approach():
    a, b = fake_grasps()
    mirror = dataclasses.replace(a, approach=(0.0, 1.0), closing=(-1.0, 0.0),
                                 contacts=(a.contacts[1], a.contacts[0]))
    assert plotting.distinct_grasps([a, mirror, b]) == [a, b]


def test_grasps_panel_with_no_grasp_says_so(yoke):
    ax = plotting.plot_grasps([], ropes=yoke)
    assert gid(ax, "jaw") == [] and "no reachable grasp" in gid(ax, "grasp-label")[0].get_text()
    with pytest.raises(ValueError, match="ropes="):
        plotting.plot_grasps([])


def test_expand_kinds():
    assert plotting.expand_kinds("all") == list(plotting.KINDS)
    assert plotting.expand_kinds(["trees", "ccw-tree", "polygon"]) == ["ccw-tree", "cw-tree",
                                                                      "polygon"]
    with pytest.raises(ValueError, match="known kinds"):
        plotting.expand_kinds(["pie"])


@pytest.mark.parametrize("kinds, gids", [
    (["polygon"], ["polygon", "hull"]),
    (["ccw-tree"], ["tree-ccw", "hull-loop"]),
    (["cw-tree"], ["tree-cw", "hull-loop"]),
    (["vertex"], ["rope-ccw", "rope-cw", "cardioid", "free-arc", "obstructing", "clearance"]),
    (["arcs"], ["arc"]),
    (["polygon", "trees", "vertex", "arcs"], ["hull", "tree-ccw", "tree-cw", "free-arc", "arc"]),
])
def test_png_has_the_size_and_the_drawing(yoke, tmp_path, kinds, gids):
    fig = plotting.figure(yoke, kinds, size=(4 * len(kinds), 3.5), dpi=50)
    assert len(fig.axes) == len(plotting.expand_kinds(kinds))
    for g in gids:
        assert gid(fig, g), g
    path = tmp_path / "fig.png"
    plotting.save(fig, path)
    data = path.read_bytes()
    w, h, rgb = png_info(data)
    assert (w, h) == (200 * len(kinds), 175)
    # the picture holds the part's grey fill and the figure's own colours
    assert count_color(rgb, plotting.COLORS["part"], tol=8) > 200
    colour = {"hull": "hull", "tree-ccw": "ccw", "tree-cw": "cw", "rope-ccw": "ccw"}
    for g in gids:
        if g in colour:
            assert count_color(rgb, plotting.COLORS[colour[g]], tol=30) > 10, g
    if "arc" in gids:  # translucent wedges (alpha 0.6) over the white background
        c = np.array([int(plotting.COLORS["arc"][i:i + 2], 16) for i in (1, 3, 5)])
        blend = "#" + "".join(f"{int(round(0.6 * v + 0.4 * 255)):02x}" for v in c)
        assert count_color(rgb, blend, tol=12) > 50


def test_svg_and_pdf_outputs(yoke, tmp_path):
    fig = plotting.figure(yoke, ["vertex"], vertex=7, size=(5, 4))
    svg = tmp_path / "v.svg"
    plotting.save(fig, svg)
    text = svg.read_text()
    for g in ("polygon", "hull", "rope-ccw", "rope-cw", "cardioid", "free-arc", "obstructing",
              "shadow-ray", "clearance"):
        assert f'id="{g}' in text, g
    assert 'width="360pt" height="288pt"' in text
    pdf = tmp_path / "v.pdf"
    plotting.save(fig, pdf)
    assert pdf.read_bytes()[:5] == b"%PDF-" and pdf.stat().st_size > 2000


@needs_grasps
def test_figure_computes_grasps_when_asked(yoke, tmp_path):
    fig = plotting.figure(yoke, ["grasps"], top=2, dpi=50)
    jaws = gid(fig, "jaw")
    from convexrope.grasp import grasps

    gs = grasps(yoke)
    assert len(jaws) == 2 * min(2, len(gs)) and len(gs) > 0
    plotting.save(fig, tmp_path / "g.png")
    w, h, rgb = png_info((tmp_path / "g.png").read_bytes())
    assert count_color(rgb, plotting.COLORS["grasps"][0], tol=60) > 20


@needs_grasps
def test_demo_figure_panels_of_two_parts(tmp_path):
    from convexrope.grasp import grasps

    rs = {"yoke": convexrope.ropes(YOKE), "hook": convexrope.ropes(HOOK)}
    gs = {n: grasps(r, top=5) for n, r in rs.items()}
    fig = plotting.demo_figure(rs, gs, dpi=40)
    axes = fig.get_axes()
    assert len(axes) == 5
    assert axes[0].get_title().startswith("yoke: best grasps")
    assert axes[-1].get_title().startswith("hook: vertex")
    assert gid(axes[0], "jaw") and gid(axes[2], "tree-ccw") and gid(axes[-1], "rope-ccw")
    plotting.save(fig, tmp_path / "d.png")
    assert (tmp_path / "d.png").read_bytes()[:4] == b"\x89PNG"


def test_without_matplotlib_the_error_names_package_and_extra(monkeypatch):
    import sys

    for name in list(sys.modules):
        if name == "matplotlib" or name.startswith("matplotlib."):
            monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import fails
    with pytest.raises(convexrope.errors.MissingDependencyError,
                       match=r"matplotlib: pip install 'convexrope\[plot\]'"):
        plotting.plot_polygon(YOKE)
