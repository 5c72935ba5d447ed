"""Batches in this process (small jobs need no cluster): the tables against
the single-process API, the per-vertex table, partition numbering, the
manifest's refusal to mix runs, tables from GeoPackage, the data-frame
function under ``dask.dataframe.map_partitions``, and the command line."""

from __future__ import annotations

import json

import numpy as np
import pytest
from batch_corpus import star
from click.testing import CliRunner
from hypothesis import given, settings
from hypothesis import strategies as st

from convexrope import grasps, ropes
from convexrope import io as cio
from convexrope.cli import main
from convexrope.io import documents

batch = pytest.importorskip("convexrope.batch")
pa = pytest.importorskip("pyarrow")
from convexrope.batch._inputs import Source, partitions  # noqa: E402


@pytest.fixture
def few(tmp_path):
    """Six small parts in three formats, one corrupt file and a README."""
    rng = np.random.default_rng(7)
    d = tmp_path / "in"
    d.mkdir()
    polys = [star(rng, int(rng.integers(5, 25))) for _ in range(6)]
    for k, v in enumerate(polys):
        fmt = ("xy", "wkt", "geojson")[k % 3]
        (d / f"p{k}.{fmt}").write_bytes(cio.dumps([v], fmt))
    (d / "zz_bad.wkt").write_text("POLYGON ((")
    (d / "README.md").write_text("not a part: a directory's other files are skipped")
    return d, polys


def test_small_job_runs_here_and_every_table_equals_the_api(few, tmp_path):
    d, polys = few
    rep = batch.run([d], tmp_path / "out", top=3, vertices=True, chunk_size=4)
    assert (rep.engine, rep.status, rep.partitions, rep.items) == ("in-process", "complete",
                                                                  2, 7)
    documents.validate(rep.to_dict())
    assert json.loads((tmp_path / "out" / "manifest.json").read_text()) == rep.to_dict()
    parts = batch.read_table(tmp_path / "out").to_pylist()
    rv = batch.read_table(tmp_path / "out", "ropes").to_pylist()
    gr = batch.read_table(tmp_path / "out", "grasps").to_pylist()
    assert [p["status"] for p in parts] == ["ok"] * 6 + ["error"]
    assert "zz_bad.wkt" in parts[-1]["error_message"] and parts[-1]["index"] is None
    for k, p in enumerate(parts[:6]):
        r = ropes(cio.read(p["source"])[0].vertices)
        g = grasps(r, top=3)
        assert np.array_equal(r.vertices, polys[k])
        assert (p["n"], p["visible"], p["grasps"]) == (r.n, r.visible.sum(), g.total)
        mine = [x for x in rv if x["item"] == p["item"]]
        assert [x["visible"] for x in mine] == r.visible.tolist()
        assert [x["ccw_source"] for x in mine] == r.ccw_source.tolist()
        cl = np.array([x["cw_clearance"] for x in mine])
        assert np.array_equal(cl, r.cw_shadow.clearance, equal_nan=True)
        arcs = np.array([[x["arc_start"], x["arc_end"]] for x in mine])
        assert np.array_equal(arcs, r.arc_angles, equal_nan=True)
        gg = [x for x in gr if x["item"] == p["item"]]
        assert [x["rank"] for x in gg] == list(range(1, len(g) + 1))
        assert [(x["width"], x["score"], x["kind"]) for x in gg] == [
            (h.width, h.score, h.kind) for h in g]


def test_a_rerun_with_other_options_is_refused_and_overwrite_starts_again(few, tmp_path):
    d, _ = few
    out = tmp_path / "out"
    batch.run([d], out, top=3, chunk_size=4, max_partitions=1)
    with pytest.raises(batch.ManifestMismatchError, match="options"):
        batch.run([d], out, top=4, chunk_size=4)
    with pytest.raises(batch.ManifestMismatchError, match="inputs"):
        batch.run([d / "p0.xy"], out, top=3, chunk_size=4)
    rep = batch.run([d], out, top=4, chunk_size=4, overwrite=True)
    assert rep.written == 2 and rep.skipped == 0 and rep.status == "complete"


def test_bad_options_and_inputs_are_clear_errors(tmp_path):
    with pytest.raises(ValueError, match="kinds"):
        batch.BatchOptions(kinds=("pinch",))
    with pytest.raises(ValueError, match="chunk_size"):
        batch.BatchOptions(chunk_size=0)
    with pytest.raises(batch.BatchInputError, match="matches no file"):
        batch.run([str(tmp_path / "*.nothing")], tmp_path / "out")


@settings(max_examples=60, deadline=None)
@given(st.lists(st.one_of(st.none(), st.integers(0, 40)), min_size=0, max_size=12),
       st.integers(1, 17))
def test_partitions_cover_every_item_once_in_order(sizes, chunk):
    """Files (None) and tables of k rows: every item in exactly one partition,
    numbered in input order, every partition full but the last."""
    sources = [Source(f"s{k}", "polygons" if n is None else "table", n)
               for k, n in enumerate(sizes)]
    total = sum(1 if n is None else n for n in sizes)
    got = list(partitions(sources, chunk))
    assert [pid for pid, _ in got] == list(range(len(got)))
    items, rows = [], []
    for _, segs in got:
        count = sum(s.count for s in segs)
        assert count == chunk or (segs is got[-1][1] and 0 < count <= chunk)
        for s in segs:
            items.extend(range(s.first, s.first + s.count))
            rows.extend((s.source.path, s.start + j) for j in range(s.count))
    assert items == list(range(total))
    want = [(f"s{k}", j) for k, n in enumerate(sizes) for j in range(1 if n is None else n)]
    assert rows == want


def _geoms(n=40):
    shapely = pytest.importorskip("shapely")
    rng = np.random.default_rng(3)
    polys = [star(rng, int(rng.integers(5, 30)), cx=20.0 * k) for k in range(n)]
    multi = shapely.MultiPolygon([shapely.Polygon(polys[0]), shapely.Polygon(polys[1])])
    return [shapely.Polygon(v).wkb for v in polys] + [multi.wkb, None]


def test_geoparquet_and_geopackage_tables_give_the_same_rows(tmp_path):
    pq = pytest.importorskip("pyarrow.parquet")
    raw = pytest.importorskip("pyogrio.raw")
    geoms = _geoms()
    good = [g for g in geoms if g is not None]
    meta = {b"geo": json.dumps({"version": "1.0.0", "primary_column": "shape", "columns": {
        "shape": {"encoding": "WKB", "geometry_types": ["Polygon", "MultiPolygon"]}}}).encode()}
    tab = pa.table({"shape": pa.array(geoms, pa.binary()),
                    "name": [f"b{k}" for k in range(len(geoms))]}).replace_schema_metadata(meta)
    pq.write_table(tab, tmp_path / "t.parquet", row_group_size=7)
    raw.write(str(tmp_path / "t.gpkg"), np.array(good, dtype=object),
                      [np.array([f"b{k}" for k in range(len(good))], dtype=object)], ["name"],
                      geometry_type="Unknown", driver="GPKG", promote_to_multi=False,
                      crs="EPSG:3857")
    a = batch.run([tmp_path / "t.parquet"], tmp_path / "a", top=2, id_column="name",
                  chunk_size=8)
    b = batch.run([tmp_path / "t.gpkg"], tmp_path / "b", top=2, id_column="name",
                  chunk_size=8)
    pa_rows = batch.read_table(tmp_path / "a").to_pylist()
    gp_rows = batch.read_table(tmp_path / "b").to_pylist()
    assert a.items == len(geoms) and b.items == len(good)
    assert [r["status"] for r in pa_rows].count("error") == 1  # the null geometry
    assert "\"name\": \"b41\"" in pa_rows[-1]["properties"]
    ok = [r for r in pa_rows if r["status"] == "ok"]
    assert len(ok) == len(good) + 1  # the MultiPolygon row holds two parts
    keys = ("n", "hull", "visible", "grasps", "best_score")
    assert [[r[k] for k in keys] for r in ok] == [[r[k] for k in keys] for r in gp_rows]
    r = ropes(cio.parse(good[5], "wkb")[0].vertices)
    assert (ok[5]["n"], ok[5]["visible"]) == (r.n, r.visible.sum())


def test_analyse_frame_under_dask_dataframe_map_partitions():
    pd = pytest.importorskip("pandas")
    dd = pytest.importorskip("dask.dataframe")
    import dask

    geoms = _geoms(30) + [b"junk"]
    df = pd.DataFrame({"geometry": geoms, "k": range(len(geoms))})
    here = batch.analyse_frame(df, top=2)
    # WKB bytes must stay bytes: dask would otherwise make object columns strings
    with dask.config.set({"dataframe.convert-string": False, "scheduler": "synchronous"}):
        ddf = dd.from_pandas(df, npartitions=4)
        there = ddf.map_partitions(batch.analyse_frame, top=2,
                                   meta=batch.frame_meta()).compute()
    pd.testing.assert_frame_equal(here, there)
    assert here.status.tolist() == ["ok"] * 31 + ["error", "error"]
    assert here.polygons.iloc[30] == 2
    for k in range(30):
        r = ropes(cio.parse(geoms[k], "wkb")[0].vertices)
        g = grasps(r, top=2)
        assert (here.n[k], here.visible[k]) == (r.n, r.visible.sum())
        assert g.total is None and pd.isna(here.grasps[k])  # top prunes: not counted
        assert here.best_score[k] == g[0].score and here.best_width[k] == g[0].width
    assert "row 32" in here.error_message.iloc[32]


def test_command_line_json_summary_progress_and_exit_codes(few, tmp_path):
    d, _ = few
    runner = CliRunner()
    out = str(tmp_path / "out")
    good = [str(p) for p in sorted(d.glob("p*"))]
    res = runner.invoke(main, ["batch", *good, "--out", out, "--top", "2", "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    documents.validate(doc)
    assert doc["kind"] == "batch" and doc["counts"]["parts"] == 6 and doc["status"] == "complete"
    assert doc["counts"]["grasps"] == batch.read_table(out, "grasps").num_rows
    assert "analysing" in res.stderr  # the progress bar
    # resumed: nothing left to do, same answer
    res = runner.invoke(main, ["batch", *good, "--out", out, "--top", "2", "--json", "-q"])
    assert res.exit_code == 0 and json.loads(res.stdout)["skipped"] == 1
    assert res.stderr == ""
    # other options into the same directory: a usage error, no traceback
    res = runner.invoke(main, ["batch", *good, "--out", out, "--top", "3"])
    assert res.exit_code == 2 and "other options" in res.stderr and "Traceback" not in res.stderr
    # a corrupt input: its error row is written, exit code 1, text summary
    res = runner.invoke(main, ["batch", str(d), "--out", str(tmp_path / "o2"), "--top", "2"])
    assert res.exit_code == 1
    assert "complete: 7 parts (1 error), " in res.stdout
    assert "1 of 7 parts failed" in res.stderr
    res = runner.invoke(main, ["batch", str(d), "--out", str(tmp_path / "o3"), "--top", "0"])
    assert res.exit_code == 2


def test_ropes_only_runs_plan_no_grasps(few, tmp_path):
    d, _ = few
    a = batch.run([d], tmp_path / "a", top=2)
    b = batch.run([d], tmp_path / "b", grasps=False, vertices=True)
    assert b.grasps == 0 and batch.read_table(tmp_path / "b", "grasps").num_rows == 0
    pa_, pb = (batch.read_table(tmp_path / x).to_pylist() for x in "ab")
    assert [(r["n"], r["visible"], r["hull"]) for r in pa_] == [
        (r["n"], r["visible"], r["hull"]) for r in pb]
    assert {r["grasps"] for r in pb} == {None} and b.vertices == sum(
        r["n"] or 0 for r in pb)
    assert a.grasps > 0
