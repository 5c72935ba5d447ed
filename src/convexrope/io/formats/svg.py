"""SVG: ``<path>``, ``<polygon>``, ``<polyline>`` and ``<rect>`` elements.

* Parsed with defusedxml (extra ``[svg]``): entity declarations (so
  "billion laughs" expansion) and external entities are refused with an
  error naming the line.
* ``transform`` attributes (matrix, translate, scale, rotate, skewX, skewY)
  of the element and all its ancestors are applied.
* Curves (cubic and quadratic Bézier, elliptical arcs, rounded rect corners)
  are flattened so that no point of the curve is farther than
  ``tolerance`` (in the SVG's user units, after transforms) from the chain
  that replaces it.
* Each subpath of a ``<path>`` is a polygon, except subpaths lying inside
  another subpath of the same path: those are holes, counted and ignored.
  Open subpaths and polylines are closed implicitly (as SVG fills them).
* Coordinates are the SVG's user units with y pointing down, as in the file.
* Elements inside ``<defs>``, ``<clipPath>``, ``<mask>``, ``<symbol>``,
  ``<pattern>`` and ``<marker>``, and elements with ``display="none"`` are
  not drawn, so they are not read; ``<use>`` references are not followed.
"""

from __future__ import annotations

import math
import re

from ...core.rings import point_in_ring
from ._base import (
    MissingDependencyError,
    ParseError,
    PolygonRecord,
    as_vertices,
    decode_text,
    drop_repeats,
    fmt_num,
    holes_note,
)

_SKIP = {"defs", "clipPath", "mask", "symbol", "pattern", "marker", "metadata", "title",
         "desc", "style", "script", "foreignObject", "linearGradient", "radialGradient",
         "filter"}
_SHAPES = {"path", "polygon", "polyline", "rect"}
_NUM = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_UNITS = {"": 1.0, "px": 1.0, "in": 96.0, "cm": 96.0 / 2.54, "mm": 96.0 / 25.4,
          "pt": 96.0 / 72.0, "pc": 16.0, "q": 96.0 / 101.6}

Matrix = tuple[float, float, float, float, float, float]
IDENTITY: Matrix = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)


class _Fault(Exception):
    """An element-level fault: becomes an error record for that element."""


def _mul(m: Matrix, n: Matrix) -> Matrix:
    a, b, c, d, e, f = m
    A, B, C, D, E, F = n
    return (a * A + c * B, b * A + d * B, a * C + c * D, b * C + d * D,
            a * E + c * F + e, b * E + d * F + f)


def _apply(m: Matrix, x: float, y: float) -> tuple[float, float]:
    return (m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5])


def _norm(m: Matrix) -> float:
    """Largest singular value of the linear part (how much lengths can grow)."""
    a, b, c, d = m[:4]
    s = a * a + b * b + c * c + d * d
    det = a * d - b * c
    return math.sqrt(max(s / 2 + math.sqrt(max(s * s / 4 - det * det, 0.0)), 0.0))


_TF = re.compile(r"\s*(matrix|translate|scale|rotate|skewX|skewY)\s*\(([^)]*)\)\s*,?", re.I)


def parse_transform(text: str) -> Matrix:
    """An SVG ``transform`` attribute as a matrix (a, b, c, d, e, f)."""
    m = IDENTITY
    pos = 0
    text = text or ""
    while pos < len(text.rstrip()):
        mt = _TF.match(text, pos)
        if mt is None:
            raise _Fault(f"transform: expected matrix(), translate(), scale(), rotate(), "
                         f"skewX() or skewY() at character {pos + 1}, got {text[pos:pos + 12]!r}")
        name = mt.group(1).lower()
        args = [float(v) for v in _NUM.findall(mt.group(2))]
        want = {"matrix": (6,), "translate": (1, 2), "scale": (1, 2), "rotate": (1, 3),
                "skewx": (1,), "skewy": (1,)}[name]
        if len(args) not in want:
            raise _Fault(f"transform: {name}() takes {' or '.join(map(str, want))} numbers, "
                         f"got {len(args)}")
        if name == "matrix":
            t = tuple(args)
        elif name == "translate":
            t = (1.0, 0.0, 0.0, 1.0, args[0], args[1] if len(args) > 1 else 0.0)
        elif name == "scale":
            sx = args[0]
            sy = args[1] if len(args) > 1 else sx
            t = (sx, 0.0, 0.0, sy, 0.0, 0.0)
        elif name == "rotate":
            r = math.radians(args[0])
            co, si = math.cos(r), math.sin(r)
            t = (co, si, -si, co, 0.0, 0.0)
            if len(args) == 3:
                cx, cy = args[1], args[2]
                t = _mul(_mul((1.0, 0.0, 0.0, 1.0, cx, cy), t), (1.0, 0.0, 0.0, 1.0, -cx, -cy))
        elif name == "skewx":
            t = (1.0, 0.0, math.tan(math.radians(args[0])), 1.0, 0.0, 0.0)
        else:
            t = (1.0, math.tan(math.radians(args[0])), 0.0, 1.0, 0.0, 0.0)
        m = _mul(m, t)
        pos = mt.end()
    return m


def _length(v: str | None, what: str, default: float | None = None) -> float:
    if v is None or not v.strip():
        if default is None:
            raise _Fault(f"missing attribute {what!r}")
        return default
    m = re.fullmatch(r"\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*([a-zA-Z%]*)\s*", v)
    if m is None or m.group(2).lower() not in _UNITS:
        raise _Fault(f"attribute {what}={v!r}: expected a length (a number, optionally "
                     "px, mm, cm, in, pt or pc)")
    return float(m.group(1)) * _UNITS[m.group(2).lower()]


# --------------------------------------------------------------------------
# Flattening
# --------------------------------------------------------------------------
def _cubic(p0, p1, p2, p3, tol):
    d = max(math.hypot(p0[0] - 2 * p1[0] + p2[0], p0[1] - 2 * p1[1] + p2[1]),
            math.hypot(p1[0] - 2 * p2[0] + p3[0], p1[1] - 2 * p2[1] + p3[1]))
    # |B''| <= 6 d; a chord over a parameter step h deviates <= |B''| h^2 / 8.
    n = max(1, math.ceil(math.sqrt(0.75 * d / tol))) if d > 0 else 1
    out = []
    for k in range(1, n + 1):
        t = k / n
        s = 1 - t
        out.append((s**3 * p0[0] + 3 * s * s * t * p1[0] + 3 * s * t * t * p2[0] + t**3 * p3[0],
                    s**3 * p0[1] + 3 * s * s * t * p1[1] + 3 * s * t * t * p2[1] + t**3 * p3[1]))
    return out


def _quad(p0, p1, p2, tol):
    d = math.hypot(p0[0] - 2 * p1[0] + p2[0], p0[1] - 2 * p1[1] + p2[1])
    n = max(1, math.ceil(math.sqrt(d / (4 * tol)))) if d > 0 else 1
    out = []
    for k in range(1, n + 1):
        t = k / n
        s = 1 - t
        out.append((s * s * p0[0] + 2 * s * t * p1[0] + t * t * p2[0],
                    s * s * p0[1] + 2 * s * t * p1[1] + t * t * p2[1]))
    return out


def _arc(m: Matrix, p0, rx, ry, phi_deg, large, sweep, p1, tol):
    """Elliptical arc (SVG endpoint form, in local coordinates) flattened, the
    points transformed by ``m``; ``tol`` is in user units."""
    if p0 == p1:
        return []
    rx, ry = abs(rx), abs(ry)
    if rx == 0 or ry == 0:
        return [_apply(m, *p1)]
    phi = math.radians(phi_deg % 360)
    co, si = math.cos(phi), math.sin(phi)
    dx, dy = (p0[0] - p1[0]) / 2, (p0[1] - p1[1]) / 2
    x1 = co * dx + si * dy
    y1 = -si * dx + co * dy
    lam = (x1 / rx) ** 2 + (y1 / ry) ** 2
    if lam > 1:
        rx *= math.sqrt(lam)
        ry *= math.sqrt(lam)
    num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1
    den = rx * rx * y1 * y1 + ry * ry * x1 * x1
    coef = math.sqrt(max(num / den, 0.0)) if den else 0.0
    if large == sweep:
        coef = -coef
    cxp = coef * rx * y1 / ry
    cyp = -coef * ry * x1 / rx
    cx = co * cxp - si * cyp + (p0[0] + p1[0]) / 2
    cy = si * cxp + co * cyp + (p0[1] + p1[1]) / 2

    def ang(ux, uy, vx, vy):
        return math.atan2(ux * vy - uy * vx, ux * vx + uy * vy)

    t1 = ang(1, 0, (x1 - cxp) / rx, (y1 - cyp) / ry)
    dt = ang((x1 - cxp) / rx, (y1 - cyp) / ry, (-x1 - cxp) / rx, (-y1 - cyp) / ry)
    if not sweep and dt > 0:
        dt -= 2 * math.pi
    elif sweep and dt < 0:
        dt += 2 * math.pi
    r = max(rx, ry) * _norm(m)
    step = 2 * math.acos(max(-1.0, 1 - tol / r)) if r > tol else math.pi / 2
    n = max(1, math.ceil(abs(dt) / step))
    out = []
    for k in range(1, n + 1):
        t = t1 + dt * k / n
        ex, ey = rx * math.cos(t), ry * math.sin(t)
        out.append(_apply(m, co * ex - si * ey + cx, si * ex + co * ey + cy))
    out[-1] = _apply(m, *p1)
    return out


# --------------------------------------------------------------------------
# Path data
# --------------------------------------------------------------------------
_PATH_TOK = re.compile(r"\s*,?\s*(?:([MmLlHhVvCcSsQqTtAaZz])|([+-]?(?:\d+\.?\d*|\.\d+)"
                       r"(?:[eE][+-]?\d+)?))")
_ARGS = {"m": 2, "l": 2, "h": 1, "v": 1, "c": 6, "s": 4, "q": 4, "t": 2, "a": 7, "z": 0}


def _path_tokens(d: str):
    pos = 0
    toks = []
    while True:
        while pos < len(d) and (d[pos].isspace() or d[pos] == ","):
            pos += 1
        if pos >= len(d):
            break
        m = _PATH_TOK.match(d, pos)
        if m is None or m.end() == pos:
            raise _Fault(f"path data, character {pos + 1}: expected a command letter or a "
                         f"number, got {d[pos:pos + 10]!r}")
        toks.append((m.group(1), m.group(2), pos))
        pos = m.end()
    return toks


def parse_path(d: str, m: Matrix, tol: float) -> list[list[tuple[float, float]]]:
    """Subpaths of SVG path data ``d``, flattened, in user coordinates."""
    toks = _path_tokens(d or "")
    if toks and toks[0][0] not in ("M", "m"):
        raise _Fault(f"path data, character {toks[0][2] + 1}: expected the path to start "
                     "with 'M' or 'm'")
    subpaths: list[list] = []
    cur = (0.0, 0.0)
    start = (0.0, 0.0)
    sub: list | None = None
    prev_ctrl = None
    prev_cmd = ""
    i = 0
    cmd = None

    def numbers(k, letter, pos):
        nonlocal i
        vals = []
        while len(vals) < k:
            if i >= len(toks) or toks[i][1] is None:
                at = toks[i][2] + 1 if i < len(toks) else len(d) + 1
                raise _Fault(f"path data, character {at}: expected {k} numbers after "
                             f"{letter!r}, got {len(vals)}")
            vals.append(float(toks[i][1]))
            i += 1
        return vals

    def numbers_arc(pos):
        # rx ry rot large sweep x y; the flags may be glued ("01", "1 1").
        nonlocal i
        vals = numbers(3, "a", pos)
        flags = []
        while len(flags) < 2:
            if i >= len(toks) or toks[i][1] is None:
                raise _Fault(f"path data, character {pos + 1}: expected arc flags 0 or 1")
            s = toks[i][1]
            if s.startswith(("0", "1")) and len(flags) < 2:
                flags.append(int(s[0]))
                rest = s[1:]
                if rest:
                    toks[i] = (None, rest, toks[i][2] + 1)
                else:
                    i += 1
            else:
                raise _Fault(f"path data, character {toks[i][2] + 1}: expected an arc flag "
                             f"0 or 1, got {s!r}")
        vals += flags
        vals += numbers(2, "a", pos)
        return vals

    while i < len(toks):
        letter, num, pos = toks[i]
        if letter is not None:
            cmd = letter
            i += 1
            if cmd in "Zz":
                if sub is not None:
                    subpaths.append(sub)
                    sub = None
                cur = start
                prev_ctrl = None
                prev_cmd = "z"
                continue
        elif cmd is None or cmd in "Zz":
            raise _Fault(f"path data, character {pos + 1}: expected a command letter, got "
                         f"{num!r}")
        lower = cmd.lower()
        rel = cmd.islower()
        ox, oy = cur if rel else (0.0, 0.0)
        if lower == "a":
            a = numbers_arc(pos)
        else:
            a = numbers(_ARGS[lower], cmd, pos)
        if lower == "m":
            if sub is not None:
                subpaths.append(sub)
            cur = (ox + a[0], oy + a[1])
            start = cur
            sub = [_apply(m, *cur)]
            cmd = "l" if rel else "L"
            prev_ctrl = None
            prev_cmd = "m"
            continue
        if sub is None:
            sub = [_apply(m, *cur)]
            start = cur
        if lower == "l":
            cur = (ox + a[0], oy + a[1])
            sub.append(_apply(m, *cur))
            prev_ctrl = None
        elif lower == "h":
            cur = (ox + a[0] if rel else a[0], cur[1])
            sub.append(_apply(m, *cur))
            prev_ctrl = None
        elif lower == "v":
            cur = (cur[0], oy + a[0] if rel else a[0])
            sub.append(_apply(m, *cur))
            prev_ctrl = None
        elif lower in "cs":
            if lower == "c":
                c1 = (ox + a[0], oy + a[1])
                c2 = (ox + a[2], oy + a[3])
                end = (ox + a[4], oy + a[5])
            else:
                c1 = (2 * cur[0] - prev_ctrl[0], 2 * cur[1] - prev_ctrl[1]) \
                    if prev_cmd in "cs" and prev_ctrl else cur
                c2 = (ox + a[0], oy + a[1])
                end = (ox + a[2], oy + a[3])
            pts = [_apply(m, *p) for p in (cur, c1, c2, end)]
            sub += _cubic(*pts, tol)
            prev_ctrl = c2
            cur = end
        elif lower in "qt":
            if lower == "q":
                c1 = (ox + a[0], oy + a[1])
                end = (ox + a[2], oy + a[3])
            else:
                c1 = (2 * cur[0] - prev_ctrl[0], 2 * cur[1] - prev_ctrl[1]) \
                    if prev_cmd in "qt" and prev_ctrl else cur
                end = (ox + a[0], oy + a[1])
            pts = [_apply(m, *p) for p in (cur, c1, end)]
            sub += _quad(*pts, tol)
            prev_ctrl = c1
            cur = end
        elif lower == "a":
            end = (ox + a[5], oy + a[6])
            sub += _arc(m, cur, a[0], a[1], a[2], bool(a[3]), bool(a[4]), end, tol)
            prev_ctrl = None
            cur = end
        prev_cmd = lower
    if sub is not None:
        subpaths.append(sub)
    return subpaths


# --------------------------------------------------------------------------
# The document
# --------------------------------------------------------------------------
class _Node:
    __slots__ = ("tag", "attrs", "children", "line", "col")

    def __init__(self, tag, attrs, line, col):
        self.tag = tag
        self.attrs = attrs
        self.children = []
        self.line = line
        self.col = col


def _parse_xml(text: str, source: str) -> _Node:
    try:
        import defusedxml
        import defusedxml.expatreader  # noqa: F401
    except ImportError:  # pragma: no cover - depends on the environment
        raise MissingDependencyError(
            "reading SVG needs defusedxml: pip install 'convexrope[svg]'") from None
    from xml.sax import SAXParseException
    from xml.sax.handler import ContentHandler

    class Handler(ContentHandler):
        def __init__(self):
            super().__init__()
            self.root = None
            self.stack = []
            self.loc = None

        def setDocumentLocator(self, locator):
            self.loc = locator

        def where(self):
            if self.loc is None:
                return None, None
            return self.loc.getLineNumber(), self.loc.getColumnNumber() + 1

        def startElement(self, name, attrs):
            line, col = self.where()
            node = _Node(name.rsplit(":", 1)[-1], {k.rsplit(":", 1)[-1]: v
                                                   for k, v in attrs.items()}, line, col)
            if self.stack:
                self.stack[-1].children.append(node)
            else:
                self.root = node
            self.stack.append(node)

        def endElement(self, name):
            self.stack.pop()

    from defusedxml.expatreader import DefusedExpatParser

    class Parser(DefusedExpatParser):
        # Entity declarations (internal or external) are refused by
        # forbid_entities, so the only external reference without one is the
        # external DTD subset of a DOCTYPE (context None), which standard SVG
        # files name: accept it without loading anything.
        def defused_external_entity_ref_handler(self, context, base, sysid, pubid):
            if context is None:
                return 1
            return super().defused_external_entity_ref_handler(context, base, sysid, pubid)

    from xml.sax.xmlreader import InputSource

    h = Handler()
    parser = Parser(forbid_dtd=False, forbid_entities=True, forbid_external=True)
    parser.setContentHandler(h)
    src = InputSource()
    src.setByteStream(__import__("io").BytesIO(text.encode("utf-8")))
    try:
        parser.parse(src)
    except SAXParseException as exc:
        raise ParseError(f"invalid XML: {exc.getMessage()} (expected an SVG document)",
                         source=source, line=exc.getLineNumber(),
                         column=exc.getColumnNumber() + 1) from None
    except defusedxml.EntitiesForbidden as exc:
        line, col = h.where()
        if getattr(exc, "sysid", None):
            msg = (f"external entity {exc.name!r} (SYSTEM {exc.sysid!r}) refused: SVG files "
                   "are read without loading external entities")
        else:
            msg = (f"entity declaration {exc.name!r} refused: SVG files are read without "
                   "entity expansion (a defence against entity-expansion attacks)")
        raise ParseError(msg, source=source, line=line, column=col) from None
    except defusedxml.ExternalReferenceForbidden as exc:
        line, col = h.where()
        raise ParseError(f"external reference {exc.sysid!r} refused: SVG files are read "
                         "without loading external entities", source=source, line=line,
                         column=col) from None
    except defusedxml.DefusedXmlException as exc:  # pragma: no cover - other refusals
        line, col = h.where()
        raise ParseError(f"refused: {exc}", source=source, line=line, column=col) from None
    if h.root is None or h.root.tag != "svg":
        raise ParseError(f"expected an <svg> root element, got "
                         f"{'<' + h.root.tag + '>' if h.root else 'nothing'}",
                         source=source, line=h.root.line if h.root else None,
                         column=h.root.col if h.root else None)
    return h.root


def _hidden(node: _Node) -> bool:
    if node.attrs.get("display", "").strip() == "none":
        return True
    style = node.attrs.get("style", "")
    return bool(re.search(r"(^|;)\s*display\s*:\s*none", style))


def _rect_path(x, y, w, h, rx, ry) -> str:
    if rx == 0 or ry == 0:
        return f"M{x},{y} H{x + w} V{y + h} H{x} Z"
    return (f"M{x + rx},{y} H{x + w - rx} A{rx},{ry} 0 0 1 {x + w},{y + ry} V{y + h - ry} "
            f"A{rx},{ry} 0 0 1 {x + w - rx},{y + h} H{x + rx} A{rx},{ry} 0 0 1 {x},{y + h - ry} "
            f"V{y + ry} A{rx},{ry} 0 0 1 {x + rx},{y} Z")


def _element_rings(node: _Node, m: Matrix, tol: float) -> list[list]:
    tag = node.tag
    a = node.attrs
    if tag == "path":
        return parse_path(a.get("d", ""), m, tol)
    if tag in ("polygon", "polyline"):
        vals = [float(v) for v in _NUM.findall(a.get("points", ""))]
        rest = _NUM.sub("", a.get("points", "")).replace(",", "").strip()
        if rest:
            raise _Fault(f"points: expected numbers, got {rest[:20]!r}")
        if len(vals) % 2:
            raise _Fault(f"points: expected x,y pairs, got an odd count of numbers "
                         f"({len(vals)})")
        return [[_apply(m, vals[k], vals[k + 1]) for k in range(0, len(vals), 2)]]
    # rect
    x = _length(a.get("x"), "x", 0.0)
    y = _length(a.get("y"), "y", 0.0)
    w = _length(a.get("width"), "width")
    h = _length(a.get("height"), "height")
    if w <= 0 or h <= 0:
        raise _Fault(f"the rect has no area (width {w}, height {h})")
    rx_s, ry_s = a.get("rx"), a.get("ry")
    rx = _length(rx_s, "rx", 0.0) if rx_s not in (None, "auto") else None
    ry = _length(ry_s, "ry", 0.0) if ry_s not in (None, "auto") else None
    if rx is None:
        rx = ry or 0.0
    if ry is None:
        ry = rx
    rx, ry = min(abs(rx), w / 2), min(abs(ry), h / 2)
    return parse_path(_rect_path(x, y, w, h, rx, ry), m, tol)


def parse_svg(text: str, source: str = "<input>", tolerance: float = 0.01):
    root = _parse_xml(text, source)
    records: list[PolygonRecord] = []
    notes: list[str] = []
    counts = {"elements": 0}

    def label(node):
        ident = node.attrs.get("id")
        s = f"{source}: <{node.tag}> line {node.line}"
        return s + (f" (id {ident!r})" if ident else "")

    def props(node):
        p = {"element": node.tag, "line": node.line}
        if node.attrs.get("id"):
            p["id"] = node.attrs["id"]
        return p

    def error(node, msg):
        records.append(PolygonRecord(
            as_vertices([]), name=label(node), source=source, index=len(records),
            properties=props(node),
            error=ParseError(f"<{node.tag}>: {msg}", source=source, line=node.line,
                             column=node.col)))

    def visit(node: _Node, m: Matrix):
        if node.tag in _SKIP or _hidden(node):
            return
        try:
            m2 = _mul(m, parse_transform(node.attrs.get("transform", "")))
        except _Fault as exc:
            error(node, str(exc))
            return
        if node.tag in _SHAPES:
            counts["elements"] += 1
            try:
                rings = _element_rings(node, m2, tolerance)
            except _Fault as exc:
                error(node, str(exc))
                return
            rings = [drop_repeats(r) for r in rings]
            dropped = [r for r in rings if len(r) < 3]
            rings = [r for r in rings if len(r) >= 3]
            if dropped:
                notes.append(f"{label(node)}: {len(dropped)} subpath(s) with fewer than 3 "
                             "points skipped")
            # Subpaths inside another subpath of the same element are holes.
            outer = [k for k, r in enumerate(rings)
                     if not any(point_in_ring(r[0], s) for q, s in enumerate(rings) if q != k)]
            holes = {k: 0 for k in outer}
            for k, r in enumerate(rings):
                if k in holes:
                    continue
                host = next((q for q in outer if point_in_ring(r[0], rings[q])), None)
                if host is not None:
                    holes[host] += 1
            for part, k in enumerate(outer):
                name = label(node) + (f" subpath {part}" if len(outer) > 1 else "")
                pr = props(node)
                if len(outer) > 1:
                    pr["subpath"] = part
                records.append(PolygonRecord(as_vertices(rings[k]), name=name, source=source,
                                             index=len(records), holes=holes[k],
                                             properties=pr))
                if holes[k]:
                    notes.append(holes_note(name, holes[k]))
            return
        for child in node.children:
            visit(child, m2)

    visit(root, IDENTITY)
    if not records:
        raise ParseError("no <path>, <polygon>, <polyline> or <rect> element found "
                         "(expected at least one shape)", source=source)
    return records, notes


def read_svg_bytes(data: bytes, source: str, tolerance: float = 0.01, **_):
    if tolerance <= 0 or not math.isfinite(tolerance):
        raise ValueError(f"tolerance must be a positive number, got {tolerance}")
    return parse_svg(decode_text(data, source, "an SVG document"), source, tolerance)


def write_svg(records) -> bytes:
    from xml.sax.saxutils import escape

    pts = [p for r in records for p in r.vertices.tolist()]
    if pts:
        xs, ys = [p[0] for p in pts], [p[1] for p in pts]
        x0, y0, x1, y1 = min(xs), min(ys), max(xs), max(ys)
    else:
        x0 = y0 = 0.0
        x1 = y1 = 1.0
    w, h = max(x1 - x0, 1e-9), max(y1 - y0, 1e-9)
    pad = 0.05 * max(w, h)
    sw = 0.005 * max(w, h)
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{fmt_num(x0 - pad)} '
           f'{fmt_num(y0 - pad)} {fmt_num(w + 2 * pad)} {fmt_num(h + 2 * pad)}">']
    for k, r in enumerate(records):
        p = " ".join(f"{fmt_num(x)},{fmt_num(y)}" for x, y in r.vertices)
        out.append(f'  <polygon id="polygon-{k}" points="{p}" fill="none" stroke="black" '
                   f'stroke-width="{fmt_num(sw)}"><title>{escape(r.name)}</title></polygon>')
    out.append("</svg>")
    return ("\n".join(out) + "\n").encode()


def looks_like_svg(text: str) -> bool:
    head = text.lstrip()[:2048]
    return head.startswith("<") and "<svg" in head
