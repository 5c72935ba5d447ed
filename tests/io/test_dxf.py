"""DXF drawings as CAD programs write them, made here with ezdxf and read
back: each part is compared with the exact shape that produced it."""

from __future__ import annotations

import io as pyio
import math
import time

import numpy as np
import pytest

from convexrope import io

ezdxf = pytest.importorskip("ezdxf")
shapely = pytest.importorskip("shapely")
from shapely.geometry import LineString  # noqa: E402


def _bytes(doc, fmt: str = "asc", tmp_path=None) -> bytes:
    if fmt == "bin":
        path = tmp_path / "drawing.dxf"
        doc.saveas(path, fmt="bin")
        return path.read_bytes()
    buf = pyio.StringIO()
    doc.write(buf)
    return buf.getvalue().encode()


def _new(insunits: int | None = None):
    doc = ezdxf.new("R2010")
    if insunits is not None:
        doc.header["$INSUNITS"] = insunits
    return doc, doc.modelspace()


def _read(doc, **kw):
    return io.parse(_bytes(doc), "dxf", name="d.dxf", **kw)


def _hausdorff(vertices, true_boundary) -> float:
    """Hausdorff distance between the polygon's boundary and a densely
    sampled true boundary."""
    ring = LineString(np.vstack([vertices, vertices[:1]]))
    return shapely.hausdorff_distance(ring, LineString(true_boundary), densify=0.01)


def _square_lines(msp, x=0.0, y=0.0, s=10.0, flip=(), layer="0"):
    pts = [(x, y), (x + s, y), (x + s, y + s), (x, y + s)]
    for k, (a, b) in enumerate(zip(pts, pts[1:] + pts[:1], strict=True)):
        msp.add_line(b, a, dxfattribs={"layer": layer}) if k in flip else msp.add_line(
            a, b, dxfattribs={"layer": layer})


def _same_ring(got, want):
    """``got`` is ``want`` up to the starting vertex and the orientation."""
    got = [tuple(p) for p in np.asarray(got).tolist()]
    want = [tuple(map(float, p)) for p in want]
    assert len(got) == len(want), (got, want)
    k = got.index(want[0])
    rolled = got[k:] + got[:k]
    assert rolled == want or [rolled[0], *rolled[1:][::-1]] == want, (got, want)


def test_square_from_four_lines_is_the_square_exactly():
    doc, msp = _new()
    _square_lines(msp, flip=(1, 3))  # two lines drawn backwards
    res = _read(doc)
    assert len(res) == 1
    r = res[0]
    _same_ring(r.vertices, [(0, 0), (10, 0), (10, 10), (0, 10)])
    assert r.tol == 0.0 and r.holes == 0
    assert r.properties["entities"] == {"LINE": 4}


def test_outline_with_two_circle_holes_is_one_part_with_two_holes():
    doc, msp = _new()
    _square_lines(msp, s=20)
    msp.add_circle((5, 5), 2)
    msp.add_circle((15, 12), 3)
    res = _read(doc)
    assert len(res) == 1
    assert res[0].holes == 2 and res[0].tol == 0.0  # the outline itself is exact
    _same_ring(res[0].vertices, [(0, 0), (20, 0), (20, 20), (0, 20)])
    assert any("2 holes" in n for n in res.notes)


def test_island_in_a_hole_is_a_part_again():
    doc, msp = _new()
    _square_lines(msp, s=30)
    _square_lines(msp, 5, 5, 20)  # the hole
    msp.add_circle((15, 15), 4)  # an island in it
    res = _read(doc)
    assert [r.holes for r in res] == [1, 0]
    assert res[1].properties["entity"] == "CIRCLE"


@pytest.mark.parametrize("tol", [0.1, 0.01, 0.001])
def test_arc_bounded_slot_within_tol_of_the_true_shape(tol):
    doc, msp = _new()
    msp.add_line((20, 0), (30, 0))
    msp.add_arc((30, 2), 2, -90, 90)
    msp.add_line((20, 4), (30, 4))  # drawn against the loop's direction
    msp.add_arc((20, 2), 2, 90, 270)
    r = _read(doc, tolerance=tol)[0]
    t = np.linspace(-math.pi / 2, math.pi / 2, 4001)
    true = np.vstack([np.column_stack([30 + 2 * np.cos(t), 2 + 2 * np.sin(t)]),
                      np.column_stack([20 - 2 * np.cos(t), 2 - 2 * np.sin(t)]),
                      [[30, -0.0 - 0.0 + 0]]])
    assert _hausdorff(r.vertices, true) <= tol * 1.001
    assert r.tol == tol
    # the lines' stored ends are kept exactly
    for p in [(20, 0), (30, 0), (30, 4), (20, 4)]:
        assert any(tuple(v) == p for v in r.vertices.tolist())


def test_circle_ellipse_and_bulges_within_tol():
    doc, msp = _new()
    msp.add_circle((0, 0), 5)
    msp.add_ellipse((20, 0), major_axis=(4, 3), ratio=0.5)
    # a 10 x 10 square whose lower side bulges out (+1) and top side in (-0.5)
    msp.add_lwpolyline([(40, 0, 1), (50, 0, 0), (50, 10, -0.5), (40, 10, 0)],
                       format="xyb", close=True)
    # the ezdxf construction tools give the true curves, sampled densely
    res = _read(doc, tolerance=0.01)
    circle, ellipse, bulged = res
    t = np.linspace(0, 2 * math.pi, 20001)
    assert _hausdorff(circle.vertices, np.column_stack([5 * np.cos(t), 5 * np.sin(t)])) <= 0.0101
    ce = msp.query("ELLIPSE")[0].construction_tool()
    true = np.array([(v.x, v.y) for v in ce.vertices(t.tolist())])
    assert _hausdorff(ellipse.vertices, true) <= 0.0101
    from ezdxf.math import Vec2, bulge_to_arc

    def arc(p, q, bulge):  # the true arc from p to q, densely
        c, a0, a1, r = bulge_to_arc(Vec2(p), Vec2(q), bulge)
        a1 = a1 if a1 > a0 else a1 + 2 * math.pi
        u = np.linspace(a0, a1, 20001)
        pts = np.column_stack([c.x + r * np.cos(u), c.y + r * np.sin(u)])
        return pts if bulge > 0 else pts[::-1]  # (counter-clockwise from q when < 0)

    true = np.vstack([arc((40, 0), (50, 0), 1), [(50, 10)], arc((50, 10), (40, 10), -0.5),
                      [(40, 0)]])
    assert _hausdorff(bulged.vertices, true) <= 0.0101
    assert bulged.vertices[:, 1].min() == pytest.approx(-5, abs=0.011)  # the half circle
    assert [r.tol for r in res] == [0.01, 0.01, 0.01]


def test_splines_and_a_chain_of_spline_and_line():
    doc, msp = _new()
    sp = msp.add_open_spline([(0, 0), (3, 8), (7, -4), (10, 0)], degree=3)
    msp.add_line((10, 0), (0, 0))
    rational = msp.add_rational_spline([(20, 0), (25, 9), (30, 0)], [1, 0.4, 1], degree=2)
    msp.add_line((20, 0), (30, 0))
    res = _read(doc, tolerance=0.005)
    assert len(res) == 2
    for r, e in zip(res, (sp, rational), strict=True):
        b = e.construction_tool()
        true = np.array([(v.x, v.y) for v in b.points(np.linspace(0, b.max_t, 20001))])
        true = np.vstack([true, true[:1]])  # and the line back
        assert _hausdorff(r.vertices, true) <= 0.0051
        assert r.tol == 0.005
    assert any("rational spline" in n for n in res.notes)


def _block_parts(doc, msp):
    blk = doc.blocks.new("SLOT")
    blk.add_line((0, 0), (4, 0))
    blk.add_arc((4, 1), 1, -90, 90)
    blk.add_line((4, 2), (0, 2))
    blk.add_line((0, 2), (0, 0))
    outer = doc.blocks.new("TWO")
    outer.add_blockref("SLOT", (0, 0))
    outer.add_blockref("SLOT", (0, 10), dxfattribs={"xscale": -1})  # mirrored arc
    msp.add_blockref("TWO", (100, 0), dxfattribs={"rotation": 90, "layer": "B"})


def test_blocks_are_expanded_with_their_transforms():
    doc, msp = _new()
    _block_parts(doc, msp)
    res = _read(doc, tolerance=0.01)
    assert len(res) == 2
    # the block's slot, turned 90 degrees about (100, 0): x -> 100 - y, y -> x
    t = np.linspace(-math.pi / 2, math.pi / 2, 4001)
    for r, (sx, dy) in zip(res, [(1, 0), (-1, 10)], strict=True):
        arc = np.column_stack([sx * (4 + np.cos(t)), 1 + np.sin(t)])
        slot = np.vstack([[[0, 0]], arc, [[0, 2]], [[0, 0]]])
        slot[:, 1] += dy
        true = np.column_stack([100 - slot[:, 1], slot[:, 0]])
        assert _hausdorff(r.vertices, true) <= 0.0101
        assert r.properties["layer"] == "B"  # layer-0 entities take the INSERT's
        assert "INSERT" in r.name


def test_binary_dxf_reads_as_the_ascii_one(tmp_path):
    doc, msp = _new()
    _block_parts(doc, msp)
    _square_lines(msp, 0, 0, 20)
    msp.add_circle((10, 10), 3)
    data = _bytes(doc, "bin", tmp_path)
    assert data.startswith(b"AutoCAD Binary DXF")
    binary = io.parse(data, name="b.dxf")
    ascii_ = _read(doc)
    assert binary.format == "dxf" and len(binary) == len(ascii_) == 3
    for a, b in zip(binary, ascii_, strict=True):
        np.testing.assert_array_equal(a.vertices, b.vertices)
        assert a.holes == b.holes


def test_layer_filter():
    doc, msp = _new()
    _square_lines(msp, layer="Outline")
    _square_lines(msp, 20, 0, 5, layer="Sketch")
    assert len(_read(doc)) == 2
    res = _read(doc, layers=["OUTLINE"])  # DXF layer names ignore case
    assert len(res) == 1 and res[0].properties["layer"] == "Outline"
    with pytest.raises(io.ParseError, match="no entity on layer 'nope'.*'Outline', 'Sketch'"):
        _read(doc, layers=["nope"])


def test_units_reported_and_converted():
    doc, msp = _new(insunits=1)  # inches
    msp.add_circle((0, 0), 1)
    res = _read(doc, tolerance=0.01)
    assert res[0].properties["units"] == "in"
    assert any("drawing units: in ($INSUNITS 1)" in n for n in res.notes)
    mm = _read(doc, tolerance=0.01, units="mm")
    np.testing.assert_allclose(mm[0].vertices, res[0].vertices * 25.4)
    assert mm[0].tol == pytest.approx(0.254) and mm[0].properties["units"] == "mm"
    doc, msp = _new(insunits=0)
    msp.add_circle((0, 0), 1)
    with pytest.raises(io.ParseError, match=r"does not state its units.*--scale"):
        _read(doc, units="mm")


def test_gaps_are_closed_within_the_gap_tolerance_only():
    doc, msp = _new()
    msp.add_line((0, 0), (10, 0))
    msp.add_line((10, 0.004), (10, 10))  # a 0.004 gap
    msp.add_line((10, 10), (0, 10))
    msp.add_line((0, 10), (0, 0))
    with pytest.raises(io.ParseError) as info:
        _read(doc, gap=0.001)
    msg = str(info.value)
    assert "found 4 LINE" in msg and "largest gap between loose ends is 0.004" in msg
    assert "(10, 0" in msg
    r = _read(doc, gap=0.005)[0]
    assert r.tol == 0.005 and len(r.vertices) == 4
    _same_ring(r.vertices, [(0, 0), (10, 0), (10, 10), (0, 10)])


def test_nothing_closes_names_what_was_found():
    doc, msp = _new()
    msp.add_line((0, 0), (1, 0))
    msp.add_arc((0, 0), 1, 0, 90)
    msp.add_text("label")
    with pytest.raises(io.ParseError, match=r"no closed outline: found 1 ARC, 1 LINE, 1 TEXT"):
        _read(doc)
    doc, msp = _new()
    msp.add_text("only text")
    with pytest.raises(io.ParseError, match=r"found 1 TEXT \(outlines are drawn with LINE"):
        _read(doc)


def test_branching_chains_take_the_outline():
    doc, msp = _new()
    _square_lines(msp, s=10)
    msp.add_line((5, 0), (5, 10))  # splits the square: three loops share edges
    # the bottom and top lines split at x = 5 so that the ends meet
    for e in list(msp.query("LINE")):
        s, t = e.dxf.start, e.dxf.end
        if s.y == t.y and {s.x, t.x} == {0, 10}:
            msp.delete_entity(e)
            msp.add_line((0, s.y), (5, s.y))
            msp.add_line((5, s.y), (10, s.y))
    res = _read(doc)
    assert len(res) == 1
    _same_ring(res[0].vertices, [(0, 0), (5, 0), (10, 0), (10, 10), (5, 10), (0, 10)])
    assert any("branch" in n for n in res.notes)


def test_block_bomb_is_refused_fast():
    doc, msp = _new()
    prev = doc.blocks.new("B0")
    prev.add_circle((0, 0), 1)
    for k in range(1, 12):  # 10 references per level: 10**11 circles
        blk = doc.blocks.new(f"B{k}")
        for j in range(10):
            blk.add_blockref(f"B{k - 1}", (j * 3 ** k, 0))
    msp.add_blockref("B11", (0, 0))
    t0 = time.perf_counter()
    with pytest.raises(io.ParseError, match="block references expand to more than"):
        _read(doc)
    assert time.perf_counter() - t0 < 20


def test_a_flattening_budget_error_keeps_the_other_parts():
    doc, msp = _new()
    msp.add_circle((0, 0), 1e9)
    _square_lines(msp, 2e9, 0, 1)
    res = _read(doc, tolerance=1e-6)
    assert [r.ok for r in res] == [True, False]
    assert "larger --tolerance" in str(res[1].error)
