"""Silhouettes from images: convexrope.parts.image and ``convexrope image``."""

from __future__ import annotations

import json
import math
import os
import warnings

import numpy as np
import pytest

pytest.importorskip("skimage")
shapely = pytest.importorskip("shapely")

from paths import EXAMPLES  # noqa: E402

import convexrope  # noqa: E402
from convexrope.core.validate import InvalidPolygonError, prepare  # noqa: E402
from convexrope.examples import BRACKET, SPIRAL  # noqa: E402
from convexrope.parts import image as images  # noqa: E402

try:
    from . import parts3d as P
except ImportError:  # pragma: no cover
    import parts3d as P


def _star(n=7, r0=80.0, r1=35.0, c=100.0, phase=0.1):
    return np.array([(c + (r0 if k % 2 == 0 else r1) * math.cos(k * math.pi / n + phase),
                      c + (r0 if k % 2 == 0 else r1) * math.sin(k * math.pi / n + phase))
                     for k in range(2 * n)])


#: (name, polygon in pixels (x = col, y = row), image shape)
CASES = [
    ("spiral", SPIRAL * 12 + 10, (150, 150)),  # hidden vertices in the pocket
    ("bracket", BRACKET * 4 + 10, (230, 270)),  # slot, notch, virtual surfaces
    ("comb", np.asarray(P.COMB, float) * 5 + 7, (110, 190)),
    ("star", _star(), (200, 200)),  # slanted edges
]


def _wavy_strip(amplitude=2.0, gap=1.0, length=60.0, step=0.5, period=3.0):
    x = np.arange(0, length + 1e-9, step)
    bot = np.stack([x, amplitude * np.sin(x / period)], 1)
    top = np.stack([x[::-1], amplitude * np.sin(x[::-1] / period) + gap], 1)
    return np.vstack([bot, top])


# -- the polygon comes back ------------------------------------------------


@pytest.mark.parametrize("tol", [1.0, 2.5])
@pytest.mark.parametrize("name,poly,shape", CASES, ids=[c[0] for c in CASES])
def test_rasterized_polygon_gives_its_visible_vertices(name, poly, shape, tol):
    from shapely.geometry import Point, Polygon

    img = P.rasterize(poly, shape)
    res = images.analyse_image(img, tolerance=tol)
    assert len(res.contours) == 1
    c = res.contours[0]
    assert c.tolerance == tol
    rt = convexrope.ropes(poly)
    ri = c.ropes
    truth = np.asarray(poly, dtype=float)
    got = c.polygon
    ring = Polygon(truth).exterior
    near = tol + 1.5  # simplification + marching squares cutting corners
    # every visible corner of the polygon has a visible image vertex near it
    for j in np.flatnonzero(rt.visible):
        if P.turn_angle(truth, j) < math.radians(20):
            continue
        d = np.linalg.norm(got[ri.visible] - truth[j], axis=1)
        assert d.min() <= near, (j, d.min())
    # every visible image vertex is on the polygon's boundary, to a pixel
    for p in got[ri.visible]:
        assert ring.distance(Point(*p)) <= 1.0
    # image vertices near a hidden vertex of the polygon are hidden too
    hidden = np.flatnonzero(~rt.visible)
    for j in hidden:
        close = np.linalg.norm(got - truth[j], axis=1) <= near
        assert not ri.visible[close].any()
    if name == "spiral":
        assert len(hidden) > 0 and (~ri.visible).sum() >= len(hidden)
    # the simplified polygon is simple, CCW and starts at its smallest vertex
    prepare(got, validate=True)
    assert ri.input_ccw and ri.start == 0
    # fewer vertices than the raw contour
    assert ri.n < c.raw_points / 4


def test_coordinates_are_column_row_with_y_down():
    # an asymmetric part: a 60 x 20 bar at the top of the image, a 10-wide
    # leg hanging down from its left end
    poly = [(10, 5), (70, 5), (70, 25), (20, 25), (20, 80), (10, 80)]
    img = P.rasterize(poly, (100, 90))
    res = images.analyse_image(img)
    (c,) = res.contours
    x, y = c.polygon[:, 0], c.polygon[:, 1]
    # the bar is wide in x (columns), the leg long in y (rows, downward)
    assert x.min() == pytest.approx(9.5, abs=0.6) and x.max() == pytest.approx(70.5, abs=0.6)
    assert y.min() == pytest.approx(4.5, abs=0.6) and y.max() == pytest.approx(80.5, abs=0.6)
    rows, cols = np.nonzero(res.mask)
    assert rows.min() == 5 and cols.max() == 70  # the mask is in (row, col)
    # the vertex numbering starts at the smallest x, then smallest y
    assert c.polygon[0].tolist() == sorted(c.polygon.tolist())[0]


def test_scale_gives_physical_units():
    Gripper = pytest.importorskip("convexrope.grasp").Gripper
    poly = BRACKET * 4 + 10  # 4 px per mm
    img = P.rasterize(poly, (230, 270))
    px = images.analyse_image(img, gripper=Gripper(max_opening=400))
    mm = images.analyse_image(img, scale=0.25, unit="mm", gripper=Gripper(max_opening=100))
    a, b = px.contours[0], mm.contours[0]
    assert np.allclose(b.polygon, 0.25 * a.polygon)
    assert np.array_equal(b.polygon_px, a.polygon_px)
    assert mm.unit == "mm" and px.unit == "px"
    wa = sorted(g.width for g in a.grasps)
    wb = sorted(g.width for g in b.grasps)
    assert wb == pytest.approx([0.25 * w for w in wa])
    # the gripper is in the output units: 100 mm = 400 px
    assert len(wa) == len(wb) > 0
    narrow = images.analyse_image(img, scale=0.25, gripper=Gripper(max_opening=55))
    assert all(g.width <= 55 for g in narrow.contours[0].grasps)
    assert len(narrow.contours[0].grasps) < len(wb)
    d = mm.to_dict()
    assert d["scale"] == 0.25 and d["unit"] == "mm" and d["kind"] == "image"


# -- segmentation ----------------------------------------------------------


def test_threshold_otsu_object_side_and_inversion():
    rng = np.random.default_rng(0)
    poly = BRACKET * 3 + 8
    base = P.rasterize(poly, (170, 200), inside=60, outside=190).astype(float)
    noisy = np.clip(base + rng.normal(0, 12, base.shape), 0, 255).astype(np.uint8)
    mask, info = images.to_mask(noisy)
    assert info["method"] == "otsu" and info["object"] == "dark"
    assert 60 / 255 < info["threshold"] < 190 / 255
    clean = P.rasterize(poly, (170, 200)) < 128
    assert (mask != clean).mean() < 0.002
    # the inverted picture gives the same object (auto: the border is background)
    mask2, info2 = images.to_mask(255 - noisy)
    assert info2["object"] == "light" and (mask2 != mask).mean() < 0.001
    # forcing the wrong side gives the background
    mask3, _ = images.to_mask(noisy, object="light")
    assert np.array_equal(mask3, ~mask)
    # a fixed threshold, as a fraction of full scale, any bit depth
    m16, i16 = images.to_mask(base.astype(np.uint16) * 257, threshold=0.5)
    assert i16["method"] == "fixed" and np.array_equal(m16, clean)
    # Otsu separates the part from the noise: same polygon as the clean image
    a = images.analyse_image(noisy, tolerance=1.5).contours[0]
    b = images.analyse_image(clean, tolerance=1.5).contours[0]
    assert abs(a.ropes.n - b.ropes.n) <= 4


def test_colour_alpha_and_binary_inputs():
    poly = SPIRAL * 10 + 6
    gray = P.rasterize(poly, (115, 115))
    ref = images.analyse_image(gray).contours[0].polygon
    rgb = np.stack([gray, gray // 2, 255 - (255 - gray) // 3], axis=2)
    assert np.array_equal(images.analyse_image(rgb).contours[0].polygon, ref)
    # transparent background, opaque part (the colour is meaningless)
    rgba = np.zeros((*gray.shape, 4), np.uint8)
    rgba[..., 3] = np.where(gray < 128, 255, 0)
    mask, info = images.to_mask(rgba)
    assert info["source"] == "alpha" and np.array_equal(mask, gray < 128)
    # a boolean mask is its own segmentation
    mask, info = images.to_mask(gray < 128)
    assert info["method"] == "binary" and info["threshold"] is None
    assert np.array_equal(images.analyse_image(gray < 128).contours[0].polygon, ref)


def test_pieces_holes_specks_and_border():
    img = np.full((120, 160), 255, np.uint8)
    big = [(10, 10), (90, 10), (90, 70), (10, 70)]
    small = [(110, 20), (150, 20), (150, 50), (110, 50)]
    img[P.rasterize(big, img.shape, holes=[[(30, 30), (60, 30), (60, 50), (30, 50)]]) < 128] = 0
    img[P.rasterize(small, img.shape) < 128] = 0
    img[100:102, 5:7] = 0  # a speck of 4 pixels
    img[95:120, 130:160] = 0  # a piece cut by the image border
    with pytest.warns(images.ImageWarning) as rec:
        res = images.analyse_image(img)
    msgs = " | ".join(str(w.message) for w in rec)
    assert "smaller than 16 pixels dropped" in msgs
    assert "touches the image border" in msgs
    assert list(res.warnings) == [str(w.message) for w in rec]
    assert len(res.contours) == 3
    areas = [c.area_px for c in res.contours]
    assert areas == sorted(areas, reverse=True)
    c0 = res.contours[0]
    assert c0.holes == 1 and not c0.touches_border
    # the hole is filled for the outline: a plain rectangle
    assert c0.ropes.n == 4
    assert [c.touches_border for c in res.contours].count(True) == 1
    with pytest.warns(images.ImageWarning, match="specks"):
        top1 = images.analyse_image(img, max_contours=1)
    assert len(top1.contours) == 1


def test_simplification_stays_simple():
    ring = _wavy_strip()
    # plain Douglas-Peucker at 5 crosses itself ...
    from skimage.measure import approximate_polygon

    closed = np.vstack([ring, ring[:1]])
    with pytest.raises(InvalidPolygonError):
        prepare(approximate_polygon(closed, 5.0)[:-1], validate=True)
    # ... simplify() halves the tolerance until it does not
    poly, used = images.simplify(ring, 5.0)
    assert used == 2.5
    prepare(poly, validate=True)
    poly1, used1 = images.simplify(ring, 1.0)
    assert used1 == 1.0 and len(poly1) >= len(poly)
    # tolerance 0 keeps every corner of the contour
    p0, u0 = images.simplify(ring, 0.0)
    assert u0 == 0.0 and len(p0) >= len(poly1)


def test_image_with_a_self_crossing_simplification_reports_the_tolerance_used():
    # a wavy strip 2 px thick with 4 px waves, simplified to 10 px
    ring = _wavy_strip(amplitude=4.0, gap=2.0, length=200.0, step=0.25, period=6.0)
    ring += [5.0, 9.0]
    img = P.rasterize(ring, (22, 212))
    with pytest.warns(images.ImageWarning, match="to keep the polygon simple"):
        res = images.analyse_image(img, tolerance=10.0)
    c = res.contours[0]
    assert c.tolerance == 5.0
    prepare(c.polygon, validate=True)


def test_errors():
    with pytest.raises(images.ImageError, match="uniform"):
        images.analyse_image(np.zeros((20, 20), np.uint8))
    with pytest.raises(images.ImageError, match="no such file"):
        images.analyse_image("/nonexistent/part.png")
    speck = np.full((30, 30), 255, np.uint8)
    speck[10:12, 10:12] = 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", images.ImageWarning)
        with pytest.raises(images.ImageError, match="no contour"):
            images.analyse_image(speck)
    with pytest.raises(ValueError, match="scale"):
        images.analyse_image(speck, scale=-1)
    with pytest.raises(ValueError, match="threshold"):
        images.to_mask(speck, threshold=3)


@pytest.mark.parametrize("ext", ["png", "jpg", "tif"])
def test_read_png_jpeg_tiff(tmp_path, ext):
    from skimage.io import imsave

    poly = BRACKET * 3 + 8
    img = P.rasterize(poly, (170, 200), inside=10, outside=245)
    path = tmp_path / f"part.{ext}"
    imsave(path, img, check_contrast=False)
    res = images.analyse_image(str(path), tolerance=1.5)
    assert res.source == str(path)
    ref = images.analyse_image(img, tolerance=1.5).contours[0]
    got = res.contours[0]
    if ext == "jpg":  # lossy: the same polygon to a pixel or so
        assert abs(got.ropes.n - ref.ropes.n) <= 3
    else:
        assert np.array_equal(got.polygon, ref.polygon)
    bad = tmp_path / f"bad.{ext}"
    bad.write_bytes(b"not an image")
    with pytest.raises(images.ImageError, match="bad"):
        images.read_image(bad)


def test_json_and_figure(tmp_path):
    pytest.importorskip("matplotlib")
    img = P.rasterize(BRACKET * 3 + 8, (170, 200))
    res = images.analyse_image(img, top=3)
    d = json.loads(json.dumps(res.to_dict()))
    (c,) = d["contours"]
    assert len(c["grasps"]) == 3 and c["visible"] == list(range(len(c["polygon"])))
    assert "y down" in d["coordinates"]
    from convexrope import plotting

    fig = plotting.image_figure(res, top=2)
    (ax,) = fig.get_axes()
    gids = [a.get_gid() for a in ax.get_children()]
    assert "image" in gids and "polygon" in gids
    assert gids.count("jaw") == 4  # two grasps, two jaws each
    # the image is shown as in the file: row 0 at the top
    lo, hi = ax.get_ylim()
    assert lo > hi
    out = tmp_path / "f.png"
    fig.savefig(out)
    assert out.read_bytes()[:4] == b"\x89PNG"


# -- command line ----------------------------------------------------------


def _run(args):
    from click.testing import CliRunner

    from convexrope.cli.parts import image_cmd

    return CliRunner().invoke(image_cmd, args)


@pytest.fixture
def bracket_png(tmp_path):
    from skimage.io import imsave

    p = tmp_path / "bracket.png"
    imsave(p, P.rasterize(BRACKET * 4 + 10, (230, 270)), check_contrast=False)
    return str(p)


def test_cli_image_table_json_plot(bracket_png, tmp_path):
    r = _run([bracket_png])
    assert r.exit_code == 0, r.output
    assert "contour 0" in r.stdout and "squeeze" in r.stdout and "y down" in r.stdout
    r = _run([bracket_png, "--json", "--scale", "0.25", "--unit", "mm", "--max-opening", "55",
              "--kind", "squeeze", "--tolerance", "2"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert d["unit"] == "mm" and d["options"]["tolerance_px"] == 2.0
    gs = d["contours"][0]["grasps"]
    assert gs and all(g["kind"] == "squeeze" and float(g["width"]) <= 55 for g in gs)
    assert d["options"]["angle_tol"] == pytest.approx(math.radians(3.0))
    png = tmp_path / "o.png"
    r = _run([bracket_png, "--plot", str(png), "--threshold", "0.5", "--object", "dark"])
    assert r.exit_code == 0, r.output
    assert os.path.getsize(png) > 1000


def test_cli_image_errors(tmp_path, bracket_png):
    r = _run([str(tmp_path / "none.png")])
    assert r.exit_code == 1 and "no such file" in r.output and "Traceback" not in r.output
    from skimage.io import imsave

    blank = tmp_path / "blank.png"
    imsave(blank, np.full((20, 20), 255, np.uint8), check_contrast=False)
    r = _run([str(blank)])
    assert r.exit_code == 1 and "uniform" in r.output and "Traceback" not in r.output
    r = _run([bracket_png, "--threshold", "2"])
    assert r.exit_code == 2
    r = _run([bracket_png, "--object", "grey"])
    assert r.exit_code == 2


def test_example_png():
    here = str(EXAMPLES / "bracket.png")
    assert os.path.getsize(here) < 200_000
    res = images.analyse_image(here, scale=0.2, unit="mm")
    (c,) = res.contours
    # the silhouette is the bracket drawn upright at 5 px/mm with a 10 px
    # margin: mm = (x, 50 - y) after removing the margin
    mm = np.column_stack([c.polygon[:, 0] - 2.0, 50.0 - (c.polygon[:, 1] - 2.0)])
    from shapely.geometry import Point, Polygon

    ring = Polygon(BRACKET).exterior
    assert max(ring.distance(Point(*p)) for p in mm) <= 0.3
    assert c.ropes.visible.all()


# -- JSON schema -------------------------------------------------------------


@pytest.mark.parametrize("kw", [{}, {"scale": 0.25, "unit": "mm", "top": 2},
                                {"threshold": 0.5, "object": "dark", "kinds": ("squeeze",)}],
                         ids=["pixels", "scaled", "fixed"])
@pytest.mark.parametrize("name,poly,shape", CASES, ids=[c[0] for c in CASES])
def test_to_dict_is_a_schema_document(name, poly, shape, kw):
    pytest.importorskip("jsonschema")
    from convexrope.io import documents as _json

    img = P.rasterize(poly, shape)
    if kw.get("threshold") is not None:  # more than two grey levels: a threshold applies
        img = img.astype(float) / 255.0 * 0.8 + 0.1
    res = images.analyse_image(img, **kw)
    d = json.loads(_json.dumps(res.to_dict()))
    _json.validate(d)
    assert d["schema_version"] == _json.SCHEMA_VERSION and d["kind"] == "image"
    assert d["segmentation"]["method"] == ("fixed" if "threshold" in kw else "binary")
    for c, cd in zip(res.contours, d["contours"], strict=True):
        assert cd["ropes"] == json.loads(_json.dumps(_json.ropes_record(c.ropes)))
        assert cd["grasps"] == json.loads(_json.dumps(_json.grasp_records(c.grasps)))
    assert [r.n for r in _json.from_json(d)] == [c.ropes.n for c in res.contours]


# -- the alpha channel only where it separates something --------------------


def _stray_alpha(gray):
    """A dark part on a light, fully opaque ground, but for 3 pixels in each
    corner whose alpha is below full (as in scikit-image's horse.png)."""
    rgba = np.stack([gray, gray, gray, np.full_like(gray, 255)], axis=2)
    for r, c in [(0, 0), (0, -1), (-1, 0), (-1, -1)]:
        for dr, dc in [(0, 0), (0, 1), (1, 0)]:
            rgba[r + (dr if r == 0 else -dr), c + (dc if c == 0 else -dc), 3] = 0
    return rgba


def test_stray_alpha_pixels_do_not_switch_to_the_alpha_channel(tmp_path):
    gray = P.rasterize(SPIRAL * 10 + 6, (115, 115))
    ref = images.analyse_image(gray).contours[0].polygon
    rgba = _stray_alpha(gray)
    mask, info = images.to_mask(rgba)
    assert info["source"] == "grey" or info["source"] == "luminance"
    assert "12 pixel(s)" in info["reason"] and "too few" in info["reason"]
    assert np.array_equal(images.analyse_image(rgba).contours[0].polygon, ref)
    # asked for, the alpha channel is used: the part is then the frame
    mask, info = images.to_mask(rgba, alpha="use")
    assert info["source"] == "alpha" and mask.sum() == mask.size - 12
    # a real cut-out is used in auto mode, and ignored when asked
    cut = np.zeros((*gray.shape, 4), np.uint8)
    cut[..., :3] = 90
    cut[..., 3] = np.where(gray < 128, 255, 0)
    mask, info = images.to_mask(cut)
    assert info["source"] == "alpha" and "transparent background" in info["reason"]
    assert np.array_equal(mask, gray < 128)
    with pytest.raises(images.ImageError, match="uniform"):
        images.to_mask(cut, alpha="ignore")  # the colour is one grey: nothing to find
    with pytest.raises(images.ImageError, match="no alpha channel"):
        images.to_mask(gray, alpha="use")


def test_object_is_always_honoured_and_reported(tmp_path):
    from click.testing import CliRunner
    from skimage.io import imsave

    from convexrope.cli import main

    gray = P.rasterize(SPIRAL * 10 + 6, (115, 115))
    cut = np.zeros((*gray.shape, 4), np.uint8)
    cut[..., 3] = np.where(gray < 128, 255, 0)
    for obj, want in [("auto", gray < 128), ("light", gray < 128), ("dark", gray >= 128)]:
        mask, info = images.to_mask(cut, object=obj)
        assert info["object"] == ("light" if obj == "auto" else obj)
        assert np.array_equal(mask, want)
    path = tmp_path / "stray.png"
    imsave(path, _stray_alpha(gray), check_contrast=False)
    runner = CliRunner()
    out = runner.invoke(main, ["image", str(path), "--object", "dark", "--top", "1"])
    assert out.exit_code == 0, out.output
    head = out.stdout.splitlines()[0]
    assert "segmented on" in head and "object dark" in head and "too few" in head
    out = runner.invoke(main, ["image", str(path), "--alpha", "ignore", "--json", "--top", "1"])
    doc = json.loads(out.stdout)
    assert doc["segmentation"]["alpha"] == "ignore" and doc["options"]["alpha"] == "ignore"
    assert doc["segmentation"]["reason"] == "alpha ignored (--alpha ignore)"
