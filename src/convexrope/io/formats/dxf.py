"""DXF: closed LWPOLYLINE and 2D POLYLINE entities of the model space (extra
``[dxf]``, via ezdxf).

Bulges (arc segments) are flattened to ``tolerance`` drawing units; the
entities' object coordinate systems are mapped to world x, y.  Open
polylines, 3D polylines, meshes and other entities are not polygons: they
are skipped (open polylines are listed in the notes).
"""

from __future__ import annotations

import contextlib
import io as _io
import logging
import math
import re

from ...errors import require
from ._base import (
    ParseError,
    PolygonRecord,
    as_vertices,
    drop_repeats,
)
from ._flatten import Flattening, flatten_path


def _ezdxf():
    require("ezdxf.recover", "dxf", "reading and writing DXF", "ezdxf")
    import ezdxf

    return ezdxf


@contextlib.contextmanager
def _ezdxf_log_as_notes(notes: list, source: str):
    """ezdxf's log messages (recovering a damaged file, ...) become notes of
    the read instead of lines on the caller's standard error."""
    log = logging.getLogger("ezdxf")

    class _ToNotes(logging.Handler):
        def emit(self, record):
            notes.append(f"{source}: ezdxf: {record.getMessage()}")

    handler = _ToNotes(logging.WARNING)
    saved = log.propagate
    log.addHandler(handler)
    log.propagate = False
    try:
        yield
    finally:
        log.removeHandler(handler)
        log.propagate = saved


def read_dxf_bytes(data: bytes, source: str, tolerance: float = 0.01, **_):
    notes: list[str] = []
    with _ezdxf_log_as_notes(notes, source):
        return _read_dxf(data, source, tolerance, notes)


def _read_dxf(data: bytes, source: str, tolerance: float, notes: list):
    ezdxf = _ezdxf()
    from ezdxf import path as ezpath
    from ezdxf import recover

    if tolerance <= 0 or not math.isfinite(tolerance):
        raise ValueError(f"tolerance must be a positive number, got {tolerance}")
    if not data.strip():
        raise ParseError("the file is empty (expected a DXF drawing)", source=source)
    try:
        doc, auditor = recover.read(_io.BytesIO(data))
    except ezdxf.DXFStructureError as exc:
        m = re.search(r"line:?\s*(\d+)", str(exc))
        raise ParseError(f"invalid DXF: {exc} (expected a DXF drawing with closed "
                         "LWPOLYLINE or POLYLINE entities)", source=source,
                         line=int(m.group(1)) if m else None) from None
    except Exception as exc:  # noqa: BLE001 - ezdxf raises many kinds on damaged files
        raise ParseError(f"invalid DXF: {exc or type(exc).__name__} (expected a DXF drawing)",
                         source=source) from None
    records: list[PolygonRecord] = []
    fl = Flattening(tolerance, len(data))
    try:
        entities = list(doc.modelspace().query("LWPOLYLINE POLYLINE"))
    except Exception as exc:  # noqa: BLE001 - a damaged drawing ezdxf could not recover
        raise ParseError(f"invalid DXF: its model space cannot be read ({type(exc).__name__}: "
                         f"{exc})", source=source) from None
    for k, e in enumerate(entities):
        try:
            kind = e.dxftype()
            handle = e.dxf.handle
            layer = e.dxf.get("layer", "0")
            flat = kind == "LWPOLYLINE" or e.is_2d_polyline
            closed = flat and (e.closed if kind == "LWPOLYLINE" else e.is_closed)
        except Exception as exc:  # noqa: BLE001 - a damaged entity ezdxf kept
            records.append(PolygonRecord(
                as_vertices([]), name=f"{source}: polyline {k}", source=source,
                index=len(records), properties={"entity": "polyline", "index": k},
                error=ParseError(f"polyline {k}: cannot read it ({type(exc).__name__}: {exc})",
                                 source=source)))
            continue
        name = f"{source}: {kind} #{handle} (layer {layer!r})"
        props = {"entity": kind, "handle": handle, "layer": layer}
        if not flat:
            notes.append(f"{name}: a 3D polyline, mesh or polyface is not a polygon; skipped")
            continue
        if not closed:
            notes.append(f"{name}: open polyline (not closed); skipped")
            continue
        try:
            p = ezpath.make_path(e)
            curved = any(c.type.name.startswith("CURVE") for c in p.commands())
            pts = flatten_path(p, fl, f"{kind} #{handle}")
        except Exception as exc:  # noqa: BLE001 - ezdxf raises many kinds
            records.append(PolygonRecord(
                as_vertices([]), name=name, source=source, index=len(records),
                properties=props,
                error=ParseError(f"{kind} #{handle}: cannot read its vertices: {exc}",
                                 source=source)))
            continue
        pts = drop_repeats(pts)
        records.append(PolygonRecord(as_vertices(pts), name=name, source=source,
                                     index=len(records), properties=props,
                                     tol=fl.tol if curved else 0.0))
    if not records:
        raise ParseError("no closed LWPOLYLINE or POLYLINE in the model space (expected "
                         "at least one closed polyline)", source=source)
    return records, notes


def write_dxf(records) -> bytes:
    ezdxf = _ezdxf()
    doc = ezdxf.new("R2010")
    msp = doc.modelspace()
    for r in records:
        msp.add_lwpolyline([(float(x), float(y)) for x, y in r.vertices], close=True)
    buf = _io.StringIO()
    doc.write(buf)
    return buf.getvalue().encode("utf-8")


def looks_like_dxf(data: bytes) -> bool:
    if data.startswith(b"AutoCAD Binary DXF"):
        return True
    head = data[:256].split()
    return len(head) >= 2 and head[0] == b"0" and head[1] in (b"SECTION", b"section")
