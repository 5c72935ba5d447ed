"""Batches of parts at scale: files or tables in, Parquet tables out, on
Dask distributed (needs the ``batch`` extra: dask[distributed], pyarrow).

:func:`run` (and ``convexrope batch INPUT... --out DIR``) analyses every
part of its inputs with the single-process API (:func:`convexrope.io.read`,
:func:`convexrope.ropes`, :func:`convexrope.grasps`,
:func:`convexrope.parts.mesh.analyse_mesh`,
:func:`convexrope.parts.image.analyse_image`), so each result is exactly the
one of those calls, and writes

* ``DIR/parts``: one row per part, or per input that failed as a whole, with
  its status and error (:data:`PARTS_FIELDS`);
* ``DIR/grasps``: one row per grasp (:data:`GRASPS_FIELDS`);
* ``DIR/ropes`` with ``vertices=True``: one row per vertex (:data:`ROPES_FIELDS`);
* ``DIR/manifest.json``: a ``batch`` document with the inputs, options,
  versions, counts and timing.

Inputs are streamed: items (files, table rows) are numbered in input order
and cut into partitions of ``chunk_size`` items (:mod:`._inputs`); the
client holds the descriptions of the partitions in flight only, the workers
read the data.  Every partition's files are written atomically
(:mod:`._store`), so a rerun after an interruption skips what is written and
ends with the tables of an uninterrupted run, and a task retried after its
worker died writes the same rows once.

Small jobs run in this process; larger ones on a local cluster of one
single-threaded worker process per core; ``scheduler="tcp://..."`` (or
``client=``) on an existing cluster.  Each worker warms the numba kernels
once when it starts (see ``docs/batch.md`` for ``NUMBA_CACHE_DIR``).

:func:`analyse_frame` is the same analysis as one summary row per row of a
data frame's geometry column, for ``map_partitions`` in an existing
``dask.dataframe`` / ``dask-geopandas`` pipeline.

This package imports nothing of Dask until a run uses a cluster, and
nothing of :mod:`convexrope.plotting`.
"""

from __future__ import annotations

from ._frames import FRAME_COLUMNS, analyse_frame, frame_meta
from ._inputs import (
    IMAGE_EXTENSIONS,
    MESH_EXTENSIONS,
    TABLE_EXTENSIONS,
    BatchInputError,
    kind_of,
)
from ._run import LOCAL_THRESHOLD, BatchReport, PartitionSummary, run
from ._store import ManifestMismatchError
from ._tables import GRASPS_FIELDS, PARTS_FIELDS, ROPES_FIELDS, TABLES, schema
from ._work import BatchOptions, PartOutcome, analyse_segments, warm_up

__all__ = [
    "FRAME_COLUMNS", "GRASPS_FIELDS", "IMAGE_EXTENSIONS", "LOCAL_THRESHOLD", "MESH_EXTENSIONS",
    "PARTS_FIELDS", "ROPES_FIELDS", "TABLES", "TABLE_EXTENSIONS", "BatchInputError",
    "BatchOptions", "BatchReport", "ManifestMismatchError", "PartOutcome", "PartitionSummary",
    "analyse_frame", "analyse_segments", "frame_meta", "kind_of", "read_table", "run",
    "schema", "warm_up",
]


def read_table(out, table: str = "parts"):
    """A table of a batch output directory as one ``pyarrow.Table``, rows in
    part order (``item``, ``index``, then ``rank`` or ``vertex``)."""
    import os

    from ..errors import require

    ds = require("pyarrow.dataset", "batch", "reading batch tables", package="pyarrow")
    if table not in TABLES:
        raise ValueError(f"table must be one of {', '.join(TABLES)}, got {table!r}")
    tab = ds.dataset(os.path.join(os.fspath(out), table), format="parquet",
                     schema=schema(table)).to_table()
    order = [("item", "ascending"), ("index", "ascending")]
    if table == "grasps":
        order.append(("rank", "ascending"))
    elif table == "ropes":
        order.append(("vertex", "ascending"))
    return tab.sort_by(order)
