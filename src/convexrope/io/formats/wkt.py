"""Well-known text (WKT, and PostGIS EWKT with ``SRID=...;``).

Reads one or more geometries (separated by white space or ``;``) of type
POLYGON, MULTIPOLYGON (one polygon per part) or GEOMETRYCOLLECTION, with
optional Z, M or ZM coordinates (only x and y are used).  Other geometry
types are reported as errors for that geometry and skipped.
"""

from __future__ import annotations

import re

from ...config import MAX_NESTING
from ._base import (
    ParseError,
    PolygonRecord,
    as_vertices,
    decode_text,
    exact_float,
    fmt_num,
    holes_note,
    line_col,
)

_TOKEN = re.compile(
    r"(?P<ws>\s+)|(?P<num>[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(?P<word>[A-Za-z_]+)"
    r"|(?P<punct>[(),;=])"
)
_TYPES = ("POINT", "LINESTRING", "POLYGON", "MULTIPOINT", "MULTILINESTRING", "MULTIPOLYGON",
          "GEOMETRYCOLLECTION", "TRIANGLE", "TIN", "POLYHEDRALSURFACE", "CIRCULARSTRING",
          "COMPOUNDCURVE", "CURVEPOLYGON", "MULTICURVE", "MULTISURFACE", "LINEARRING")


class _Lexer:
    def __init__(self, text: str, source: str):
        self.text = text
        self.source = source
        self.toks: list[tuple[str, str, int]] = []
        pos = 0
        while pos < len(text):
            m = _TOKEN.match(text, pos)
            if m is None:
                raise self.fail(pos, f"unexpected character {text[pos]!r}")
            if m.lastgroup != "ws":
                self.toks.append((m.lastgroup, m.group(), pos))
            pos = m.end()
        self.toks.append(("end", "", len(text)))
        self.i = 0

    def fail(self, pos: int, msg: str) -> ParseError:
        line, col = line_col(self.text, pos)
        return ParseError(msg, source=self.source, line=line, column=col)

    def peek(self):
        return self.toks[self.i]

    def next(self):
        t = self.toks[self.i]
        if t[0] != "end":
            self.i += 1
        return t

    def expect(self, value: str, what: str | None = None):
        kind, text, pos = self.next()
        if text.upper() != value:
            got = repr(text) if kind != "end" else "the end of the file"
            raise self.fail(pos, f"expected {what or repr(value)}, got {got}")

    def word(self, value: str) -> bool:
        kind, text, _ = self.peek()
        if kind == "word" and text.upper() == value:
            self.i += 1
            return True
        return False


class _Parser:
    def __init__(self, text: str, source: str):
        self.lx = _Lexer(text, source)
        self.source = source
        self.records: list[PolygonRecord] = []
        self.notes: list[str] = []
        self.seen_dims: int | None = None

    def run(self):
        lx = self.lx
        k = 0
        while lx.peek()[0] != "end":
            if lx.peek()[1] == ";":
                lx.next()
                continue
            self.geometry(f"{self.source}: geometry {k}", {"geometry": k})
            k += 1
        if k == 0:
            raise ParseError("no geometry found (expected POLYGON ((x y, ...)))",
                             source=self.source)

    def dims(self) -> int | None:
        if self.lx.word("ZM"):
            return 4
        if self.lx.word("Z") or self.lx.word("M"):
            return 3
        return None

    def geometry(self, name, props, depth=0):
        lx = self.lx
        kind, text, pos = lx.next()
        if kind == "word" and text.upper() == "SRID":
            lx.expect("=")
            kind2, srid, pos2 = lx.next()
            if kind2 != "num":
                raise lx.fail(pos2, f"expected an SRID number, got {srid!r}")
            props = {**props, "srid": int(float(srid))}
            lx.expect(";")
            kind, text, pos = lx.next()
        t = text.upper()
        if kind != "word" or t not in _TYPES:
            got = repr(text) if kind != "end" else "the end of the file"
            raise lx.fail(pos, f"expected a geometry type (POLYGON, MULTIPOLYGON or "
                          f"GEOMETRYCOLLECTION), got {got}")
        line, col = line_col(lx.text, pos)
        props = {**props, "line": line}
        dims = self.dims()
        self.seen_dims = None
        if lx.word("EMPTY"):
            self.notes.append(f"{name}: {t} EMPTY; skipped")
            return
        if t == "POLYGON":
            self.add(self.polygon(dims), name, props)
        elif t == "MULTIPOLYGON":
            lx.expect("(", "'(' or EMPTY")
            k = 0
            while True:
                if lx.word("EMPTY"):
                    self.notes.append(f"{name} part {k}: EMPTY; skipped")
                else:
                    self.add(self.polygon(dims), f"{name} part {k}", {**props, "part": k})
                k += 1
                if not self._comma_or_close():
                    break
        elif t == "GEOMETRYCOLLECTION":
            if depth >= MAX_NESTING:
                raise lx.fail(pos, f"GEOMETRYCOLLECTIONs nest deeper than {MAX_NESTING} levels")
            lx.expect("(", "'(' or EMPTY")
            k = 0
            while True:
                self.geometry(f"{name} member {k}", {**props, "member": k}, depth + 1)
                k += 1
                if not self._comma_or_close():
                    break
        else:
            self._skip_balanced()
            err = ParseError(f"geometry type {t} is not a polygon (expected POLYGON or "
                             "MULTIPOLYGON)", source=self.source, line=line, column=col)
            self.records.append(PolygonRecord(as_vertices([]), name=name, source=self.source,
                                              index=len(self.records), properties=props,
                                              error=err))

    def _comma_or_close(self) -> bool:
        kind, text, pos = self.lx.next()
        if text == ",":
            return True
        if text == ")":
            return False
        got = repr(text) if kind != "end" else "the end of the file"
        raise self.lx.fail(pos, f"expected ',' or ')', got {got}")

    def _skip_balanced(self):
        lx = self.lx
        lx.expect("(", "'(' or EMPTY")
        depth = 1
        while depth:
            kind, text, pos = lx.next()
            if kind == "end":
                raise lx.fail(pos, "expected ')', got the end of the file")
            depth += {"(": 1, ")": -1}.get(text, 0)

    def polygon(self, dims):
        lx = self.lx
        lx.expect("(", "'(' or EMPTY")
        rings = []
        while True:
            rings.append(self.ring(dims))
            if not self._comma_or_close():
                break
        return rings

    def ring(self, dims):
        lx = self.lx
        lx.expect("(", "'(' starting a ring")
        pts = []
        while True:
            coords = []
            start = lx.peek()[2]
            while lx.peek()[0] == "num":
                _, tok, tpos = lx.next()
                try:
                    coords.append(exact_float(tok))
                except ValueError as exc:
                    raise lx.fail(tpos, str(exc)) from None
            kind, text, pos = lx.peek()
            if not coords:
                got = repr(text) if kind != "end" else "the end of the file"
                raise lx.fail(pos, f"expected a coordinate 'x y', got {got}")
            want = dims if dims is not None else self.seen_dims
            if (want is not None and len(coords) != want) or not 2 <= len(coords) <= 4:
                why = (" (as declared)" if dims is not None else " (as in the first "
                       "coordinate)") if want is not None else ""
                raise lx.fail(start, f"expected {want or '2 to 4'} numbers per coordinate"
                              f"{why}, got {len(coords)}")
            if self.seen_dims is None:
                self.seen_dims = len(coords)
            pts.append((coords[0], coords[1]))
            if not self._comma_or_close():
                break
        return pts

    def add(self, rings, name, props):
        holes = len(rings) - 1
        self.records.append(PolygonRecord(as_vertices(rings[0]), name=name, source=self.source,
                                          index=len(self.records), holes=holes,
                                          properties=props))
        if holes:
            self.notes.append(holes_note(name, holes))


def parse_wkt(text: str, source: str = "<input>"):
    p = _Parser(text, source)
    p.run()
    return p.records, p.notes


def read_wkt_bytes(data: bytes, source: str, **_):
    return parse_wkt(decode_text(data, source, "WKT text"), source)


def _ring_text(vertices) -> str:
    rows = [f"{fmt_num(x)} {fmt_num(y)}" for x, y in vertices]
    if rows and rows[0] != rows[-1]:
        rows.append(rows[0])
    return "(" + ", ".join(rows) + ")"


def write_wkt(records) -> bytes:
    return "".join(f"POLYGON ({_ring_text(r.vertices)})\n" for r in records).encode()


_HEAD = re.compile(r"\s*(?:SRID\s*=\s*\d+\s*;)?\s*(?:" + "|".join(_TYPES) +
                   r")\s*(?:ZM|Z|M)?\s*(?:\(|EMPTY\b)", re.I)


def looks_like_wkt(text: str) -> bool:
    return _HEAD.match(text) is not None
