"""The registry of polygon file formats (see :mod:`convexrope.io` for the API).

Each :class:`Format` knows its extensions, how to recognise its content,
and its reader and writer.  Readers take the file's bytes and return
``(records, notes)``; writers take records and return bytes.  Readers that
need an optional dependency import it only when called.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Callable
from dataclasses import dataclass

from . import dxf, gis, jsonfmt, svg, text, wkb, wkt
from ._base import (
    DEFAULT_TOLERANCE,
    MissingDependencyError,
    ParseError,
    PolygonRecord,
    UnknownFormatError,
)

__all__ = [
    "DEFAULT_TOLERANCE", "FORMATS", "Format", "MissingDependencyError", "ParseError",
    "PolygonRecord", "UnknownFormatError", "by_extension", "detect", "get",
]


@dataclass(frozen=True)
class Format:
    name: str
    title: str
    extensions: tuple[str, ...]
    reader: Callable
    writer: Callable | None
    description: str
    extra: str | None = None  # pip extra that provides the dependency
    module: str | tuple | None = None  # the module(s) the extra installs
    binary: bool = False
    multi: bool = True  # whether one file can hold several polygons

    @property
    def missing_module(self) -> str | None:
        """The first module of the format's extra that is not installed."""
        mods = (self.module,) if isinstance(self.module, str) else self.module or ()
        return next((m for m in mods if importlib.util.find_spec(m) is None), None)

    @property
    def available(self) -> bool:
        return self.missing_module is None

    def info(self) -> dict:
        return {
            "name": self.name,
            "title": self.title,
            "extensions": list(self.extensions),
            "read": True,
            "write": self.writer is not None,
            "multiple": self.multi,
            "extra": self.extra,
            "available": self.available,
            "description": self.description,
        }


FORMATS: dict[str, Format] = {
    f.name: f
    for f in (
        Format("xy", "The paper's format", (".xy", ".txt", ".dat", ".pts"), text.read_xy_bytes,
               text.write_xy,
               "One 'x y' pair per line; integers or floats; spaces, tabs, commas or "
               "semicolons; blank lines and # comments.", multi=False),
        Format("csv", "CSV", (".csv", ".tsv"), text.read_csv_bytes, text.write_csv,
               "Rows x,y with or without a header; with a header, columns x/y (or lon/lat) "
               "and an optional polygon/part/id column for several polygons."),
        Format("json", "JSON", (".json",), jsonfmt.read_json_bytes, jsonfmt.write_json,
               "A list of [x, y] pairs, {\"vertices\": [...]}, {\"polygons\": [...]}, or a "
               "convexrope JSON document (read back from any command's --json output)."),
        Format("geojson", "GeoJSON", (".geojson",), jsonfmt.read_geojson_bytes,
               jsonfmt.write_geojson,
               "Polygon, MultiPolygon (one polygon per part), Feature, FeatureCollection, "
               "GeometryCollection; outer rings (holes reported as ignored)."),
        Format("wkt", "WKT", (".wkt",), wkt.read_wkt_bytes, wkt.write_wkt,
               "Well-known text (and EWKT): POLYGON, MULTIPOLYGON, GEOMETRYCOLLECTION; "
               "Z/M ignored; several geometries per file."),
        Format("wkb", "WKB", (".wkb", ".hexwkb"), wkb.read_wkb_bytes, wkb.write_wkb,
               "Well-known binary (ISO or EWKB, either byte order) or hex WKB one per line; "
               "Polygon, MultiPolygon, GeometryCollection.", binary=True),
        Format("svg", "SVG", (".svg",), svg.read_svg_bytes, svg.write_svg,
               "path, polygon, polyline, rect, circle, ellipse (via svgelements): "
               "transforms, use/defs, units; fill rules make holes; stroke-only shapes "
               "warned (--strokes reads them); curves flattened to --tolerance; parsed "
               "with defusedxml first (entities refused).",
               extra="svg", module=("defusedxml", "svgelements")),
        Format("dxf", "DXF", (".dxf",), dxf.read_dxf_bytes, dxf.write_dxf,
               "LINE, ARC, CIRCLE, ELLIPSE, SPLINE, LWPOLYLINE, POLYLINE chained into "
               "closed outlines (--gap), nested into parts with holes; blocks expanded; "
               "ASCII or binary; --layer, $INSUNITS (--units); via ezdxf.", extra="dxf",
               module="ezdxf", binary=True),
        Format("gis", "GIS vector", (".gpkg", ".shp", ".fgb"), gis.read_gis_bytes, None,
               "GeoPackage, Shapefile (read from its path), FlatGeobuf via pyogrio (GDAL): "
               "one part per polygon feature, its attributes as properties; every layer, "
               "or --layer.", extra="gis", module="pyogrio", binary=True),
        Format("geoparquet", "GeoParquet", (".parquet", ".geoparquet"),
               gis.read_geoparquet_bytes, None,
               "GeoParquet (WKB geometry column) via pyarrow: one part per polygon row, "
               "the other columns as properties.", extra="gis", module="pyarrow",
               binary=True),
    )
}


def _known() -> str:
    return ", ".join(FORMATS)


def get(name: str) -> Format:
    """The format called ``name`` (case-insensitive)."""
    key = name.lower().lstrip(".")
    if key in FORMATS:
        return FORMATS[key]
    for f in FORMATS.values():
        if "." + key in f.extensions:
            return f
    raise UnknownFormatError(f"unknown format {name!r}: known formats are {_known()}")


def by_extension(filename: str) -> Format | None:
    """The format whose extension ``filename`` has, or None."""
    low = str(filename).lower()
    best = None
    for f in FORMATS.values():
        for ext in f.extensions:
            if low.endswith(ext) and (best is None or len(ext) > len(best[1])):
                best = (f, ext)
    return best[0] if best else None


def detect(data: bytes, filename: str | None = None) -> Format:
    """The format of a file: by extension when it has a known one, else by
    content.  Raises :class:`ParseError` (listing the known formats) when
    neither tells."""
    if filename and filename != "-":
        f = by_extension(filename)
        if f is not None:
            return f
    f = sniff(data)
    if f is not None:
        return f
    if text.starts_like_xy(data):
        # Most likely the paper's format with a fault further down: read it
        # as such so that the error names the line and column.
        return FORMATS["xy"]
    raise ParseError(
        f"cannot tell the format from the name or the content: known formats are "
        f"{_known()} (use --format to choose one)",
        source=filename or "<input>",
    )


def sniff(data: bytes) -> Format | None:
    """The format recognised from content alone, or None."""
    if dxf.looks_like_dxf(data):
        return FORMATS["dxf"]
    if gis.looks_like_gis(data):
        return FORMATS["gis"]
    if gis.looks_like_parquet(data):
        return FORMATS["geoparquet"]
    if wkb.looks_like_wkb(data):
        return FORMATS["wkb"]
    chunk = data[:65536]
    try:
        t = chunk.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        if exc.start < len(chunk) - 4:
            return None
        t = chunk[: exc.start].decode("utf-8-sig")  # the sample ends inside a character
    kind = jsonfmt.json_kind(t)
    if kind:
        return FORMATS[kind]
    if svg.looks_like_svg(t):
        return FORMATS["svg"]
    if wkt.looks_like_wkt(t):
        return FORMATS["wkt"]
    if text.looks_like_csv(t):
        return FORMATS["csv"]
    if text.looks_like_xy(t):
        return FORMATS["xy"]
    return None
