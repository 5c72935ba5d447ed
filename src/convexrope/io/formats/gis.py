"""GIS vector files: GeoPackage, Shapefile and FlatGeobuf through pyogrio
(GDAL), GeoParquet through pyarrow (extra ``[gis]``).

One part per polygon feature (a MultiPolygon gives one part per polygon, as
in GeoJSON), its attributes carried into the record's ``properties`` with
the layer and the feature id.  Geometries are decoded by convexrope's own
WKB reader, so coordinates are exactly the file's; holes are counted and
ignored, Z and M dropped, other geometry types listed in the notes.  Every
layer of a file is read unless ``layers=`` names some.  Coordinates are the
layer's own (degrees for a geographic CRS: the notes name the CRS).

A shapefile is read from its path, so that GDAL finds the ``.shx`` and
``.dbf`` beside it; from bytes alone (standard input) it cannot be.
"""

from __future__ import annotations

import datetime as _dt
import io as _io
import json
import math
import os

from ...errors import require
from ._base import ParseError, PolygonRecord, as_vertices
from .wkb import read_wkb_bytes

__all__ = ["read_gis_bytes", "read_geoparquet_bytes", "looks_like_gis", "looks_like_parquet"]


def _jsonable(v):
    """An attribute value as JSON: numbers, text, booleans, None; dates as
    ISO text, bytes as hex, NaN as None."""
    if v is None:
        return None
    if hasattr(v, "item") and not isinstance(v, (bytes, str)):
        try:
            v = v.item()
        except (ValueError, TypeError):
            v = str(v)
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, (bool, int, float, str)):
        return v
    if isinstance(v, (bytes, bytearray, memoryview)):
        return bytes(v).hex()
    if isinstance(v, (_dt.date, _dt.datetime, _dt.time)):
        return v.isoformat()
    return str(v)


def _features(geoms, props_of, source: str, layer: str | None, notes: list):
    """Records of the polygon features: ``geoms`` WKB (or None) per feature,
    ``props_of(k)`` their attributes."""
    records: list[PolygonRecord] = []
    where = f"layer {layer!r}, " if layer else ""
    skipped = 0
    for k, g in enumerate(geoms):
        label = f"{source}: {where}feature {k}"
        if g is None:
            skipped += 1
            continue
        try:
            recs, _ = read_wkb_bytes(bytes(g), label)
        except ParseError as exc:
            msg = str(exc)
            if "not a polygon" in msg or "is not a polygon" in msg:
                skipped += 1
                continue
            records.append(PolygonRecord(as_vertices([]), name=label, source=source,
                                         properties={"layer": layer, "feature": k},
                                         error=ParseError(f"{where}feature {k}: {msg}",
                                                          source=source)))
            continue
        props = {"layer": layer, "feature": k, **props_of(k)} if layer else {
            "feature": k, **props_of(k)}
        polys = [r for r in recs if r.error is None]
        for r in recs:
            if r.error is None:
                continue
            if "not a polygon" in str(r.error):
                skipped += 1
            else:
                records.append(PolygonRecord(as_vertices([]), name=label, source=source,
                                             properties=dict(props), error=r.error))
        for j, r in enumerate(polys):
            name = label + (f" polygon {j}" if len(polys) > 1 else "")
            p = dict(props)
            if len(polys) > 1:
                p["part"] = j
            records.append(PolygonRecord(r.vertices, name=name, source=source,
                                         holes=r.holes, properties=p))
            if r.holes:
                notes.append(f"{name}: {r.holes} hole(s) ignored: holes cannot change what is "
                             "visible or reachable from outside")
    if skipped:
        notes.append(f"{source}: {where}{skipped} feature(s) without a polygon skipped "
                     "(points, lines or no geometry)")
    return records


def read_gis_bytes(data: bytes, source: str, *, layers=None, **_):
    """Read a GeoPackage, Shapefile or FlatGeobuf (see the module docstring)."""
    require("pyogrio", "gis", "reading GIS vector files (GeoPackage, Shapefile, FlatGeobuf)")
    import pyogrio
    import pyogrio.raw

    src = source if os.path.isfile(source) else _io.BytesIO(data)
    if source.lower().endswith(".shp") and not isinstance(src, str):
        raise ParseError("a shapefile is read from its path (GDAL needs the .shx and .dbf "
                         "beside it), not from standard input", source=source)
    try:
        names = [str(n) for n in pyogrio.list_layers(src)[:, 0]]
    except Exception as exc:  # noqa: BLE001 - GDAL's errors
        raise ParseError(f"cannot open it as a GIS vector file: {exc}", source=source) from None
    if layers:
        want = {str(n).lower(): n for n in layers}
        pick = [n for n in names if n.lower() in want]
        unknown = sorted(set(want) - {n.lower() for n in names})
        if unknown:
            raise ParseError(f"no layer {', '.join(map(repr, unknown))}: the file's layers are "
                             f"{', '.join(map(repr, names))}", source=source)
        names = pick
    records: list[PolygonRecord] = []
    notes: list[str] = []
    for layer in names:
        if isinstance(src, _io.BytesIO):
            src.seek(0)
        try:
            meta, _fids, geoms, fields = pyogrio.raw.read(src, layer=layer,
                                                          datetime_as_string=True)
        except Exception as exc:  # noqa: BLE001 - GDAL's errors
            raise ParseError(f"layer {layer!r}: cannot read it: {exc}", source=source) from None
        cols = [str(c) for c in meta.get("fields", [])]

        def props_of(k, cols=cols, fields=fields):
            return {c: _jsonable(f[k]) for c, f in zip(cols, fields, strict=True)}

        label = layer if len(names) > 1 or layers else None
        recs = _features(geoms if geoms is not None else [], props_of, source,
                         label or layer, notes)
        records += recs
        crs = meta.get("crs")
        if crs:
            notes.append(f"{source}: layer {layer!r}: CRS {crs}; coordinates as stored")
    for k, r in enumerate(records):
        r.index = k
    if not records:
        raise ParseError("no polygon feature in the file", source=source)
    return records, notes


def read_geoparquet_bytes(data: bytes, source: str, **_):
    """Read a GeoParquet file (WKB-encoded geometry column, ``geo`` metadata)."""
    require("pyarrow.parquet", "gis", "reading GeoParquet", "pyarrow")
    import pyarrow.parquet as pq

    try:
        table = pq.read_table(_io.BytesIO(data))
    except Exception as exc:  # noqa: BLE001 - pyarrow's errors
        raise ParseError(f"cannot read it as Parquet: {exc}", source=source) from None
    meta = table.schema.metadata or {}
    try:
        geo = json.loads(meta[b"geo"])
        col = geo["primary_column"]
        enc = str(geo["columns"][col].get("encoding", "WKB")).upper()
    except (KeyError, ValueError, TypeError):
        raise ParseError("a Parquet file without GeoParquet 'geo' metadata (expected a "
                         "GeoParquet file with a WKB geometry column)", source=source) from None
    if enc != "WKB":
        raise ParseError(f"geometry encoding {enc} is not read (expected WKB)", source=source)
    geoms = table.column(col).to_pylist()
    others = [c for c in table.column_names if c != col]
    data_cols = {c: table.column(c).to_pylist() for c in others}
    notes: list[str] = []
    records = _features(geoms, lambda k: {c: _jsonable(v[k]) for c, v in data_cols.items()},
                        source, None, notes)
    crs = geo["columns"][col].get("crs")
    if isinstance(crs, dict) and crs.get("id"):
        notes.append(f"{source}: CRS {crs['id'].get('authority')}:{crs['id'].get('code')}; "
                     "coordinates as stored")
    for k, r in enumerate(records):
        r.index = k
    if not records:
        raise ParseError("no polygon feature in the file", source=source)
    return records, notes


def looks_like_gis(data: bytes) -> bool:
    """GeoPackage (SQLite), FlatGeobuf or a shapefile's .shp, by magic bytes."""
    return (data.startswith(b"SQLite format 3\x00") or data.startswith(b"fgb\x03")
            or data[:4] == b"\x00\x00\x27\x0a")


def looks_like_parquet(data: bytes) -> bool:
    return data.startswith(b"PAR1") and data.endswith(b"PAR1")
