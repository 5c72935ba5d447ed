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

from ...config import MAX_NESTING
from ...core.rings import point_in_ring
from ...errors import require
from ._base import (
    ParseError,
    PolygonRecord,
    as_vertices,
    decode_text,
    drop_repeats,
    fmt_num,
    holes_note,
)
from ._flatten import TooManyPoints
from ._svgpath import (
    _NUM,
    IDENTITY,
    Flattening,
    Matrix,
    _apply,
    _Fault,
    _mul,
    parse_path,
    parse_transform,
)

_SKIP = {"defs", "clipPath", "mask", "symbol", "pattern", "marker", "metadata", "title",
         "desc", "style", "script", "foreignObject", "linearGradient", "radialGradient",
         "filter"}
_SHAPES = {"path", "polygon", "polyline", "rect"}

_UNITS = {"": 1.0, "px": 1.0, "in": 96.0, "cm": 96.0 / 2.54, "mm": 96.0 / 25.4,
          "pt": 96.0 / 72.0, "pc": 16.0, "q": 96.0 / 101.6}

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
    require("defusedxml.expatreader", "svg", "reading SVG", "defusedxml")
    from xml.sax import SAXParseException
    from xml.sax.handler import ContentHandler

    import defusedxml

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
            if len(self.stack) >= MAX_NESTING:
                raise ParseError(f"elements nest deeper than {MAX_NESTING} levels",
                                 source=source, line=line, column=col)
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
    except LookupError as exc:  # the XML declaration names an unknown encoding
        raise ParseError(f"invalid XML: {exc} (expected an SVG document in UTF-8)",
                         source=source, line=1) from None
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
    # after defusedxml's own refusals, which are ValueErrors too
    except ValueError as exc:  # expat: the declaration names a multi-byte encoding (UTF-7)
        raise ParseError(f"invalid XML: {exc} (expected an SVG document in UTF-8)",
                         source=source, line=1) from None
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


def _element_rings(node: _Node, m: Matrix, fl: Flattening) -> list[list]:
    tag = node.tag
    a = node.attrs
    if tag == "path":
        return parse_path(a.get("d", ""), m, fl)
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
    return parse_path(_rect_path(x, y, w, h, rx, ry), m, fl)


def parse_svg(text: str, source: str = "<input>", tolerance: float = 0.01):
    root = _parse_xml(text, source)
    fl = Flattening(tolerance, len(text))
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
            budget = fl.left
            try:
                rings = _element_rings(node, m2, fl)
            except (_Fault, TooManyPoints) as exc:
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
                                             properties=pr,
                                             tol=fl.tol if fl.left < budget else 0.0))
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
