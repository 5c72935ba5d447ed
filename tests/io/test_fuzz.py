"""Fuzzing every reader and the command line (hardening).

Inputs are valid files of every format mutated at random (bytes flipped,
inserted, deleted, runs repeated, the file cut short) and plain random
bytes.  Whatever comes in, a reader either returns polygons or raises a
:class:`convexrope.ConvexRopeError` (a clear message naming the place), fast;
each polygon it returns is either analysed, with a result that the exact
certificate accepts, or refused with :class:`InvalidPolygonError`; the
command line exits 0 or 1 with no traceback.

CI runs a few examples of each; at length (a documented command, README)::

    CONVEXROPE_FUZZ_EXAMPLES=5000 python -m pytest tests/io/test_fuzz.py -n 0 -q
"""

from __future__ import annotations

import os
import time

import pytest
from click.testing import CliRunner
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from paths import DATA, EXAMPLES

import convexrope
from convexrope import io
from convexrope.cli import main
from convexrope.testing import check_ropes

EXAMPLES_N = int(os.environ.get("CONVEXROPE_FUZZ_EXAMPLES", "40"))
SETTINGS = settings(max_examples=EXAMPLES_N, deadline=None, derandomize=EXAMPLES_N <= 40,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
#: Seconds one parse may take on these small inputs.
TIME_BOUND = 10.0

SEEDS = {
    "xy": (EXAMPLES / "yoke.xy").read_bytes(),
    "csv": (DATA / "parts.csv").read_bytes(),
    "json": (DATA / "polygons.json").read_bytes(),
    "geojson": (EXAMPLES / "parts.geojson").read_bytes(),
    "wkt": (DATA / "parts.wkt").read_bytes(),
    "wkb": (DATA / "parts.wkb").read_bytes(),
    "svg": (EXAMPLES / "hook.svg").read_bytes(),
    "dxf": (DATA / "parts.dxf").read_bytes(),
}


def _dxf_drawing(binary: bool) -> bytes:
    """A part drawing as CAD programs write it: an outline of LINEs and ARCs
    with a CIRCLE hole, a SPLINE closed by a LINE, and a block reference."""
    import io as pyio
    import tempfile

    import ezdxf

    doc = ezdxf.new("R2010")
    msp = doc.modelspace()
    msp.add_line((0, 0), (20, 0))
    msp.add_arc((20, 5), 5, -90, 90)
    msp.add_line((20, 10), (0, 10))
    msp.add_line((0, 10), (0, 0))
    msp.add_circle((8, 5), 2)
    msp.add_open_spline([(40, 0), (43, 8), (47, -4), (50, 0)])
    msp.add_line((50, 0), (40, 0))
    blk = doc.blocks.new("TAB")
    blk.add_lwpolyline([(0, 0, 0.5), (6, 0), (6, 3), (0, 3)], format="xyb", close=True)
    msp.add_blockref("TAB", (60, 0), dxfattribs={"rotation": 30})
    if not binary:
        buf = pyio.StringIO()
        doc.write(buf)
        return buf.getvalue().encode()
    with tempfile.TemporaryDirectory() as tmp:
        doc.saveas(f"{tmp}/d.dxf", fmt="bin")
        with open(f"{tmp}/d.dxf", "rb") as fh:
            return fh.read()


SEEDS["svg-shapes"] = (
    b'<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" '
    b'width="100mm" viewBox="0 0 100 60"><style>.o { fill: none; stroke: #000 }</style>'
    b'<defs><polygon id="t" points="0,0 4,0 0,3"/></defs>'
    b'<use xlink:href="#t" x="50" y="40" transform="rotate(10)"/>'
    b'<circle cx="10" cy="10" r="6"/><ellipse cx="30" cy="10" rx="8" ry="3"/>'
    b'<rect x="45" y="2" width="12" height="8" rx="2"/><line x1="0" y1="0" x2="9" y2="9"/>'
    b'<polyline class="o" points="60,0 70,0 65,9"/>'
    b'<path fill-rule="evenodd" d="M0 30 h30 v20 h-30 z M5 35 h5 v5 h-5 z '
    b'M40 30 a10 10 0 1 0 20 0 a10 10 0 1 0 -20 0 z"/></svg>')
def _flatgeobuf() -> bytes:
    """Two polygon features (one with a hole) and attributes, by pyogrio."""
    import tempfile

    import numpy as np
    import pyogrio.raw
    import shapely

    geoms = np.array([shapely.to_wkb(shapely.Polygon([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)])),
                      shapely.to_wkb(shapely.Polygon([(10, 0), (20, 0), (20, 9), (10, 9)],
                                                     [[(12, 2), (14, 2), (13, 4)]]))],
                     dtype=object)
    with tempfile.TemporaryDirectory() as tmp:
        pyogrio.raw.write(f"{tmp}/p.fgb", geoms, [np.array(["a", "b"], dtype=object)],
                          ["name"], driver="FlatGeobuf", geometry_type="Polygon",
                          crs="EPSG:3857")
        with open(f"{tmp}/p.fgb", "rb") as fh:
            return fh.read()


try:
    SEEDS["gis-fgb"] = _flatgeobuf()
except ImportError:  # pragma: no cover - without the [gis] extra
    pass
SEEDS["dxf-chains"] = _dxf_drawing(False)
SEEDS["dxf-binary"] = _dxf_drawing(True)


@st.composite
def mutated(draw, seed: bytes) -> bytes:
    data = bytearray(seed)
    for _ in range(draw(st.integers(1, 6))):
        if not data:
            break
        op = draw(st.sampled_from(["flip", "insert", "delete", "repeat", "cut", "token"]))
        k = draw(st.integers(0, len(data) - 1))
        if op == "flip":
            data[k] = draw(st.integers(0, 255))
        elif op == "insert":
            data[k:k] = draw(st.binary(min_size=1, max_size=8))
        elif op == "delete":
            del data[k:k + draw(st.integers(1, 16))]
        elif op == "repeat":
            run = data[k:k + draw(st.integers(1, 12))]
            data[k:k] = run * draw(st.integers(1, 50))
        elif op == "cut":
            del data[k:]
        else:  # a token that readers treat specially
            tok = draw(st.sampled_from([b"1e308", b"-0", b"nan", b"inf", b"[", b"]", b"(",
                                        b")", b"<g>", b"EMPTY", b"9007199254740993",
                                        b"\x00", b"\xff", b"A 1e300 1e300 0 1 1 5 5"]))
            data[k:k] = tok
    return bytes(data)


def _check_read(data: bytes, fmt: str | None):
    t0 = time.perf_counter()
    try:
        res = io.parse(data, fmt, name=f"fuzz.{fmt}", tolerance=0.05)
    except convexrope.ConvexRopeError:
        res = None
    assert time.perf_counter() - t0 < TIME_BOUND
    if res is None:
        return
    for rec in res:
        if rec.error is not None:
            assert isinstance(rec.error, convexrope.ConvexRopeError)
            continue
        if len(rec.vertices) > 2000:
            continue  # the certificate below is for small polygons
        for validate in (True, False):
            try:
                r = convexrope.ropes(rec.vertices, validate=validate)
            except convexrope.InvalidPolygonError:
                continue
            if validate:
                check_ropes(r)


@pytest.mark.parametrize("fmt", sorted(SEEDS))
def test_mutated_files_read_or_fail_clearly(fmt):
    @SETTINGS
    @given(data=mutated(SEEDS[fmt]), auto=st.booleans())
    def run(data, auto):
        _check_read(data, None if auto else fmt.split("-")[0])

    run()


@SETTINGS
@given(st.binary(max_size=400))
def test_random_bytes_read_or_fail_clearly(data):
    _check_read(data, None)


@pytest.mark.parametrize("fmt", ["xy", "geojson", "svg", "wkt"])
def test_command_line_never_shows_a_traceback(fmt, tmp_path_factory):
    runner = CliRunner()

    @settings(max_examples=max(5, EXAMPLES_N // 4), deadline=None,
              derandomize=EXAMPLES_N <= 40,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                     HealthCheck.function_scoped_fixture])
    @given(data=mutated(SEEDS[fmt]), cmd=st.sampled_from(["ropes", "grasps"]),
           as_json=st.booleans())
    def run(data, cmd, as_json):
        path = tmp_path_factory.mktemp("fuzz") / f"part.{fmt}"
        path.write_bytes(data)
        args = [cmd, str(path), "--tolerance", "0.05", *(["--json"] if as_json else [])]
        if cmd == "grasps":
            args += ["--top", "3"]
        res = runner.invoke(main, args)
        assert res.exit_code in (0, 1), (res.exit_code, res.output)
        assert "Traceback" not in res.output and "Traceback" not in (res.stderr or "")
        assert res.exception is None or isinstance(res.exception, SystemExit)

    run()
