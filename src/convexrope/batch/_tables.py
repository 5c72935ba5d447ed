"""The output tables of a batch, built from typed outcomes at the boundary.

Every table keys its rows by ``partition``, ``item`` and ``index`` (see
:mod:`._inputs`); ``(item, index)`` is a part's identity, the same in every
run over the same inputs.

* ``parts``: one row per part (also one per item that failed as a whole,
  ``index`` null): :data:`PARTS_FIELDS`.
* ``grasps``: one row per grasp kept, ``rank`` from 1, best first:
  :data:`GRASPS_FIELDS` (for mesh sections also the 4x4 gripper ``pose``,
  row-major, and the extrusion ``axis`` and its range).
* ``ropes`` (``vertices=True``): one row per vertex: :data:`ROPES_FIELDS`.
"""

from __future__ import annotations

import numpy as np

from ..errors import require
from ..io import documents

__all__ = ["GRASPS_FIELDS", "PARTS_FIELDS", "ROPES_FIELDS", "TABLES", "grasps_table",
           "parts_table", "ropes_table", "schema", "tables"]

TABLES = ("parts", "grasps", "ropes")


def _pa():
    return require("pyarrow", "batch", "writing batch tables")


_KEY = [("partition", "int32"), ("item", "int64"), ("index", "int32")]

#: The columns of ``parts`` (name, Arrow type).
PARTS_FIELDS = _KEY + [
    ("source", "string"), ("kind", "string"), ("format", "string"), ("name", "string"),
    ("properties", "string"), ("status", "string"), ("n", "int32"), ("holes", "int32"),
    ("tol", "float64"), ("hull", "int32"), ("visible", "int32"),
    ("grasps", "int64"), ("grasps_kept", "int32"), ("best_score", "float64"),
    ("error_type", "string"), ("error_message", "string"), ("seconds", "float64"),
]

#: The columns of ``grasps``.
GRASPS_FIELDS = _KEY + [
    ("rank", "int32"), ("kind", "string"), ("score", "float64"), ("width", "float64"),
    ("center_x", "float64"), ("center_y", "float64"), ("approach_x", "float64"),
    ("approach_y", "float64"), ("closing_x", "float64"), ("closing_y", "float64"),
    ("theta", "float64"), ("depth_min", "float64"), ("depth_max", "float64"),
    ("pose_depth", "float64"), ("overlap", "float64"), ("force_closure", "bool"),
    ("centroid_offset", "float64"), ("width_margin", "float64"), ("misalignment", "float64"),
    ("a_vertices", "list<int64>"), ("a_surface", "string"),
    ("b_vertices", "list<int64>"), ("b_surface", "string"),
    ("pose", "list<float64>"), ("axis", "list<float64>"), ("axis_min", "float64"),
    ("axis_max", "float64"),
]

#: The columns of ``ropes``.
ROPES_FIELDS = _KEY + [
    ("vertex", "int32"), ("x", "float64"), ("y", "float64"), ("visible", "bool"),
    ("ccw_source", "int64"), ("cw_source", "int64"), ("arc_start", "float64"),
    ("arc_end", "float64"), ("ccw_clearance", "float64"), ("cw_clearance", "float64"),
]

_FIELDS = {"parts": PARTS_FIELDS, "grasps": GRASPS_FIELDS, "ropes": ROPES_FIELDS}


def _type(pa, name: str):
    if name.startswith("list<"):
        return pa.list_(_type(pa, name[5:-1]))
    return {"int32": pa.int32(), "int64": pa.int64(), "float64": pa.float64(),
            "bool": pa.bool_(), "string": pa.string()}[name]


def schema(table: str):
    """The ``pyarrow.Schema`` of ``table`` (one of :data:`TABLES`)."""
    pa = _pa()
    return pa.schema([pa.field(n, _type(pa, t)) for n, t in _FIELDS[table]])


def _build(table: str, cols: dict):
    pa = _pa()
    sch = schema(table)
    return pa.table([pa.array(cols[f.name], type=f.type) for f in sch], schema=sch)


def _empty(table: str) -> dict:
    return {n: [] for n, _ in _FIELDS[table]}


def _key(cols: dict, partition: int, o, times: int = 1) -> None:
    cols["partition"].extend([partition] * times)
    cols["item"].extend([o.item] * times)
    cols["index"].extend([o.index] * times)


def _num(v) -> float | None:
    """A float column value: NaN stays NaN (Parquet holds it)."""
    return None if v is None else float(v)


def parts_table(outcomes, partition: int):
    """The ``parts`` rows of ``outcomes``."""
    c = _empty("parts")
    for o in outcomes:
        _key(c, partition, o)
        c["source"].append(o.source)
        c["kind"].append(o.kind)
        c["format"].append(o.format)
        c["name"].append(o.name)
        c["properties"].append(documents.dumps(o.properties) if o.properties else None)
        c["holes"].append(int(o.holes))
        c["tol"].append(float(o.tolerance))
        c["seconds"].append(float(o.seconds))
        if o.error is not None:
            orig = getattr(o.error, "original", o.error)
            c["status"].append("error")
            c["error_type"].append(type(orig).__name__)
            c["error_message"].append(str(o.error))
            for k in ("n", "hull", "visible", "grasps", "grasps_kept", "best_score"):
                c[k].append(None)
            continue
        r, g = o.ropes, o.grasps
        c["status"].append("ok")
        c["error_type"].append(None)
        c["error_message"].append(None)
        c["n"].append(int(r.n))
        c["hull"].append(len(r.hull))
        c["visible"].append(int(np.count_nonzero(r.visible)))
        # with top, the planner prunes and does not count the full list
        c["grasps"].append(None if g is None or g.total is None else int(g.total))
        c["grasps_kept"].append(None if g is None else len(g))
        c["best_score"].append(float(g[0].score) if g is not None and len(g) else None)
    return _build("parts", c)


def grasps_table(outcomes, partition: int):
    """The ``grasps`` rows of ``outcomes`` (the parts that have grasps)."""
    c = _empty("grasps")
    for o in outcomes:
        if o.error is not None or o.grasps is None or not len(o.grasps):
            continue
        lifted = o.grasps3d
        for rank, g in enumerate(o.grasps, start=1):
            _key(c, partition, o)
            c["rank"].append(rank)
            c["kind"].append(g.kind)
            for name, v in (("score", g.score), ("width", g.width),
                            ("center_x", g.center[0]), ("center_y", g.center[1]),
                            ("approach_x", g.approach[0]), ("approach_y", g.approach[1]),
                            ("closing_x", g.closing[0]), ("closing_y", g.closing[1]),
                            ("theta", g.pose[2]), ("depth_min", g.depth[0]),
                            ("depth_max", g.depth[1]), ("pose_depth", g.pose_depth),
                            ("overlap", g.overlap), ("centroid_offset", g.centroid_offset),
                            ("width_margin", g.width_margin),
                            ("misalignment", g.misalignment)):
                c[name].append(float(v))
            c["force_closure"].append(bool(g.force_closure))
            a, b = g.contacts
            c["a_vertices"].append([int(v) for v in a.vertices])
            c["a_surface"].append(a.surface)
            c["b_vertices"].append([int(v) for v in b.vertices])
            c["b_surface"].append(b.surface)
            g3 = lifted[rank - 1] if lifted is not None else None
            if g3 is None:
                c["pose"].append(None)
                c["axis"].append(None)
                c["axis_min"].append(None)
                c["axis_max"].append(None)
            else:
                c["pose"].append([float(v) for v in np.asarray(g3.pose).ravel()])
                c["axis"].append(None if g3.axis is None else [float(v) for v in g3.axis])
                lo, hi = (None, None) if g3.axis_range is None else g3.axis_range
                c["axis_min"].append(_num(lo))
                c["axis_max"].append(_num(hi))
    return _build("grasps", c)


def ropes_table(outcomes, partition: int):
    """The per-vertex ``ropes`` rows of ``outcomes`` (vectorised per part)."""
    pa = _pa()
    pieces = []
    for o in outcomes:
        if o.error is not None:
            continue
        r = o.ropes
        n = int(r.n)
        arcs = np.asarray(r.arc_angles)
        cols = {
            "partition": np.full(n, partition, np.int32), "item": np.full(n, o.item, np.int64),
            "index": np.full(n, o.index, np.int32),
            "vertex": np.arange(n, dtype=np.int32),
            "x": r.vertices[:, 0], "y": r.vertices[:, 1], "visible": np.asarray(r.visible),
            "ccw_source": np.asarray(r.ccw_source), "cw_source": np.asarray(r.cw_source),
            "arc_start": arcs[:, 0], "arc_end": arcs[:, 1],
            "ccw_clearance": np.asarray(r.ccw_shadow.clearance),
            "cw_clearance": np.asarray(r.cw_shadow.clearance),
        }
        pieces.append(cols)
    sch = schema("ropes")
    if not pieces:
        return sch.empty_table()
    merged = {f.name: np.concatenate([p[f.name] for p in pieces]) for f in sch}
    return pa.table([pa.array(merged[f.name], type=f.type) for f in sch], schema=sch)


def tables(outcomes, partition: int, vertices: bool) -> dict:
    """The tables of one partition: ``{"parts": ..., "grasps": ..., ["ropes": ...]}``."""
    out = {"parts": parts_table(outcomes, partition),
           "grasps": grasps_table(outcomes, partition)}
    if vertices:
        out["ropes"] = ropes_table(outcomes, partition)
    return out

