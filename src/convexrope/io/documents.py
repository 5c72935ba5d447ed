"""The versioned JSON documents of convexrope (schema: ``schema/convexrope.schema.json``).

Every JSON the command line prints is one *document*::

    {"schema_version": "1.0",
     "kind": "ropes" | "grasps" | "demo" | "polygons" | "formats" | "mesh" | "image"
             | "batch",
     "convexrope_version": "...", ...}

Polygon documents (``polygons``, ``ropes``, ``grasps``, ``demo``) hold
``"results": [ {one result per polygon}, ... ]``.  A result names the polygon
(``index``, ``name``, ``source``, ``format``, ``properties``), holds it
(``polygon``: ``vertices``, ``n``, ``holes_ignored``) and either the analysis
(``ropes``, ``grasps``) or an ``error`` (``type``, ``message``, ``line``,
``column``, ``offset``).  ``formats`` lists the file formats (``formats``,
``units``).

Part documents have no ``results``:

* ``mesh`` (``convexrope mesh``, :meth:`convexrope.parts.mesh.MeshAnalysis.to_dict`):
  ``mesh`` (source, faces, vertices, watertight, bounds, area, volume,
  units), ``mode``, ``frame_convention``, ``planes`` (each: ``label``,
  ``origin``, ``u``, ``v``, ``normal``, ``offset`` and the 4x4 plane-to-world
  ``matrix``), ``extrusion`` (or ``null``), ``options`` (with the
  ``gripper``), ``warnings``, ``sections`` (each: its plane, ``polygon`` in
  the plane's 2D frame, ``polygon_3d``, ``holes``, ``area``, ``extrusion``,
  the ``ropes`` record of a ``ropes`` result and its ``grasps`` lifted to
  3D) and ``grasps``: every lifted grasp of every section, best first, with
  its ``rank``.  A lifted grasp has ``pose``, the 4x4 gripper pose (columns:
  closing axis, approach x closing, approach, grasp point; last row
  ``[0, 0, 0, 1]``), ``width``, 3D points and vectors, and ``grasp_2d``: the
  planar grasp record of a ``grasps`` result.
* ``image`` (``convexrope image``, :meth:`convexrope.parts.image.ImageAnalysis.to_dict`):
  ``source``, ``shape`` ([rows, cols]), ``coordinates``, ``scale``, ``unit``,
  ``segmentation``, ``options`` (with the ``gripper``), ``warnings`` and
  ``contours`` (each: ``polygon`` in output units, ``polygon_px``,
  simplification and piece facts, ``visible``, the ``ropes`` record and the
  planar ``grasps`` records).

Conventions: arrays are per vertex in the caller's numbering (for a section
or contour: its own numbering); ``null`` is an absent value (a hidden
vertex's arc, a ray that escapes); an infinite number is the string ``"inf"``
(``"-inf"``), since JSON has no infinity.

:func:`from_json` reads a document back: the polygons, re-analysed.

Large documents are written as a stream: :func:`ropes_record` and
:func:`result_base` with ``lazy=True`` keep the per-vertex arrays as
:class:`Column` (numpy arrays and their encoding rule), and
:func:`write_json` / :func:`iter_json` encode them by :data:`CHUNK_ROWS`
items, to exactly the text of :func:`dumps` of the lists (``json.dumps``,
any ``indent``).  The numbers of a chunk go through orjson when it is
installed, their notation then made Python's (see :func:`_python_floats`).

Why one file: this module is the one place where the documents' values are
encoded and decoded (NaN, the infinities, the gripper, the per-vertex
columns); the streamed writer and the records share those rules, and apart
they would each need the other's.
"""

from __future__ import annotations

import json
import math
from functools import lru_cache

import numpy as np

try:  # a fast encoder of the numbers of large arrays (its text is checked to be Python's)
    import orjson as _orjson
except ImportError:  # pragma: no cover - then json alone, to the same text
    _orjson = None

from .._version import __version__

SCHEMA_VERSION = "1.0"
SCHEMA_FILE = "convexrope.schema.json"
SCHEMA_ID = "urn:convexrope:schema:1.0"
KINDS = ("polygons", "ropes", "grasps", "demo", "formats", "mesh", "image", "batch")
#: The kinds whose documents hold ``results`` (one per polygon).
RESULT_KINDS = ("polygons", "ropes", "grasps", "demo")


def jsonable(obj):
    """``obj`` with numpy values as Python ones, tuples as lists, NaN as
    ``None`` and infinities as ``"inf"`` / ``"-inf"``."""
    if isinstance(obj, Column):
        return obj.tolist()
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return jsonable(obj.tolist())
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return number(obj)
    if obj is None or isinstance(obj, str):
        return obj
    if hasattr(obj, "tolist"):
        return jsonable(obj.tolist())
    raise TypeError(f"cannot convert {type(obj).__name__} to JSON")


def dumps(doc, indent: int | None = None) -> str:
    """JSON text of ``doc`` (made :func:`jsonable`; strict: no NaN/Infinity).
    ``doc`` may hold :class:`Column` arrays: the text is that of their lists."""
    return "".join(iter_json(doc, indent))


def number(v):
    """One number as JSON: ``None`` for NaN, ``"inf"``/``"-inf"`` for the
    infinities, else a Python float (the only place where they are encoded).

    >>> number(float("inf")), number(float("nan")), number(2)
    ('inf', None, 2.0)
    """
    v = float(v)
    if v != v:
        return None
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return v


def parse_number(v: str | float | None) -> float:
    """A number read back from JSON: the inverse of :func:`number` (the only
    place where ``"inf"`` and ``null`` are decoded).

    >>> parse_number("inf"), parse_number(None), parse_number(1)
    (inf, nan, 1.0)
    """
    if v is None:
        return math.nan
    if v == "inf":
        return math.inf
    if v == "-inf":
        return -math.inf
    return float(v)


# --------------------------------------------------------------------------
# Streamed writing: large per-vertex arrays chunk by chunk
# --------------------------------------------------------------------------
#: Items of a :class:`Column` encoded at once by :func:`iter_json`.
CHUNK_ROWS = 1 << 12

#: :func:`write_json` passes text on in pieces of about this many characters.
WRITE_CHARS = 1 << 20

_COLUMN_KINDS = ("int", "bool", "number", "pairs", "points")


class _Raw:
    """An item whose ``repr`` is its JSON text (inside ``repr`` of a list)."""

    __slots__ = ("text",)

    def __init__(self, text: str):
        self.text = text

    def __repr__(self) -> str:
        return self.text


_NULL, _INF, _NINF = _Raw("null"), _Raw('"inf"'), _Raw('"-inf"')


class Column:
    """A per-vertex array of a document kept as numpy, for :func:`iter_json`
    and :func:`write_json` to encode chunk by chunk.

    Its text is that of :meth:`tolist` (what :func:`jsonable` makes of it),
    so a document reads back the same whether its arrays are lists or
    columns.

    Parameters
    ----------
    values : array
        One value per vertex: shape (n,) or, for ``pairs`` and ``points``,
        (n, 2).
    kind : {'int', 'bool', 'number', 'pairs', 'points'}
        ``int``: integers; ``bool``: ``true``/``false``; ``number``: floats
        by :func:`number` (NaN ``null``, infinities ``"inf"``); ``pairs``:
        ``[x, y]``, each by :func:`number`; ``points``: ``[x, y]`` or
        ``null`` for a row with a NaN (an absent point).
    """

    __slots__ = ("values", "kind")

    def __init__(self, values, kind: str):
        if kind not in _COLUMN_KINDS:
            raise ValueError(f"unknown column kind {kind!r}")
        self.values = np.asarray(values)
        self.kind = kind

    def __len__(self) -> int:
        return len(self.values)

    def __repr__(self) -> str:
        return f"Column({self.kind}, n={len(self)})"

    def tolist(self) -> list:
        """The values as the JSON-ready list (what :func:`jsonable` gives)."""
        if self.kind in ("int", "bool"):
            return self.values.tolist()
        if self.kind == "points":
            return jsonable(_pts(self.values))
        return jsonable(self.values.astype(float).tolist())

    def _items(self, a, raw: bool) -> list:
        """Chunk ``a`` as a JSON-ready list: NaN ``None``, infinities
        ``"inf"``; with ``raw`` those as items whose ``repr`` is their text
        (booleans then as ``"true"``/``"false"``)."""
        kind = self.kind
        if kind == "bool":
            return list(map(_BOOL_TEXT.__getitem__, a.tolist())) if raw else a.tolist()
        if kind == "int":
            return a.tolist()
        null, inf, ninf = (_NULL, _INF, _NINF) if raw else (None, "inf", "-inf")
        a = a.astype(float, copy=False)
        items = a.tolist()

        def special(v):
            return null if v != v else (inf if v > 0 else ninf)

        if kind == "number":
            for i in np.flatnonzero(~np.isfinite(a)).tolist():
                items[i] = special(items[i])
            return items
        bad = ~np.isfinite(a)
        if kind == "points":
            for i in np.flatnonzero(np.isnan(a).any(axis=1)).tolist():
                items[i] = null
                bad[i] = False
        for i, k in np.argwhere(bad).tolist():
            items[i][k] = special(items[i][k])
        return items

    def _compact(self, a) -> str:
        """Chunk ``a`` as JSON items joined by ``", "`` (no brackets)."""
        if _orjson is not None and self.kind in ("int", "bool"):
            data = _orjson.dumps(np.ascontiguousarray(a), option=_orjson.OPT_SERIALIZE_NUMPY)
            return data[1:-1].replace(b",", b", ").decode("ascii")
        if _orjson is not None:
            fin = np.isfinite(a)
            if not (np.abs(a[fin]) >= 1e16).any():  # else Python's exponents: json below
                if fin.all():
                    data = _orjson.dumps(np.ascontiguousarray(a),
                                         option=_orjson.OPT_SERIALIZE_NUMPY)
                else:
                    data = _orjson.dumps(self._items(a, False))
                return _python_floats(data)[1:-1].replace(b",", b", ").decode("ascii")
        return json.dumps(self._items(a, False), allow_nan=False)[1:-1]

    def iter_text(self, indent: int | None = None, level: int = 0):
        """The JSON text of the column as it stands at nesting ``level``, in
        pieces of :data:`CHUNK_ROWS` items."""
        n = len(self.values)
        if n == 0:
            yield "[]"
            return
        pad1 = None if indent is None else "\n" + " " * (indent * (level + 1))
        yield "[" if pad1 is None else "[" + pad1
        sep = ", " if pad1 is None else "," + pad1
        pairs = self.kind in ("pairs", "points")
        if pad1 is not None and pairs:
            pad2 = "\n" + " " * (indent * (level + 2))
            row = "[" + pad2 + "%r," + pad2 + "%r" + pad1 + "]"
        for start in range(0, n, CHUNK_ROWS):
            chunk = self.values[start:start + CHUNK_ROWS]
            if start:
                yield sep
            if pad1 is None:
                yield self._compact(chunk)
                continue
            items = self._items(chunk, True)
            if self.kind == "bool":
                yield sep.join(items)
            elif pairs:
                yield sep.join([row % tuple(p) if isinstance(p, list) else repr(p)
                                for p in items])
            else:  # numbers: no item's text has ", "
                yield repr(items)[1:-1].replace(", ", sep)
        yield "]" if pad1 is None else "\n" + " " * (indent * level) + "]"


def _python_floats(data: bytes) -> bytes:
    """orjson's compact text ``data`` of numbers below 1e16 with every float
    as ``json.dumps`` writes it.

    Both write the shortest digits that read back; they differ only in the
    notation of some numbers: orjson's exponents (``1e-7``, Python
    ``1e-07``) and its fixed notation below 1e-4 (``0.00001``, Python
    ``1e-05``).  Every number with an ``e`` or a ``0.0000`` is written
    again by ``float.__repr__`` (a no-op where they agree)."""
    if b"e" not in data and b"0.0000" not in data:
        return data
    spans = set()
    for mark in (b"e", b"0.0000"):
        i = data.find(mark)
        while i >= 0:
            start = max(data.rfind(b",", 0, i), data.rfind(b"[", 0, i)) + 1
            ends = [k for k in (data.find(b",", i), data.find(b"]", i)) if k >= 0]
            stop = min(ends) if ends else len(data)
            spans.add((start, stop))
            i = data.find(mark, stop)
    out, pos = [], 0
    for start, stop in sorted(spans):
        out += [data[pos:start], repr(float(data[start:stop])).encode("ascii")]
        pos = stop
    out.append(data[pos:])
    return b"".join(out)


_BOOL_TEXT = ("false", "true")


def _has_column(obj) -> bool:
    if isinstance(obj, Column):
        return True
    if isinstance(obj, dict):
        return any(_has_column(v) for v in obj.values())
    if isinstance(obj, (list, tuple)):
        return any(_has_column(v) for v in obj)
    return False


def _iter(obj, indent, level, lazy):
    if isinstance(obj, Column):
        yield from obj.iter_text(indent, level)
        return
    if not lazy:
        text = json.dumps(jsonable(obj), indent=indent, allow_nan=False)
        if indent is not None and level:
            text = text.replace("\n", "\n" + " " * (indent * level))
        yield text
        return
    pad = None if indent is None else "\n" + " " * (indent * (level + 1))
    sep = ", " if pad is None else "," + pad
    if isinstance(obj, dict):
        items = [(json.dumps(str(k)) + ": ", v) for k, v in obj.items()]
        yield "{" if pad is None else "{" + pad
        close = "}"
    else:
        items = [("", v) for v in obj]
        yield "[" if pad is None else "[" + pad
        close = "]"
    for k, (key, v) in enumerate(items):
        yield sep + key if k else key
        yield from _iter(v, indent, level + 1, _has_column(v))
    yield close if pad is None else "\n" + " " * (indent * level) + close


def iter_json(doc, indent: int | None = None):
    """The text of :func:`dumps` in pieces: a :class:`Column` of ``doc`` by
    :data:`CHUNK_ROWS` items, so that the whole text of a large document is
    never in memory at once.  The pieces join to exactly ``json.dumps`` of
    :func:`jsonable` of ``doc`` (``indent`` as there).

    >>> "".join(iter_json({"a": Column(np.array([1.5, np.inf, np.nan]), "number")}))
    '{"a": [1.5, "inf", null]}'
    """
    return _iter(doc, indent, 0, _has_column(doc))


def write_blocks(pieces, write, chars: int = WRITE_CHARS) -> None:
    """Join the strings ``pieces`` into blocks of about ``chars`` characters
    and pass each to ``write(str)`` (memory: one block, not the whole text)."""
    buf: list[str] = []
    size = 0
    for piece in pieces:
        buf.append(piece)
        size += len(piece)
        if size >= chars:
            write("".join(buf))
            buf.clear()
            size = 0
    if buf:
        write("".join(buf))


def write_json(doc, write, indent: int | None = None, chars: int = WRITE_CHARS) -> None:
    """Write the text of :func:`dumps` of ``doc`` by ``write(str)`` calls of
    about ``chars`` characters each (memory: a few chunks, not the document)."""
    write_blocks(iter_json(doc, indent), write, chars)


# --------------------------------------------------------------------------
# Pieces
# --------------------------------------------------------------------------
def _pts(a) -> list:
    return [None if np.isnan(p).any() else [float(p[0]), float(p[1])] for p in np.asarray(a)]


def ropes_record(r, lazy: bool = False) -> dict:
    """The ``ropes`` object of a result: everything in a :class:`~convexrope.Ropes`.

    With ``lazy`` the per-vertex arrays are :class:`Column` views of the
    result's arrays (no Python list per vertex): :func:`write_json` and
    :func:`iter_json` encode them chunk by chunk, to the same text."""
    if lazy:
        def ints(a):
            return Column(a, "int")

        def pts(a):
            return Column(a, "points")

        def flags(a):
            return Column(a, "bool")

        def numbers(a):
            return Column(np.asarray(a, dtype=float), "number")
    else:
        def ints(a):
            return a.tolist()

        pts = _pts

        def flags(a):
            return a.tolist()

        def numbers(a):
            return jsonable(np.asarray(a, dtype=float))
    d = {
        "n": int(r.n),
        "input_ccw": bool(r.input_ccw),
        "start": int(r.start),
        "hull": ints(r.hull),
        "hull_boundary": ints(r.hull_boundary),
        "visible": flags(r.visible),
        "hidden": ints(r.hidden),
        "ccw_source": ints(r.ccw_source),
        "cw_source": ints(r.cw_source),
        "raw_ccw_source": ints(r.raw_ccw_source),
        "raw_cw_source": ints(r.raw_cw_source),
        "arc_start": pts(r.arc_start),
        "arc_end": pts(r.arc_end),
        "arc_angles": pts(r.arc_angles),
    }
    for name, sh in (("ccw_shadow", r.ccw_shadow), ("cw_shadow", r.cw_shadow)):
        d[name] = {
            "edge": ints(sh.edge),
            "vertex": ints(sh.vertex),
            "point": pts(sh.point),
            "clearance": numbers(sh.clearance),
        }
    d["stats"] = jsonable(r.stats)
    d["holes_ignored"] = int(r.holes_ignored)
    return d


def polygon_record(vertices, holes: int = 0, lazy: bool = False) -> dict:
    """The ``polygon`` of a result; with ``lazy`` its vertices are a
    :class:`Column` (see :func:`ropes_record`)."""
    v = np.asarray(vertices, dtype=float).reshape(-1, 2)
    return {"vertices": Column(v, "pairs") if lazy else v.tolist(), "n": int(len(v)),
            "holes_ignored": int(holes)}


def error_record(exc: BaseException) -> dict:
    return {
        "type": type(exc).__name__,
        "message": str(exc),
        "line": getattr(exc, "line", None),
        "column": getattr(exc, "column", None),
        "offset": getattr(exc, "offset", None),
    }


def result_base(rec=None, *, index: int = 0, name: str | None = None, source: str = "<input>",
                fmt: str | None = None, vertices=None, holes: int = 0,
                properties: dict | None = None, error: BaseException | None = None,
                lazy: bool = False) -> dict:
    """The fields every result has.  ``rec`` may be a
    :class:`~convexrope.io.PolygonRecord` giving them; ``lazy``: see
    :func:`polygon_record`."""
    if rec is not None:
        index, name, source = rec.index, rec.name, rec.source
        holes, properties = rec.holes, rec.properties
        if vertices is None and rec.error is None:
            vertices = rec.vertices
        error = error or rec.error
    return {
        "index": int(index),
        "name": name if name is not None else source,
        "source": source,
        "format": fmt,
        "properties": jsonable(properties or {}),
        "polygon": None if vertices is None else polygon_record(vertices, holes, lazy),
        "error": None if error is None else error_record(error),
    }


def document(kind: str, results: list | None = None, **extra) -> dict:
    """A document of ``kind``: ``schema_version``, ``kind``,
    ``convexrope_version``, then ``results`` (for :data:`RESULT_KINDS` only)
    and ``extra`` in the given order."""
    if kind not in KINDS:
        raise ValueError(f"unknown document kind {kind!r}")
    doc = {"schema_version": SCHEMA_VERSION, "kind": kind,
           "convexrope_version": __version__}
    if kind in RESULT_KINDS:
        doc["results"] = [] if results is None else results
    elif results:
        raise ValueError(f"a {kind!r} document has no results")
    doc.update(extra)
    return doc


def polygons_document(records) -> dict:
    return document("polygons", [result_base(r) for r in records])


_GRIPPER_FIELDS = ("min_opening", "max_opening", "finger_length", "mu")


def gripper_record(g) -> dict:
    """A :class:`~convexrope.Gripper` as JSON (the only encoder of a gripper)."""
    return {k: number(getattr(g, k)) for k in _GRIPPER_FIELDS}


def gripper_from_record(d: dict):
    """The :class:`~convexrope.Gripper` of :func:`gripper_record` (its only
    decoder); absent fields take the gripper's defaults."""
    from ..grasp.planner import Gripper

    return Gripper(**{k: parse_number(d[k]) for k in _GRIPPER_FIELDS if k in d})



def _pair(p) -> list:
    return [number(p[0]), number(p[1])]


def contact_record(c) -> dict:
    """One :class:`~convexrope.Contact` as JSON."""
    return {
        "vertices": [int(v) for v in c.vertices],
        "points": [_pair(p) for p in c.points],
        "sense": c.sense,
        "surface": c.surface,
        "region": [_pair(p) for p in c.region],
    }


def grasp_record(g, reverse: bool = True) -> dict:
    """One :class:`~convexrope.Grasp` as JSON (schema ``$defs/grasp``); its
    ``reverse`` (the other approach direction of its jaw placement) nested,
    with ``reverse: null`` inside."""
    return {
        "kind": g.kind,
        "contacts": [contact_record(c) for c in g.contacts],
        "approach": _pair(g.approach),
        "closing": _pair(g.closing),
        "width": number(g.width),
        "center": _pair(g.center),
        "pose": [number(v) for v in g.pose],
        "depth": _pair(g.depth),
        "pose_depth": number(g.pose_depth),
        "overlap": number(g.overlap),
        "force_closure": bool(g.force_closure),
        "centroid_offset": number(g.centroid_offset),
        "width_margin": number(g.width_margin),
        "misalignment": number(g.misalignment),
        "score": number(g.score),
        "merged": int(g.merged),
        "placement": int(g.placement),
        "reverse": (grasp_record(g.reverse, False) if reverse and g.reverse is not None
                    else None),
    }


def grasp_records(gs) -> list:
    """The grasps of a :class:`~convexrope.Grasps` (or any iterable of
    :class:`~convexrope.Grasp`), best first, as JSON."""
    return [grasp_record(g) for g in gs]


def surface_records(s) -> list:
    """The surfaces of a :class:`~convexrope.Surfaces` as JSON, one per surface."""
    P = s.ropes.vertices
    out = []
    for k in range(len(s)):
        vs = s.vertices(k)
        out.append({
            "sense": str(s.sense[k]),
            "surface": str(s.surface[k]),
            "head": int(s.head[k]),
            "source": int(s.source[k]),
            "vertices": [int(v) for v in vs],
            "points": [_pair(P[v]) for v in vs],
            "approach": _pair(s.approach[k]),
            "normal": _pair(s.normal[k]),
            "length": number(s.length[k]),
            "clearance": number(s.clearance[k]),
            "depth": _pair(s.depth[k]),
            "open_end": bool(s.open_end[k]),
        })
    return out


# --------------------------------------------------------------------------
# Whole documents from Python results
# --------------------------------------------------------------------------
def ropes_document(r, name: str = "polygon") -> dict:
    """A ``ropes`` document of one :class:`~convexrope.Ropes`."""
    res = result_base(name=name, vertices=r.vertices, holes=r.holes_ignored)
    res["ropes"] = ropes_record(r)
    return document("ropes", [res])




def grasps_document(gs, name: str = "polygon", options: dict | None = None) -> dict:
    """A ``grasps`` document of one :class:`~convexrope.grasp.Grasps`."""
    r = gs.ropes
    res = result_base(name=name, vertices=r.vertices, holes=r.holes_ignored)
    res["tol"] = number(gs.tol)
    res["grasps"] = grasp_records(gs)
    return document("grasps", [res], gripper=gripper_record(gs.gripper),
                    options=jsonable(options or {}))


def to_document(obj, name: str = "polygon") -> dict:
    """The document of a :class:`~convexrope.Ropes` (kind ``ropes``) or a
    :class:`~convexrope.Grasps` (kind ``grasps``)."""
    from ..core.result import Ropes
    from ..grasp.planner import Grasps

    if isinstance(obj, Ropes):
        return ropes_document(obj, name)
    if isinstance(obj, Grasps):
        return grasps_document(obj, name)
    raise TypeError(f"no JSON document for a {type(obj).__name__}: pass Ropes or Grasps")


def to_json(obj, indent: int | None = None, name: str = "polygon") -> str:
    """The JSON text of :func:`to_document`: the versioned document of a
    :class:`~convexrope.Ropes` or :class:`~convexrope.Grasps`.

    Examples
    --------
    >>> import json, convexrope
    >>> from convexrope.io import to_json, from_json
    >>> r = convexrope.ropes([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)])
    >>> doc = json.loads(to_json(r))
    >>> doc["kind"], doc["results"][0]["ropes"]["hull"]
    ('ropes', [0, 1, 2, 4])
    >>> from_json(to_json(r))[0].hull.tolist()
    [0, 1, 2, 4]
    """
    return dumps(to_document(obj, name), indent)


# --------------------------------------------------------------------------
# Back from JSON
# --------------------------------------------------------------------------
def loads(text: str | bytes) -> dict:
    """Parse a convexrope document and check its schema version."""
    doc = json.loads(text)
    if not isinstance(doc, dict) or "schema_version" not in doc:
        raise ValueError("not a convexrope JSON document (no schema_version)")
    major = str(doc["schema_version"]).split(".")[0]
    if major != SCHEMA_VERSION.split(".")[0]:
        raise ValueError(f"schema version {doc['schema_version']} is not supported (this is "
                         f"convexrope {__version__}, schema {SCHEMA_VERSION})")
    return doc


def from_json(text_or_doc) -> list:
    """The results of a document read back.

    For ``ropes``/``demo`` documents a list of :class:`~convexrope.Ropes`
    (re-analysed from the stored vertices), for ``grasps`` documents a list
    of :class:`~convexrope.grasp.Grasps` (recomputed with the stored gripper
    and options), for ``polygons`` documents a list of (n, 2) arrays.  Failed
    results give ``None`` in their place.  For ``mesh`` and ``image``
    documents a list of :class:`~convexrope.Ropes`, one per section or
    contour (its 2D ``polygon`` re-analysed; empty for a failure document).
    """
    from ..core.analysis import ropes

    doc = loads(text_or_doc) if isinstance(text_or_doc, (str, bytes)) else text_or_doc
    kind = doc.get("kind")
    if kind in ("mesh", "image"):
        parts = doc.get("sections" if kind == "mesh" else "contours") or []
        return [ropes(np.asarray(p["polygon"], dtype=np.float64).reshape(-1, 2))
                for p in parts]
    out: list = []
    for res in doc.get("results", []):
        poly = res.get("polygon")
        if poly is None or res.get("error") is not None:
            out.append(None)
            continue
        v = np.asarray(poly["vertices"], dtype=np.float64).reshape(-1, 2)
        if kind in ("ropes", "demo"):
            out.append(ropes(v))
        elif kind == "grasps":
            from ..grasp.planner import grasps

            opts = doc.get("options") or {}
            kw = {}
            if "angle_tol" in opts:
                kw["angle_tol"] = parse_number(opts["angle_tol"])
            if "kinds" in opts:
                kw["kinds"] = tuple(opts["kinds"])
            if opts.get("top") is not None:
                kw["top"] = int(opts["top"])
            kw["tol"] = parse_number(res.get("tol", 0.0))
            out.append(grasps(v, gripper_from_record(doc.get("gripper", {})), **kw))
        else:
            out.append(v)
    return out


@lru_cache(maxsize=1)
def schema() -> dict:
    """The JSON Schema (draft 2020-12) every document follows."""
    from importlib.resources import files

    return json.loads(files("convexrope").joinpath("schema", SCHEMA_FILE).read_text("utf-8"))


def validate(doc) -> None:
    """Check ``doc`` against :func:`schema` (needs the ``jsonschema`` package);
    raises ``jsonschema.ValidationError``."""
    import jsonschema

    jsonschema.validate(doc, schema(), cls=jsonschema.Draft202012Validator)
