"""Batches on a real Dask LocalCluster of 2 worker processes over 2,000
generated parts and corrupt inputs: results equal the single-process API,
every corrupt input is one error row, a worker killed mid-run loses and
duplicates nothing, and a stopped run resumed ends with the tables of an
uninterrupted one."""

from __future__ import annotations

import json
import os
import signal
import time

import numpy as np
import pandas as pd
import pytest
from batch_corpus import CHUNK, N_IMAGES, N_MESHES, TOP, Corpus, make_corpus

from convexrope import grasps, ropes
from convexrope import io as cio

batch = pytest.importorskip("convexrope.batch")
pytest.importorskip("distributed")

pytestmark = pytest.mark.xdist_group("batch-cluster")


# The corpus, and a real LocalCluster of 2 worker processes started once for
# these tests (one xdist group), the kernels compiled here first so that the
# workers load them from numba's cache.
@pytest.fixture(scope="session")
def corpus(tmp_path_factory) -> Corpus:
    return make_corpus(tmp_path_factory)


@pytest.fixture(scope="session")
def cluster():
    distributed = pytest.importorskip("distributed")
    from convexrope.batch import warm_up

    warm_up()  # compile into numba's cache once; the workers load it
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None, silence_logs=40) as lc, \
            distributed.Client(lc) as client:
        yield client


def frame(out, table: str = "parts"):
    """A table of a batch output in part order, without the timings."""
    df = batch.read_table(out, table).to_pandas()
    return df.drop(columns=[c for c in ("seconds",) if c in df.columns])


def same_tables(a, b) -> None:
    for t in ("parts", "grasps"):
        fa, fb = frame(a, t), frame(b, t)
        assert len(fa) == len(fb), t
        # partition ids, item numbers and every value, NaN equal to NaN
        assert fa.reset_index(drop=True).equals(fb.reset_index(drop=True)), t


@pytest.fixture(scope="module")
def reference(corpus, cluster, tmp_path_factory):
    out = tmp_path_factory.mktemp("reference") / "out"
    rep = batch.run(corpus.inputs, out, client=cluster, top=TOP, chunk_size=CHUNK)
    assert rep.status == "complete" and rep.engine == "client" and rep.workers == 2
    return out, rep


def _api(row, opts_top=TOP):
    """The single-process API's analysis of the part of one ``parts`` row:
    (Ropes, planar Grasps, lifted grasps or None)."""
    src, idx, kind = row.source, int(row["index"]), row.kind
    if kind == "mesh":
        from convexrope.parts.mesh import analyse_mesh

        s = analyse_mesh(src, top=opts_top).sections[idx]
        return s.ropes, s.grasps, s.grasps3d
    if kind == "image":
        from convexrope.parts.image import analyse_image

        c = analyse_image(src, top=opts_top).contours[idx]
        return c.ropes, c.grasps, None
    if row.format == "wkb":
        import pyarrow.parquet as pq

        r = json.loads(row.properties)["row"]
        wkb = pq.read_table(src, columns=["geometry"]).column(0)[r].as_py()
        rec = cio.parse(wkb, "wkb", name="t")[idx]
    else:
        rec = cio.read(src)[idx]
    rp = ropes(rec.vertices)
    return rp, grasps(rp, top=opts_top, tol=rec.tol), None


def test_every_result_equals_the_single_process_api(corpus, reference):
    out, rep = reference
    parts = frame(out)
    gr = frame(out, "grasps")
    ok = parts[parts.status == "ok"]
    n_mesh, n_image = (ok.kind == "mesh").sum(), (ok.kind == "image").sum()
    assert n_mesh >= N_MESHES and n_image == N_IMAGES  # every section, every contour
    assert len(set(ok[ok.kind == "mesh"].source)) == N_MESHES
    assert rep.parts == len(parts) == corpus.parts + n_mesh + n_image + len(corpus.corrupt)
    assert rep.errors == len(corpus.corrupt)
    assert set(parts.kind) == {"polygon", "mesh", "image"}
    assert {"xy", "wkt", "geojson", "svg", "dxf", "wkb", "mesh", "image"} <= set(parts.format)
    by_part = {k: g for k, g in gr.groupby(["item", "index"])}
    for _, row in ok.iterrows():
        r, g, g3 = _api(row)
        assert (row.n, row.hull, row.visible) == (r.n, len(r.hull), int(r.visible.sum()))
        assert row.grasps_kept == len(g)
        # with top the planner prunes and does not count (unless tol > 0)
        assert (None if pd.isna(row.grasps) else row.grasps) == g.total
        rows = by_part.get((row["item"], row["index"]))
        assert (0 if rows is None else len(rows)) == len(g)
        if not len(g):
            continue
        assert row.best_score == g[0].score
        for (_, x), want in zip(rows.iterrows(), g, strict=True):
            assert x.kind == want.kind and x.score == want.score and x.width == want.width
            assert (x.center_x, x.center_y) == want.center
            assert (x.approach_x, x.approach_y) == want.approach
            assert tuple(x.a_vertices) == want.contacts[0].vertices
            assert tuple(x.b_vertices) == want.contacts[1].vertices
            assert x.a_surface == want.contacts[0].surface
        if g3 is not None:
            for (_, x), want in zip(rows.iterrows(), g3, strict=True):
                assert np.array_equal(np.asarray(x.pose).reshape(4, 4), want.pose)


def test_every_corrupt_input_is_one_error_row_naming_it(corpus, reference):
    out, _ = reference
    parts = frame(out)
    bad = parts[parts.status == "error"]
    assert len(bad) == len(corpus.corrupt)
    for label in corpus.corrupt:
        hits = bad[bad.error_message.str.contains(label, regex=False)]
        assert len(hits) == 1, (label, bad.error_message.tolist())
    assert set(bad.error_type) >= {"ParseError", "InvalidPolygonError"}
    # nothing else of the corrupt files' neighbours was lost
    assert parts.groupby(["item", "index"], dropna=False).size().max() == 1


def test_a_worker_killed_mid_run_loses_and_duplicates_nothing(corpus, cluster, reference,
                                                              tmp_path):
    ref, _ = reference
    before = cluster.run(os.getpid)
    killed = []

    def kill_one(done, total):
        if done and not killed:  # the first partition is written: the others are running
            busy = [a for a, keys in cluster.processing().items() if keys]
            addr = sorted(busy or before)[0]
            killed.append((addr, len(cluster.processing().get(addr, ()))))
            os.kill(before[addr], signal.SIGKILL)

    rep = batch.run(corpus.inputs, tmp_path / "out", client=cluster, top=TOP,
                    chunk_size=CHUNK, progress=kill_one)
    assert killed and killed[0][1] > 0, killed  # it died holding tasks
    assert rep.status == "complete"
    same_tables(ref, tmp_path / "out")
    # the nanny restarted the worker: a new process
    deadline = time.monotonic() + 60
    while len(cluster.run(os.getpid)) < 2 and time.monotonic() < deadline:
        time.sleep(0.5)
    after = cluster.run(os.getpid)
    assert set(after.values()) != set(before.values())
    assert not [p for p in (tmp_path / "out").rglob(".*.tmp")]


def test_a_stopped_run_resumed_equals_an_uninterrupted_one(corpus, cluster, reference,
                                                           tmp_path):
    ref, rep0 = reference
    out = tmp_path / "out"
    first = batch.run(corpus.inputs, out, client=cluster, top=TOP, chunk_size=CHUNK,
                      max_partitions=7)
    assert first.status == "partial" and first.written == 7
    assert batch.read_table(out).num_rows < rep0.parts
    second = batch.run(corpus.inputs, out, client=cluster, top=TOP, chunk_size=CHUNK)
    assert second.status == "complete"
    assert second.skipped == 7 and second.written == rep0.partitions - 7
    assert (second.parts, second.errors, second.grasps) == (rep0.parts, rep0.errors,
                                                            rep0.grasps)
    same_tables(ref, out)
    # and a third run has nothing left to do
    third = batch.run(corpus.inputs, out, client=cluster, top=TOP, chunk_size=CHUNK)
    assert third.written == 0 and third.skipped == rep0.partitions
