"""SVG attribute syntax checks that name the character of a fault.

svgelements (which reads the geometry) passes over malformed path data and
transforms without a word; these checks run first, so that a broken
element becomes an error record naming the character where its ``d`` or
``transform`` goes wrong, while the others are read.
"""

from __future__ import annotations

import re

__all__ = ["Fault", "check_path", "check_transform"]

_NUM = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_PATH_TOK = re.compile(r"\s*,?\s*(?:([MmLlHhVvCcSsQqTtAaZz])|([+-]?(?:\d+\.?\d*|\.\d+)"
                       r"(?:[eE][+-]?\d+)?))")
_ARGS = {"m": 2, "l": 2, "h": 1, "v": 1, "c": 6, "s": 4, "q": 4, "t": 2, "a": 7, "z": 0}
_TF = re.compile(r"\s*(matrix|translate|scale|rotate|skewX|skewY)\s*\(([^)]*)\)\s*,?", re.I)
_TF_ARGS = {"matrix": (6,), "translate": (1, 2), "scale": (1, 2), "rotate": (1, 3),
            "skewx": (1,), "skewy": (1,)}


class Fault(Exception):
    """An element-level fault: becomes an error record for that element."""


def _tokens(d: str):
    pos = 0
    toks = []
    while True:
        while pos < len(d) and (d[pos].isspace() or d[pos] == ","):
            pos += 1
        if pos >= len(d):
            return toks
        m = _PATH_TOK.match(d, pos)
        if m is None or m.end() == pos:
            raise Fault(f"path data, character {pos + 1}: expected a command letter or a "
                        f"number, got {d[pos:pos + 10]!r}")
        toks.append((m.group(1), m.group(2), pos))
        pos = m.end()


#: Arc radii below this are scaled up (keeping their ratio) before the
#: geometry library sees them: a radius too small for its chord becomes the
#: half ellipse anyway (SVG 2, F.6.6), and squares of 1e-300 underflow.
_TINY_RADIUS = 1e-100


def check_path(d: str) -> str:
    """``d`` itself, or with tiny arc radii scaled up (same ratio, same arc);
    raise :class:`Fault` naming the character where path data ``d`` is not
    SVG path syntax (arc flags may be glued: ``a5 5 0 1110 0``).

    >>> check_path("M0 0 L 10 0 a5 5 0 1110 0 z")
    'M0 0 L 10 0 a5 5 0 1110 0 z'
    >>> check_path("M0 0 A 1e-300 2e-300 0 0 1 1 1")
    'M0 0 A 1e-100 2e-100 0 0 1 1 1'
    >>> try:
    ...     check_path("M 0 0 L 10 # 10 Z")
    ... except Fault as exc:
    ...     print(exc)
    path data, character 12: expected a command letter or a number, got '# 10 Z'
    """
    toks = _tokens(d or "")
    if toks and toks[0][0] not in ("M", "m"):
        raise Fault(f"path data, character {toks[0][2] + 1}: expected the path to start "
                    "with 'M' or 'm'")
    cmd = None
    i = 0
    edits = []
    while i < len(toks):
        letter, num, pos = toks[i]
        if letter is not None:
            cmd = letter.lower()
            i += 1
            if cmd == "z":
                continue
        elif cmd is None or cmd == "z":
            raise Fault(f"path data, character {pos + 1}: expected a command letter, got "
                        f"{num!r}")
        want = _ARGS[cmd]
        got = 0
        first = i
        while got < want:
            if i >= len(toks) or toks[i][1] is None:
                at = toks[i][2] + 1 if i < len(toks) else len(d) + 1
                raise Fault(f"path data, character {at}: expected {want} numbers after "
                            f"{cmd!r}, got {got}")
            s = toks[i][1]
            if cmd == "a" and got in (3, 4):  # a flag, perhaps glued to what follows
                if s[0] not in "01":
                    raise Fault(f"path data, character {toks[i][2] + 1}: expected an arc "
                                f"flag 0 or 1, got {s!r}")
                if len(s) > 1:
                    toks[i] = (None, s[1:], toks[i][2] + 1)
                    got += 1
                    continue
            got += 1
            i += 1
        if cmd == "a":
            rx, ry = abs(float(toks[first][1])), abs(float(toks[first + 1][1]))
            if 0 < min(rx, ry) < _TINY_RADIUS:
                k = _TINY_RADIUS / min(rx, ry)
                edits += [(toks[first][2], toks[first][1], repr(rx * k)),
                          (toks[first + 1][2], toks[first + 1][1], repr(ry * k))]
        if cmd == "m":
            cmd = "l"
    for pos, old, new in reversed(edits):
        at = d.index(old, pos)
        d = d[:at] + new + d[at + len(old):]
    return d


def check_transform(text: str) -> None:
    """Raise :class:`Fault` unless ``text`` is an SVG transform list.

    >>> check_transform("translate(10) rotate(90 5 5)")
    >>> try:
    ...     check_transform("scale(1 2 3)")
    ... except Fault as exc:
    ...     print(exc)
    transform: scale() takes 1 or 2 numbers, got 3
    """
    pos = 0
    text = text or ""
    while pos < len(text.rstrip()):
        mt = _TF.match(text, pos)
        if mt is None:
            raise Fault(f"transform: expected matrix(), translate(), scale(), rotate(), "
                        f"skewX() or skewY() at character {pos + 1}, got {text[pos:pos + 12]!r}")
        name = mt.group(1).lower()
        args = _NUM.findall(mt.group(2))
        rest = _NUM.sub("", mt.group(2)).replace(",", "").strip()
        want = _TF_ARGS[name]
        if rest or len(args) not in want:
            raise Fault(f"transform: {name}() takes {' or '.join(map(str, want))} numbers, "
                        f"got {len(args) if not rest else repr(mt.group(2).strip())}")
        pos = mt.end()
