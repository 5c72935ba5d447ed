"""SVG text with every shape element, read back and compared with the exact
shape each element describes."""

from __future__ import annotations

import math

import numpy as np
import pytest
from click.testing import CliRunner

from convexrope import io
from convexrope.cli import main

pytest.importorskip("svgelements")
shapely = pytest.importorskip("shapely")
from shapely.geometry import LineString  # noqa: E402

HEAD = '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"{}>'


def _svg(body: str, root: str = "") -> bytes:
    return (HEAD.format(root) + body + "</svg>").encode()


def _read(body: str, root: str = "", **kw):
    return io.parse(_svg(body, root), "svg", name="t.svg", **kw)


def _hausdorff(vertices, true) -> float:
    ring = LineString(np.vstack([vertices, vertices[:1]]))
    return shapely.hausdorff_distance(ring, LineString(np.vstack([true, true[:1]])),
                                      densify=0.01)


def _ellipse(cx, cy, rx, ry, rot_deg=0.0, n=20000):
    t = np.linspace(0, 2 * math.pi, n, endpoint=False)
    c, s = math.cos(math.radians(rot_deg)), math.sin(math.radians(rot_deg))
    x, y = rx * np.cos(t), ry * np.sin(t)
    return np.column_stack([cx + c * x - s * y, cy + s * x + c * y])


def _same_ring(got, want):
    got = [tuple(p) for p in np.asarray(got, dtype=float).tolist()]
    want = [tuple(map(float, p)) for p in want]
    assert len(got) == len(want), (got, want)
    k = got.index(want[0])
    rolled = got[k:] + got[:k]
    assert rolled == want or [rolled[0], *rolled[1:][::-1]] == want, (got, want)


def test_every_shape_element():
    res = _read(
        '<polygon id="pg" points="0,0 10,0 10,10 5,3 0,10"/>'
        '<polyline id="pl" points="20,0 30,0 25,8"/>'
        '<rect id="r" x="40" y="0" width="10" height="6"/>'
        '<rect id="rr" x="60" y="0" width="10" height="6" rx="2"/>'
        '<circle id="c" cx="85" cy="5" r="5"/>'
        '<ellipse id="e" cx="110" cy="5" rx="8" ry="3" transform="rotate(30 110 5)"/>'
        '<path id="p" d="M120 0 h10 v10 h-10 z"/>'
        '<line id="l" x1="0" y1="50" x2="10" y2="50" stroke="black"/>', tolerance=0.01)
    by = {r.properties["id"]: r for r in res}
    assert set(by) == {"pg", "pl", "r", "rr", "c", "e", "p"}
    _same_ring(by["pg"].vertices, [(0, 0), (10, 0), (10, 10), (5, 3), (0, 10)])
    _same_ring(by["pl"].vertices, [(20, 0), (30, 0), (25, 8)])  # closed implicitly
    _same_ring(by["r"].vertices, [(40, 0), (50, 0), (50, 6), (40, 6)])
    _same_ring(by["p"].vertices, [(120, 0), (130, 0), (130, 10), (120, 10)])
    for k in ("pg", "pl", "r", "p"):
        assert by[k].tol == 0.0
    assert _hausdorff(by["c"].vertices, _ellipse(85, 5, 5, 5)) <= 0.0101
    assert _hausdorff(by["e"].vertices, _ellipse(110, 5, 8, 3, 30)) <= 0.0101
    # the rounded rect: four quarter circles of radius 2 joined by its sides
    t = np.linspace(0, math.pi / 2, 2000)
    corners = [(68, 2, 1.5 * math.pi), (68, 4, 0.0), (62, 4, 0.5 * math.pi), (62, 2, math.pi)]
    true = np.vstack([np.column_stack([cx + 2 * np.cos(a + t), cy + 2 * np.sin(a + t)])
                      for cx, cy, a in corners])
    assert _hausdorff(by["rr"].vertices, true) <= 0.0101
    for k in ("c", "e", "rr"):
        assert by[k].tol == 0.01
    assert any("1 <line> element(s) skipped" in n for n in res.notes)
    assert by["c"].name == "t.svg: <circle> line 1 (id 'c')"


def test_use_defs_symbol_and_transforms():
    res = _read('<defs><polygon id="tri" points="0,0 4,0 0,3"/></defs>'
                '<g transform="translate(100 0)"><use href="#tri" x="10" y="5"/></g>'
                '<use xlink:href="#tri" transform="scale(2)"/>')
    assert len(res) == 2
    got = sorted([sorted(map(tuple, r.vertices.tolist())) for r in res])
    assert got == sorted([sorted([(110, 5), (114, 5), (110, 8)]),
                          sorted([(0, 0), (8, 0), (0, 6)])])


def test_units_and_viewbox():
    root = ' width="100mm" height="50mm" viewBox="0 0 200 100"'
    res = _read('<rect x="0" y="0" width="20" height="10"/>', root)
    r = res[0]
    _same_ring(r.vertices, [(0, 0), (20, 0), (20, 10), (0, 10)])  # user units, as in the file
    assert r.properties["unit_mm"] == 0.5
    mm = _read('<rect x="0" y="0" width="20" height="10"/>', root, units="mm")[0]
    _same_ring(mm.vertices, [(0, 0), (10, 0), (10, 5), (0, 5)])
    assert mm.properties["units"] == "mm"
    one = _read('<rect width="4" height="2"/>', ' width="40mm" viewBox="0 0 40 20"')[0]
    assert one.properties["units"] == "mm"
    # a length with a unit inside the drawing is converted to user units (96 px/in)
    inch = _read('<rect width="1in" height="0.5in"/>')[0]
    _same_ring(inch.vertices, [(0, 0), (96, 0), (96, 48), (0, 48)])
    with pytest.raises(io.ParseError, match="does not state its size"):
        _read('<rect width="4" height="2"/>', ' viewBox="0 0 40 20"', units="mm")


@pytest.mark.parametrize(("inner", "rule", "holes"), [
    ("M3 3 V7 H7 V3 Z", "nonzero", 1),    # drawn the other way: a hole
    ("M3 3 H7 V7 H3 Z", "nonzero", 0),    # the same way: filled too
    ("M3 3 H7 V7 H3 Z", "evenodd", 1),
])
def test_fill_rules_make_holes(inner, rule, holes):
    res = _read(f'<path fill-rule="{rule}" d="M0 0 H10 V10 H0 Z {inner}"/>')
    assert len(res) == 1 and res[0].holes == holes
    _same_ring(res[0].vertices, [(0, 0), (10, 0), (10, 10), (0, 10)])


def test_an_island_in_a_hole_is_a_part():
    res = _read('<path fill-rule="evenodd" d="M0 0 H30 V30 H0 Z M5 5 H25 V25 H5 Z '
                'M10 10 H20 V20 H10 Z"/>')
    assert [r.holes for r in res] == [1, 0]
    assert [r.properties["subpath"] for r in res] == [0, 1]


def test_stroke_only_shapes_warn_and_read_with_strokes(tmp_path):
    body = ('<style>.o { fill: none; stroke: black }</style>'
            '<circle class="o" cx="5" cy="5" r="4"/>'
            '<path fill="none" stroke="red" d="M20 0 L30 0 L25 9"/>'
            '<rect x="40" y="0" width="5" height="5"/>')
    res = _read(body)
    assert len(res) == 1 and res[0].properties["element"] == "rect"
    assert len(res.warnings) == 1
    assert "2 shape(s) have a stroke but no fill" in res.warnings[0]
    assert "--strokes" in res.warnings[0]
    both = _read(body, strokes=True)
    assert len(both) == 3 and not both.warnings
    assert [r.properties.get("stroke", False) for r in both] == [True, True, False]
    # only strokes: the error says why
    with pytest.raises(io.ParseError, match="stroke but no fill"):
        _read('<path fill="none" stroke="red" d="M20 0 L30 0 L25 9"/>')
    path = tmp_path / "icon.svg"
    path.write_bytes(_svg(body))
    out = CliRunner().invoke(main, ["ropes", str(path)])
    assert out.exit_code == 0 and "warning: " in out.stderr and "stroke but no fill" in out.stderr
    out = CliRunner().invoke(main, ["ropes", str(path), "--strokes", "--json"])
    assert out.exit_code == 0 and "warning" not in out.stderr


def test_many_tiny_fragments_warn_with_their_count():
    bits = "".join(f'<rect x="{3 * k}" y="0" width="0.5" height="0.5"/>' for k in range(40))
    res = _read(bits + '<rect x="0" y="0" width="1" height="300"/>')
    assert len(res) == 41
    assert len(res.warnings) == 1 and "40 of 41 shapes are tiny fragments" in res.warnings[0]
    few = "".join(f'<rect x="{3 * k}" y="0" width="0.5" height="0.5"/>' for k in range(5))
    assert not _read(few + '<rect x="0" y="0" width="1" height="300"/>').warnings


def test_curve_tolerance_is_met_and_bounded():
    d = "M0 0 C 0 50 100 50 100 0 Q 50 -40 0 0 Z"
    for tol in (0.5, 0.05, 0.005):
        r = _read(f'<path d="{d}"/>', tolerance=tol)[0]
        t = np.linspace(0, 1, 4001)[:, None]
        c = (1 - t) ** 3 * [0, 0] + 3 * (1 - t) ** 2 * t * [0, 50] + 3 * (1 - t) * t**2 * [
            100, 50] + t**3 * [100, 0]
        q = (1 - t) ** 2 * [100, 0] + 2 * (1 - t) * t * [50, -40] + t**2 * [0, 0]
        assert _hausdorff(r.vertices, np.vstack([c, q[1:-1]])) <= tol * 1.01
        assert r.tol == tol


def test_xml_safety_is_kept():
    bomb = (b'<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "aaaaaaaaaa">]>'
            b'<svg xmlns="http://www.w3.org/2000/svg"><text>&a;</text></svg>')
    with pytest.raises(io.ParseError, match="entity declaration 'a' refused"):
        io.parse(bomb, "svg")
