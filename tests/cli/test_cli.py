"""The command line through click's test runner: output, JSON schema, exit codes."""

import contextlib
import csv
import importlib.util
import io
import json
import re
import shlex
import shutil
import sys
from pathlib import Path

import click
import numpy as np
import pytest
from click.testing import CliRunner
from paths import DATA, ROOT

import convexrope
from convexrope import io as cio
from convexrope.cli import main
from convexrope.cli._common import PROGRESS_MIN_VERTICES
from convexrope.cli._output import Table
from convexrope.examples import BRACKET, YOKE
from convexrope.io import documents as _json

NOTCH = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [2.0, 1.0], [0.0, 4.0]]
HAS_GRASPS = importlib.util.find_spec("convexrope.grasp") is not None
HAS_PLOT = importlib.util.find_spec("matplotlib") is not None
HAS_SCHEMA = importlib.util.find_spec("jsonschema") is not None
needs_grasps = pytest.mark.skipif(not HAS_GRASPS, reason="convexrope.grasp not present")
needs_plot = pytest.mark.skipif(not HAS_PLOT, reason="needs matplotlib ([plot] extra)")


def run(*args, input=None, code=0):
    res = CliRunner().invoke(main, [str(a) for a in args], input=input)
    assert res.exit_code == code, (res.exit_code, res.output, res.stderr, res.exception)
    return res


def doc_of(res):
    doc = json.loads(res.stdout)
    if HAS_SCHEMA:
        _json.validate(doc)
    return doc


# --------------------------------------------------------------------------
# ropes
# --------------------------------------------------------------------------
def test_ropes_without_file_prints_the_example_table():
    res = run("ropes")
    r = convexrope.ropes(BRACKET)
    out = res.stdout
    assert out.startswith(f"polygon: {r.n} vertices, input CCW, start vertex 0\n")
    assert f"hull corners ({len(r.hull)}): {' '.join(map(str, r.hull.tolist()))}" in out
    rows = [ln.split() for ln in out.splitlines() if re.match(r"\s*\d+\s", ln)]
    assert len(rows) == r.n
    for j, row in enumerate(rows):
        assert int(row[0]) == j
        assert int(row[4]) == r.ccw_source[j] and int(row[5]) == r.cw_source[j]


def test_ropes_json_matches_the_library_and_the_schema():
    doc = doc_of(run("ropes", DATA / "notch.xy", "--json"))
    assert doc["kind"] == "ropes" and doc["schema_version"] == _json.SCHEMA_VERSION
    (res,) = doc["results"]
    r = convexrope.ropes(NOTCH)
    assert res["ropes"] == json.loads(_json.dumps(_json.ropes_record(r)))
    assert res["polygon"]["vertices"] == NOTCH and res["format"] == "xy"
    assert res["error"] is None


def test_ropes_example_option_and_vertex_details():
    res = run("ropes", "--example", "yoke", "--vertex", "7")
    r = convexrope.ropes(YOKE)
    out = res.stdout
    assert "vertex 7 at (42, 18):" in out
    assert f"CCW rope:      {' '.join(map(str, r.rope(7, 'ccw')))}" in out
    assert f"cardioid hull: {' '.join(map(str, r.cardioid_hull(7)))}" in out
    assert f"clearance {r.ccw_shadow.clearance[7]:.4f}" in out
    run("ropes", "--example", "yoke", "--vertex", "99", code=2)
    hidden = run("ropes", "--example", "yoke", "--vertex", "8").stdout
    assert "hidden: no direction reaches it" in hidden


FILES = ["notch.xy", "parts.csv", "noheader.csv", "pairs.json", "parts.wkt", "parts.hexwkb",
         pytest.param("parts.svg", marks=pytest.mark.skipif(
             importlib.util.find_spec("defusedxml") is None, reason="no defusedxml")),
         pytest.param("parts.dxf", marks=pytest.mark.skipif(
             importlib.util.find_spec("ezdxf") is None, reason="no ezdxf"))]


@pytest.mark.parametrize("name", FILES)
def test_ropes_json_for_every_format(name):
    read = cio.read(DATA / name)
    doc = doc_of(run("ropes", DATA / name, "--json", code=1 if read.errors else 0))
    assert len(doc["results"]) == len(read)
    doc["results"] = [d for d in doc["results"] if d["error"] is None]
    recs = [r for r in read if r.error is None]
    assert len(doc["results"]) == len(recs)
    for res, rec in zip(doc["results"], recs, strict=True):
        r = convexrope.ropes(rec.vertices)
        assert res["ropes"]["ccw_source"] == r.ccw_source.tolist()
        assert res["name"] == rec.name


def test_one_bad_polygon_does_not_lose_the_others():
    res = run("ropes", DATA / "parts.geojson", "--json", code=1)
    doc = doc_of(res)
    results = doc["results"]
    assert [bool(r["error"]) for r in results] == [False, False, False, True, True]
    assert results[3]["error"]["type"] == "InvalidPolygonError"
    assert "not simple" in results[3]["error"]["message"]
    assert results[4]["error"]["type"] == "ParseError" and results[4]["error"]["line"] == 13
    assert results[3]["ropes"] is None and results[0]["ropes"]["n"] == 5
    assert "feature 2" in res.stderr and "edge 1 (vertices 1-2)" in res.stderr
    assert "note:" in res.stderr and "hole ignored" in res.stderr
    assert "Traceback" not in res.stderr
    # the table shows the good ones too, and the exit code is still 1
    table = run("ropes", DATA / "parts.geojson", code=1).stdout
    assert table.count("== ") == 3


@pytest.mark.parametrize("name, where", [
    ("bad_number.xy", "line 3, column 3"),
    ("bad_syntax.json", "line 5, column 1"),
    ("bad.wkt", "line 2, column 16"),
    ("truncated.wkb", "byte 13"),
])
def test_broken_file_exit_1_with_location_and_no_traceback(name, where):
    res = run("ropes", DATA / name, code=1)
    assert res.stdout == ""
    assert res.stderr.startswith(f"error: {DATA / name}, {where}: ")
    assert "Traceback" not in res.stderr
    doc = doc_of(run("ropes", DATA / name, "--json", code=1))
    (r,) = doc["results"]
    assert r["polygon"] is None and r["ropes"] is None and r["error"]["type"] == "ParseError"


def test_invalid_polygon_names_the_edges():
    res = run("ropes", DATA / "selfcross.xy", code=1)
    assert "edge 1 (vertices 1-2) and edge 3 (vertices 3-0) meet" in res.stderr


def test_debug_shows_the_traceback():
    res = run("--debug", "ropes", DATA / "unknown.bin", code=1)
    assert "Traceback" in res.stderr and "cannot tell the format" in res.stderr
    assert "xy, csv, json, geojson, wkt, wkb, svg, dxf" in res.stderr
    res = run("ropes", DATA / "unknown.bin", "--debug", code=1)
    assert "Traceback" in res.stderr


def test_usage_errors_exit_2():
    res = run("ropes", DATA / "notch.xy", "--format", "shapefile", code=2)
    assert "'shapefile' is not one of 'xy', 'csv'" in res.stderr
    run("ropes", DATA / "notch.xy", "--json", "--csv", code=2)
    run("ropes", DATA / "notch.xy", "--scale", "furlong:mm", code=2)
    run("nosuchcommand", code=2)
    run("ropes", DATA / "notch.xy", "--example", "yoke", code=2)


def test_missing_extra_exits_2(monkeypatch):
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda n, *a: None if n == "defusedxml" else real(n, *a))
    res = run("ropes", DATA / "parts.svg", code=2)
    assert "pip install 'convexrope[svg]'" in res.stderr


def test_stdin_format_and_scale():
    text = (DATA / "notch.xy").read_text()
    doc = doc_of(run("ropes", "-", "--json", "--scale", "in:mm", input=text))
    (res,) = doc["results"]
    assert res["source"] == "<stdin>"
    assert res["polygon"]["vertices"] == (np.array(NOTCH) * 25.4).tolist()
    wkt = (DATA / "parts.wkt").read_text()
    assert len(doc_of(run("ropes", "-", "--json", input=wkt, code=1))["results"]) == 5
    forced = run("ropes", "-", "--format", "csv", "--json", input="0,0\n4,0\n0,4\n")
    assert doc_of(forced)["results"][0]["format"] == "csv"


def test_ropes_csv_reads_back_as_polygons():
    out = run("ropes", DATA / "parts.csv", "--csv").stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    r = convexrope.ropes(NOTCH)
    first = [row for row in rows if row["polygon"] == "0"]
    assert [int(row["ccw_source"]) for row in first] == r.ccw_source.tolist()
    assert first[3]["ccw_clearance"] == "0" and first[0]["ccw_clearance"] == "inf"
    back = cio.parse(out, "csv")
    np.testing.assert_array_equal(back[0].vertices, NOTCH)
    assert len(back) == 2


def test_json_output_reads_back_as_input():
    out = run("ropes", DATA / "parts.csv", "--json").stdout
    back = run("ropes", "-", "--json", input=out).stdout
    a, b = json.loads(out)["results"], json.loads(back)["results"]
    assert [x["ropes"] for x in a] == [x["ropes"] for x in b]


class _TTY(io.StringIO):
    def isatty(self):
        return True


def test_progress_on_a_terminal_and_quiet(monkeypatch):
    from convexrope.cli import _common

    two = ["a", "b"]
    monkeypatch.setattr(sys, "stderr", _TTY())
    with click.Context(main):  # a real progress bar on a terminal
        assert list(_common.progress(two, "analysing", 10)) == two
    assert "analysing" in sys.stderr.getvalue()

    shown = []

    def fake(items, **kw):
        shown.append(kw["label"])
        return contextlib.nullcontext(items)

    monkeypatch.setattr(_common.click, "progressbar", fake)
    with click.Context(main):
        list(_common.progress(two, "analysing", 10))  # several polygons
        assert shown == ["analysing"]
        list(_common.progress(["a"], "analysing", 10))  # short work: none
        assert len(shown) == 1
        list(_common.progress(["a"], "analysing", PROGRESS_MIN_VERTICES))  # one big polygon
        assert len(shown) == 2
        _common.state().quiet = True
        list(_common.progress(two, "analysing", 10))
        assert len(shown) == 2
    monkeypatch.setattr(sys, "stderr", io.StringIO())  # not a terminal: none
    with click.Context(main):
        list(_common.progress(two, "analysing", 10**9))
    assert len(shown) == 2


def test_quiet_silences_notes():
    assert "note:" in run("ropes", DATA / "parts.wkt", code=1).stderr
    res = run("ropes", DATA / "parts.wkt", "--quiet", code=1)
    assert "note:" not in res.stderr and "error:" in res.stderr
    res = run("-q", "ropes", DATA / "parts.wkt", code=1)
    assert "note:" not in res.stderr


def test_rich_table_rendering():
    pytest.importorskip("rich")
    from rich.console import Console

    t = Table(["v", "x"], title="T")
    t.add(0, "1.5")
    buf = io.StringIO()
    t.rich(Console(file=buf, width=40, force_terminal=False))
    out = buf.getvalue()
    assert "T" in out and "1.5" in out and "v" in out
    assert t.text().splitlines() == ["T", "v   x", "-----", "0 1.5"]


# --------------------------------------------------------------------------
# formats and convert
# --------------------------------------------------------------------------
def test_formats_table_and_json():
    out = run("formats").stdout
    for name in ("xy", "csv", "json", "geojson", "wkt", "wkb", "svg", "dxf"):
        assert re.search(rf"^{name}\s", out, re.M), name
    doc = doc_of(run("formats", "--json"))
    assert [f["name"] for f in doc["formats"]] == list(cio.FORMATS)
    assert doc["units"]["in"] == 25.4


@pytest.mark.parametrize("fmt", ["xy", "csv", "json", "geojson", "wkt", "wkb", "svg", "dxf"])
def test_convert_round_trip(fmt, tmp_path):
    f = cio.FORMATS[fmt]
    if not f.available:
        pytest.skip(f"needs {f.module}")
    src = DATA / ("notch.xy" if not f.multi else "parts.csv")
    out = tmp_path / f"out{f.extensions[0]}"
    res = run("convert", src, "-o", out)
    assert "wrote" in res.stderr
    a = cio.read(src)
    b = cio.read(out)
    assert b.format == fmt and len(a) == len(b)
    for ra, rb in zip(a, b, strict=True):
        np.testing.assert_array_equal(ra.vertices, rb.vertices)


def test_convert_to_stdout_and_skips_bad_polygons():
    res = run("convert", DATA / "parts.geojson", "-o", "-", "--to", "wkt", code=1)
    lines = res.stdout.strip().splitlines()
    assert len(lines) == 3 and all(ln.startswith("POLYGON ((") for ln in lines)
    assert "not simple" in res.stderr and "'Point' is not a polygon" in res.stderr
    run("convert", DATA / "notch.xy", "-o", "-", code=2)  # stdout needs --to
    doc = doc_of(run("convert", DATA / "notch.xy", "-o", "-", "--to", "json"))
    assert doc["kind"] == "polygons" and doc["results"][0]["polygon"]["vertices"] == NOTCH


# --------------------------------------------------------------------------
# plot
# --------------------------------------------------------------------------
@needs_plot
def test_plot_png_size_and_svg_content(tmp_path):
    from PIL import Image

    out = tmp_path / "fig.png"
    res = run("plot", DATA / "notch.xy", "-o", out, "--kind", "polygon", "--kind", "trees",
              "--size", "15x4", "--dpi", "40")
    assert res.stdout.strip() == str(out)
    assert Image.open(out).size == (600, 160)
    svg = tmp_path / "v.svg"
    run("plot", "--example", "yoke", "-o", svg, "-k", "vertex", "--vertex", "7")
    text = svg.read_text()
    for g in ("rope-ccw", "rope-cw", "cardioid", "free-arc", "obstructing", "shadow-ray"):
        assert f'id="{g}' in text
    assert 'id="vertex-label' in text
    run("plot", "--example", "yoke", "-o", svg, "--no-labels")
    assert 'id="vertex-label' not in svg.read_text()


@needs_plot
def test_plot_several_polygons_and_errors(tmp_path):
    out = tmp_path / "p.png"
    res = run("plot", DATA / "parts.geojson", "-o", out, "--dpi", "20", code=1)
    names = res.stdout.split()
    assert names == [str(tmp_path / f"p-{k}.png") for k in (0, 1, 2)]
    assert all(Path(n).stat().st_size > 0 for n in names)
    assert "not simple" in res.stderr
    res = run("plot", DATA / "parts.geojson", "-o", out, "--polygon", "1", "--dpi", "20")
    assert res.stdout.split() == [str(out)]
    run("plot", DATA / "notch.xy", "-o", tmp_path / "x.gif", code=2)
    run("plot", DATA / "notch.xy", "-o", out, "--size", "big", code=2)
    run("plot", DATA / "notch.xy", "-o", out, "--kind", "pie", code=2)
    pdf = run("plot", DATA / "notch.xy", "-o", "-", "--image-format", "pdf").stdout_bytes
    assert pdf[:5] == b"%PDF-"


@needs_plot
@needs_grasps
def test_plot_grasps(tmp_path):
    svg = tmp_path / "g.svg"
    run("plot", "--example", "yoke", "-o", svg, "--kind", "grasps", "--top", "2")
    text = svg.read_text()
    assert text.count('id="palm') == 2 and text.count('id="jaw') == 4


# --------------------------------------------------------------------------
# grasps and demo
# --------------------------------------------------------------------------
@needs_grasps
def test_grasps_json_table_csv():
    from convexrope.grasp import Gripper, grasps

    doc = doc_of(run("grasps", "--example", "yoke", "--json", "--top", "4"))
    (res,) = doc["results"]
    gs = grasps(convexrope.ropes(YOKE), Gripper(), top=4)
    assert res["grasps"] == json.loads(_json.dumps(_json.grasp_records(gs)))
    assert doc["gripper"]["max_opening"] == "inf" and doc["options"]["top"] == 4
    table = run("grasps", "--example", "yoke", "--top", "4").stdout
    assert table.startswith(f"== example 'yoke': {len(gs)} grasp")
    assert len([ln for ln in table.splitlines() if re.match(r"\s*\d+ (squeeze|expansion)",
                                                            ln)]) == len(gs)
    rows = list(csv.DictReader(io.StringIO(run("grasps", "--example", "yoke", "--csv",
                                               "--top", "4").stdout)))
    assert [r["kind"] for r in rows] == [g.kind for g in gs]


@needs_grasps
def test_grasps_gripper_options():
    from convexrope.grasp import Gripper, grasps

    small = doc_of(run("grasps", "--example", "yoke", "--json", "--max-opening", "20",
                       "--kind", "expansion"))
    gs = grasps(convexrope.ropes(YOKE), Gripper(max_opening=20.0), kinds=("expansion",))
    got = small["results"][0]["grasps"]
    assert got == json.loads(_json.dumps(_json.grasp_records(gs)))
    assert all(g["kind"] == "expansion" and g["width"] <= 20 for g in got)
    run("grasps", "--example", "yoke", "--mu", "-1", code=2)
    run("grasps", "--example", "yoke", "--kind", "pinch", code=2)


def test_one_gripper_option_set():
    from convexrope.cli.parts import image_cmd, mesh_cmd

    gripper = {"min_opening", "max_opening", "finger_length", "mu", "angle_tol", "top",
               "grasp_kind"}
    for name in ("grasps", "plot"):
        assert gripper <= {p.name for p in main.commands[name].params}
    for cmd in (mesh_cmd, image_cmd):
        assert gripper <= {p.name for p in cmd.params}
    angle = {c.name: next(p for p in c.params if p.name == "angle_tol").default
             for c in (main.commands["grasps"], mesh_cmd, image_cmd)}
    assert angle == {"grasps": 0.0, "mesh": pytest.approx(0.0057, abs=1e-4), "image": 3.0}


@needs_grasps
def test_grasps_several_polygons_and_errors():
    doc = doc_of(run("grasps", DATA / "parts.geojson", "--json", code=1))
    assert [r["grasps"] is None for r in doc["results"]] == [False, False, False, True, True]


@needs_grasps
def test_demo(tmp_path):
    out = tmp_path / "demo.png"
    res = run("demo", "-o", out)
    assert "== yoke" in res.stdout and "== hook" in res.stdout
    assert f"figure written to {out}" in res.stdout
    assert "on two virtual surfaces" in res.stdout
    if HAS_PLOT:
        assert out.stat().st_size > 10_000
    doc = doc_of(run("demo", "--json", "--no-figure"))
    assert [r["name"] for r in doc["results"]] == ["example 'yoke'", "example 'hook'"]
    yoke = doc["results"][0]
    assert any(all(c["surface"] == "virtual" for c in g["contacts"]) for g in yoke["grasps"])
    assert yoke["ropes"]["hidden"]  # the pocket hides vertices


def test_python_m_convexrope():
    import subprocess

    out = subprocess.run([sys.executable, "-m", "convexrope", "--version"], capture_output=True,
                         text=True, env={**__import__("os").environ,
                                         "PYTHONPATH": str(ROOT / "src")}, check=True)
    assert out.stdout.strip() == f"convexrope, version {convexrope.__version__}"


# --------------------------------------------------------------------------
# The README's commands themselves
# --------------------------------------------------------------------------
def readme_commands():
    text = (ROOT / "README.md").read_text()
    cmds = []
    for block in re.findall(r"```(?:bash|sh|console|shell)\n(.*?)```", text, re.S):
        for line in block.splitlines():
            line = line.split(" #", 1)[0].strip().lstrip("$ ").strip()
            for part in line.split("&&"):
                part = part.strip()
                if part.startswith(("convexrope ", "python -m convexrope ")) or \
                        (" | convexrope" in part and not part.startswith("pip")):
                    cmds.append(part)
    return cmds


@pytest.mark.parametrize("cmd", readme_commands() or ["convexrope demo"])
def test_readme_command(cmd, tmp_path, monkeypatch):
    """Each `convexrope ...` line of the README runs and exits 0 (piped
    commands feed each other; files are looked up from the repository)."""
    for d in ("examples", "tests/data"):  # copies: a command may write next to them
        if (ROOT / d).exists():
            shutil.copytree(ROOT / d, tmp_path / d)
    monkeypatch.chdir(tmp_path)
    stdin = None
    for stage in cmd.split("|"):
        argv = shlex.split(stage)
        if argv[:3] == ["python", "-m", "convexrope"]:
            argv = argv[3:]
        elif argv[0] == "convexrope":
            argv = argv[1:]
        elif argv[0] == "cat" and len(argv) == 2:
            stdin = Path(argv[1]).read_text()
            continue
        else:
            pytest.skip(f"not a convexrope command: {stage}")
        if argv and argv[0] in ("demo", "grasps") and not HAS_GRASPS:
            pytest.skip("convexrope.grasp not present")
        if argv and (argv[0] == "plot" or argv[0] == "demo") and not HAS_PLOT:
            pytest.skip("needs matplotlib")
        res = CliRunner().invoke(main, argv, input=stdin)
        assert res.exit_code == 0, (cmd, res.output, res.stderr)
        stdin = res.stdout
        if "--json" in argv:
            doc_of(res)
    shutil.rmtree(tmp_path, ignore_errors=True)


def test_flip_y_option():
    doc = doc_of(run("ropes", DATA / "notch.xy", "--flip-y", "--json"))
    assert doc["results"][0]["polygon"]["vertices"] == (np.array(NOTCH) * [1, -1]).tolist()
    assert doc["results"][0]["properties"]["flip_y"] is True


@pytest.mark.parametrize("name", ["yoke.xy", "parts.geojson", "hook.svg", "bracket.dxf"])
def test_example_files_analyse(name):
    doc = doc_of(run("ropes", ROOT / "examples" / name, "--json", "--quiet"))
    assert doc["results"] and all(r["error"] is None for r in doc["results"])


@needs_grasps
def test_without_matplotlib_demo_still_runs_and_plot_exits_2(monkeypatch, tmp_path):
    for name in list(sys.modules):
        if name == "matplotlib" or name.startswith("matplotlib."):
            monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import fails
    res = run("demo", "-o", tmp_path / "d.png")
    assert "no figure: " in res.stderr
    assert "needs matplotlib: pip install 'convexrope[plot]'" in res.stderr
    assert "== yoke" in res.stdout and not (tmp_path / "d.png").exists()
    res = run("plot", DATA / "notch.xy", "-o", tmp_path / "p.png", code=2)
    assert "pip install 'convexrope[plot]'" in res.stderr


# --------------------------------------------------------------------------
# mesh and image: schema documents
# --------------------------------------------------------------------------
HAS_MESH = all(importlib.util.find_spec(m) is not None for m in ("trimesh", "mapbox_earcut"))
HAS_IMAGE = importlib.util.find_spec("skimage") is not None
needs_mesh = pytest.mark.skipif(not HAS_MESH, reason="needs trimesh ([mesh] extra)")
needs_image = pytest.mark.skipif(not HAS_IMAGE, reason="needs scikit-image ([image] extra)")
needs_schema = pytest.mark.skipif(not HAS_SCHEMA, reason="needs jsonschema")
BRACKET_STL = ROOT / "examples" / "bracket.stl"
BRACKET_PNG = ROOT / "examples" / "bracket.png"


def _is_pose(m):
    a = np.asarray(m, dtype=float)
    return (a.shape == (4, 4) and a[3].tolist() == [0, 0, 0, 1]
            and np.allclose(a[:3, :3].T @ a[:3, :3], np.eye(3)))


@needs_mesh
@needs_schema
@pytest.mark.parametrize("extra, mode, n_planes, along_axis", [
    ([], "auto-extrusion", 1, True),
    (["--heights", "1,4,7"], "planes", 3, True),
    (["--heights", "2"], "plane", 1, True),
    (["--heights", "10:40:3", "--normal", "1", "0", "0", "--kind", "squeeze"], "planes", 3,
     False),
    (["--origin", "30", "25", "4", "--normal", "0", "1", "0", "--top", "2"], "plane", 1, False),
])
def test_mesh_json_is_a_schema_document(extra, mode, n_planes, along_axis):
    doc = doc_of(run("mesh", BRACKET_STL, "--json", *extra))
    assert doc["schema_version"] == _json.SCHEMA_VERSION and doc["kind"] == "mesh"
    assert doc["convexrope_version"] == convexrope.__version__
    assert list(doc)[:3] == ["schema_version", "kind", "convexrope_version"]
    assert "results" not in doc and "error" not in doc
    assert doc["mode"] == mode and len(doc["planes"]) == n_planes
    assert doc["mesh"]["source"] == str(BRACKET_STL) and doc["mesh"]["watertight"] is True
    assert doc["options"]["gripper"]["max_opening"] == "inf"
    assert doc["grasps"] and [g["rank"] for g in doc["grasps"]] == list(
        range(1, len(doc["grasps"]) + 1))
    assert doc["extrusion"]["axis"] == [0, 0, 1]
    for g in doc["grasps"]:
        assert _is_pose(g["pose"]) and np.allclose(np.asarray(g["pose"])[:3, 3], g["center"])
        assert set(g["grasp_2d"]) >= {"contacts", "depth", "pose", "score"}
        # planes across the extrusion axis: the grasps hold along it, cap to cap
        assert g["axis_range"] == ([0, 8] if along_axis else None)
        assert (g["contact_faces"] is None) == (not along_axis)
    # the sections hold the same ropes records as a ``ropes`` document
    for s in doc["sections"]:
        assert _is_pose(s["plane"]["matrix"])
        r = convexrope.ropes(np.asarray(s["polygon"]))
        assert s["ropes"] == json.loads(_json.dumps(_json.ropes_record(r)))
        assert len(s["polygon_3d"]) == len(s["polygon"]) == s["ropes"]["n"]
    # and read back: one Ropes per section
    back = _json.from_json(json.dumps(doc))
    assert [b.n for b in back] == [s["ropes"]["n"] for s in doc["sections"]]


@needs_mesh
@needs_schema
def test_mesh_json_matches_the_library():
    from convexrope.parts import mesh as slicing

    doc = doc_of(run("mesh", BRACKET_STL, "--json", "--heights", "1,4,7", "--angle-tol",
                     "0", "--max-opening", "55"))
    from convexrope.grasp import Gripper

    res = slicing.analyse_mesh(
        BRACKET_STL, slicing.parallel_planes((0, 0, 1), [1, 4, 7]), angle_tol=0.0,
        gripper=Gripper(max_opening=55), name=str(BRACKET_STL))
    lib = res.to_dict()
    _json.validate(lib)
    assert doc == json.loads(_json.dumps(lib))


@needs_image
@needs_schema
@pytest.mark.parametrize("extra", [
    [],
    ["--scale", "0.25", "--unit", "mm", "--max-opening", "55", "--kind", "squeeze"],
    ["--threshold", "0.5", "--object", "dark", "--top", "2", "--tolerance", "2"],
])
def test_image_json_is_a_schema_document(extra):
    doc = doc_of(run("image", BRACKET_PNG, "--json", *extra))
    assert doc["schema_version"] == _json.SCHEMA_VERSION and doc["kind"] == "image"
    assert doc["convexrope_version"] == convexrope.__version__
    assert list(doc)[:3] == ["schema_version", "kind", "convexrope_version"]
    assert "results" not in doc and "error" not in doc
    assert doc["source"] == str(BRACKET_PNG) and len(doc["shape"]) == 2
    seg = doc["segmentation"]
    assert (seg["threshold"] is None) == (seg["method"] == "binary")
    (c,) = doc["contours"]
    assert c["grasps"]
    r = convexrope.ropes(np.asarray(c["polygon"]))
    assert c["ropes"] == json.loads(_json.dumps(_json.ropes_record(r)))
    assert c["visible"] == np.flatnonzero(r.visible).tolist()
    (back,) = _json.from_json(json.dumps(doc))
    assert back.n == c["ropes"]["n"]


@needs_schema
@pytest.mark.parametrize("cmd, make, error", [
    pytest.param("mesh", lambda p: p.with_suffix(".stl").write_text("solid x\nnot a mesh\n"),
                 "MeshError", marks=needs_mesh),
    pytest.param("mesh", None, "MeshError", marks=needs_mesh),
    pytest.param("image", lambda p: p.with_suffix(".png").write_bytes(b"not an image"),
                 "ImageError", marks=needs_image),
    pytest.param("image", None, "ImageError", marks=needs_image),
])
def test_mesh_and_image_failures_print_an_error_document(tmp_path, cmd, make, error):
    path = tmp_path / "part"
    path = path.with_suffix(".stl" if cmd == "mesh" else ".png")
    if make is not None:
        make(path)
    res = run(cmd, path, "--json", code=1)
    doc = doc_of(res)
    assert doc["kind"] == cmd and doc["schema_version"] == _json.SCHEMA_VERSION
    assert doc["source"] == str(path) and doc["error"]["type"] == error
    assert set(doc) == {"schema_version", "kind", "convexrope_version", "source", "error"}
    assert res.stderr.startswith("error: ") and "Traceback" not in res.stderr
    # without --json: nothing on stdout
    assert run(cmd, path, code=1).stdout == ""


@needs_mesh
@needs_schema
def test_mesh_section_error_document_and_one_document_only(tmp_path):
    doc = doc_of(run("mesh", BRACKET_STL, "--json", "--heights", "100", code=1))
    assert doc["error"]["type"] == "SectionError" and "no section polygon" in doc["error"][
        "message"]
    # a failure after the analysis was printed (the .npz cannot be written):
    # still exactly one document on stdout
    res = run("mesh", BRACKET_STL, "--json", "--npz", tmp_path / "no" / "such" / "g.npz",
              code=1)
    doc = doc_of(res)
    assert "error" not in doc and doc["sections"]
    assert res.stderr.startswith("error: ")


def _corrupt(doc, path, value=None, delete=False):
    d = json.loads(json.dumps(doc))
    *head, last = path
    node = d
    for k in head:
        node = node[k]
    if delete:
        del node[last]
    else:
        node[last] = value(node[last]) if callable(value) else value
    return d


MESH_CORRUPTIONS = [
    ("pose with 3 rows", ("grasps", 0, "pose"), lambda m: m[:3]),
    ("pose with 5 rows", ("grasps", 0, "pose"), lambda m: m + [[0, 0, 0, 1]]),
    ("pose row of 3", ("grasps", 0, "pose", 1), lambda r: r[:3]),
    ("pose last row", ("grasps", 0, "pose", 3), [0, 0, 1, 1]),
    ("pose not numbers", ("grasps", 0, "pose", 0, 0), "0"),
    ("plane matrix 3x4", ("planes", 0, "matrix"), lambda m: m[:3]),
    ("section grasp pose 4x3", ("sections", 0, "grasps", 0, "pose"),
     lambda m: [r[:3] for r in m]),
    ("no rank", ("grasps", 0, "rank"), None),
    ("rank 0", ("grasps", 0, "rank"), 0),
    ("grasp_2d not a grasp", ("grasps", 0, "grasp_2d", "contacts"), []),
    ("center in 2D", ("grasps", 0, "center"), [1.0, 2.0]),
    ("bad kind", ("grasps", 0, "kind"), "pinch"),
    ("unknown key", ("grasps", 0, "extra"), 1),
    ("infinity as a number string", ("options", "gripper", "max_opening"), "Infinity"),
    ("gripper missing", ("options", "gripper"), None),
    ("ropes record incomplete", ("sections", 0, "ropes", "hidden"), None),
    ("section polygon of 2", ("sections", 0, "polygon"), lambda p: p[:2]),
    ("extrusion axis 2D", ("extrusion", "axis"), [0.0, 1.0]),
    ("no sections", ("sections",), []),
    ("bad mode", ("mode",), "auto"),
    ("no schema_version", ("schema_version",), None),
    ("wrong schema_version", ("schema_version",), "2.0"),
    ("kind image", ("kind",), "image"),
    ("results", ("results",), []),
]


@needs_mesh
@needs_schema
@pytest.mark.parametrize("what, path, value", MESH_CORRUPTIONS,
                         ids=[c[0] for c in MESH_CORRUPTIONS])
def test_corrupted_mesh_documents_fail_validation(what, path, value):
    import jsonschema

    doc = json.loads(run("mesh", BRACKET_STL, "--json").stdout)
    _json.validate(doc)
    bad = _corrupt(doc, path, value, delete=value is None)
    with pytest.raises(jsonschema.ValidationError):
        _json.validate(bad)


IMAGE_CORRUPTIONS = [
    ("threshold with binary", ("segmentation", "threshold"), 0.5),
    ("threshold above 1", ("options", "threshold"), 1.5),
    ("shape of 3", ("shape",), [1, 2, 3]),
    ("scale 0", ("scale",), 0),
    ("no contours", ("contours",), []),
    ("contour polygon of 2", ("contours", 0, "polygon"), lambda p: p[:2]),
    ("contour point in 3D", ("contours", 0, "polygon_px", 0), [0.0, 0.0, 0.0]),
    ("grasp record incomplete", ("contours", 0, "grasps", 0, "pose"), None),
    ("ropes record without raw_cw_source", ("contours", 0, "ropes", "raw_cw_source"), None),
    ("segmentation source", ("segmentation", "source"), "binary"),
    ("missing warnings", ("warnings",), None),
    ("error and analysis", ("error",), {"type": "X", "message": "y"}),
]


@needs_image
@needs_schema
@pytest.mark.parametrize("what, path, value", IMAGE_CORRUPTIONS,
                         ids=[c[0] for c in IMAGE_CORRUPTIONS])
def test_corrupted_image_documents_fail_validation(what, path, value):
    import jsonschema

    doc = json.loads(run("image", BRACKET_PNG, "--json").stdout)
    _json.validate(doc)
    bad = _corrupt(doc, path, value, delete=value is None)
    with pytest.raises(jsonschema.ValidationError):
        _json.validate(bad)


@needs_schema
def test_failure_documents_are_strict():
    import jsonschema

    ok = _json.document("mesh", source="a.stl",
                        error=_json.error_record(ValueError("bad")))
    _json.validate(ok)
    _json.validate(dict(ok, kind="image"))
    for bad in (dict(ok, kind="ropes"), dict(ok, mode="plane"),
                {k: v for k, v in ok.items() if k != "error"},
                dict(ok, error={"type": "ValueError"})):
        with pytest.raises(jsonschema.ValidationError):
            _json.validate(bad)
    with pytest.raises(ValueError, match="no results"):
        _json.document("mesh", [{}])
