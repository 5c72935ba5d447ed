"""Reading and writing polygons in every common format.

>>> from convexrope import io
>>> res = io.parse(b"POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0))")
>>> res.format, len(res), res[0].vertices.tolist()
('wkt', 1, [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]])

Formats (``convexrope formats`` lists them with their state here):

==========  =========================================================  ========
name        content                                                    extra
==========  =========================================================  ========
xy          the paper's format: one ``x y`` pair per line              -
csv         CSV with or without header (x/y columns, optional id)      -
json        list of pairs, ``{"vertices": ...}``, convexrope documents -
geojson     Polygon, MultiPolygon, Feature(Collection), collections    -
wkt         WKT / EWKT (POLYGON, MULTIPOLYGON, GEOMETRYCOLLECTION)      -
wkb         WKB / EWKB, raw or hex, either byte order                  -
svg         every shape element, use/defs, fill rules, units; curves   ``svg``
            flattened; stroke-only shapes warned (``strokes=True``)
dxf         LINE, ARC, CIRCLE, ELLIPSE, SPLINE, polylines chained into ``dxf``
            parts with holes; blocks; binary; layers; ``$INSUNITS``
gis         GeoPackage, Shapefile, FlatGeobuf (pyogrio); read only     ``gis``
geoparquet  GeoParquet, WKB geometry (pyarrow); read only              ``gis``
==========  =========================================================  ========

The format is chosen by the file's extension, else recognised from the
content; ``format=`` forces one.  A file may hold several polygons: every
reader returns one :class:`PolygonRecord` per polygon, and a polygon that
cannot be read gets a record whose ``error`` says why while the others are
still returned.  Faults that stop the whole file raise :class:`ParseError`
naming the file, the line and column (or byte) and what was expected.
"""

from __future__ import annotations

import math
import os
import sys
from dataclasses import dataclass, field

import numpy as np

from ..errors import missing
from .documents import from_json, schema, to_document, to_json, validate
from .formats import FORMATS, Format, detect, get
from .formats._base import (
    DEFAULT_TOLERANCE,
    UNITS,
    MissingDependencyError,
    ParseError,
    PolygonRecord,
    ReadWarning,
    UnknownFormatError,
    as_vertices,
)
from .formats.text import parse_xy

__all__ = [
    "DEFAULT_TOLERANCE", "FORMATS", "MissingDependencyError", "ParseError", "PolygonRecord",
    "ReadResult", "UNITS", "UnknownFormatError", "dumps", "formats", "parse", "parse_scale",
    "parse_xy", "read", "read_vertices", "read_xy", "to_records", "write",
    "from_json", "schema", "to_document", "to_json", "validate",
]

_CLOSED_RING_FORMATS = ("geojson", "wkt", "wkb", "svg", "dxf", "gis", "geoparquet")



@dataclass
class ReadResult:
    """The polygons of one file (a sequence of :class:`PolygonRecord`).

    ``format`` is the format used, ``source`` the file name, ``notes``
    things worth telling that are not errors (holes ignored, open DXF
    curves left over, ...) and ``warnings`` signs that the file may not
    have been read as its author meant (stroke-only SVG shapes skipped, a
    drawing made of many tiny fragments).
    """

    polygons: list[PolygonRecord]
    format: str
    source: str
    notes: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def __iter__(self):
        return iter(self.polygons)

    def __len__(self) -> int:
        return len(self.polygons)

    def __getitem__(self, k):
        return self.polygons[k]

    @property
    def errors(self) -> list[PolygonRecord]:
        """The records that could not be read."""
        return [r for r in self.polygons if r.error is not None]


def formats() -> list[dict]:
    """What can be read and written: one dict per format (name, title,
    extensions, read, write, multiple, extra, available, description)."""
    return [f.info() for f in FORMATS.values()]


def parse_scale(value) -> float:
    """A scale factor from a number (``2.5``) or a unit conversion
    (``"in:mm"`` multiplies by 25.4; ``"mm:m"`` by 0.001).

    >>> parse_scale("in:mm"), parse_scale("0.5")
    (25.4, 0.5)
    """
    if isinstance(value, (int, float)):
        s = float(value)
    else:
        text = str(value).strip()
        if ":" in text:
            a, b = (t.strip().lower() for t in text.split(":", 1))
            bad = [u for u in (a, b) if u not in UNITS]
            if bad:
                raise ValueError(f"unknown unit {bad[0]!r}: known units are "
                                 f"{', '.join(UNITS)}")
            s = UNITS[a] / UNITS[b]
        else:
            try:
                s = float(text)
            except ValueError:
                raise ValueError(f"expected a scale factor (a number) or FROM:TO units such "
                                 f"as in:mm, got {text!r}") from None
    if not math.isfinite(s) or s == 0:
        raise ValueError(f"the scale must be a finite non-zero number, got {s}")
    return s


def _format(fmt) -> Format | None:
    if fmt is None or isinstance(fmt, Format):
        return fmt
    return get(fmt)


def parse(
    data: bytes | str,
    format: str | None = None,  # noqa: A002 - the natural name
    *,
    name: str = "<input>",
    scale: float | str = 1.0,
    tolerance: float = DEFAULT_TOLERANCE,
    flip_y: bool = False,
    layers=None,
    units: str | None = None,
    gap: float | None = None,
    strokes: bool = False,
) -> ReadResult:
    """Read polygons from the content of a file (bytes or text).

    Parameters
    ----------
    data : bytes or str
        The file's content.
    format : str, optional
        A format name from :data:`FORMATS` (or an extension); by default
        recognised from ``name``'s extension, else from the content.
    name : str
        The file name used in messages (and for its extension).
    scale : float or str
        Multiply every coordinate (see :func:`parse_scale`: ``"in:mm"``).
    tolerance : float
        Curve flattening tolerance in the file's units (SVG, DXF).
    flip_y : bool
        Mirror y to -y (after scaling): SVG and image coordinates point y
        down, so a flip makes a plot with y up look like the drawing.
    layers : iterable of str, optional
        DXF: keep only the entities on these layers (GIS: read this layer).
    units : str, optional
        DXF: convert from the drawing's ``$INSUNITS`` to this unit (a key of
        :data:`UNITS`), before ``scale``; SVG: from the user unit the root's
        ``width`` and ``viewBox`` give.
    gap : float, optional
        DXF: join curve ends at most this far apart (default ``tolerance``).
    strokes : bool
        SVG: read stroke-only (unfilled) shapes as outlines without a warning.

    Each record's ``tol`` (the distance its vertices may be from the drawn
    shape) is scaled with the coordinates.

    Raises
    ------
    ParseError
        When the file as a whole cannot be read (syntax, no polygon, unknown
        content); per-polygon faults are in the records' ``error``.
    UnknownFormatError
        For an unknown ``format`` name.
    MissingDependencyError
        When the format needs an extra that is not installed.
    """
    raw = data.encode("utf-8") if isinstance(data, str) else bytes(data)
    f = _format(format) or detect(raw, name)
    if not f.available:
        raise missing(f"reading {f.title}", f.missing_module, f.extra)
    s = parse_scale(scale)
    records, notes = f.reader(raw, name, tolerance=tolerance, layers=layers, units=units,
                              gap=gap, strokes=strokes)
    if not records:  # only skipped geometries (null, EMPTY): nothing to analyse is an error
        why = "; ".join(n[len(name) + 2:] if n.startswith(f"{name}: ") else n for n in notes)
        raise ParseError(f"no polygon to analyse{f' ({why})' if why else ''}", source=name)
    if f.name in _CLOSED_RING_FORMATS:
        for r in records:  # the repeated closing point is the format's convention
            v = r.vertices
            if len(v) > 3 and v[0, 0] == v[-1, 0] and v[0, 1] == v[-1, 1]:
                r.vertices = np.ascontiguousarray(v[:-1])
    if s != 1.0 or flip_y:
        m = np.array([s, -s if flip_y else s])
        for r in records:
            r.vertices = as_vertices(r.vertices * m)
            r.tol = r.tol * abs(s)
            if s != 1.0:
                r.properties = {**r.properties, "scale": s}
            if flip_y:
                r.properties = {**r.properties, "flip_y": True}
    warns = [str(n) for n in notes if isinstance(n, ReadWarning)]
    notes = [str(n) for n in notes if not isinstance(n, ReadWarning)]
    return ReadResult(records, f.name, name, notes, warns)


def read(
    source,
    format: str | None = None,  # noqa: A002
    *,
    scale: float | str = 1.0,
    tolerance: float = DEFAULT_TOLERANCE,
    name: str | None = None,
    flip_y: bool = False,
    **options,
) -> ReadResult:
    """Read polygons from a file name, ``"-"`` (standard input) or a binary
    file object; see :func:`parse` for the options (``layers``, ``units``,
    ``gap``, ``strokes`` too)."""
    if hasattr(source, "read"):
        data = source.read()
        label = name or getattr(source, "name", "<input>")
    elif str(source) == "-":
        stream = getattr(sys.stdin, "buffer", sys.stdin)
        data = stream.read()
        label = name or "<stdin>"
    else:
        path = os.fspath(source)
        label = name or path
        try:
            with open(path, "rb") as fh:
                data = fh.read()
        except OSError as exc:
            raise ParseError(f"cannot read the file: {exc.strerror or exc}",
                             source=label) from None
    if isinstance(data, str):
        data = data.encode("utf-8")
    return parse(data, format, name=str(label), scale=scale, tolerance=tolerance,
                 flip_y=flip_y, **options)


def read_vertices(source, format: str | None = None, **kw) -> np.ndarray:  # noqa: A002
    """The vertices of a file holding exactly one polygon."""
    res = read(source, format, **kw)
    if len(res) != 1:
        raise ParseError(f"expected one polygon, found {len(res)}", source=res.source)
    if res[0].error is not None:
        raise res[0].error
    return res[0].vertices


def read_xy(path: str) -> np.ndarray:
    """Read a file in the paper's format (see :func:`parse_xy`); ``-`` is stdin."""
    return read_vertices(path, "xy")


def to_records(polygons, names=None) -> list[PolygonRecord]:
    """Normalise what :func:`write` accepts into records: one (n, 2) array or
    sequence of pairs, a list of them, :class:`~convexrope.Ropes` results,
    :class:`PolygonRecord` objects or a :class:`ReadResult`."""
    if isinstance(polygons, ReadResult):
        items = list(polygons.polygons)
    elif isinstance(polygons, (PolygonRecord, np.ndarray)) or hasattr(polygons, "vertices"):
        items = [polygons]
    else:
        items = list(polygons)
        if items and not isinstance(items[0], (PolygonRecord, np.ndarray)) and not hasattr(
                items[0], "vertices") and np.asarray(items[0], dtype=object).ndim == 1:
            items = [items]  # a single sequence of pairs
    out = []
    for k, it in enumerate(items):
        if isinstance(it, PolygonRecord):
            if it.error is not None:
                continue
            rec = it
        else:
            v = it.vertices if hasattr(it, "vertices") else it
            rec = PolygonRecord(as_vertices(v), name=f"polygon {k}", index=k)
        if names is not None:
            rec = PolygonRecord(rec.vertices, name=names[k], source=rec.source, index=k,
                                holes=rec.holes, properties=rec.properties, tol=rec.tol)
        out.append(rec)
    return out


def dumps(polygons, format: str, *, names=None) -> bytes:  # noqa: A002
    """The bytes of a file of ``format`` holding ``polygons`` (see
    :func:`to_records`).  Coordinates are written exactly (shortest float
    text that reads back the same), vertex order kept."""
    f = _format(format)
    if f.writer is None:  # GIS formats are read only
        raise UnknownFormatError(f"{f.title} cannot be written")
    if not f.available:
        raise missing(f"writing {f.title}", f.missing_module, f.extra)
    recs = to_records(polygons, names)
    if not recs:
        raise ValueError("nothing to write: no polygon")
    return f.writer(recs)


def write(polygons, dest, format: str | None = None, *, names=None) -> str:  # noqa: A002
    """Write polygons to a file name, ``"-"`` (standard output) or a file
    object; the format is ``format`` or the extension of ``dest``.  Returns
    the format name used."""
    if format is None:
        from .formats import by_extension

        fname = getattr(dest, "name", dest)
        f = by_extension(str(fname)) if isinstance(fname, (str, os.PathLike)) else None
        if f is None:
            raise UnknownFormatError(
                f"cannot tell the format to write from {str(fname)!r}: give a format, one "
                f"of {', '.join(FORMATS)}")
    else:
        f = _format(format)
    data = dumps(polygons, f.name, names=names)
    if hasattr(dest, "write"):
        try:
            dest.write(data)
        except TypeError:
            dest.write(data.decode("utf-8") if not f.binary or f.name == "dxf" else data.hex())
    elif str(dest) == "-":
        out = getattr(sys.stdout, "buffer", None)
        if out is None:
            sys.stdout.write(data.decode("utf-8") if f.name != "wkb" else data.hex() + "\n")
        else:
            out.write(data)
            out.flush()
    else:
        with open(os.fspath(dest), "wb") as fh:
            fh.write(data)
    return f.name
