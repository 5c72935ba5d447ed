"""Well-known binary (WKB: ISO and PostGIS EWKB), raw or as hex text.

A file may hold several geometries one after another (binary), or one hex
string per line.  Polygon, MultiPolygon (one polygon per part) and
GeometryCollection are read; other types are reported as errors for that
geometry and skipped.  Errors name the byte offset (binary) or the line and
column (hex).
"""

from __future__ import annotations

import re
import struct

from ...config import MAX_NESTING
from ._base import ParseError, PolygonRecord, as_vertices, decode_text, holes_note

_NAMES = {1: "Point", 2: "LineString", 3: "Polygon", 4: "MultiPoint", 5: "MultiLineString",
          6: "MultiPolygon", 7: "GeometryCollection"}
_HEX = re.compile(rb"^[\s0-9A-Fa-f]+$")


class _Bad(Exception):
    def __init__(self, offset, msg):
        self.offset = offset
        self.msg = msg


class _Reader:
    def __init__(self, data: bytes):
        self.b = data
        self.i = 0

    def take(self, n: int, what: str) -> bytes:
        if self.i + n > len(self.b):
            raise _Bad(self.i, f"expected {n} bytes for {what}, but the data ends after "
                       f"{len(self.b) - self.i}")
        out = self.b[self.i:self.i + n]
        self.i += n
        return out

    def header(self):
        start = self.i
        order = self.take(1, "the byte-order marker")[0]
        if order not in (0, 1):
            raise _Bad(start, f"expected a byte-order marker 0 or 1, got 0x{order:02x}")
        e = "<" if order == 1 else ">"
        (t,) = struct.unpack(e + "I", self.take(4, "the geometry type"))
        z = bool(t & 0x80000000)
        m = bool(t & 0x40000000)
        if t & 0x20000000:
            self.take(4, "the SRID")
        t &= 0x0FFFFFFF
        iso, base = divmod(t, 1000)
        if iso in (1, 3):
            z = True
        if iso in (2, 3):
            m = True
        if base not in _NAMES or iso > 3:
            raise _Bad(start + 1, f"expected a geometry type code 1-7 (ISO or EWKB), got {t}")
        return e, base, 2 + z + m

    def count(self, e, what):
        (n,) = struct.unpack(e + "I", self.take(4, f"the number of {what}"))
        if n > len(self.b):
            raise _Bad(self.i - 4, f"the number of {what} ({n}) is larger than the data")
        return n

    def points(self, e, dims, n):
        raw = self.take(8 * dims * n, f"{n} points")
        vals = struct.unpack(f"{e}{dims * n}d", raw)
        return [(vals[k * dims], vals[k * dims + 1]) for k in range(n)]

    def ring(self, e, dims):
        return self.points(e, dims, self.count(e, "points"))

    def body(self, e, base, dims, depth=0):
        """The geometry after its header as nested lists (polygons: rings)."""
        if base == 1:
            return self.points(e, dims, 1)
        if base == 2:
            return self.ring(e, dims)
        if base == 3:
            return [self.ring(e, dims) for _ in range(self.count(e, "rings"))]
        if depth >= MAX_NESTING:
            raise _Bad(self.i, f"geometry collections nest deeper than {MAX_NESTING} levels")
        return [self.geometry(depth + 1) for _ in range(self.count(e, "geometries"))]

    def geometry(self, depth=0):
        start = self.i
        e, base, dims = self.header()
        return start, base, self.body(e, base, dims, depth)


class _Out:
    def __init__(self, source):
        self.source = source
        self.records: list[PolygonRecord] = []
        self.notes: list[str] = []

    def emit(self, geom, name, props, where):
        start, base, body = geom
        if base == 3:
            if not body:
                self.notes.append(f"{name}: empty Polygon; skipped")
                return
            holes = len(body) - 1
            self.records.append(PolygonRecord(as_vertices(body[0]), name=name,
                                              source=self.source, index=len(self.records),
                                              holes=holes, properties=props))
            if holes:
                self.notes.append(holes_note(name, holes))
        elif base in (6, 7):
            label = "part" if base == 6 else "member"
            for k, sub in enumerate(body):
                if base == 6 and sub[1] != 3:
                    err = ParseError(f"a MultiPolygon part must be a Polygon, got "
                                     f"{_NAMES[sub[1]]}", source=self.source, **where(sub[0]))
                    self._error(f"{name} {label} {k}", props, err)
                    continue
                self.emit(sub, f"{name} {label} {k}", {**props, label: k}, where)
        else:
            err = ParseError(f"geometry type {_NAMES[base]} is not a polygon (expected "
                             "Polygon or MultiPolygon)", source=self.source, **where(start))
            self._error(name, props, err)

    def _error(self, name, props, err):
        self.records.append(PolygonRecord(as_vertices([]), name=name, source=self.source,
                                          index=len(self.records), properties=props,
                                          error=err))


def parse_wkb(data: bytes, source: str = "<input>"):
    """Read raw WKB bytes (several geometries may follow each other)."""
    out = _Out(source)
    rd = _Reader(data)
    k = 0
    while rd.i < len(data):
        try:
            geom = rd.geometry()
        except _Bad as exc:
            raise ParseError(exc.msg, source=source, offset=exc.offset) from None
        out.emit(geom, f"{source}: geometry {k}", {"geometry": k},
                 lambda off: {"offset": off})
        k += 1
    if k == 0:
        raise ParseError("no geometry found (the file is empty)", source=source)
    return out.records, out.notes


def parse_hex_wkb(text: str, source: str = "<input>"):
    """Read hex-encoded WKB, one geometry per line."""
    out = _Out(source)
    k = 0
    for lineno, raw in enumerate(text.splitlines(), start=1):
        s = raw.strip()
        if not s:
            continue
        lead = len(raw) - len(raw.lstrip())
        if len(s) % 2:
            raise ParseError(f"expected an even number of hex digits, got {len(s)}",
                             source=source, line=lineno, column=lead + len(s))
        try:
            data = bytes.fromhex(s)
        except ValueError:
            bad = next(i for i, c in enumerate(s) if c not in "0123456789abcdefABCDEF")
            raise ParseError(f"expected a hex digit, got {s[bad]!r}", source=source,
                             line=lineno, column=lead + bad + 1) from None
        rd = _Reader(data)

        def where(off, lineno=lineno, lead=lead):
            return {"line": lineno, "column": lead + 2 * off + 1}

        try:
            geom = rd.geometry()
        except _Bad as exc:
            raise ParseError(exc.msg, source=source, **where(exc.offset)) from None
        if rd.i != len(data):
            raise ParseError(f"expected the end of the line after the geometry, got "
                             f"{len(data) - rd.i} more bytes", source=source, **where(rd.i))
        out.emit(geom, f"{source}: geometry {k}", {"geometry": k, "line": lineno}, where)
        k += 1
    if k == 0:
        raise ParseError("no geometry found (expected hex WKB, one per line)", source=source)
    return out.records, out.notes


def read_wkb_bytes(data: bytes, source: str, **_):
    # Raw WKB starts with its byte-order marker 0x00 or 0x01; anything else
    # is taken as hex text (whose faults are then named by line and column).
    if data and data[0] not in (0, 1):
        if data[0] not in _HEX_BYTES:  # neither binary nor hex WKB from its first byte
            raise ParseError(
                f"expected WKB: a byte-order marker 0x00 or 0x01 (binary WKB) or hex "
                f"digits (hex WKB), got byte 0x{data[0]:02x}", source=source, offset=0)
        return parse_hex_wkb(decode_text(data, source, "hex WKB"), source)
    return parse_wkb(data, source)


_HEX_BYTES = frozenset(b"0123456789abcdefABCDEF \t\r\n")


def _polygon(vertices) -> bytes:
    rows = [(float(x), float(y)) for x, y in vertices]
    if rows and rows[0] != rows[-1]:
        rows.append(rows[0])
    flat = [v for p in rows for v in p]
    return struct.pack(f"<BII I{len(flat)}d", 1, 3, 1, len(rows), *flat)


def write_wkb(records) -> bytes:
    """One Polygon, or a MultiPolygon for several (little-endian ISO WKB)."""
    if len(records) == 1:
        return _polygon(records[0].vertices)
    return struct.pack("<BII", 1, 6, len(records)) + b"".join(
        _polygon(r.vertices) for r in records)


def looks_like_wkb(data: bytes) -> bool:
    if len(data) >= 9 and data[0] in (0, 1):
        e = "<" if data[0] == 1 else ">"
        (t,) = struct.unpack(e + "I", data[1:5])
        return (t & 0x0FFFFFFF) % 1000 in _NAMES
    s = data.strip()
    return bool(s) and bool(_HEX.match(s)) and s[:2] in (b"00", b"01") and len(s) >= 18
