"""Regressions (hardening 5, 6 and 7): every reader bounds its work on hostile
input and names the place of a fault; no RecursionError, MemoryError,
ZeroDivisionError or bare library error reaches the caller."""

from __future__ import annotations

import io as pyio
import logging
import struct
import time

import pytest
from click.testing import CliRunner

from convexrope import io
from convexrope.cli import main
from convexrope.config import FLATTEN_MIN_POINTS, MAX_NESTING

SVG = '<svg xmlns="http://www.w3.org/2000/svg">{}</svg>'


def _parse(data: bytes, fmt, name, **kw):
    t0 = time.perf_counter()
    try:
        return io.parse(data, fmt, name=name, **kw)
    finally:
        assert time.perf_counter() - t0 < 20, "a reader took too long"


def _record_error(res) -> str:
    errs = [str(r.error) for r in res if r.error is not None]
    assert errs, "expected a record with an error"
    return errs[0]


# -- 5. deep nesting ---------------------------------------------------------
WKB_POLY = b"\x01" + struct.pack("<III", 3, 1, 4) + struct.pack("<8d", 0, 0, 1, 0, 1, 1, 0, 0)
DEEP = {
    "svg": (SVG.format("<g>" * 100_000 + '<polygon points="0,0 4,0 4,4"/>' + "</g>" * 100_000)
            .encode(), "elements nest deeper"),
    "geojson": (b"[" * 100_000 + b"]" * 100_000, "nest deeper"),
    "json": (b"[" * 100_000 + b"]" * 100_000, "nest deeper"),
    "wkt": (b"GEOMETRYCOLLECTION (" * 50_000 + b"POLYGON ((0 0, 1 0, 1 1, 0 0))" + b")" * 50_000,
            "GEOMETRYCOLLECTIONs nest deeper"),
    "wkb": (b"".join(b"\x01" + struct.pack("<II", 7, 1) for _ in range(50_000)) + WKB_POLY,
            "collections nest deeper"),
}


@pytest.mark.parametrize("fmt", sorted(DEEP))
def test_deep_nesting_is_a_parse_error_not_a_recursion_error(fmt):
    data, words = DEEP[fmt]
    with pytest.raises(io.ParseError, match=words) as info:
        _parse(data, fmt, f"deep.{fmt}")
    assert str(MAX_NESTING) in str(info.value)
    assert info.value.source == f"deep.{fmt}"
    assert info.value.line is not None or info.value.offset is not None


def test_nesting_within_the_limit_still_reads():
    inner = '{"type": "Polygon", "coordinates": [[[0, 0], [4, 0], [4, 4], [0, 0]]]}'
    doc = '{"type": "GeometryCollection", "geometries": [' * 20 + inner + "]}" * 20
    assert len(_parse(doc.encode(), "geojson", "ok.geojson")) == 1
    wkt = b"GEOMETRYCOLLECTION (" * 20 + b"POLYGON ((0 0, 1 0, 1 1, 0 0))" + b")" * 20
    assert len(_parse(wkt, "wkt", "ok.wkt")) == 1


# -- 6. unbounded curve flattening ---------------------------------------------
def test_tiny_svg_curve_cannot_become_millions_of_points():
    data = SVG.format('<path d="M0 0 C 1e12 0 1e12 1e12 0 1e12 Z"/>').encode()
    err = _record_error(_parse(data, "svg", "curve.svg"))
    assert "flattening a cubic curve" in err and "larger --tolerance" in err
    assert f"{FLATTEN_MIN_POINTS:,}" in err


@pytest.mark.parametrize("path", [
    "M0 0 C 1 0 1 1 0 1 Z",            # with tolerance 1e-300
    "M0 0 Q 1 0 1 1 Z",
    "M0 0 A 1 1 0 0 1 1 1 L 0 1 Z",
])
def test_tiny_tolerance_is_refused_not_divided_by(path):
    res = _parse(SVG.format(f'<path d="{path}"/>').encode(), "svg", "t.svg", tolerance=1e-300)
    assert "needs" in _record_error(res)


@pytest.mark.parametrize(("radius", "points"), [("1e300", 3), ("1e-300", 12)])
def test_extreme_arc_radii_read(radius, points):
    """A huge radius through two near points is their chord; a tiny one is
    scaled up to the half ellipse the SVG specification asks for."""
    d = f"M0 0 A {radius} {radius} 0 0 1 1 1 L 0 1 Z"
    res = _parse(SVG.format(f'<path d="{d}"/>').encode(), "svg", "arc.svg")
    assert res[0].error is None and len(res[0].vertices) == points


def _dxf(entities) -> bytes:
    ezdxf = pytest.importorskip("ezdxf")
    doc = ezdxf.new("R2010")
    msp = doc.modelspace()
    for pts in entities:
        msp.add_lwpolyline(pts, format="xyseb", close=True)
    buf = pyio.StringIO()
    doc.write(buf)
    return buf.getvalue().encode()


def test_dxf_bulge_flattening_is_bounded_and_keeps_the_others():
    data = _dxf([[(0, 0, 0, 0, 1e6), (1e9, 0, 0, 0, 1), (1e9, 1e9), (0, 1e9)],
                 [(0, 0, 0, 0, 0.5), (10, 0), (10, 10), (0, 10)]])
    res = _parse(data, "dxf", "bulge.dxf", tolerance=1e-6)
    assert "needs" in _record_error(res) and "larger --tolerance" in _record_error(res)
    good = [r for r in res if r.error is None]
    assert len(good) == 1 and len(good[0].vertices) > 10  # the other polyline, its arc flattened


def test_dxf_tolerance_1e_300():
    data = _dxf([[(0, 0, 0, 0, 0.5), (10, 0), (10, 10), (0, 10)]])
    with pytest.raises(io.ParseError) as info:
        res = _parse(data, "dxf", "t.dxf", tolerance=1e-300)
        raise res[0].error
    assert "needs" in str(info.value)


# -- 7. smaller faults -----------------------------------------------------------
def test_csv_field_over_the_limit_names_file_and_line():
    data = b"x,y\n" + b"1" * 200_000 + b",2\n3,4\n5,6\n"
    with pytest.raises(io.ParseError, match="field longer than") as info:
        _parse(data, "csv", "big.csv")
    assert info.value.source == "big.csv" and info.value.line == 2


def test_wkb_bad_byte_order_marker():
    data = b"\x07" + WKB_POLY[1:]
    with pytest.raises(io.ParseError, match="byte-order marker 0x00 or 0x01") as info:
        _parse(data, "wkb", "o.wkb")
    assert info.value.offset == 0 and "0x07" in str(info.value)


@pytest.mark.parametrize(("data", "fmt", "why"), [
    (b'{"type": "Feature", "geometry": null, "properties": {}}', "geojson", "no geometry"),
    (b"POLYGON EMPTY", "wkt", "POLYGON EMPTY"),
    (b'{"type": "FeatureCollection", "features": []}', "geojson", ""),
])
def test_file_without_polygon_is_an_error(data, fmt, why, tmp_path):
    with pytest.raises(io.ParseError, match="no polygon to analyse") as info:
        _parse(data, fmt, f"empty.{fmt}")
    assert why in str(info.value)
    path = tmp_path / f"empty.{fmt}"
    path.write_bytes(data)
    res = CliRunner().invoke(main, ["ropes", str(path)])
    assert res.exit_code == 1 and "no polygon to analyse" in res.output


def test_ezdxf_log_lines_become_notes(tmp_path, capsys):
    data = _dxf([[(0, 0), (4, 0), (4, 4), (0, 4)]]).decode()
    at = data.index("AcDbPolyline")
    data = data[:at] + data[at:].replace(" 10\n4.0\n", " 10\n4.0xyz\n", 1)  # ezdxf recovers it
    path = tmp_path / "recovered.dxf"
    path.write_text(data)
    handlers = list(logging.getLogger("ezdxf").handlers)
    res = io.read(str(path))
    assert len(res) == 1 and res[0].error is None
    assert any("ezdxf: recovered invalid floating point value" in n for n in res.notes)
    assert logging.getLogger("ezdxf").handlers == handlers  # nothing left behind
    out = CliRunner().invoke(main, ["ropes", str(path)])
    assert out.exit_code == 0
    assert all(ln.startswith("note: ") for ln in out.stderr.splitlines() if "recovered" in ln)


# -- found by tests/io/test_fuzz.py ----------------------------------------------
def test_svg_unknown_xml_encoding():
    data = b'<?xml version="1.0" encoding="TF-8"?>' + SVG.format(
        '<polygon points="0,0 4,0 4,4"/>').encode()
    with pytest.raises(io.ParseError, match="unknown encoding"):
        _parse(data, "svg", "enc.svg")


@pytest.mark.parametrize("enc", ["UTF-7", "UTF-16", "UTF-32"])
def test_svg_multibyte_xml_encoding(enc):
    """Found by the coverage-guided fuzzer (tests/io/fuzz_readers.py)."""
    data = f'<?xml version="1.0" encoding="{enc}"?>'.encode() + SVG.format(
        '<polygon points="0,0 4,0 4,4"/>').encode()
    with pytest.raises(io.ParseError, match="invalid XML: .*encoding"):
        _parse(data, "svg", "enc.svg")


def test_dxf_with_a_damaged_layout(tmp_path):
    from paths import DATA

    text = (DATA / "parts.dxf").read_text()
    bad = text.replace(" 76\n1\n330\n1B", " 76\n1 76\n1 76\n1\n330\n1B", 1)
    assert bad != text
    with pytest.raises(io.ParseError, match="invalid DXF"):
        _parse(bad.encode(), "dxf", "layout.dxf")


def test_far_vertex_keeps_the_certificate():
    """A vertex 1e17 times farther out than the others: the reported shadow
    points round, the decisions do not, and the certificate accepts them."""
    import convexrope
    from convexrope.examples import HOOK
    from convexrope.testing import check_ropes

    P = HOOK.copy()
    P[12, 0] = 5555555555555555559.0
    check_ropes(convexrope.ropes(P))
