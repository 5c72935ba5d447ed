"""The paper's ``x y`` format and CSV."""

from __future__ import annotations

import csv
import io as _io
import re
import warnings

import numpy as np

from ...config import MAX_CSV_FIELD
from ._base import ParseError, PolygonRecord, as_vertices, decode_text, exact_float, fmt_num

_SPLIT = re.compile(r"[^\s,;]+")


def _is_number(s: str) -> bool:
    try:
        float(s)
    except ValueError:
        return False
    return True


# --------------------------------------------------------------------------
# The paper's format
# --------------------------------------------------------------------------
def parse_xy(text: str, name: str = "<input>"):
    """Parse the paper's format: one ``x y`` pair per line.

    Integers or floats; separators may be spaces, tabs, commas or
    semicolons; blank lines and ``#`` comments are ignored.  Returns an
    (n, 2) float64 array; raises :class:`ParseError` naming the line and
    column of the first fault.

    Examples
    --------
    >>> parse_xy("# part\\n0 0\\n4, 0\\n\\n4\\t4  # corner\\n").tolist()
    [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0]]
    """
    fast = _parse_xy_fast(text)
    return fast if fast is not None else _parse_xy_lines(text, name)


def _parse_xy_lines(text: str, name: str):
    """:func:`parse_xy` line by line, naming the line and column of a fault."""
    rows: list[tuple[float, float]] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0]
        fields = [(m.group(), m.start() + 1) for m in _SPLIT.finditer(line)]
        if not fields:
            continue
        for f, col in fields:
            if not _is_number(f):
                raise ParseError(
                    f"expected a number, got {f!r}", source=name, line=lineno, column=col
                )
        if len(fields) != 2:
            col = fields[2][1] if len(fields) > 2 else len(line.rstrip()) + 1
            raise ParseError(
                f"expected two numbers 'x y', got {len(fields)} field(s): {raw.strip()!r}",
                source=name,
                line=lineno,
                column=col,
            )
        xy = []
        for f, col in fields:
            try:
                xy.append(exact_float(f))
            except ValueError as exc:
                raise ParseError(str(exc), source=name, line=lineno, column=col) from None
        rows.append((xy[0], xy[1]))
    if not rows:
        raise ParseError("no vertices found (expected one 'x y' pair per line)", source=name)
    return as_vertices(rows)


_SEPARATORS = str.maketrans(",;", "  ")


def _parse_xy_fast(text: str):
    """:func:`parse_xy` for a plain ASCII file with no fault (the common
    case) in bulk, with the same ``float`` of every field and the same
    refusal of integers beyond float64; ``None`` when anything is off or
    unusual, for the line-by-line reader to name the place."""
    if "#" in text or not text.isascii():
        return None
    t = text.translate(_SEPARATORS)
    b = np.frombuffer(t.encode("ascii"), dtype=np.uint8)
    if np.any((b == 0x0B) | (b == 0x0C) | ((b >= 0x1C) & (b <= 0x1F))):
        return None  # rare line breaks and blanks: the line-by-line reader
    newline = (b == 0x0A) | (b == 0x0D)
    field = ~(newline | (b == 0x20) | (b == 0x09))
    starts = field.copy()
    starts[1:] &= ~field[:-1]
    first = np.flatnonzero(starts)  # where each field begins
    before = np.searchsorted(first, np.flatnonzero(newline))  # fields before each break
    per_line = np.diff(before, prepend=0, append=len(first))
    if not len(first) or np.any((per_line != 0) & (per_line != 2)):
        return None
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a field that is not a number stops the parse
        try:
            # numpy's text parse rounds as float() does (both correctly rounded)
            values = np.fromstring(t, dtype=np.float64, sep=" ")
        except (ValueError, DeprecationWarning):
            return None
    if len(values) != len(first):
        return None
    big = np.flatnonzero(np.abs(values) >= 2.0**53)
    if len(big):
        fields = t.split()
        try:
            for k in big.tolist():
                exact_float(fields[k])  # integers beyond 2**53 may not be exact
        except ValueError:
            return None
    return as_vertices(values.reshape(-1, 2))


def read_xy_bytes(data: bytes, source: str, **_):
    text = decode_text(data, source, "text with one 'x y' pair per line")
    return [PolygonRecord(parse_xy(text, source), name=source, source=source)], []


def write_xy(records) -> bytes:
    if len(records) != 1:
        raise ValueError(
            f"the xy format holds one polygon, got {len(records)}: write csv, json, "
            "geojson, wkt, wkb, svg or dxf instead"
        )
    rec = records[0]
    lines = [f"# {rec.name}"] if rec.name else []
    lines += [f"{fmt_num(x)} {fmt_num(y)}" for x, y in rec.vertices]
    return ("\n".join(lines) + "\n").encode()


def starts_like_xy(data: bytes) -> bool:
    """Whether the first data line of ``data`` is an 'x y' pair."""
    try:
        t = data[:4096].decode("utf-8-sig", errors="strict")
    except UnicodeDecodeError:
        return False
    for raw in t.splitlines():
        fields = _SPLIT.findall(raw.split("#", 1)[0])
        if fields:
            return len(fields) == 2 and all(_is_number(f) for f in fields)
    return False


def looks_like_xy(text: str) -> bool:
    for raw in text.splitlines()[:50]:
        line = raw.split("#", 1)[0]
        fields = _SPLIT.findall(line)
        if not fields:
            continue
        if len(fields) != 2 or not all(_is_number(f) for f in fields):
            return False
    return True


# --------------------------------------------------------------------------
# CSV
# --------------------------------------------------------------------------
_X_NAMES = ("x", "lon", "lng", "long", "longitude", "easting")
_Y_NAMES = ("y", "lat", "latitude", "northing")
_GROUP_NAMES = ("polygon", "polygon_id", "poly", "part", "ring", "shape", "shape_id", "id",
                "name", "feature")


def _dialect(lines: list[str]) -> str:
    sample = [ln for ln in lines if ln.strip() and not ln.lstrip().startswith("#")][:20]
    counts = {d: min((ln.count(d) for ln in sample), default=0) for d in (",", ";", "\t")}
    best = max(counts, key=lambda d: counts[d])
    return best if counts[best] > 0 else ","


def _cells(line: str, delim: str) -> list[tuple[str, int]]:
    """Fields of one CSV line with their 1-based start columns.  A field
    longer than :data:`~convexrope.config.MAX_CSV_FIELD` characters raises
    ``ValueError``."""
    try:
        cells = next(csv.reader([line], delimiter=delim, skipinitialspace=True), [])
    except csv.Error as exc:
        raise ValueError(f"a field longer than {MAX_CSV_FIELD:,} characters ({exc})") from None
    out = []
    pos = 0
    for c in cells:
        k = line.find(c, pos) if c else pos
        if k < 0:
            k = pos
        out.append((c.strip(), k + 1))
        pos = k + len(c)
        nxt = line.find(delim, pos)
        pos = nxt + 1 if nxt >= 0 else pos
    return out


def parse_csv(text: str, source: str = "<input>"):
    """Read CSV with or without a header row.

    Without a header every row is ``x, y``.  With a header the columns
    named ``x``/``y`` (or ``lon``/``lat``, ``easting``/``northing``; any
    case) are the coordinates and a column named ``polygon``, ``part``,
    ``ring``, ``shape``, ``id`` or ``name`` (the first present, in that
    order) groups rows into several polygons, in order of first appearance.
    Delimiters ``,``, ``;`` or tab; ``#`` comment lines and blank lines are
    skipped.
    """
    lines = text.splitlines()
    delim = _dialect(lines)
    header = None
    groups: dict[str, list] = {}
    first_line: dict[str, int] = {}
    xi, yi, gi = 0, 1, None
    for lineno, raw in enumerate(lines, start=1):
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        try:
            cells = _cells(raw, delim)
        except ValueError as exc:
            raise ParseError(str(exc), source=source, line=lineno) from None
        if header is None and any(not _is_number(c) for c, _ in cells[:2] or [("", 1)]):
            if groups:
                bad = next(c for c in cells[:2] if not _is_number(c[0]))
                raise ParseError(
                    f"expected a number, got {bad[0]!r}", source=source, line=lineno,
                    column=bad[1],
                )
            header = [c.lower() for c, _ in cells]
            xi = next((header.index(n) for n in _X_NAMES if n in header), None)
            yi = next((header.index(n) for n in _Y_NAMES if n in header), None)
            if xi is None or yi is None:
                missing = "x" if xi is None else "y"
                raise ParseError(
                    f"the header has no {missing!r} column (expected columns named x and y, "
                    f"or lon and lat; got {', '.join(c for c, _ in cells)})",
                    source=source, line=lineno, column=1,
                )
            gi = next((header.index(n) for n in _GROUP_NAMES if n in header), None)
            continue
        if header is None and len(cells) != 2:
            col = cells[2][1] if len(cells) > 2 else len(raw) + 1
            raise ParseError(
                f"expected 2 fields 'x,y' (or a header row naming the x and y columns), "
                f"got {len(cells)}",
                source=source, line=lineno, column=col,
            )
        need = max(xi, yi, gi if gi is not None else 0)
        if len(cells) <= need:
            raise ParseError(
                f"expected at least {need + 1} fields as in the header, got {len(cells)}",
                source=source, line=lineno, column=len(raw) + 1,
            )
        vals = []
        for k in (xi, yi):
            c, col = cells[k]
            if not _is_number(c):
                raise ParseError(
                    f"expected a number in column {header[k] if header else k + 1!r}, "
                    f"got {c!r}",
                    source=source, line=lineno, column=col,
                )
            try:
                vals.append(exact_float(c))
            except ValueError as exc:
                raise ParseError(str(exc), source=source, line=lineno, column=col) from None
        key = cells[gi][0] if gi is not None else ""
        if key not in groups:
            groups[key] = []
            first_line[key] = lineno
        groups[key].append(vals)
    if not groups:
        raise ParseError("no vertices found (expected rows of x,y)", source=source)
    records = []
    for k, (key, rows) in enumerate(groups.items()):
        props = {"line": first_line[key]}
        if gi is not None:
            props[header[gi]] = key
        name = f"{source}: {header[gi]} {key!r}" if gi is not None else source
        records.append(PolygonRecord(as_vertices(rows), name=name, source=source, index=k,
                                     properties=props))
    return records


def read_csv_bytes(data: bytes, source: str, **_):
    text = decode_text(data, source, "CSV text")
    return parse_csv(text, source), []


def write_csv(records) -> bytes:
    buf = _io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["polygon", "vertex", "x", "y"])
    for k, rec in enumerate(records):
        for j, (x, y) in enumerate(rec.vertices):
            w.writerow([k, j, fmt_num(x), fmt_num(y)])
    return buf.getvalue().encode()


def looks_like_csv(text: str) -> bool:
    lines = [ln for ln in text.splitlines()[:50] if ln.strip() and not ln.startswith("#")]
    if not lines:
        return False
    delim = _dialect(lines)
    try:
        head = [c for c, _ in _cells(lines[0], delim)]
    except ValueError:
        return False
    names = {c.lower() for c in head}
    return bool(names & set(_X_NAMES)) and bool(names & set(_Y_NAMES))
