"""Types shared by every polygon reader and writer.

Nothing here imports an optional dependency.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from ...config import DEFAULT_TOLERANCE
from ...errors import MissingDependencyError, ParseError, UnknownFormatError

__all__ = [
    "DEFAULT_TOLERANCE", "MissingDependencyError", "ParseError", "UnknownFormatError",
    "PolygonRecord", "as_vertices", "drop_repeats", "decode_text", "line_col", "fmt_num",
    "holes_note", "exact_float", "UNITS", "ReadWarning",
]

#: Length units (``--scale in:mm``, ``--units``), in millimetres.
UNITS = {
    "nm": 1e-6, "um": 1e-3, "mm": 1.0, "cm": 10.0, "dm": 100.0, "m": 1000.0, "km": 1e6,
    "in": 25.4, "ft": 304.8, "yd": 914.4, "mil": 0.0254, "thou": 0.0254,
    "pt": 25.4 / 72, "pc": 25.4 / 6, "px": 25.4 / 96,
}


class ReadWarning(str):
    """A reader's note that is a warning: the file was read, but perhaps not
    as its author meant (stroke-only SVG shapes skipped, a drawing made of
    fragments); :func:`convexrope.io.parse` puts these in
    ``ReadResult.warnings``."""

    __slots__ = ()


@dataclass
class PolygonRecord:
    """One polygon read from a file.

    Attributes
    ----------
    vertices : (n, 2) float64 array
        The outer ring as stored (a repeated closing point is kept if the
        file has one; :func:`convexrope.ropes` drops it).  Empty when
        ``error`` is set.
    name : str
        A human-readable name: the file and where in it the polygon was
        (``"parts.geojson: feature 2 (id 'b')"``).
    source : str
        The file name (``"<stdin>"`` for standard input).
    index : int
        Position of the polygon in the file, from 0, counting failed ones.
    holes : int
        Interior rings that were read and ignored (they cannot change what
        is visible or reachable from outside).
    properties : dict
        JSON-ready facts the file gave about the polygon (GeoJSON
        properties, an SVG element's id, a DXF layer and handle, ...).
    error : ParseError or None
        Set when this polygon could not be read; the other polygons of the
        file are still returned.
    tol : float
        How far, in the part's units, the vertices may be from the shape the
        file describes: the flattening tolerance when a curve was flattened,
        the gap tolerance when gaps were closed (the larger), 0 when the file
        gave the vertices exactly.  The grasp planner works under it
        (:func:`convexrope.grasps`, docs/grasps.md).
    """

    vertices: np.ndarray
    name: str
    source: str = "<input>"
    index: int = 0
    holes: int = 0
    properties: dict = field(default_factory=dict)
    error: ParseError | None = None
    tol: float = 0.0  # distance from the drawn shape (part units); 0 = exact data

    @property
    def ok(self) -> bool:
        """Whether the polygon was read (``error`` is ``None``)."""
        return self.error is None


def as_vertices(rows) -> np.ndarray:
    """``rows`` (a sequence of (x, y)) as a C-contiguous (n, 2) float64 array."""
    a = np.asarray(rows, dtype=np.float64)
    if a.size == 0:
        return np.zeros((0, 2), dtype=np.float64)
    return np.ascontiguousarray(a.reshape(-1, 2))


def drop_repeats(rows: list) -> list:
    """Remove consecutive repeated points and a closing point equal to the first
    (used by readers that generate points themselves, e.g. by flattening)."""
    out: list = []
    for p in rows:
        if not out or (p[0] != out[-1][0] or p[1] != out[-1][1]):
            out.append(p)
    while len(out) > 1 and out[-1][0] == out[0][0] and out[-1][1] == out[0][1]:
        out.pop()
    return out


def decode_text(data: bytes, source: str, expected: str) -> str:
    """``data`` as UTF-8 text (a BOM is skipped); the error names the line,
    column and byte of the first byte that is not UTF-8."""
    if isinstance(data, str):
        return data
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        start = exc.start
        line = data.count(b"\n", 0, start) + 1
        col = start - (data.rfind(b"\n", 0, start) + 1) + 1
        raise ParseError(
            f"not UTF-8 text (byte 0x{data[start]:02x}); expected {expected}",
            source=source,
            line=line,
            column=col,
        ) from None


def line_col(text: str, pos: int) -> tuple[int, int]:
    """1-based (line, column) of character offset ``pos`` in ``text``."""
    line = text.count("\n", 0, pos) + 1
    col = pos - (text.rfind("\n", 0, pos) + 1) + 1
    return line, col


def fmt_num(v: float) -> str:
    """A float as the shortest text that reads back to the same float
    (integers without a decimal point)."""
    v = float(v)
    if v.is_integer() and abs(v) < 1e16:
        return str(int(v))
    return repr(v)


_INTEGER = re.compile(r"\s*[+-]?\d+\s*\Z")


def exact_float(v) -> float:
    """``float(v)`` for a number or its text, refusing an integer that a
    float64 cannot hold exactly (beyond 2**53 most integers round): the
    readers never round a coordinate silently.

    Raises ``ValueError`` saying why; the readers turn it into a
    :class:`ParseError` naming the place.

    >>> exact_float("2.5"), exact_float(2**53), exact_float("-12")
    (2.5, 9007199254740992.0, -12.0)
    >>> try:
    ...     exact_float(2**53 + 1)
    ... except ValueError as exc:
    ...     print(str(exc)[:86])
    the integer 9007199254740993 has no exact float64 (it would round to 9007199254740992)
    """
    if isinstance(v, str):
        f = float(v)
        if not _INTEGER.match(v) or (abs(f) < 2.0**53):
            return f
        i = int(v)
    elif isinstance(v, int) and not isinstance(v, bool):
        i = v
        if -(2**53) <= i <= 2**53:
            return float(i)
        try:
            f = float(i)
        except OverflowError:
            f = math.inf
    else:
        return float(v)
    if not math.isfinite(f):
        digits = str(abs(i))
        raise ValueError(f"the integer {'-' if i < 0 else ''}{digits[:12]}... ({len(digits)} "
                         "digits) is too large for a float64")
    if int(f) != i:
        raise ValueError(f"the integer {i} has no exact float64 (it would round to {int(f)}): "
                         "give it as a float, or shift or rescale the part")
    return f


def holes_note(name: str, holes: int) -> str:
    """The note a reader gives for a polygon whose ``holes`` interior rings it
    read and ignored.

    >>> holes_note("a.wkt: polygon 0", 2)[:38]
    'a.wkt: polygon 0: 2 holes ignored: hol'
    """
    return (f"{name}: {holes} hole{'s' if holes > 1 else ''} ignored: holes cannot change "
            "what is visible or reachable from outside")
