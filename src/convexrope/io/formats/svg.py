"""SVG: every shape element, read with svgelements after defusedxml (extra ``[svg]``).

* **Safety.** The file is parsed with defusedxml first: entity declarations
  ("billion laughs") and external entities are refused with an error
  naming the line.  svgelements then reads a clean copy written from that
  parse (no DOCTYPE, no entity, only SVG elements), each element tagged
  with its line so that messages name it.
* **Geometry** (svgelements): ``path``, ``polygon``, ``polyline``, ``rect``
  (rounded too), ``circle``, ``ellipse``; ``transform`` of every ancestor,
  ``use``/``defs``/``symbol``, nested ``svg`` viewports, CSS ``<style>``
  and ``style`` attributes, lengths with units (``mm``, ``in``, ``pt``, ...;
  96 px to the inch).  ``display:none`` and the content of ``defs``,
  ``clipPath``, ``mask`` and ``marker`` are not drawn, so not read.
  ``<line>`` encloses nothing (a note counts them).
* **Curves** (cubic and quadratic Bézier, elliptical arcs, rounded
  corners) are flattened so that no point of the curve is farther than
  ``tolerance`` (user units, after transforms) from the chain that replaces
  it; such a part's ``tol`` is the tolerance.
* **Fill rules.** The subpaths of one element are nested; with its
  ``fill-rule`` (``nonzero`` by default, or ``evenodd``) a subpath is an
  outer boundary where the filled region begins, a hole where it ends
  (counted in ``holes``: holes cannot change what is visible or reachable
  from outside), and no boundary where the fill goes on (a same-direction
  subpath inside another under ``nonzero``).
* **Strokes.** A shape with ``fill="none"`` and a stroke is a drawn line,
  not a filled part: it is skipped with a warning, or read as an outline
  with ``strokes=True`` (``--strokes``).  Many tiny shapes (a drawing made
  of separate strokes) give a warning with their count.
* **Units.** Coordinates are the root's user units (the ``viewBox``), y
  down, as in the file.  When the root's ``width`` states a physical size,
  the unit is reported (property ``units``, or ``unit_mm``) and ``units=``
  converts to another.
"""

from __future__ import annotations

import io as _io
import math
import re
from xml.sax.saxutils import escape, quoteattr

import numpy as np

from ...config import MAX_NESTING
from ...errors import require
from ._base import (
    UNITS,
    ParseError,
    PolygonRecord,
    ReadWarning,
    as_vertices,
    decode_text,
    drop_repeats,
    fmt_num,
    holes_note,
)
from ._flatten import Flattening, TooManyPoints, cubic, quad
from ._nesting import ring_area, tree
from ._svgpath import Fault, check_path, check_transform

_SVG_NS = "http://www.w3.org/2000/svg"
_NOT_RENDERED = {"script", "foreignObject", "metadata", "title", "desc"}
_SHAPES = {"path", "polygon", "polyline", "rect", "circle", "ellipse", "line"}
_NUM = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_PX = {"": 1.0, "px": 1.0, "in": 96.0, "cm": 96.0 / 2.54, "mm": 96.0 / 25.4,
       "pt": 96.0 / 72.0, "pc": 16.0, "q": 96.0 / 101.6}

#: A shape is a "tiny fragment" when its size is under this share of the
#: drawing's; at least :data:`FRAGMENTS_WARN` of them give a warning.
FRAGMENT_SHARE = 0.01
FRAGMENTS_WARN = 20


# --------------------------------------------------------------------------
# The document, parsed safely
# --------------------------------------------------------------------------
class _Node:
    __slots__ = ("tag", "prefix", "attrs", "children", "line", "col", "text")

    def __init__(self, tag, prefix, attrs, line, col):
        self.tag = tag
        self.prefix = prefix
        self.attrs = attrs
        self.children = []
        self.line = line
        self.col = col
        self.text = []


def _split(qname: str) -> tuple[str | None, str]:
    if ":" in qname:
        p, n = qname.split(":", 1)
        return p, n
    return None, qname


def _parse_xml(text: str, source: str) -> _Node:
    require("defusedxml.expatreader", "svg", "reading SVG", "defusedxml")
    from xml.sax import SAXParseException
    from xml.sax.handler import ContentHandler
    from xml.sax.xmlreader import InputSource

    import defusedxml
    from defusedxml.expatreader import DefusedExpatParser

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
            prefix, tag = _split(name)
            node = _Node(tag, prefix, dict(attrs.items()), line, col)
            if self.stack:
                self.stack[-1].children.append(node)
            else:
                self.root = node
            self.stack.append(node)

        def characters(self, content):
            if self.stack and self.stack[-1].tag == "style":
                self.stack[-1].text.append(content)

        def endElement(self, name):
            self.stack.pop()

    class Parser(DefusedExpatParser):
        # Entity declarations (internal or external) are refused by
        # forbid_entities, so the only external reference without one is the
        # external DTD subset of a DOCTYPE (context None), which standard SVG
        # files name: accept it without loading anything.
        def defused_external_entity_ref_handler(self, context, base, sysid, pubid):
            if context is None:
                return 1
            return super().defused_external_entity_ref_handler(context, base, sysid, pubid)

    h = Handler()
    parser = Parser(forbid_dtd=False, forbid_entities=True, forbid_external=True)
    parser.setContentHandler(h)
    src = InputSource()
    src.setByteStream(_io.BytesIO(text.encode("utf-8")))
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


def _check(node: _Node) -> None:
    """Raise :class:`Fault` for attributes svgelements would pass over."""
    a = node.attrs
    if a.get("transform"):
        check_transform(a["transform"])
    if node.tag == "path" and a.get("d"):
        a["d"] = check_path(a["d"])
    elif node.tag in ("polygon", "polyline"):
        pts = a.get("points", "")
        rest = _NUM.sub("", pts).replace(",", "").strip()
        if rest:
            raise Fault(f"points: expected numbers, got {rest[:20]!r}")
        n = len(_NUM.findall(pts))
        if n % 2:
            raise Fault(f"points: expected x,y pairs, got an odd count of numbers ({n})")


def _write(root: _Node, on_fault) -> str:
    """The clean copy of the document that svgelements reads: SVG elements
    only (foreign namespaces dropped), unprefixed attributes (and
    ``xlink:href`` as ``href``), each element tagged with its line."""
    out: list[str] = []
    stack = [(root, 0)]
    while stack:
        node, state = stack.pop()
        if state == 1:
            out.append(f"</{node.tag}>")
            continue
        if node.prefix not in (None, "svg") or node.tag in _NOT_RENDERED:
            continue
        try:
            _check(node)
        except Fault as exc:
            on_fault(node, str(exc))
            continue
        attrs = {}
        for k, v in node.attrs.items():
            p, n = _split(k)
            if node is root and k in ("width", "height", "viewBox", "preserveAspectRatio"):
                continue  # coordinates stay in the root's user units, as in the file
            if p is None and not k.startswith("xmlns"):
                attrs[n] = v
            elif p == "xlink" and n == "href":
                attrs.setdefault("href", v)
        attrs["data-cr-line"] = str(node.line)
        attrs["data-cr-col"] = str(node.col)
        attrs["data-cr-tag"] = node.tag
        head = " ".join(f"{k}={quoteattr(v)}" for k, v in attrs.items())
        if node is root:
            head = f'xmlns="{_SVG_NS}" ' + head
        out.append(f"<{node.tag} {head}>")
        if node.text:
            out.append(escape("".join(node.text)))
        stack.append((node, 1))
        for child in reversed(node.children):
            stack.append((child, 0))
    return "".join(out)


# --------------------------------------------------------------------------
# Units of the root
# --------------------------------------------------------------------------
def _px(v: str | None) -> float | None:
    m = re.fullmatch(r"\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*([a-zA-Z%]*)\s*",
                     v or "")
    if m is None or m.group(2).lower() not in _PX:
        return None
    return float(m.group(1)) * _PX[m.group(2).lower()]


def _unit_mm(root: _Node) -> tuple[float | None, bool]:
    """Millimetres per user unit of the root, and whether the file states a
    physical size (a ``width`` with a unit other than px)."""
    width = root.attrs.get("width")
    vb = [float(v) for v in _NUM.findall(root.attrs.get("viewBox", ""))]
    w = _px(width)
    physical = bool(width) and re.search(r"(mm|cm|in|pt|pc|q)\s*$", width.strip(), re.I)
    if len(vb) == 4 and vb[2] > 0:
        if w is None or w <= 0:
            return None, False
        return w * 25.4 / 96.0 / vb[2], bool(physical)
    return 25.4 / 96.0, bool(physical)  # no viewBox: user units are px


def _unit_name(mm: float) -> str | None:
    for name, v in UNITS.items():
        if abs(v - mm) <= 1e-12 * v:
            return name
    return None


# --------------------------------------------------------------------------
# Geometry
# --------------------------------------------------------------------------
def _arc_points(seg, fl: Flattening) -> list:
    """An svgelements ``Arc`` (centre form, after transforms) flattened:
    equal steps of the ellipse's parameter, from the sagitta for a circle,
    from ``max(rx, ry) h^2 / 8 <= tol`` for an ellipse."""
    end = (float(seg.end.x), float(seg.end.y))
    a, b = abs(float(seg.rx)), abs(float(seg.ry))
    sweep = float(seg.sweep)
    c = seg.center
    if not all(math.isfinite(v) for v in (a, b, sweep, float(c.x), float(c.y))) or a == 0 \
            or b == 0 or sweep == 0:
        return [end]  # degenerate or beyond the float range: the chord
    r = max(a, b)
    if abs(a - b) <= 1e-12 * r:
        h = 4.0 * math.asin(math.sqrt(fl.tol / (2.0 * r))) if fl.tol < 2.0 * r else math.pi
    else:
        h = math.sqrt(8.0 * fl.tol / r)
    n = fl.take(abs(sweep) / h if h > 0 else math.inf, "an elliptical arc")
    if n == 1:
        return [end]
    pts = seg.npoint(np.arange(1, n + 1) / n)
    out = [(float(x), float(y)) for x, y in pts[:-1]]
    out.append(end)
    return out


def _subpaths(path, fl: Flattening) -> tuple[list[list], bool]:
    """The subpaths of an svgelements ``Path`` as point lists (each one closed
    implicitly), and whether a curve was flattened."""
    from svgelements import Arc, Close, CubicBezier, Line, Move, QuadraticBezier

    subs: list[list] = []
    cur: list | None = None
    curved = False
    for seg in path:
        if isinstance(seg, Move):
            if cur:
                subs.append(cur)
            cur = [(float(seg.end.x), float(seg.end.y))]
            continue
        if isinstance(seg, Close):
            if cur:
                subs.append(cur)
            cur = None
            continue
        if cur is None:
            cur = [(float(seg.start.x), float(seg.start.y))]
        p0 = cur[-1]
        if isinstance(seg, Line):
            cur.append((float(seg.end.x), float(seg.end.y)))
        elif isinstance(seg, CubicBezier):
            pts = [(float(p.x), float(p.y)) for p in (seg.control1, seg.control2, seg.end)]
            cur += cubic(p0, *pts, fl)
            curved = True
        elif isinstance(seg, QuadraticBezier):
            pts = [(float(p.x), float(p.y)) for p in (seg.control, seg.end)]
            cur += quad(p0, *pts, fl)
            curved = True
        elif isinstance(seg, Arc):
            cur += _arc_points(seg, fl)
            curved = True
    if cur:
        subs.append(cur)
    return subs, curved


def _boundaries(rings: list, evenodd: bool) -> list[tuple[int, list[int]]]:
    """``[(outer, [holes])]`` of one element's subpaths under its fill rule."""
    order, parent, depth = tree(rings)
    wind = [0] * len(rings)
    filled = [False] * len(rings)
    for k in order:  # parents first
        sign = 1 if ring_area(rings[k]) > 0 else -1
        wind[k] = (wind[parent[k]] if parent[k] >= 0 else 0) + sign
        filled[k] = depth[k] % 2 == 0 if evenodd else wind[k] != 0
    parts: dict[int, list[int]] = {}
    owner = [-1] * len(rings)
    for k in order:
        outside = filled[parent[k]] if parent[k] >= 0 else False
        up = owner[parent[k]] if parent[k] >= 0 else -1
        if filled[k] and not outside:
            parts[k] = []
            owner[k] = k
        elif not filled[k] and outside:
            if up >= 0:
                parts[up].append(k)
            owner[k] = -1
        else:
            owner[k] = up
    return [(k, parts[k]) for k in order if k in parts]


def parse_svg(text: str, source: str = "<input>", tolerance: float = 0.01, *,
              strokes: bool = False, units: str | None = None):
    require("svgelements", "svg", "reading SVG", "svgelements")
    import svgelements as se

    root = _parse_xml(text, source)
    fl = Flattening(tolerance, len(text))
    records: list[PolygonRecord] = []
    notes: list = []
    errors: list[tuple[int, PolygonRecord]] = []

    def label(tag, line, ident):
        s = f"{source}: <{tag}> line {line}"
        return s + (f" (id {ident!r})" if ident else "")

    def props(tag, line, ident):
        p = {"element": tag, "line": line}
        if ident:
            p["id"] = ident
        return p

    def fault(node, msg):
        ident = node.attrs.get("id")
        errors.append((node.line or 0, PolygonRecord(
            as_vertices([]), name=label(node.tag, node.line, ident), source=source,
            properties=props(node.tag, node.line, ident),
            error=ParseError(f"<{node.tag}>: {msg}", source=source, line=node.line,
                             column=node.col))))

    clean = _write(root, fault)
    mm, physical = _unit_mm(root)
    factor = 1.0
    if units is not None:
        if mm is None:
            raise ParseError("the SVG does not state its size (the root has a viewBox but no "
                             "width): give --scale instead of --units", source=source)
        factor = mm / UNITS[units.lower()]
    try:
        svg = se.SVG.parse(_io.StringIO(clean), reify=True, ppi=96.0, on_error="ignore")
        elements = list(svg.elements())
    except Exception as exc:  # noqa: BLE001 - svgelements raises many kinds
        raise ParseError(f"cannot read the SVG geometry: {type(exc).__name__}: {exc}",
                         source=source) from None
    stroke_only = []
    lines = invisible = 0
    found: list[tuple[int, PolygonRecord]] = []
    for e in elements:
        if not isinstance(e, se.Shape):
            continue
        tag = e.values.get("data-cr-tag", type(e).__name__.lower())
        line = int(e.values.get("data-cr-line", 0) or 0)
        col = int(e.values.get("data-cr-col", 0) or 0)
        ident = e.values.get("id") or None
        if tag not in _SHAPES:  # a shape svgelements made of another element
            tag = type(e).__name__.lower()
        if tag == "line" or isinstance(e, se.SimpleLine):
            lines += 1
            continue
        fill = e.fill is not None and e.fill.value is not None
        stroke = e.stroke is not None and e.stroke.value is not None
        if not fill:
            if not stroke:
                invisible += 1
                continue
            if not strokes:
                stroke_only.append(label(tag, line, ident))
                continue
        evenodd = str(e.values.get("fill-rule", "nonzero")).strip().lower() == "evenodd"
        try:
            path = abs(se.Path(e))
            subs, curved = _subpaths(path, fl)
        except TooManyPoints as exc:
            found.append((line, PolygonRecord(
                as_vertices([]), name=label(tag, line, ident), source=source,
                properties=props(tag, line, ident),
                error=ParseError(f"<{tag}>: {exc}", source=source, line=line, column=col))))
            continue
        except Exception as exc:  # noqa: BLE001 - svgelements on odd geometry
            found.append((line, PolygonRecord(
                as_vertices([]), name=label(tag, line, ident), source=source,
                properties=props(tag, line, ident),
                error=ParseError(f"<{tag}>: cannot read its geometry: {exc}", source=source,
                                 line=line, column=col))))
            continue
        rings = [drop_repeats(r) for r in subs]
        short = sum(1 for r in rings if len(r) < 3)
        rings = [r for r in rings if len(r) >= 3 and ring_area(r) != 0]
        if short:
            notes.append(f"{label(tag, line, ident)}: {short} subpath(s) with fewer than 3 "
                         "points skipped")
        parts = _boundaries(rings, evenodd) if rings else []
        parts.sort(key=lambda t: t[0])  # in the order of the path data
        for k, (outer, holes) in enumerate(parts):
            name = label(tag, line, ident) + (f" subpath {k}" if len(parts) > 1 else "")
            pr = props(tag, line, ident)
            if len(parts) > 1:
                pr["subpath"] = k
            if not fill:
                pr["stroke"] = True
            if mm is not None and physical:
                unit = units.lower() if units is not None else _unit_name(mm)
                if unit is not None:
                    pr["units"] = unit
                else:
                    pr["unit_mm"] = mm
            v = as_vertices(rings[outer])
            found.append((line, PolygonRecord(
                v * factor if factor != 1.0 else v, name=name, source=source, holes=len(holes),
                properties=pr, tol=(tolerance if curved else 0.0) * factor)))
            if holes:
                notes.append(holes_note(name, len(holes)))
    found += errors
    found.sort(key=lambda t: t[0])
    records = [r for _, r in found]
    for k, r in enumerate(records):
        r.index = k
    _tell(records, notes, source, stroke_only, lines, invisible, strokes)
    if units is not None:
        notes.append(f"{source}: user units ({fmt_num(mm)} mm each) converted to "
                     f"{units.lower()} (x {fmt_num(factor)})")
    if not records:
        why = ("; ".join(n.split(": ", 1)[-1] for n in notes if n.startswith(source))
               or "expected at least one filled shape")
        raise ParseError(f"no shape to read: {why}", source=source)
    return records, notes


def _tell(records, notes, source, stroke_only, lines, invisible, strokes) -> None:
    if stroke_only:
        first = ", ".join(s.split(": ", 1)[-1] for s in stroke_only[:3])
        notes.append(ReadWarning(
            f"{source}: {len(stroke_only)} shape(s) have a stroke but no fill ({first}"
            f"{', ...' if len(stroke_only) > 3 else ''}): drawn lines, not filled parts, so "
            "skipped; --strokes (strokes=True) reads them as outlines"))
    if lines:
        notes.append(f"{source}: {lines} <line> element(s) skipped (a line encloses nothing)")
    if invisible:
        notes.append(f"{source}: {invisible} shape(s) with neither fill nor stroke skipped")
    ok = [r for r in records if r.error is None]
    if len(ok) >= FRAGMENTS_WARN:
        lo = np.min([r.vertices.min(axis=0) for r in ok], axis=0)
        hi = np.max([r.vertices.max(axis=0) for r in ok], axis=0)
        size = float(np.hypot(*(hi - lo)))
        tiny = sum(1 for r in ok
                   if np.hypot(*(r.vertices.max(axis=0) - r.vertices.min(axis=0)))
                   < FRAGMENT_SHARE * size)
        if tiny >= FRAGMENTS_WARN:
            notes.append(ReadWarning(
                f"{source}: {tiny} of {len(ok)} shapes are tiny fragments (under "
                f"{FRAGMENT_SHARE:.0%} of the drawing's size): the drawing is likely made of "
                "separate strokes or pieces (a CAD export?), each read as a part of its own"))


def read_svg_bytes(data: bytes, source: str, tolerance: float = 0.01, *,
                   strokes: bool = False, units: str | None = None, **_):
    if tolerance <= 0 or not math.isfinite(tolerance):
        raise ValueError(f"tolerance must be a positive number, got {tolerance}")
    if units is not None and units.lower() not in UNITS:
        raise ValueError(f"unknown unit {units!r}: known units are {', '.join(UNITS)}")
    return parse_svg(decode_text(data, source, "an SVG document"), source, tolerance,
                     strokes=strokes, units=units)


def write_svg(records) -> bytes:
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
        out.append(f'  <polygon id="polygon-{k}" points="{p}" fill="#ddd" stroke="black" '
                   f'stroke-width="{fmt_num(sw)}"><title>{escape(r.name)}</title></polygon>')
    out.append("</svg>")
    return ("\n".join(out) + "\n").encode()


def looks_like_svg(text: str) -> bool:
    head = text.lstrip()[:2048]
    return head.startswith("<") and "<svg" in head
