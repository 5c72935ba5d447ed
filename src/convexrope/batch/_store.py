"""The output directory of a batch: one Parquet file per table and
partition, written atomically, and the manifest.

Layout::

    DIR/manifest.json              the batch document (options, versions, counts, timing)
    DIR/parts/part-000000.parquet  one file per partition and table
    DIR/grasps/part-000000.parquet
    DIR/ropes/part-000000.parquet  (with vertices=True)

Each directory is a Parquet dataset (``pyarrow.dataset.dataset(DIR / "parts")``,
``pandas.read_parquet``, ``dask.dataframe.read_parquet``).  A partition's
files are written under a hidden temporary name (readers skip names that
start with a dot) and renamed into place, ``parts`` last: a partition whose
``parts`` file exists is complete, whatever happened to the process that
wrote it, and a task run twice (a worker that died, then the retry) leaves
one file with the same rows.
"""

from __future__ import annotations

import os
import uuid

from ..errors import ConvexRopeError, require
from ..io import documents
from ._tables import TABLES

__all__ = ["ManifestMismatchError", "Store"]

MANIFEST = "manifest.json"


class ManifestMismatchError(ConvexRopeError):
    """The output directory holds a batch run with other inputs, options or
    convexrope version: resuming would mix results."""


def _file(pid: int) -> str:
    return f"part-{pid:06d}.parquet"


class Store:
    """The output directory ``root`` (see the module docstring)."""

    def __init__(self, root):
        self.root = os.fspath(root)

    def path(self, table: str, pid: int) -> str:
        return os.path.join(self.root, table, _file(pid))

    def done(self, pid: int) -> bool:
        """Whether partition ``pid`` is completely written."""
        return os.path.exists(self.path("parts", pid))

    def write(self, pid: int, tables: dict) -> None:
        """Write the tables of partition ``pid`` atomically, ``parts`` last."""
        pq = require("pyarrow.parquet", "batch", "writing batch tables", package="pyarrow")
        for name in sorted(tables, key=lambda t: t == "parts"):
            final = self.path(name, pid)
            os.makedirs(os.path.dirname(final), exist_ok=True)
            tmp = os.path.join(os.path.dirname(final),
                               f".{_file(pid)}.{uuid.uuid4().hex}.tmp")
            try:
                pq.write_table(tables[name], tmp)
                os.replace(tmp, final)
            finally:
                if os.path.exists(tmp):
                    os.remove(tmp)

    def clean(self) -> int:
        """Remove temporary files left by writers that died; their count."""
        k = 0
        for t in TABLES:
            d = os.path.join(self.root, t)
            if not os.path.isdir(d):
                continue
            for e in os.scandir(d):
                if e.name.startswith(".part-") and e.name.endswith(".tmp"):
                    os.remove(e.path)
                    k += 1
        return k

    def summary(self, pid: int) -> dict:
        """The counts of a written partition, from its files."""
        pq = require("pyarrow.parquet", "batch", "reading batch tables", package="pyarrow")
        status = pq.read_table(self.path("parts", pid), columns=["status"]).column(0)
        errors = sum(1 for s in status.to_pylist() if s != "ok")
        out = {"partition": pid, "parts": len(status), "errors": errors,
               "grasps": pq.ParquetFile(self.path("grasps", pid)).metadata.num_rows}
        rp = self.path("ropes", pid)
        if os.path.exists(rp):
            out["vertices"] = pq.ParquetFile(rp).metadata.num_rows
        return out

    # -- the manifest ------------------------------------------------------
    @property
    def manifest_path(self) -> str:
        return os.path.join(self.root, MANIFEST)

    def read_manifest(self) -> dict | None:
        """The manifest document, or None when there is none."""
        try:
            with open(self.manifest_path, "rb") as fh:
                return documents.loads(fh.read())
        except FileNotFoundError:
            return None

    def write_manifest(self, doc: dict) -> None:
        os.makedirs(self.root, exist_ok=True)
        tmp = os.path.join(self.root, f".{MANIFEST}.{uuid.uuid4().hex}.tmp")
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(documents.dumps(doc, indent=2) + "\n")
        os.replace(tmp, self.manifest_path)

    def check_resume(self, identity: dict) -> bool:
        """Whether the directory holds a run to resume (True), nothing (False),
        or a run of other ``identity`` (inputs, options, version):
        :class:`ManifestMismatchError`."""
        old = self.read_manifest()
        if old is None:
            if any(os.path.isdir(os.path.join(self.root, t)) and os.listdir(
                    os.path.join(self.root, t)) for t in TABLES):
                raise ManifestMismatchError(
                    f"{self.root} holds batch tables but no {MANIFEST}: not resuming into it "
                    "(choose another --out, or --overwrite)")
            return False
        if old.get("kind") != "batch":
            raise ManifestMismatchError(f"{self.manifest_path} is not a batch manifest")
        theirs = old.get("identity", {})
        diff = sorted(k for k in set(theirs) | set(identity) if theirs.get(k) != identity.get(k))
        if diff:
            raise ManifestMismatchError(
                f"{self.root} holds a batch run with other {', '.join(diff)}; resuming would "
                "mix results (choose another --out, or --overwrite to start again)")
        return True

    def remove(self) -> None:
        """Delete the tables and manifest of a previous run (``overwrite``)."""
        for t in TABLES:
            d = os.path.join(self.root, t)
            if os.path.isdir(d):
                for e in os.scandir(d):
                    if e.name.endswith((".parquet", ".tmp")):
                        os.remove(e.path)
                if not os.listdir(d):
                    os.rmdir(d)
        if os.path.exists(self.manifest_path):
            os.remove(self.manifest_path)
