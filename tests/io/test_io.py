"""Readers and writers of every polygon format (convexrope.io, convexrope.formats)."""

import importlib.util
import io as pyio
import json
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from paths import DATA, ROOT

import convexrope
from convexrope import io
from convexrope.io import documents as _json
from convexrope.io.formats import FORMATS, sniff

NOTCH = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [2.0, 1.0], [0.0, 4.0]]
HAS_SVG = importlib.util.find_spec("defusedxml") is not None
HAS_DXF = importlib.util.find_spec("ezdxf") is not None
needs_svg = pytest.mark.skipif(not HAS_SVG, reason="needs defusedxml ([svg] extra)")
needs_dxf = pytest.mark.skipif(not HAS_DXF, reason="needs ezdxf ([dxf] extra)")


def _ok(res):
    return [r for r in res if r.error is None]


# --------------------------------------------------------------------------
# Good fixtures of every format
# --------------------------------------------------------------------------
GOOD = [
    # file, format, polygons, failed polygons, holes per polygon read
    ("notch.xy", "xy", 1, 0, [0]),
    ("parts.csv", "csv", 2, 0, [0, 0]),
    ("noheader.csv", "csv", 1, 0, [0]),
    ("pairs.json", "json", 1, 0, [0]),
    ("polygons.json", "json", 3, 1, [0, 0]),
    ("parts.geojson", "geojson", 5, 1, [1, 0, 0, 0]),
    ("parts.wkt", "wkt", 5, 1, [0, 0, 1, 0]),
    ("parts.wkb", "wkb", 4, 1, [0, 1, 0]),
    ("parts.hexwkb", "wkb", 3, 0, [0, 1, 0]),
    pytest.param("parts.svg", "svg", 6, 0, [1, 0, 0, 0, 0, 0], marks=needs_svg),
    pytest.param("parts.dxf", "dxf", 2, 0, [0, 0], marks=needs_dxf),
]


@pytest.mark.parametrize("name, fmt, count, failed, holes", GOOD)
def test_good_fixture(name, fmt, count, failed, holes):
    res = io.read(DATA / name)
    assert res.format == fmt
    assert len(res) == count
    assert len(res.errors) == failed
    ok = _ok(res)
    assert [r.holes for r in ok] == holes
    for k, r in enumerate(res):
        assert r.index == k
        assert r.source == str(DATA / name)
        assert r.name.startswith(str(DATA / name))
    for r in ok:  # every polygon read is analysable (except the deliberate bow ties)
        if "bowtie" in json.dumps(r.properties):
            continue
        convexrope.ropes(r.vertices)


@pytest.mark.parametrize("name", ["notch.xy", "noheader.csv", "pairs.json"])
def test_single_polygon_fixtures_hold_the_notch(name):
    np.testing.assert_array_equal(io.read_vertices(DATA / name), NOTCH)


def test_paper_format_accepts_what_the_paper_allows():
    text = "# c\n\n0 0\n4,0\n4\t4 # tab\n 2.0 ; 1e0\n0 4\n"
    np.testing.assert_array_equal(io.parse(text, "xy").polygons[0].vertices, NOTCH)


def test_csv_groups_rows_by_polygon_column():
    res = io.read(DATA / "parts.csv")
    assert [r.properties["polygon"] for r in res] == ["a", "b"]
    np.testing.assert_array_equal(res[0].vertices, NOTCH)
    np.testing.assert_array_equal(res[1].vertices, [[10, 0], [14, 0], [12, 3]])


def test_csv_lon_lat_header_and_tabs():
    res = io.parse("name\tlat\tlon\nq\t0\t1\nq\t0\t2\nq\t5\t2\n", "csv")
    np.testing.assert_array_equal(res[0].vertices, [[1, 0], [2, 0], [2, 5]])


def test_geojson_parts_properties_and_notes():
    res = io.read(DATA / "parts.geojson")
    plate, p0, p1, bow, point = res
    assert plate.properties["id"] == "plate" and plate.properties["material"] == "steel"
    np.testing.assert_array_equal(plate.vertices, NOTCH)  # closing point dropped
    assert (p0.properties["part"], p1.properties["part"]) == (0, 1)
    assert "part 1" in p1.name
    assert point.error is not None and "'Point' is not a polygon" in str(point.error)
    assert point.error.line == 13
    assert any("1 hole ignored" in n for n in res.notes)
    assert any("feature 4: no geometry" in n for n in res.notes)


def test_geojson_single_geometry_and_geometry_collection():
    g = {"type": "GeometryCollection", "geometries": [
        {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]},
        {"type": "MultiPolygon", "coordinates": [[[[5, 5], [6, 5], [6, 6], [5, 5]]]]}]}
    res = io.parse(json.dumps(g))
    assert res.format == "geojson"
    assert [len(r.vertices) for r in res] == [3, 3]


def test_wkt_variants():
    res = io.read(DATA / "parts.wkt")
    assert res[1].properties["srid"] == 4326
    np.testing.assert_array_equal(res[0].vertices, NOTCH)
    np.testing.assert_array_equal(res[3].vertices, [[0, 10], [3, 10], [3, 13]])  # Z dropped
    assert "LINESTRING is not a polygon" in str(res[4].error)
    assert res[4].error.line == 5
    empty = io.parse("POLYGON EMPTY\nPOLYGON ((0 0, 1 0, 0 1, 0 0))", "wkt")
    assert len(empty) == 1 and any("EMPTY" in n for n in empty.notes)


def test_wkb_binary_and_hex_agree():
    a, b = io.read(DATA / "parts.wkb"), io.read(DATA / "parts.hexwkb")
    for ra, rb in zip(_ok(a), _ok(b), strict=True):
        np.testing.assert_array_equal(ra.vertices, rb.vertices)
    np.testing.assert_array_equal(a[2].vertices, NOTCH)  # ISO Z polygon, little-endian
    assert a[0].properties["part"] == 0
    assert "LineString is not a polygon" in str(a[3].error) and a[3].error.offset == 408


@needs_svg
def test_svg_shapes_transforms_and_curves():
    res = io.read(DATA / "parts.svg")
    by_id = {r.properties["id"]: r for r in res}
    assert set(by_id) == {"plate", "pad", "notch", "wedge", "disc", "blob"}
    # the notch rotated by 90 degrees about (140, 30): (x, y) -> (140-(y-30), 30+(x-140))
    src = np.array([[120, 10], [160, 10], [160, 50], [140, 20], [120, 50]], float)
    want = np.stack([140 - (src[:, 1] - 30), 30 + (src[:, 0] - 140)], axis=1)
    np.testing.assert_allclose(by_id["notch"].vertices, want, atol=1e-12)
    # the translated plate: straight part exact, curve within its control hull
    plate = by_id["plate"].vertices
    np.testing.assert_array_equal(plate[:2], [[10, 10], [50, 10]])
    assert plate[:, 0].max() <= 57.5 + 1e-9 and by_id["plate"].holes == 1
    # the scaled rounded rect stays in its box and cuts its corners
    pad = by_id["pad"].vertices
    assert pad[:, 0].min() == 60 and pad[:, 0].max() == 100
    assert pad[:, 1].min() == 50 and pad[:, 1].max() == 70
    assert not any((p == [60, 50]).all() for p in pad)
    # the polyline is closed implicitly; defs and display:none are not read
    assert len(by_id["wedge"].vertices) == 3
    assert all(len(r.vertices) != 3 or r.properties["id"] == "wedge" for r in res)


@needs_svg
@pytest.mark.parametrize("tol", [1.0, 0.1, 0.01])
def test_svg_arcs_are_flattened_to_the_tolerance(tol):
    res = io.read(DATA / "parts.svg", tolerance=tol)
    disc = next(r for r in res if r.properties["id"] == "disc").vertices
    c = np.array([110.0, 80.0])
    d = np.hypot(*(disc - c).T)
    np.testing.assert_allclose(d, 10.0, atol=1e-9)  # the points are on the circle
    # chords: midpoints deviate from the circle by at most the tolerance
    nxt = np.roll(disc, -1, axis=0)
    sag = 10.0 - np.hypot(*(((disc + nxt) / 2) - c).T)
    assert sag.max() <= tol + 1e-12
    assert sag.max() > tol / 4  # and not needlessly finer


@needs_svg
def test_svg_bezier_flattening_error_within_tolerance():
    # a cubic whose exact curve we can sample: compare every sample to the chain
    d = "M0,0 C0,100 100,100 100,0 Z"
    tol = 0.05
    pts = io.parse(f'<svg xmlns="http://www.w3.org/2000/svg"><path d="{d}"/></svg>',
                   "svg", tolerance=tol)[0].vertices
    t = np.linspace(0, 1, 2001)
    curve = np.stack([3 * (1 - t) * t**2 * 100 + t**3 * 100,
                      3 * (1 - t) ** 2 * t * 100 + 3 * (1 - t) * t**2 * 100], axis=1)
    ring = np.vstack([pts, pts[:1]])
    a, b = ring[:-1], ring[1:]
    ab = b - a
    worst = 0.0
    for p in curve:
        s = np.clip(((p - a) * ab).sum(1) / (ab * ab).sum(1), 0, 1)
        worst = max(worst, np.hypot(*(a + s[:, None] * ab - p).T).min())
    assert worst <= tol * 1.01


@needs_svg
def test_svg_path_syntax_relative_commands_and_glued_arc_flags():
    svg = ('<svg xmlns="http://www.w3.org/2000/svg"><path d="m10 10h10v10H10z'
           'M30,10 l10,0 0,10 -10,0Z M50 10 a5 5 0 1110 0 v10 h-10z"/></svg>')
    res = io.parse(svg, "svg")
    assert len(res) == 3
    np.testing.assert_array_equal(res[0].vertices, [[10, 10], [20, 10], [20, 20], [10, 20]])
    np.testing.assert_array_equal(res[1].vertices, [[30, 10], [40, 10], [40, 20], [30, 20]])
    arc = res[2].vertices
    assert arc[:, 1].min() == pytest.approx(5.0, abs=0.02)  # the upper half circle (y down)


@needs_dxf
def test_dxf_bulge_and_notes():
    res = io.read(DATA / "parts.dxf")
    square = res[0].vertices
    assert res[0].properties["layer"] == "PARTS"
    # the bulge 1 makes a half circle of radius 5 right of x = 10
    right = square[square[:, 0] > 10]
    # (ezdxf flattens arcs through Bezier curves: points lie within the tolerance)
    np.testing.assert_allclose(np.hypot(right[:, 0] - 10, right[:, 1] - 5), 5, atol=0.01)
    assert right[:, 0].max() == pytest.approx(15, abs=0.01)
    coarse = io.read(DATA / "parts.dxf", tolerance=0.5)[0].vertices
    assert 4 < len(coarse) < len(square)
    np.testing.assert_array_equal(res[1].vertices, [[20, 0], [24, 0], [24, 4], [22, 1], [20, 4]])
    assert any("open curve" in n and "SKETCH" in n for n in res.notes)


# --------------------------------------------------------------------------
# Broken fixtures: each gives its clear error
# --------------------------------------------------------------------------
BROKEN = [
    # file, line, column, offset, words the message must contain
    ("bad_number.xy", 3, 3, None, ["expected a number", "'zero'"]),
    ("three_fields.xy", 2, 5, None, ["expected two numbers", "3 field"]),
    ("bad_number.csv", 4, 3, None, ["expected a number", "'y'", "'four'"]),
    ("bad_header.csv", 1, 1, None, ["no 'y' column", "x, height"]),
    ("bad_syntax.json", 5, 1, None, ["invalid JSON", "Expecting value"]),
    ("unknown_type.geojson", 1, 1, None, ["'Polygonn'", "FeatureCollection"]),
    ("bad.wkt", 2, 16, None, ["expected 2 numbers per coordinate", "got 4"]),
    ("bad.hexwkb", 1, 123, None, ["expected a hex digit", "'Z'"]),
    ("truncated.wkb", None, None, 13, ["expected 144 bytes for 6 points", "ends after 132"]),
    ("unknown.bin", None, None, None, ["cannot tell the format", "xy, csv, json, geojson"]),
    pytest.param("malformed.svg", 3, 3, None, ["invalid XML", "mismatched tag"], marks=needs_svg),
    pytest.param("bomb.svg", 3, None, None, ["entity declaration 'lol' refused"],
                 marks=needs_svg),
    pytest.param("xxe.svg", 2, None, None, ["external entity 'secret'", "refused"],
                 marks=needs_svg),
    pytest.param("broken.dxf", 8, None, None, ["invalid DXF", "abc"], marks=needs_dxf),
    pytest.param("open_only.dxf", None, None, None, ["no closed outline", "1 LWPOLYLINE",
                                                     "largest gap", "is 10 at"],
                 marks=needs_dxf),
]


@pytest.mark.parametrize("name, line, column, offset, words", BROKEN)
def test_broken_fixture_error(name, line, column, offset, words):
    with pytest.raises(io.ParseError) as info:
        io.read(DATA / name)
    exc = info.value
    msg = str(exc)
    assert msg.startswith(str(DATA / name))
    assert isinstance(exc, convexrope.ConvexRopeError)
    assert (exc.line, exc.offset) == (line, offset)
    if column is not None:
        assert exc.column == column
    if line is not None:
        assert f"line {line}" in msg
    for w in words:
        assert w in msg


PER_POLYGON = [
    # file, index, line, column, words
    ("bad.geojson", 0, 3, 48, ["expected a vertex", '["4", 4]', "$.geometry.coordinates[0][2]"]),
    ("bad_shape.json", 0, 3, 3, ["expected a vertex [x, y]", "$.vertices[1]"]),
    ("polygons.json", 1, 3, 43, ["[1, \"one\"]", "$.polygons[1].vertices[1]"]),
    pytest.param("bad_path.svg", 1, 3, 3, ["<path>", "character 19", "'# 10 Z'"],
                 marks=needs_svg),
]


@pytest.mark.parametrize("name, index, line, column, words", PER_POLYGON)
def test_broken_polygon_inside_a_file_keeps_the_others(name, index, line, column, words):
    res = io.read(DATA / name)
    err = res[index].error
    assert err is not None and (err.line, err.column) == (line, column)
    for w in words:
        assert w in str(err)
    assert len(res[index].vertices) == 0
    for k, r in enumerate(res):
        if k != index:
            assert r.error is None and len(r.vertices) >= 3


def test_missing_file_and_empty_input():
    with pytest.raises(io.ParseError, match="cannot read the file"):
        io.read(DATA / "does-not-exist.xy")
    with pytest.raises(io.ParseError, match="no vertices found"):
        io.parse("# only a comment\n", "xy")
    with pytest.raises(io.ParseError, match="not UTF-8 text .* line 2, column 3|line 2, column 3"):
        io.parse(b"0 0\n1 \xff\n", "xy")


def test_unknown_format_names_the_known_ones():
    with pytest.raises(io.UnknownFormatError) as info:
        io.parse("0 0\n1 0\n0 1\n", "shapefile")
    for name in FORMATS:
        assert name in str(info.value)
    with pytest.raises(io.UnknownFormatError, match="xy, csv"):
        io.write(NOTCH, "out.unknown")


def test_missing_extra_is_reported(monkeypatch):
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda n, *a: None if n in ("defusedxml", "ezdxf") else real(n, *a))
    with pytest.raises(io.MissingDependencyError, match=r"convexrope\[svg\]"):
        io.read(DATA / "parts.svg")
    with pytest.raises(io.MissingDependencyError, match=r"convexrope\[dxf\]"):
        io.dumps([NOTCH], "dxf")
    info = {f["name"]: f for f in io.formats()}
    assert info["svg"]["available"] is False and info["xy"]["available"] is True


# --------------------------------------------------------------------------
# Detection by content (standard input has no name)
# --------------------------------------------------------------------------
@pytest.mark.parametrize("name, fmt", [
    ("notch.xy", "xy"), ("parts.csv", "csv"), ("pairs.json", "json"),
    ("parts.geojson", "geojson"), ("parts.wkt", "wkt"), ("parts.wkb", "wkb"),
    ("parts.hexwkb", "wkb"), ("parts.svg", "svg"), ("parts.dxf", "dxf"),
])
def test_detect_by_content(name, fmt):
    assert sniff((DATA / name).read_bytes()).name == fmt


def test_stdin_is_read(monkeypatch):
    class Stdin:
        buffer = pyio.BytesIO(b"POLYGON ((0 0, 4 0, 4 4, 2 1, 0 4, 0 0))")

    monkeypatch.setattr("sys.stdin", Stdin)
    res = io.read("-")
    assert res.source == "<stdin>" and res.format == "wkt"
    np.testing.assert_array_equal(res[0].vertices, NOTCH)


# --------------------------------------------------------------------------
# Scale and units
# --------------------------------------------------------------------------
def test_parse_scale():
    assert io.parse_scale("in:mm") == 25.4
    assert io.parse_scale("mm:m") == 0.001
    assert io.parse_scale(2) == 2.0
    assert io.parse_scale(" 0.5 ") == 0.5
    for bad in ("furlong:mm", "abc", "0", "inf"):
        with pytest.raises(ValueError):
            io.parse_scale(bad)


@pytest.mark.parametrize("name", ["notch.xy", "parts.csv", "parts.wkt", "parts.geojson",
                                  "parts.wkb", pytest.param("parts.svg", marks=needs_svg),
                                  pytest.param("parts.dxf", marks=needs_dxf)])
def test_scale_applies_to_every_reader(name):
    a = _ok(io.read(DATA / name))
    b = _ok(io.read(DATA / name, scale="in:mm"))
    for ra, rb in zip(a, b, strict=True):
        np.testing.assert_allclose(rb.vertices, ra.vertices * 25.4)
        assert rb.properties["scale"] == 25.4


# --------------------------------------------------------------------------
# Round trips: write, then read back exactly
# --------------------------------------------------------------------------
AWKWARD = [[0.1, 0.2], [1 / 3, -1e-7], [123456.789, 2**-30], [5.5e3, 1e5], [-0.0, 7.25]]


def _writable():
    out = []
    for name, f in FORMATS.items():
        if f.writer is None:  # read-only formats (GIS)
            continue
        marks = []
        if not f.available:
            marks = [pytest.mark.skip(reason=f"needs {f.missing_module}")]
        out.append(pytest.param(name, marks=marks))
    return out


@pytest.mark.parametrize("fmt", _writable())
def test_round_trip_every_format(fmt, tmp_path):
    polys = [np.array(NOTCH), np.array(AWKWARD)]
    if not FORMATS[fmt].multi:
        polys = polys[1:]
    path = tmp_path / f"out{FORMATS[fmt].extensions[0]}"
    assert io.write(polys, path) == fmt
    back = io.read(path)
    assert back.format == fmt and len(back) == len(polys)
    for want, rec in zip(polys, back, strict=True):
        np.testing.assert_array_equal(rec.vertices, want)  # exact, order kept
    # and by content alone, as from standard input
    again = io.parse(path.read_bytes())
    assert again.format == fmt and len(again) == len(polys)


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.floats(-1e9, 1e9, allow_nan=False, width=64),
                          st.floats(-1e9, 1e9, allow_nan=False, width=64)),
                min_size=3, max_size=12))
def test_round_trip_is_exact_for_any_floats(pts):
    pts = np.array(pts, dtype=float)
    while len(pts) > 3 and (pts[0] == pts[-1]).all():  # ring formats drop closing points
        pts = pts[:-1]
    if (pts[0] == pts[-1]).all():
        return
    for fmt in ("xy", "csv", "json", "geojson", "wkt", "wkb"):
        back = io.parse(io.dumps(pts, fmt), fmt)[0].vertices
        np.testing.assert_array_equal(back, pts, err_msg=fmt)


def test_write_to_stdout_and_file_objects(capsysbinary):
    io.write([NOTCH], "-", "wkt")
    assert capsysbinary.readouterr().out == b"POLYGON ((0 0, 4 0, 4 4, 2 1, 0 4, 0 0))\n"
    buf = pyio.BytesIO()
    io.write([NOTCH], buf, "wkb")
    np.testing.assert_array_equal(io.parse(buf.getvalue())[0].vertices, NOTCH)
    text = pyio.StringIO()
    io.write([NOTCH], text, "wkb")  # a text stream gets hex
    np.testing.assert_array_equal(io.parse(text.getvalue())[0].vertices, NOTCH)


def test_writers_accept_ropes_records_and_results():
    r = convexrope.ropes(NOTCH)
    assert io.dumps(r, "xy") == io.dumps(NOTCH, "xy")
    res = io.read(DATA / "polygons.json")  # the failed record is left out
    back = io.parse(io.dumps(res, "json"))
    assert [len(p.vertices) for p in back] == [5, 3]
    assert [p.name for p in back] == [p.name for p in _ok(res)]


def test_xy_holds_one_polygon():
    with pytest.raises(ValueError, match="holds one polygon"):
        io.dumps([NOTCH, NOTCH], "xy")


# --------------------------------------------------------------------------
# JSON documents: Python results to JSON and back
# --------------------------------------------------------------------------
def test_jsonable():
    out = _json.jsonable({"a": np.float64(np.inf), "b": np.nan, "c": (np.int64(3), True),
                          "d": np.array([[1.5, -np.inf]])})
    assert out == {"a": "inf", "b": None, "c": [3, True], "d": [[1.5, "-inf"]]}
    with pytest.raises(TypeError):
        _json.jsonable(object())
    assert "NaN" not in _json.dumps({"x": float("nan")})


def test_ropes_document_reads_back():
    from convexrope.examples import YOKE

    r = convexrope.ropes(YOKE)
    text = _json.to_json(r)
    doc = json.loads(text)
    res = doc["results"][0]["ropes"]
    assert res["hidden"] == r.hidden.tolist() == [8, 9]
    assert res["arc_angles"][8] is None and res["ccw_shadow"]["clearance"][8] is None
    assert res["ccw_shadow"]["clearance"][0] == "inf"
    (back,) = _json.from_json(text)
    for name in ("hull", "visible", "ccw_source", "cw_source", "arc_start"):
        np.testing.assert_array_equal(getattr(back, name), getattr(r, name))
    # and the file readers take the document as a polygon file
    np.testing.assert_array_equal(io.parse(text)[0].vertices, YOKE)


def test_from_json_polygons_and_version_check():
    doc = _json.polygons_document(io.read(DATA / "parts.csv"))
    arrays = _json.from_json(_json.dumps(doc))
    np.testing.assert_array_equal(arrays[0], NOTCH)
    bad = dict(doc, schema_version="2.0")
    with pytest.raises(ValueError, match="schema version 2.0"):
        _json.from_json(json.dumps(bad))
    with pytest.raises(ValueError, match="not a convexrope JSON document"):
        _json.loads("[1, 2]")


@pytest.mark.skipif(importlib.util.find_spec("jsonschema") is None, reason="needs jsonschema")
def test_schema_is_valid_and_documents_follow_it():
    import jsonschema

    jsonschema.Draft202012Validator.check_schema(_json.schema())
    assert _json.schema()["properties"]["schema_version"]["const"] == _json.SCHEMA_VERSION
    from convexrope.examples import SPIRAL

    r = convexrope.ropes(SPIRAL)
    _json.validate(_json.ropes_document(r))
    _json.validate(_json.polygons_document(io.read(DATA / "parts.geojson")))
    doc = _json.ropes_document(r)
    doc["results"][0]["ropes"]["visible"][0] = "yes"
    with pytest.raises(jsonschema.ValidationError):
        _json.validate(doc)
    doc = _json.ropes_document(r)
    doc["results"][0]["surprise"] = 1
    with pytest.raises(jsonschema.ValidationError):
        _json.validate(doc)


def test_schema_file_ships_with_the_package():
    path = Path(convexrope.__file__).parent / "schema" / _json.SCHEMA_FILE
    assert json.loads(path.read_text())["$id"] == _json.SCHEMA_ID


def test_infinite_gripper_values_round_trip():
    class G:
        min_opening, max_opening, finger_length, mu = 0.0, math.inf, math.inf, 0.5

    rec = _json.gripper_record(G)
    assert rec == {"min_opening": 0.0, "max_opening": "inf", "finger_length": "inf", "mu": 0.5}
    assert _json.parse_number(rec["max_opening"]) == math.inf


def test_flip_y_mirrors_after_scaling():
    a = io.read(DATA / "notch.xy")[0].vertices
    b = io.read(DATA / "notch.xy", scale=2, flip_y=True)[0]
    np.testing.assert_array_equal(b.vertices, a * [2, -2])
    assert b.properties == {"scale": 2.0, "flip_y": True}
    r, rf = convexrope.ropes(a), convexrope.ropes(b.vertices)
    assert r.input_ccw != rf.input_ccw  # a mirror reverses the orientation
    np.testing.assert_array_equal(r.visible, rf.visible)


@needs_svg
def test_example_svg_reads_upright_with_flip_y():
    root = ROOT
    v = io.read(root / "examples" / "hook.svg", flip_y=True, tolerance=0.2)[0].vertices
    assert v[0].tolist() == [0.0, 90.0]  # the shank's top, as drawn (y up in the group)
    assert v[:, 1].min() == pytest.approx(0.0, abs=0.2)
    assert len(convexrope.ropes(v).hidden) >= 3  # the bowl under the tip
