"""DXF: part outlines drawn as CAD programs draw them (extra ``[dxf]``, via ezdxf).

* ASCII and binary DXF; damaged files are recovered by ezdxf (its log
  lines become notes).
* Block references (INSERT, MINSERT) are expanded with their transforms
  (ezdxf's ``virtual_entities``), nested blocks too, up to
  :data:`~convexrope.config.MAX_NESTING` levels; entities of a block on
  layer ``0`` take the layer of the reference.
* LINE, ARC, CIRCLE, ELLIPSE, SPLINE, LWPOLYLINE and 2D POLYLINE (with
  bulges) are the curves (:mod:`._dxfgeom` flattens them to ``tolerance``);
  closed ones are loops by themselves, open ones are chained end to end by
  ezdxf's edge miner (:mod:`ezdxf.edgeminer`): two ends at most ``gap``
  apart are one point.  Where chains branch, edge-disjoint loops are chosen
  largest first.
* Loops are nested into parts: an outer loop with the loops directly inside
  it as holes (counted in ``holes``; they cannot change what is visible or
  reachable from outside); an island inside a hole is a part again.
* A part's ``tol`` is the flattening tolerance when a curve of it was
  flattened, the gap tolerance when it closed a gap (the larger of the
  two), else 0 (its vertices are the drawing's own).
* ``$INSUNITS`` is reported (property ``units``); ``units=`` converts to
  another unit.  ``layers=`` keeps only the entities of the layers named.
* When nothing closes, the error lists the entity types found and the
  largest gap between loose ends (and where it is).
"""

from __future__ import annotations

import contextlib
import io as _io
import logging
import math
import re
from collections import Counter

import numpy as np

from ...config import DXF_ENTITIES_PER_BYTE, DXF_MIN_ENTITIES, MAX_NESTING
from ...errors import require
from ._base import (
    UNITS,
    ParseError,
    PolygonRecord,
    as_vertices,
    drop_repeats,
    fmt_num,
    holes_note,
)
from ._dxfgeom import NotPlanar, entity_points
from ._flatten import Flattening
from ._nesting import nest, ring_area

__all__ = ["read_dxf_bytes", "write_dxf", "looks_like_dxf", "INSUNITS_MM"]

#: Millimetres per drawing unit of each ``$INSUNITS`` code (0: unitless).
INSUNITS_MM = {
    1: ("in", 25.4), 2: ("ft", 304.8), 3: ("mi", 1609344.0), 4: ("mm", 1.0), 5: ("cm", 10.0),
    6: ("m", 1000.0), 7: ("km", 1e6), 8: ("uin", 25.4e-6), 9: ("mil", 0.0254),
    10: ("yd", 914.4), 11: ("angstrom", 1e-7), 12: ("nm", 1e-6), 13: ("um", 1e-3),
    14: ("dm", 100.0), 15: ("dam", 1e4), 16: ("hm", 1e5), 17: ("Gm", 1e12),
    18: ("au", 149597870700e3), 21: ("us_ft", 1200 / 3937 * 1000),
    22: ("us_in", 100 / 3937 * 1000), 23: ("us_yd", 3600 / 3937 * 1000),
    24: ("us_mi", 6336000 / 3937 * 1000),
}

_CURVES = ("LINE", "ARC", "CIRCLE", "ELLIPSE", "SPLINE", "LWPOLYLINE", "POLYLINE")

#: Seconds ezdxf's loop search may spend where chains branch.
LOOP_SEARCH_SECONDS = 5.0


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


def read_dxf_bytes(data: bytes, source: str, tolerance: float = 0.01, *, layers=None,
                   units: str | None = None, gap: float | None = None, **_):
    """Read the parts of a DXF drawing (see the module docstring).

    Parameters
    ----------
    data : bytes
    source : str
        The file name for messages.
    tolerance : float
        Curve flattening tolerance, in drawing units.
    layers : iterable of str, optional
        Keep only entities on these layers (case-insensitive, as in DXF).
    units : str, optional
        Convert to this unit (a key of :data:`convexrope.io.UNITS`) from
        the drawing's ``$INSUNITS``.
    gap : float, optional
        Ends of curves at most this far apart are joined (default
        ``tolerance``), in drawing units.
    """
    if tolerance <= 0 or not math.isfinite(tolerance):
        raise ValueError(f"tolerance must be a positive number, got {tolerance}")
    gap = float(tolerance if gap is None else gap)
    if gap < 0 or not math.isfinite(gap):
        raise ValueError(f"the gap tolerance must be a number >= 0, got {gap}")
    if units is not None and units.lower() not in UNITS:
        raise ValueError(f"unknown unit {units!r}: known units are {', '.join(UNITS)}")
    notes: list[str] = []
    with _ezdxf_log_as_notes(notes, source):
        return _read_dxf(data, source, tolerance, gap, layers, units, notes)


def _open(data: bytes, source: str):
    ezdxf = _ezdxf()
    from ezdxf import recover

    if not data.strip():
        raise ParseError("the file is empty (expected a DXF drawing)", source=source)
    try:
        if data.startswith(b"AutoCAD Binary DXF"):
            from ezdxf.document import Drawing
            from ezdxf.lldxf.tagger import binary_tags_loader

            return Drawing.load(binary_tags_loader(data))
        doc, _auditor = recover.read(_io.BytesIO(data))
        return doc
    except ezdxf.DXFStructureError as exc:
        m = re.search(r"line:?\s*(\d+)", str(exc))
        raise ParseError(f"invalid DXF: {exc} (expected a DXF drawing)", source=source,
                         line=int(m.group(1)) if m else None) from None
    except Exception as exc:  # noqa: BLE001 - ezdxf raises many kinds on damaged files
        raise ParseError(f"invalid DXF: {exc or type(exc).__name__} (expected a DXF drawing)",
                         source=source) from None


def _count_expanded(doc, msp, limit: int, source: str) -> int:
    """How many entities the model space holds with its block references
    expanded, counted per block definition (nothing is expanded): a block
    bomb is refused before it costs anything."""
    memo: dict = {}

    def count(layout, name: str, depth: int) -> int:
        if name in memo:
            if memo[name] is None:
                raise ParseError(f"block {name!r} references itself", source=source)
            return memo[name]
        if depth > MAX_NESTING:
            raise ParseError(f"block references nest deeper than {MAX_NESTING} levels "
                             f"(block {name!r})", source=source)
        memo[name] = None
        n = 0
        for e in layout:
            n += 1
            if e.dxftype() == "INSERT":
                blk = doc.blocks.get(e.dxf.name)
                if blk is None:
                    continue
                reps = max(1, int(e.dxf.get("row_count", 1))) * max(
                    1, int(e.dxf.get("column_count", 1)))
                n += reps * count(blk, e.dxf.name.lower(), depth + 1)
            if n > limit:
                break
        memo[name] = n
        return n

    return count(msp, "*model_space", 0)


def _entities(msp, size: int, source: str):
    """The model space's entities with block references expanded:
    ``(entity, layer, via)`` triples, the layer inherited through layer-0
    entities, ``via`` naming the outermost block reference (or None)."""
    stack = [(iter(msp), 0, None, None)]
    limit = max(DXF_MIN_ENTITIES, DXF_ENTITIES_PER_BYTE * size)
    if _count_expanded(msp.doc, msp, limit, source) > limit:
        count = limit  # refused below, before anything is expanded
    else:
        count = 0
    while stack:
        it, depth, inherited, via = stack[-1]
        e = next(it, None)
        if e is None:
            stack.pop()
            continue
        count += 1
        if count > limit:
            raise ParseError(f"block references expand to more than {limit:,} entities "
                             f"(the limit for a file of {size:,} bytes: "
                             f"{DXF_ENTITIES_PER_BYTE} per byte, at least "
                             f"{DXF_MIN_ENTITIES:,})", source=source)
        layer = e.dxf.get("layer", "0")
        if layer == "0" and inherited is not None:
            layer = inherited
        if e.dxftype() == "INSERT":
            if depth >= MAX_NESTING:
                raise ParseError(f"block references nest deeper than {MAX_NESTING} levels "
                                 f"(INSERT #{e.dxf.handle} of block {e.dxf.name!r})",
                                 source=source)
            subs = []
            for ins in e.multi_insert():
                subs.extend(ins.virtual_entities())
            stack.append((iter(subs), depth + 1, layer,
                          via or f"INSERT #{e.dxf.handle} of block {e.dxf.name!r}"))
            continue
        yield e, layer, via


def _label(e, via) -> str:
    if via is not None:
        return f"{e.dxftype()} in {via}"
    return f"{e.dxftype()} #{e.dxf.get('handle')}"


def _props(kind, handle, layer, via) -> dict:
    p = {"entity": kind, "handle": handle, "layer": layer}
    if via is not None:
        p["block"] = via
    return p


def _read_dxf(data, source, tolerance, gap, layers, units, notes):
    from ezdxf import edgeminer as em
    from ezdxf.upright import upright

    doc = _open(data, source)
    fl = Flattening(tolerance, len(data))
    try:
        msp = doc.modelspace()
        code = int(doc.header.get("$INSUNITS", 0) or 0)
        found = list(_entities(msp, len(data), source))
    except ParseError:
        raise
    except Exception as exc:  # noqa: BLE001 - a damaged drawing ezdxf could not recover
        raise ParseError(f"invalid DXF: its model space cannot be read ({type(exc).__name__}: "
                         f"{exc})", source=source) from None
    unit_name, unit_mm = INSUNITS_MM.get(code, (None, None))
    factor = 1.0
    if units is not None:
        if unit_mm is None:
            raise ParseError(f"the drawing does not state its units ($INSUNITS {code}): give "
                             "--scale instead of --units", source=source)
        factor = unit_mm / UNITS[units.lower()]
    if layers:
        wanted = {str(n).lower() for n in layers}
        present = {lay.lower(): lay for _, lay, _ in found}
        missing = sorted(wanted - set(present))
        if missing:
            have = ", ".join(map(repr, sorted(present.values())))
            raise ParseError(f"no entity on layer {', '.join(map(repr, missing))}: the "
                             f"drawing's layers are {have}", source=source)
        found = [t for t in found if t[1].lower() in wanted]
    kinds = Counter(t[0].dxftype() for t in found)

    # 1. every curve as a chain of points
    loops = []  # (points, curved, max_gap, [(entity label, layer)])
    edges = []
    errors: list[PolygonRecord] = []
    skipped = Counter()
    for pos, (e, layer, via) in enumerate(found):
        kind = e.dxftype()
        if kind not in _CURVES:
            continue
        what = _label(e, via)
        try:
            upright(e)
            ch = entity_points(e, fl)
        except (NotPlanar, TypeError) as exc:
            skipped[kind] += 1
            notes.append(f"{source}: {exc}; skipped")
            continue
        except Exception as exc:  # noqa: BLE001 - TooManyPoints, or a damaged entity
            errors.append(PolygonRecord(
                as_vertices([]), name=f"{source}: {what} (layer {layer!r})", source=source,
                properties=_props(kind, e.dxf.get("handle"), layer, via),
                error=ParseError(f"{what}: cannot flatten it: {exc}", source=source)))
            continue
        pts = ch.points
        if ch.adaptive:
            notes.append(f"{source}: {what}: a rational spline, flattened by ezdxf's adaptive "
                         f"subdivision (to {fmt_num(tolerance)} at the segments' midpoints)")
        info = [(what, layer, kind, e.dxf.get("handle"), pos, via)]
        if ch.closed:
            loops.append((pts, ch.curved, 0.0, info))
            continue
        end_gap = float(np.hypot(*(pts[-1] - pts[0])))
        if end_gap <= gap:
            if len(drop_repeats(pts.tolist())) >= 3:
                loops.append((pts[:-1] if end_gap == 0 else pts, ch.curved, end_gap, info))
            continue
        edges.append(em.make_edge(tuple(pts[0]), tuple(pts[-1]),
                                  payload=(pts, ch.curved, info)))

    # 2. open curves chained into loops by ezdxf's edge miner
    loose = []
    if edges:
        dep = em.Deposit(edges, gap_tol=gap)
        rest = []
        for chain in em.find_all_simple_chains(dep):
            if len(chain) > 1 and em.is_loop_fast(chain, gap_tol=gap):
                loops.append(_join(chain))
            else:
                rest.extend(chain)
        if len(rest) > 1 and em.Deposit(rest, gap_tol=gap).max_degree > 2:
            used = set()
            try:
                found_loops = em.find_all_loops(em.Deposit(rest, gap_tol=gap),
                                                timeout=LOOP_SEARCH_SECONDS)
            except em.TimeoutError as exc:
                found_loops = exc.solutions
                notes.append(f"{source}: the search for loops where chains branch stopped "
                             f"after {LOOP_SEARCH_SECONDS:g} s; loops found so far are used")
            joined = sorted(((_join(c), c) for c in found_loops),
                            key=lambda t: -abs(ring_area(t[0][0])))
            for lp, c in joined:
                ids = {ed.id for ed in c}
                if ids & used:
                    continue
                used |= ids
                loops.append(lp)
            if joined:
                notes.append(f"{source}: curves branch (more than two ends meet at a point); "
                             "edge-disjoint loops were taken largest first")
            rest = [ed for ed in rest if ed.id not in used]
        loose = rest

    # 3. rings, nested into parts
    rings, meta = [], []
    for pts, curved, g, info in loops:
        r = drop_repeats([tuple(p) for p in pts.tolist()])
        if len(r) < 3 or ring_area(r) == 0:
            notes.append(f"{source}: {info[0][0]}: a loop enclosing no area; skipped")
            continue
        rings.append(r)
        meta.append((curved, g, info))
    if not rings and not errors:
        raise ParseError(_nothing_closes(kinds, loose, gap, skipped), source=source)
    if loose:
        lays = sorted({i[1] for ed in loose for i in ed.payload[2]})
        notes.append(f"{source}: {len(loose)} open curve(s) on layer(s) "
                     f"{', '.join(map(repr, lays))} belong to no closed loop; "
                     f"{_loose_summary(loose, gap)}")
    records: list[PolygonRecord] = []
    tols = []
    # parts in the order of the drawing (their first entity); the tolerance
    # is the outer loop's (holes cannot be touched from outside)
    parts = sorted(nest(rings), key=lambda t: min(i[4] for i in meta[t[0]][2]))
    for outer, holes in parts:
        curved, g, info = meta[outer]
        flat = tolerance if curved else 0.0
        tol = max(flat, gap if g > flat else 0.0)
        info = sorted(info, key=lambda i: i[4])
        what, layer, kind, handle, _, via = info[0]
        if len(info) == 1:
            name = f"{source}: {what} (layer {layer!r})"
            props = _props(kind, handle, layer, via)
        else:
            name = f"{source}: {what} and {len(info) - 1} more (layer {layer!r})"
            props = {"entity": "chain", "handles": [i[3] or i[5] for i in info[:64]],
                     "entities": dict(Counter(i[2] for i in info)), "layer": layer}
        if unit_name is not None:
            props["units"] = units.lower() if units is not None else unit_name
        v = as_vertices(rings[outer]) * factor if factor != 1.0 else as_vertices(rings[outer])
        rec = PolygonRecord(v, name=name, source=source, index=len(records), holes=len(holes),
                            properties=props, tol=tol * factor)
        records.append(rec)
        tols.append(tol * factor)
        if holes:
            notes.append(holes_note(name, len(holes)))
    for r in errors:
        r.index = len(records)
        records.append(r)
    if units is not None:
        notes.append(f"{source}: drawing units {unit_name} ($INSUNITS {code}) converted to "
                     f"{units.lower()} (x {fmt_num(factor)})")
    elif unit_name is not None:
        notes.append(f"{source}: drawing units: {unit_name} ($INSUNITS {code})")
    if any(tols):
        notes.append(f"{source}: {sum(1 for t in tols if t)} part(s) carry a tolerance of up "
                     f"to {fmt_num(max(tols))} (curves flattened or gaps closed)")
    return records, notes


def _join(chain) -> tuple:
    """``(points, curved, largest gap, entities)`` of a loop of edges, each
    edge's points in its direction.  Where two ends meet they become one
    point: the stored vertex of a line or polyline rather than a computed
    end of an arc, ellipse or spline."""
    # the same loop whatever order the edge miner found it in: from the
    # start of its first entity in the drawing, in that entity's direction
    chain = list(chain)
    k = min(range(len(chain)), key=lambda i: chain[i].payload[2][0][4])
    chain = chain[k:] + chain[:k]
    if chain[0].is_reverse:
        chain = [ed.reversed() for ed in chain[::-1]]
        chain = chain[-1:] + chain[:-1]
    out: list = []
    curved = False
    max_gap = 0.0
    info = []
    first_exact = last_exact = False
    for ed in chain:
        pts, c, inf = ed.payload
        if ed.is_reverse:
            pts = pts[::-1]
        exact = inf[0][2] in ("LINE", "LWPOLYLINE", "POLYLINE")
        curved |= c
        info += inf
        rows = [tuple(p) for p in pts.tolist()]
        if not out:
            out.extend(rows)
            first_exact = exact
        else:
            max_gap = max(max_gap, math.dist(out[-1], rows[0]))
            if exact and not last_exact:
                out[-1] = rows[0]
            out.extend(rows[1:])
        last_exact = exact
    max_gap = max(max_gap, math.dist(out[-1], out[0]))
    if last_exact and not first_exact:
        out[0] = out[-1]
    out.pop()  # the last end is the first start
    return np.asarray(out, dtype=np.float64), curved, max_gap, info


def _leaves(loose, gap):
    ends = []
    for ed in loose:
        _, _, info = ed.payload
        ends.append(((ed.start.x, ed.start.y), info[0][0]))
        ends.append(((ed.end.x, ed.end.y), info[-1][0]))
    return ends


def _largest_gap(loose, gap):
    """``(distance, point, entity, other entity)``: of every loose end's
    distance to the nearest other loose end, the largest (the gap tolerance
    that would join every end to a neighbour)."""
    ends = _leaves(loose, gap)
    if len(ends) < 2:
        return None
    xy = np.array([p for p, _ in ends], dtype=np.float64)
    if len(xy) > 4000:  # keep it quadratic-small: sample evenly
        idx = np.linspace(0, len(xy) - 1, 4000).astype(int)
    else:
        idx = np.arange(len(xy))
    best = None
    for i in idx:
        d = np.hypot(xy[:, 0] - xy[i, 0], xy[:, 1] - xy[i, 1])
        d[i] = np.inf
        j = int(np.argmin(d))
        if best is None or d[j] > best[0]:
            best = (float(d[j]), tuple(xy[i]), ends[i][1], ends[j][1])
    return best


def _loose_summary(loose, gap) -> str:
    g = _largest_gap(loose, gap)
    if g is None:
        return "one loose curve"
    d, (x, y), a, b = g
    return (f"the largest gap between loose ends is {d:.6g} at ({x:.6g}, {y:.6g}), between "
            f"{a} and {b} (ends at most --gap {fmt_num(gap)} apart are joined)")


def _nothing_closes(kinds: Counter, loose, gap, skipped) -> str:
    if not kinds:
        return "no entity in the model space (expected closed outlines)"
    found = ", ".join(f"{n} {k}" for k, n in sorted(kinds.items(), key=lambda t: (-t[1], t[0])))
    msg = f"no closed outline: found {found}"
    if loose:
        msg += f"; {_loose_summary(loose, gap)}"
    elif not any(k in kinds for k in _CURVES):
        msg += f" (outlines are drawn with {', '.join(_CURVES)})"
    if skipped:
        msg += f"; skipped as not planar in xy: {', '.join(f'{n} {k}' for k, n in skipped.items())}"
    return msg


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
