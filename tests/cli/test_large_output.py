"""Large results print as streams: JSON, tables and CSV are written chunk by
chunk (bounded memory), to the same bytes as the documents and tables built
whole; long work on one polygon says so on standard error."""

from __future__ import annotations

import csv
import io
import json
import tracemalloc

import numpy as np
import pytest
from click.testing import CliRunner

import convexrope
from convexrope import io as cio
from convexrope.cli import _output, main
from convexrope.cli import ropes as ropes_cli
from convexrope.examples import DEMO_PARTS, EXAMPLES
from convexrope.io import documents

BIG = 200_000


def star(n: int, seed: int = 0, scale: float = 1.0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    t = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.5, 1, n)
    return scale * np.c_[r * np.cos(t), r * np.sin(t)]


@pytest.fixture(scope="module")
def big():
    return convexrope.ropes(star(BIG))


def whole_document(r, lazy: bool) -> dict:
    res = documents.result_base(name="p", vertices=r.vertices, lazy=lazy)
    res["ropes"] = documents.ropes_record(r, lazy=lazy)
    return documents.document("ropes", [res])


def old_json(doc, indent=None) -> str:
    """The text as it was made before streaming: all of it at once."""
    return json.dumps(documents.jsonable(doc), indent=indent, allow_nan=False)


def old_text(r) -> str:
    return "\n".join(ropes_cli.ropes_summary(r)) + "\n\n" + ropes_cli.ropes_vertex_table(r).text() \
        + "\n"


def old_csv(k, r) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(ropes_cli.vertex_csv_rows(k, r))
    return buf.getvalue()


def peak_while(fn) -> tuple[int, object]:
    tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        base = tracemalloc.get_traced_memory()[0]
        out = fn()
        return tracemalloc.get_traced_memory()[1] - base, out
    finally:
        tracemalloc.stop()


def polygons():
    out = [*EXAMPLES.values(), *DEMO_PARTS.values()]
    out += [star(3000, 1), star(2000, 2, 1e-5), star(2000, 3, 1e5), star(1500, 4, 1234.5)]
    return out


def traced_peaks(write, monkeypatch, chunk: int = 512) -> list:
    """Peak traced memory and characters written by ``write(ropes, sink)``
    for polygons of 4 and 16 chunks of vertices."""
    monkeypatch.setattr(documents, "CHUNK_ROWS", chunk)
    monkeypatch.setattr(ropes_cli, "CHUNK_ROWS", chunk)
    out = []
    for n in (4 * chunk, 16 * chunk):
        r = convexrope.ropes(star(n, 5))
        # the result derives these on first access: computed once, before measuring
        for name in ("arc_angles", "arc_start", "arc_end", "raw_ccw_source",
                     "raw_cw_source", "ccw_shadow", "cw_shadow"):
            getattr(r, name)
        size = [0]

        def sink(text, size=size):
            size[0] += len(text)

        peak, _ = peak_while(lambda r=r, sink=sink: write(r, sink))
        out.append((peak, size[0]))
    monkeypatch.undo()
    return out


def assert_bounded(peaks) -> None:
    (small, small_size), (large, large_size) = peaks
    assert large_size > 3.5 * small_size  # four times the output ...
    assert large < 1.25 * small + 100_000, peaks  # ... in about the same memory
    assert large < 2e6, peaks  # a few chunks of 512 rows


def test_large_json_is_streamed_with_bounded_memory(big, monkeypatch):
    def write(r, sink):
        documents.write_json(whole_document(r, lazy=True), sink, chars=1 << 15)

    assert_bounded(traced_peaks(write, monkeypatch))

    # n = 200,000: the streamed text reads back as the document built whole
    text = io.StringIO()
    documents.write_json(whole_document(big, lazy=True), text.write)
    assert json.loads(text.getvalue()) == documents.jsonable(whole_document(big, lazy=False))


def test_large_table_and_csv_are_streamed_with_bounded_memory(monkeypatch):
    for make in (ropes_cli._text_pieces, lambda r: ropes_cli.vertex_csv_text(0, r)):
        def write(r, sink, make=make):
            for piece in make(r):
                sink(piece)

        assert_bounded(traced_peaks(write, monkeypatch))


@pytest.mark.parametrize("indent", [None, 0, 2])
def test_large_json_is_byte_identical_to_the_document_built_whole(indent, monkeypatch):
    r = convexrope.ropes(star(5000, 7))
    expected = old_json(whole_document(r, lazy=False), indent)
    assert documents.dumps(whole_document(r, lazy=True), indent) == expected
    monkeypatch.setattr(documents, "CHUNK_ROWS", 7)  # chunk boundaries everywhere
    pieces = []
    documents.write_json(whole_document(r, lazy=True), pieces.append, indent, chars=1000)
    assert "".join(pieces) == expected
    assert max(map(len, pieces)) < 1000 + 7 * 200


@pytest.mark.parametrize("indent", [None, 0, 1, 3])
def test_streamed_json_encodes_absent_and_infinite_values_as_before(indent, monkeypatch):
    monkeypatch.setattr(documents, "CHUNK_ROWS", 2)
    odd = np.array([[1, np.inf], [np.nan, 2], [-np.inf, 1e-7], [1e16, -0.0], [np.nan, np.nan]])
    doc = {"pairs": documents.Column(odd, "pairs"), "points": documents.Column(odd, "points"),
           "numbers": documents.Column(odd.ravel(), "number"),
           "more": [documents.Column(np.array([], dtype=int), "int"),
                    documents.Column(np.array([True, False, True]), "bool"), {}, [], None,
                    {"x": documents.Column(np.array([3, -1, 0]), "int"), "s": "é\n"}]}
    assert documents.dumps(doc, indent) == old_json(doc, indent)
    assert documents.jsonable(doc) == json.loads(documents.dumps(doc))


def test_streamed_table_and_csv_match_the_old_formatting(monkeypatch):
    for chunk in (ropes_cli.CHUNK_ROWS, 5):
        monkeypatch.setattr(ropes_cli, "CHUNK_ROWS", chunk)
        for P in polygons():
            r = convexrope.ropes(P)
            assert "".join(ropes_cli._text_pieces(r)) == old_text(r)
            assert "".join(ropes_cli.vertex_csv_text(2, r)) == old_csv(2, r)


def invoke(*args):
    return CliRunner().invoke(main, [*args], catch_exceptions=False)


@pytest.fixture(scope="module")
def mid_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("large") / "star.xy"
    cio.write(star(5000, 11), str(path))
    return path


def test_large_outputs_of_the_command_line_are_unchanged(mid_file):
    res = cio.read(str(mid_file))
    rec = list(res)[0]
    r = convexrope.ropes(rec.vertices)
    for indent in (None, 2):
        d = documents.result_base(rec, fmt=res.format, vertices=r.vertices)
        d["tol"] = rec.tol
        d["ropes"] = documents.ropes_record(r)
        expected = old_json(documents.document("ropes", [d]), indent) + "\n"
        args = ["-q", "ropes", str(mid_file), "--json"] + ([] if indent is None else
                                                            ["--indent", str(indent)])
        out = invoke(*args)
        assert out.exit_code == 0
        assert out.stdout == expected
    out = invoke("-q", "ropes", str(mid_file), "--csv")
    assert out.stdout == ",".join(ropes_cli.VERTEX_CSV) + "\n" + old_csv(0, r)
    out = invoke("-q", "ropes", str(mid_file))
    assert out.stdout == f"== {rec.name} ==\n" + old_text(r)


def test_long_single_polygon_work_is_noted_on_stderr(mid_file, monkeypatch):
    from convexrope.cli import _common

    monkeypatch.setattr(_common, "PROGRESS_MIN_VERTICES", 1000)
    monkeypatch.setattr(_output, "BIG_OUTPUT_VERTICES", 1000)
    out = invoke("ropes", str(mid_file), "--json")
    assert "5,000 vertices" in out.stderr
    assert "analysing" in out.stderr and "writing the JSON document" in out.stderr
    json.loads(out.stdout)
    assert "writing the table of 5,000 vertices" in invoke("ropes", str(mid_file)).stderr
    assert "writing the CSV" in invoke("ropes", str(mid_file), "--csv").stderr
    quiet = invoke("-q", "ropes", str(mid_file), "--json")
    assert quiet.stderr == "" and quiet.stdout == out.stdout


@pytest.mark.parametrize("encoder", ["orjson", "json"])
def test_streamed_numbers_are_written_as_json_dumps_writes_them(encoder, monkeypatch):
    if encoder == "json":
        monkeypatch.setattr(documents, "_orjson", None)
    elif documents._orjson is None:
        pytest.skip("orjson is not installed")
    rng = np.random.default_rng(0)
    bits = rng.integers(0, 2**63, 60_000, dtype=np.uint64)
    bits |= rng.integers(0, 2, 60_000, dtype=np.uint64) << np.uint64(63)
    a = np.concatenate([bits.view(np.float64), 10.0 ** rng.uniform(-30, 30, 20_000),
                        10.0 ** np.arange(-330, 309), -(10.0 ** np.arange(-20, 22)),
                        rng.uniform(-1, 1, 20_000) * 1e-4, rng.uniform(-1, 1, 20_000) * 1e16,
                        np.round(rng.uniform(-1e6, 1e6, 20_000), 3),
                        [0.0, -0.0, 5e-324, 1.7976931348623157e308, np.nan, np.inf, -np.inf]])
    rng.shuffle(a)
    for b in (a, a[~(np.abs(a) >= 1e16)]):
        b = b[: len(b) // 2 * 2]
        doc = {kind: documents.Column(b if kind == "number" else b.reshape(-1, 2), kind)
               for kind in ("number", "pairs", "points")}
        doc["int"] = documents.Column(rng.integers(-2**62, 2**62, 5000), "int")
        doc["bool"] = documents.Column(rng.integers(0, 2, 5000).astype(bool), "bool")
        assert documents.dumps(doc) == old_json(doc)
