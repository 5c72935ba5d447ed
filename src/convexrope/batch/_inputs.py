"""What a batch reads: files, globs and directories of parts, and tables
with a geometry column, as one numbered stream of items cut into partitions.

An *item* is one input unit: a file (which may hold several polygons, or a
mesh or an image with several sections or contours) or one row of a table.
Items are numbered from 0 in input order: the arguments in the order given,
a directory's part files (:func:`known` extensions) sorted by path,
recursively, a glob's matches sorted (whatever their extension),
a table's rows in storage order.  Partition ``k`` holds items
``[k * chunk_size, (k + 1) * chunk_size)``: the numbering depends only on the
inputs and the chunk size, which is what lets a rerun skip the partitions
already written and a retried task write exactly the rows of the first try.

A partition is described by :class:`Segment` objects (a file, or a range of
rows of one table), never by the parts themselves: the client streams the
descriptions, the workers read the data.
"""

from __future__ import annotations

import glob
import os
from collections.abc import Iterator
from typing import NamedTuple

from ..errors import ConvexRopeError, require

__all__ = [
    "IMAGE_EXTENSIONS", "MESH_EXTENSIONS", "TABLE_EXTENSIONS", "Segment", "Source",
    "expand", "kind_of", "known", "partitions", "table_geometries", "table_rows",
]

#: Files analysed as meshes (:func:`convexrope.parts.mesh.analyse_mesh`).
MESH_EXTENSIONS = frozenset({".stl", ".obj", ".ply", ".off", ".glb", ".gltf", ".3mf", ".dae"})
#: Files analysed as images (:func:`convexrope.parts.image.analyse_image`).
IMAGE_EXTENSIONS = frozenset({".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp", ".gif",
                              ".webp"})
#: Tables: one item per row, the polygon in a WKB geometry column.
TABLE_EXTENSIONS = frozenset({".parquet", ".geoparquet", ".gpkg"})


class BatchInputError(ConvexRopeError):
    """An INPUT that names nothing (no such file, an empty glob), or a table
    without a usable geometry column: a usage fault of the whole run."""


class Source(NamedTuple):
    """One input: a file (``rows`` is None) or a table of ``rows`` rows."""

    path: str
    kind: str  # 'polygons', 'mesh', 'image' or 'table'
    rows: int | None = None


class Segment(NamedTuple):
    """A piece of a partition: items ``first .. first + count - 1``, read
    from ``source`` (for a table: its rows ``start .. start + count - 1``)."""

    first: int
    source: Source
    start: int
    count: int


def kind_of(path: str) -> str:
    """How a file is analysed, by its extension: ``'mesh'``, ``'image'``,
    ``'table'``, else ``'polygons'`` (any 2D format :func:`convexrope.io.read`
    reads, recognised by extension or content).

    >>> kind_of("a/part.STL"), kind_of("b.png"), kind_of("c.parquet"), kind_of("d.svg")
    ('mesh', 'image', 'table', 'polygons')
    """
    ext = os.path.splitext(path)[1].lower()
    if ext in MESH_EXTENSIONS:
        return "mesh"
    if ext in IMAGE_EXTENSIONS:
        return "image"
    if ext in TABLE_EXTENSIONS:
        return "table"
    return "polygons"


def known(path: str) -> bool:
    """Whether ``path`` has the extension of a part a batch reads (a 2D
    format of :mod:`convexrope.io`, a mesh, an image or a table).

    >>> known("a/b.dxf"), known("a/README.md")
    (True, False)
    """
    from ..io.formats import by_extension

    return kind_of(path) != "polygons" or by_extension(path) is not None


def _walk(top: str) -> Iterator[str]:
    """The part files under ``top`` (:func:`known` extensions), sorted by
    path, hidden ones skipped."""
    entries = sorted(os.scandir(top), key=lambda e: e.name)
    for e in entries:
        if e.name.startswith("."):
            continue
        if e.is_dir(follow_symlinks=True):
            yield from _walk(e.path)
        elif e.is_file(follow_symlinks=True) and known(e.path):
            yield e.path


def _paths(inputs) -> Iterator[str]:
    for arg in inputs:
        arg = os.fspath(arg)
        if os.path.isdir(arg):
            yield from _walk(arg)
        elif os.path.exists(arg):
            yield arg
        elif glob.has_magic(arg):
            hits = sorted(glob.glob(arg, recursive=True))
            if not hits:
                raise BatchInputError(f"{arg}: the pattern matches no file")
            for h in hits:
                yield from (_walk(h) if os.path.isdir(h) else (h,))
        else:
            # a file that is missing is one bad record (an error row), like an unreadable one
            yield arg


def expand(inputs) -> Iterator[Source]:
    """The :class:`Source` of every input, in order (lazily; a table's row
    count is read from its metadata)."""
    for p in _paths(inputs):
        kind = kind_of(p)
        if kind == "table" and os.path.isfile(p):
            yield Source(p, "table", table_rows(p))
        else:
            yield Source(p, "polygons" if kind == "table" else kind)


def partitions(sources, chunk_size: int) -> Iterator[tuple[int, list[Segment]]]:
    """``(partition id, segments)`` for the item stream of ``sources``, cut
    every ``chunk_size`` items."""
    if chunk_size < 1:
        raise ValueError(f"chunk_size must be at least 1, got {chunk_size}")
    pid, item, segs, filled = 0, 0, [], 0
    for src in sources:
        total = 1 if src.rows is None else src.rows
        start = 0
        while start < total:
            take = min(chunk_size - filled, total - start)
            segs.append(Segment(item, src, start, take))
            item += take
            start += take
            filled += take
            if filled == chunk_size:
                yield pid, segs
                pid, segs, filled = pid + 1, [], 0
    if segs:
        yield pid, segs


# --------------------------------------------------------------------------
# Tables
# --------------------------------------------------------------------------
def _parquet(path: str):
    pq = require("pyarrow.parquet", "batch", "reading Parquet tables", package="pyarrow")
    return pq.ParquetFile(path)


def _geometry_column(path: str, schema_names, metadata, column: str | None) -> str:
    if column is not None:
        if column not in schema_names:
            raise BatchInputError(f"{path}: no column {column!r} (columns: "
                                  f"{', '.join(schema_names)})")
        return column
    geo = (metadata or {}).get(b"geo")
    if geo is not None:  # GeoParquet: the primary geometry column
        import json  # GeoParquet's own metadata, not a convexrope document

        name = json.loads(geo).get("primary_column")
        if name in schema_names:
            return name
    for name in ("geometry", "geom", "wkb", "wkb_geometry"):
        if name in schema_names:
            return name
    raise BatchInputError(f"{path}: no geometry column (looked for a GeoParquet primary column, "
                          f"geometry, geom, wkb; columns: {', '.join(schema_names)}); name it "
                          "with --geometry-column")


def table_rows(path: str) -> int:
    """Rows of a Parquet table (footer metadata) or GeoPackage layer."""
    if path.lower().endswith(".gpkg"):
        pyogrio = require("pyogrio", "gis", "reading GeoPackage tables")
        return int(pyogrio.read_info(path)["features"])
    return int(_parquet(path).metadata.num_rows)


def table_geometries(path: str, start: int, count: int, column: str | None = None,
                     id_column: str | None = None) -> tuple[list, list | None]:
    """The WKB of rows ``start .. start + count - 1`` of a table (``None``
    for a null geometry), and their ``id_column`` values (or None)."""
    if path.lower().endswith(".gpkg"):
        pyogrio = require("pyogrio", "gis", "reading GeoPackage tables")
        cols = [id_column] if id_column else []
        _meta, _fids, geoms, fields = pyogrio.raw.read(
            path, skip_features=start, max_features=count, columns=cols)
        ids = [None if v is None else v for v in fields[0].tolist()] if id_column else None
        return [None if g is None else bytes(g) for g in geoms], ids
    pf = _parquet(path)
    names = pf.schema_arrow.names
    col = _geometry_column(path, names, pf.schema_arrow.metadata, column)
    if id_column is not None and id_column not in names:
        raise BatchInputError(f"{path}: no column {id_column!r}")
    want = [col] + ([id_column] if id_column else [])
    # the row groups overlapping the range, then the slice of them
    md = pf.metadata
    groups, first_row, row = [], None, 0
    for g in range(md.num_row_groups):
        n = md.row_group(g).num_rows
        if row + n > start and row < start + count:
            groups.append(g)
            if first_row is None:
                first_row = row
        row += n
    if not groups:
        return [], ([] if id_column else None)
    tab = pf.read_row_groups(groups, columns=want).slice(start - first_row, count)
    geoms = tab.column(col).to_pylist()
    geoms = [g.encode("ascii") if isinstance(g, str) else g for g in geoms]
    ids = tab.column(id_column).to_pylist() if id_column else None
    return geoms, ids
