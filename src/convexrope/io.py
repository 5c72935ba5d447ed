"""Reading polygons from text."""

from __future__ import annotations

import re

import numpy as np

from ._validate import InvalidPolygonError

_SPLIT = re.compile(r"[\s,;]+")


class ParseError(InvalidPolygonError):
    """A file could not be read as a polygon; the message names file and line."""


def parse_xy(text: str, name: str = "<input>") -> np.ndarray:
    """Parse the paper's format: one ``x y`` pair per line.

    Integers or floats; separators may be spaces, tabs, commas or
    semicolons; blank lines and ``#`` comments are ignored.

    Examples
    --------
    >>> parse_xy("# part\\n0 0\\n4, 0\\n\\n4\\t4  # corner\\n").tolist()
    [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0]]
    """
    rows: list[tuple[float, float]] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        fields = [f for f in _SPLIT.split(line) if f]
        if len(fields) != 2:
            raise ParseError(
                f"{name}, line {lineno}: expected two numbers 'x y', got "
                f"{len(fields)} field(s): {raw.strip()!r}"
            )
        try:
            x, y = float(fields[0]), float(fields[1])
        except ValueError:
            bad = next(f for f in fields if not _is_number(f))
            col = raw.find(bad) + 1
            raise ParseError(
                f"{name}, line {lineno}, column {col}: expected a number, got {bad!r}"
            ) from None
        rows.append((x, y))
    if not rows:
        raise ParseError(f"{name}: no vertices found (expected one 'x y' pair per line)")
    return np.array(rows, dtype=np.float64)


def _is_number(s: str) -> bool:
    try:
        float(s)
    except ValueError:
        return False
    return True


def read_xy(path: str) -> np.ndarray:
    """Read a file in the paper's format (see :func:`parse_xy`); ``-`` is stdin."""
    if path == "-":
        import sys

        return parse_xy(sys.stdin.read(), "<stdin>")
    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except OSError as exc:
        raise ParseError(f"{path}: cannot read: {exc.strerror or exc}") from None
    except UnicodeDecodeError:
        raise ParseError(f"{path}: not a text file (expected one 'x y' pair per line)") from None
    return parse_xy(text, path)
