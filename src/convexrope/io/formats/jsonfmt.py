"""JSON and GeoJSON readers and writers.

Structure errors (a vertex that is not a pair of numbers, an unknown GeoJSON
type, ...) name the line and column of the JSON array or object at fault and
its JSON path (``$.features[2].geometry.coordinates[0]``).  To find those
positions the text is parsed a second time, only when something is wrong,
with a decoder that remembers where each array and object starts.
"""

from __future__ import annotations

import json
import json.decoder
import json.scanner
import re

from ...config import MAX_NESTING
from ..documents import dumps, polygons_document
from ._base import (
    ParseError,
    PolygonRecord,
    as_vertices,
    decode_text,
    exact_float,
    holes_note,
    line_col,
)

GEOJSON_GEOMETRIES = (
    "Point", "MultiPoint", "LineString", "MultiLineString", "Polygon", "MultiPolygon",
    "GeometryCollection",
)
GEOJSON_TYPES = (*GEOJSON_GEOMETRIES, "Feature", "FeatureCollection")



class _PList(list):
    pos = None


class _PDict(dict):
    pos = None


def _positional_loads(text: str):
    """json.loads whose arrays and objects carry ``.pos`` (character offset)."""
    dec = json.JSONDecoder()

    def parse_array(s_and_end, scan_once):
        values, end = json.decoder.JSONArray(s_and_end, scan_once)
        out = _PList(values)
        out.pos = s_and_end[1] - 1
        return out, end

    def parse_object(s_and_end, strict, scan_once, object_hook, object_pairs_hook, memo=None):
        obj, end = json.decoder.JSONObject(s_and_end, strict, scan_once, None, None, memo)
        out = _PDict(obj)
        out.pos = s_and_end[1] - 1
        return out, end

    dec.parse_array = parse_array
    dec.parse_object = parse_object
    dec.scan_once = json.scanner.py_make_scanner(dec)
    return dec.decode(text)


def load_json(data: bytes, source: str, expected: str = "JSON"):
    """(text, value) of a JSON file; syntax errors name line and column."""
    text = decode_text(data, source, expected)
    try:
        value = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ParseError(
            f"invalid JSON: {exc.msg} (expected {expected})",
            source=source, line=exc.lineno, column=exc.colno,
        ) from None
    except RecursionError:
        raise _too_deep(text, source) from None
    return text, value


_STRUCTURE = re.compile(r'"(?:[^"\\]|\\.)*"|[\[\]{}]')


def _too_deep(text: str, source: str) -> ParseError:
    """The error for JSON nested past :data:`~convexrope.config.MAX_NESTING`,
    at the bracket that passes it (strings skipped)."""
    depth = 0
    for m in _STRUCTURE.finditer(text):
        c = m.group()
        if c in "[{":
            depth += 1
            if depth > MAX_NESTING:
                line, col = line_col(text, m.start())
                return ParseError(f"arrays and objects nest deeper than {MAX_NESTING} levels",
                                  source=source, line=line, column=col)
        elif c in "]}":
            depth -= 1
    return ParseError(f"arrays and objects nest deeper than {MAX_NESTING} levels",
                      source=source)


def _path_str(path) -> str:
    out = "$"
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else f".{p}"
    return out


class _Walker:
    """Turns parsed JSON into polygon records; collects per-polygon errors."""

    def __init__(self, text: str, source: str):
        self.text = text
        self.source = source
        self.records: list[PolygonRecord] = []
        self.notes: list[str] = []
        self.failed = False

    # -- errors ------------------------------------------------------------
    def error(self, node, path, msg: str) -> ParseError:
        self.failed = True
        pos = getattr(node, "pos", None)
        line, col = line_col(self.text, pos) if pos is not None else (None, None)
        return ParseError(f"{msg} (at {_path_str(path)})", source=self.source, line=line,
                          column=col)

    def add(self, rows, name, holes=0, props=None):
        self.records.append(PolygonRecord(
            as_vertices(rows), name=name, source=self.source, index=len(self.records),
            holes=holes, properties=props or {},
        ))
        if holes:
            self.notes.append(holes_note(name, holes))

    def add_error(self, name, exc, props=None):
        self.records.append(PolygonRecord(
            as_vertices([]), name=name, source=self.source, index=len(self.records),
            properties=props or {}, error=exc,
        ))

    # -- shapes ------------------------------------------------------------
    def position(self, node, parent, path, what="vertex", exact2=True):
        if not isinstance(node, list):
            raise self.error(parent, path, f"expected a {what} [x, y], got {_kind(node)}")
        ok = len(node) == 2 if exact2 else len(node) >= 2
        if not ok or not all(_is_num(v) for v in node[:2]) or not all(_is_num(v) for v in node):
            want = "[x, y]" if exact2 else "[x, y] or [x, y, z]"
            raise self.error(node, path, f"expected a {what} {want} of numbers, got "
                             f"{json.dumps(node)[:60]}")
        try:
            return (exact_float(node[0]), exact_float(node[1]))
        except ValueError as exc:
            raise self.error(node, path, str(exc)) from None

    def ring(self, node, path, exact2=True, min_len=3):
        if not isinstance(node, list):
            raise self.error(None, path, f"expected a list of vertices, got {_kind(node)}")
        rows = [self.position(p, node, (*path, k), exact2=exact2) for k, p in enumerate(node)]
        if len(rows) < min_len:
            raise self.error(node, path, f"expected at least {min_len} vertices, got {len(rows)}")
        return rows

    # -- plain JSON ----------------------------------------------------------
    def plain(self, value):
        path = ()
        if isinstance(value, dict):
            if isinstance(value.get("type"), str) and "results" not in value:
                return self.geojson(value, path)
            if "results" in value and isinstance(value["results"], list):
                return self.document(value)
            if "vertices" in value:
                return self.one(value, path, self.source, 0)
            if "polygons" in value:
                polys = value["polygons"]
                if not isinstance(polys, list):
                    raise self.error(value, ("polygons",), "expected a list of polygons")
                for k, p in enumerate(polys):
                    self.one(p, ("polygons", k), f"{self.source}: polygon {k}", k)
                return
            raise self.error(value, path, "expected a list of [x, y] pairs, an object with "
                             "'vertices' or 'polygons', or GeoJSON")
        if isinstance(value, list):
            if value and isinstance(value[0], (list, dict)) and _depth(value) >= 3:
                for k, p in enumerate(value):
                    self.one(p, (k,), f"{self.source}: polygon {k}", k)
                return
            if value and isinstance(value[0], dict):
                for k, p in enumerate(value):
                    self.one(p, (k,), f"{self.source}: polygon {k}", k)
                return
            self.add(self.ring(value, path), self.source)
            return
        raise self.error(None, path, f"expected a list of [x, y] pairs, got {_kind(value)}")

    def one(self, node, path, name, k):
        props = {"polygon": k}
        try:
            if isinstance(node, dict):
                if "vertices" not in node:
                    raise self.error(node, path, "expected an object with 'vertices'")
                if isinstance(node.get("name"), str):
                    name = f"{self.source}: {node['name']}"
                    props["name"] = node["name"]
                self.add(self.ring(node["vertices"], (*path, "vertices")), name, props=props)
            else:
                self.add(self.ring(node, path), name, props=props)
        except ParseError as exc:
            self.add_error(name, exc, props)

    def document(self, value):
        """A convexrope JSON document (any kind): each result's polygon."""
        for k, res in enumerate(value["results"]):
            path = ("results", k)
            if not isinstance(res, dict):
                raise self.error(value["results"], path, "expected a result object")
            name = res.get("name") if isinstance(res.get("name"), str) else f"result {k}"
            poly = res.get("polygon")
            props = res.get("properties") if isinstance(res.get("properties"), dict) else {}
            if poly is None:
                self.notes.append(f"{name}: no polygon in this result (it failed to read)")
                continue
            try:
                if not isinstance(poly, dict) or "vertices" not in poly:
                    raise self.error(poly, (*path, "polygon"), "expected {'vertices': [...]}")
                self.add(self.ring(poly["vertices"], (*path, "polygon", "vertices")), name,
                         props=dict(props))
            except ParseError as exc:
                self.add_error(name, exc, dict(props))

    # -- GeoJSON -------------------------------------------------------------
    def geojson(self, value, path=()):
        t = value.get("type") if isinstance(value, dict) else None
        if t not in GEOJSON_TYPES:
            raise self.error(value, path, f"expected a GeoJSON object with 'type' one of "
                             f"{', '.join(GEOJSON_TYPES)}, got {t!r}")
        if t == "FeatureCollection":
            feats = value.get("features")
            if not isinstance(feats, list):
                raise self.error(value, path, "a FeatureCollection needs a 'features' list")
            for k, f in enumerate(feats):
                self.feature(f, (*path, "features", k), k)
        elif t == "Feature":
            self.feature(value, path, 0)
        else:
            self.geometry(value, path, self.source, {})

    def feature(self, f, path, k):
        name = f"{self.source}: feature {k}"
        if not isinstance(f, dict) or f.get("type") != "Feature":
            self.add_error(name, self.error(f if isinstance(f, dict) else None, path,
                                            "expected a GeoJSON Feature"))
            return
        props = dict(f.get("properties") or {}) if isinstance(f.get("properties"), dict) else {}
        props["feature"] = k
        if "id" in f and isinstance(f["id"], (str, int, float)):
            name += f" (id {f['id']!r})"
            props["id"] = f["id"]
        g = f.get("geometry")
        if g is None:
            self.notes.append(f"{name}: no geometry; skipped")
            return
        self.geometry(g, (*path, "geometry"), name, props)

    def geometry(self, g, path, name, props, depth=0):
        if not isinstance(g, dict) or g.get("type") not in GEOJSON_GEOMETRIES:
            got = g.get("type") if isinstance(g, dict) else _kind(g)
            self.add_error(name, self.error(g if isinstance(g, dict) else None, path,
                                            f"expected a GeoJSON geometry, got {got!r}"), props)
            return
        t = g["type"]
        if t == "GeometryCollection":
            geoms = g.get("geometries")
            if not isinstance(geoms, list):
                self.add_error(name, self.error(g, path, "a GeometryCollection needs a "
                                                "'geometries' list"), props)
                return
            if depth >= MAX_NESTING:
                self.add_error(name, self.error(g, path, "GeometryCollections nest deeper "
                                                f"than {MAX_NESTING} levels"), props)
                return
            for k, sub in enumerate(geoms):
                self.geometry(sub, (*path, "geometries", k), f"{name} geometry {k}",
                              {**props, "geometry": k}, depth + 1)
            return
        if t not in ("Polygon", "MultiPolygon"):
            self.add_error(name, self.error(g, path, f"geometry type {t!r} is not a polygon "
                                            "(expected Polygon or MultiPolygon)"), props)
            return
        coords = g.get("coordinates")
        cpath = (*path, "coordinates")
        if t == "Polygon":
            self.polygon(coords, cpath, g, name, props)
        else:
            if not isinstance(coords, list):
                self.add_error(name, self.error(g, cpath, "expected a list of polygons"), props)
                return
            if not coords:
                self.notes.append(f"{name}: empty MultiPolygon; skipped")
            for k, part in enumerate(coords):
                self.polygon(part, (*cpath, k), coords, f"{name} part {k}",
                             {**props, "part": k})

    def polygon(self, coords, path, parent, name, props):
        try:
            if not isinstance(coords, list):
                raise self.error(parent, path, "expected a list of rings")
            if not coords:
                raise self.error(coords, path, "the Polygon is empty (no rings)")
            outer = self.ring(coords[0], (*path, 0), exact2=False, min_len=3)
            for k, hole in enumerate(coords[1:], start=1):
                self.ring(hole, (*path, k), exact2=False, min_len=3)
        except ParseError as exc:
            self.add_error(name, exc, props)
            return
        self.add(outer, name, holes=len(coords) - 1, props=props)


def _is_num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _kind(v) -> str:
    if isinstance(v, dict):
        return "an object"
    if isinstance(v, list):
        return "a list"
    if isinstance(v, str):
        return "a string"
    if isinstance(v, bool):
        return "a boolean"
    if v is None:
        return "null"
    return "a number"


def _depth(v) -> int:
    d = 0
    while isinstance(v, list) and v:
        d += 1
        v = v[0]
    if isinstance(v, dict):
        d += 2
    return d


def _walk(data: bytes, source: str, method: str, expected: str):
    text, value = load_json(data, source, expected)
    w = _Walker(text, source)
    try:
        getattr(w, method)(value)
    except ParseError:
        pass
    if not w.failed:
        return w.records, w.notes
    # Something is wrong: walk again on a tree that knows positions.
    w = _Walker(text, source)
    try:
        tree = _positional_loads(text)
    except RecursionError:  # the pure-Python scanner nests deeper per level
        raise _too_deep(text, source) from None
    getattr(w, method)(tree)
    return w.records, w.notes


def read_json_bytes(data: bytes, source: str, **_):
    return _walk(data, source, "plain", "a list of [x, y] pairs or {\"vertices\": ...}")


def read_geojson_bytes(data: bytes, source: str, **_):
    return _walk(data, source, "geojson", "GeoJSON")


def _ring_list(rec, close: bool):
    rows = [[float(x), float(y)] for x, y in rec.vertices]
    if close and rows and rows[0] != rows[-1]:
        rows.append(list(rows[0]))
    return rows


def write_json(records) -> bytes:
    return (dumps(polygons_document(records)) + "\n").encode()


def write_geojson(records) -> bytes:
    feats = []
    for rec in records:
        props = {"name": rec.name}
        feats.append({"type": "Feature", "properties": props,
                      "geometry": {"type": "Polygon", "coordinates": [_ring_list(rec, True)]}})
    doc = {"type": "FeatureCollection", "features": feats}
    return (json.dumps(doc) + "\n").encode()


def json_kind(text: str) -> str | None:
    """'geojson' or 'json' when ``text`` looks like JSON, else None."""
    s = text.lstrip()
    if not s or s[0] not in "[{":
        return None
    head = s[:4096]
    if s[0] == "{" and '"type"' in head and any(f'"{t}"' in head for t in GEOJSON_TYPES) \
            and '"results"' not in head:
        return "geojson"
    return "json"
