"""One batch run: count the inputs, check the manifest, analyse the
partitions not yet written (in this process, on a local cluster, or on a
cluster by address), write the manifest.
"""

from __future__ import annotations

import os
import platform
import time
import uuid
from dataclasses import dataclass, field
from importlib import metadata
from typing import NamedTuple

from .._version import __version__
from ..io import documents
from ._inputs import expand, partitions
from ._store import Store
from ._tables import tables
from ._work import BatchOptions, analyse_segments

__all__ = ["BatchReport", "LOCAL_THRESHOLD", "PartitionSummary", "run"]

#: Up to this many items to analyse, a run with no scheduler given runs in
#: this process: starting a cluster (and warming its workers) costs seconds.
LOCAL_THRESHOLD = 500


class PartitionSummary(NamedTuple):
    """What a partition task reports back (its rows are in the files)."""

    partition: int
    items: int
    parts: int
    errors: int
    grasps: int
    vertices: int
    seconds: float


def _partition_task(root: str, pid: int, segments, opts: BatchOptions) -> PartitionSummary:
    """Analyse and write one partition (runs on a worker)."""
    t0 = time.perf_counter()
    outcomes = analyse_segments(opts, segments)
    tabs = tables(outcomes, pid, opts.vertices)
    Store(root).write(pid, tabs)
    errors = sum(1 for o in outcomes if o.error is not None)
    return PartitionSummary(pid, sum(s.count for s in segments), len(outcomes), errors,
                            tabs["grasps"].num_rows,
                            tabs["ropes"].num_rows if "ropes" in tabs else 0,
                            time.perf_counter() - t0)


def _versions() -> dict:
    out = {"convexrope": __version__, "python": platform.python_version()}
    for pkg in ("numpy", "numba", "pyarrow", "dask", "distributed", "pyogrio"):
        try:
            out[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            out[pkg] = None
    return out


@dataclass
class BatchReport:
    """The outcome of :func:`run` (also written as ``DIR/manifest.json``).

    Attributes
    ----------
    out : str
        The output directory.
    status : {'complete', 'partial', 'interrupted'}
        Whether every partition is written (``partial``: ``max_partitions``
        stopped the run; ``interrupted``: an exception or Ctrl-C did).
    items, partitions : int
        Items of the inputs and partitions they make.
    written, skipped : int
        Partitions written by this run, and found already written.
    parts, errors, grasps, vertices : int
        Rows of ``parts`` (of which ``errors`` have status ``error``),
        ``grasps`` and ``ropes`` over every written partition.
    seconds : float
        Wall time of this run.
    engine : str
        ``'in-process'``, ``'local-cluster'``, ``'scheduler'`` or ``'client'``.
    workers : int
    """

    out: str
    identity: dict
    versions: dict
    status: str = "running"
    items: int = 0
    partitions: int = 0
    written: int = 0
    skipped: int = 0
    parts: int = 0
    errors: int = 0
    grasps: int = 0
    vertices: int = 0
    seconds: float = 0.0
    engine: str = "in-process"
    workers: int = 1
    summaries: list = field(default_factory=list, repr=False)

    def to_dict(self) -> dict:
        """The ``batch`` document (schema ``$defs/batch_document``)."""
        return documents.jsonable(documents.document(
            "batch", status=self.status, out=self.out, identity=self.identity,
            versions=self.versions, items=self.items, partitions=self.partitions,
            written=self.written, skipped=self.skipped,
            counts={"parts": self.parts, "ok": self.parts - self.errors,
                    "errors": self.errors, "grasps": self.grasps, "vertices": self.vertices},
            seconds=self.seconds, engine=self.engine, workers=self.workers,
            parts_per_second=(self.parts / self.seconds if self.seconds > 0 else None),
            tables={t: t for t in (("parts", "grasps", "ropes")
                                   if self.identity["options"]["vertices"]
                                   else ("parts", "grasps"))},
        ))

    def add(self, s: PartitionSummary | dict) -> None:
        g = s._asdict() if isinstance(s, PartitionSummary) else s
        self.parts += g["parts"]
        self.errors += g["errors"]
        self.grasps += g["grasps"]
        self.vertices += g.get("vertices", 0)


def _sizes(total: int, chunk: int) -> list[int]:
    n = -(-total // chunk)
    return [min(chunk, total - k * chunk) for k in range(n)]


def run(inputs, out, options: BatchOptions | None = None, *, scheduler: str | None = None,
        client=None, workers: int | None = None, local_threshold: int = LOCAL_THRESHOLD,
        max_partitions: int | None = None, overwrite: bool = False, progress=None,
        **kw) -> BatchReport:
    """Analyse every part of ``inputs`` into Parquet tables under ``out``.

    Parameters
    ----------
    inputs : sequence of str or path
        Files, directories (every file under them, sorted), globs, and
        tables (``.parquet``/``.geoparquet``/``.gpkg``: one item per row).
    out : str or path
        The output directory (see :mod:`convexrope.batch`); a rerun into it
        with the same inputs and options resumes.
    options : BatchOptions, optional
        Or its fields as keywords (``top=5``, ``gripper=...``).
    scheduler : str, optional
        A Dask scheduler address (``tcp://host:8786``): run there (its
        workers need convexrope, and ``out`` on a file system they share).
        ``"local"`` forces a local cluster, ``"none"`` this process.
        Default: this process for at most ``local_threshold`` items to
        analyse, else a local cluster of ``workers`` processes.
    client : distributed.Client, optional
        Run on this client's cluster.
    workers : int, optional
        Size of a local cluster (default: one process per core).
    max_partitions : int, optional
        Stop after writing this many partitions (a later run resumes).
    overwrite : bool
        Delete an earlier run in ``out`` first.
    progress : callable, optional
        Called as ``progress(items_done, items_total)`` as partitions finish.

    Returns
    -------
    BatchReport

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / "a.wkt").write_text("POLYGON ((0 0, 4 0, 4 4, 2 1, 0 4, 0 0))")
    >>> rep = run([d / "a.wkt"], d / "out", top=3)
    >>> rep.status, rep.parts, rep.errors, rep.grasps
    ('complete', 1, 0, 3)
    >>> import shutil; shutil.rmtree(d)
    """
    t0 = time.perf_counter()
    opts = options if options is not None else BatchOptions(**kw)
    if options is not None and kw:
        raise TypeError("give options or their keywords, not both")
    inputs = [os.fspath(p) for p in inputs]
    store = Store(out)
    if overwrite:
        store.remove()
    chunk = int(opts.chunk_size)
    total = sum(1 if s.rows is None else s.rows for s in expand(inputs))
    identity = {"inputs": inputs, "options": opts.record(), "items": total,
                "convexrope_version": __version__}
    store.check_resume(identity)
    store.clean()
    report = BatchReport(store.root, identity, _versions(), items=total)
    sizes = _sizes(total, chunk)
    report.partitions = len(sizes)
    done = [store.done(k) for k in range(len(sizes))]
    report.skipped = sum(done)
    pending_items = sum(n for n, d in zip(sizes, done, strict=True) if not d)
    store.write_manifest(report.to_dict())

    def pending():
        k = 0
        for pid, segs in partitions(expand(inputs), chunk):
            if done[pid]:
                continue
            if max_partitions is not None and k >= max_partitions:
                return
            k += 1
            yield pid, segs

    items_done = total - pending_items
    if progress is not None:
        progress(items_done, total)

    def finished(s: PartitionSummary) -> None:
        nonlocal items_done
        report.written += 1
        report.add(s)
        report.summaries.append(s)
        items_done += s.items
        if progress is not None:
            progress(items_done, total)

    mode = scheduler
    if isinstance(scheduler, str) and scheduler.lower() in ("none", "local"):
        mode = scheduler.lower()
    try:
        if client is not None:
            from . import _dask

            _dask.register(client)
            report.engine, report.workers = "client", _dask.nthreads(client)
            _on_client(client, store.root, pending(), opts, finished)
        elif mode == "none" or (mode is None and pending_items <= local_threshold):
            for pid, segs in pending():
                finished(_partition_task(store.root, pid, segs, opts))
        else:
            from . import _dask

            addr = None if mode in (None, "local") else scheduler
            with _dask.open_client(addr, workers) as cl:
                report.engine = "local-cluster" if addr is None else "scheduler"
                report.workers = _dask.nthreads(cl)
                _on_client(cl, store.root, pending(), opts, finished)
    except BaseException:
        report.status = "interrupted"
        _finish(report, store, done, t0)
        raise
    _finish(report, store, done, t0)
    return report


def _finish(report: BatchReport, store: Store, done: list, t0: float) -> None:
    for k, d in enumerate(done):
        if d:
            report.add(store.summary(k))
    complete = all(store.done(k) for k in range(report.partitions))
    if report.status == "running":
        report.status = "complete" if complete else "partial"
    store.clean()
    report.seconds = time.perf_counter() - t0
    store.write_manifest(report.to_dict())


def _on_client(client, root: str, work, opts: BatchOptions, finished) -> None:
    """Run the partitions of ``work`` on ``client``, a bounded number in
    flight (the client holds descriptions of those only)."""
    from distributed import as_completed

    from . import _dask

    limit = 2 * _dask.nthreads(client) + 2
    token = uuid.uuid4().hex[:12]
    ac = as_completed(loop=client.loop)
    futures = set()
    inflight = 0
    work = iter(work)

    def submit() -> bool:
        nonlocal inflight
        nxt = next(work, None)
        if nxt is None:
            return False
        pid, segs = nxt
        fut = client.submit(_partition_task, root, pid, segs, opts, pure=False,
                            key=f"convexrope-batch-{token}-{pid:06d}")
        futures.add(fut)
        ac.add(fut)
        inflight += 1
        return True

    while inflight < limit and submit():
        pass
    try:
        for fut in ac:
            inflight -= 1
            s = fut.result()
            futures.discard(fut)
            fut.release()
            finished(s)
            while inflight < limit and submit():
                pass
    except BaseException:
        client.cancel(list(futures))
        raise
