"""The work of one partition: every part of its items analysed with the
public single-process API, one typed :class:`PartOutcome` per part.

Polygons are read with :func:`convexrope.io.read` (files) or
:func:`convexrope.io.parse` (a table row's WKB) and analysed with
:func:`convexrope.ropes` and :func:`convexrope.grasps`; meshes with
:func:`convexrope.parts.mesh.analyse_mesh` (one part per section) and images
with :func:`convexrope.parts.image.analyse_image` (one part per contour), so
a batch gives exactly what those calls give.  Any fault of an item or a part
(an unreadable file, an invalid polygon, a mesh with no closed section, a
part that raises) becomes an outcome holding the error: it never stops the
other parts.
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, field

from .. import io as cio
from ..config import jit_mode
from ..core import ropes
from ..grasp import Gripper, grasps
from ..io import documents
from ._inputs import Segment, table_geometries

__all__ = ["BatchOptions", "PartOutcome", "analyse_segments", "warm_up"]

KINDS = ("squeeze", "expansion")


@dataclass(frozen=True)
class BatchOptions:
    """What every part is analysed with (recorded in the manifest; a resume
    with other options is refused).

    Attributes
    ----------
    gripper : Gripper
    angle_tol : float or None
        Parallelism tolerance in radians; None: each kind's default (0 for
        polygons, as :func:`convexrope.grasps`; the defaults of
        ``analyse_mesh`` and ``analyse_image`` for meshes and images).
    kinds : tuple of str
    top : int or None
        Keep the ``top`` best grasps of each part (None: all).
    grasps : bool
        Plan grasps (False: the convex ropes and external visibility only,
        as a GIS user wants of building footprints; the ``grasps`` table is
        then empty and the grasp columns of ``parts`` null).
    vertices : bool
        Also write the per-vertex ``ropes`` table.
    validate : bool
        Check polygons for simplicity (``ropes(validate=...)``).
    tolerance : float
        Curve flattening tolerance of SVG and DXF, in the file's units (a
        part's length tolerance ``tol`` follows from it, docs/grasps.md).
    scale : float or str
        As :func:`convexrope.io.read` (``2.5``, ``"in:mm"``).
    flip_y : bool
    format : str or None
        Force a 2D format for every polygon file.
    geometry_column, id_column : str or None
        Of tables: the WKB column (default: the GeoParquet primary column,
        else ``geometry``/``geom``/``wkb``) and a column naming each row.
    chunk_size : int
        Items per partition.
    """

    gripper: Gripper = field(default_factory=Gripper)
    angle_tol: float | None = None
    kinds: tuple = KINDS
    top: int | None = None
    grasps: bool = True
    vertices: bool = False
    validate: bool = True
    tolerance: float = cio.DEFAULT_TOLERANCE
    scale: float | str = 1.0
    flip_y: bool = False
    format: str | None = None
    geometry_column: str | None = None
    id_column: str | None = None
    chunk_size: int = 256

    def __post_init__(self):
        kinds = (self.kinds,) if isinstance(self.kinds, str) else tuple(self.kinds)
        bad = [k for k in kinds if k not in KINDS]
        if bad or not kinds:
            raise ValueError(f"kinds must be among {', '.join(KINDS)}, got {self.kinds!r}")
        object.__setattr__(self, "kinds", kinds)
        if self.top is not None and int(self.top) < 1:
            raise ValueError(f"top must be at least 1, got {self.top}")
        if int(self.chunk_size) < 1:
            raise ValueError(f"chunk_size must be at least 1, got {self.chunk_size}")
        if self.angle_tol is not None and not 0 <= self.angle_tol < math.pi / 4:
            raise ValueError(f"angle_tol must be in [0, pi/4) radians, got {self.angle_tol}")
        cio.parse_scale(self.scale)

    def search(self, default_angle: float) -> dict:
        """Keywords of the grasp search for a kind whose default angle is ``default_angle``."""
        a = default_angle if self.angle_tol is None else self.angle_tol
        return {"angle_tol": a, "kinds": self.kinds, "top": self.top}

    def record(self) -> dict:
        """The options as JSON-ready values (the manifest's ``options``)."""
        return documents.jsonable({
            "gripper": documents.gripper_record(self.gripper),
            "angle_tol": self.angle_tol, "kinds": list(self.kinds), "top": self.top,
            "grasps": self.grasps, "vertices": self.vertices, "validate": self.validate,
            "tolerance": self.tolerance, "scale": cio.parse_scale(self.scale),
            "flip_y": self.flip_y,
            "format": self.format, "geometry_column": self.geometry_column,
            "id_column": self.id_column, "chunk_size": int(self.chunk_size),
        })


@dataclass
class PartOutcome:
    """One part of a batch: what it is and either its analysis or its error.

    ``index`` is the part's position in its item (polygon of a file, section
    of a mesh, contour of an image, polygon of a table row), ``None`` when
    the whole item failed.  ``grasps`` is the planar
    :class:`~convexrope.grasp.Grasps` (for a mesh section, of the section
    polygon) and ``grasps3d`` the lifted grasps of a mesh section.
    """

    item: int
    index: int | None
    source: str
    kind: str
    name: str
    format: str | None = None
    properties: dict = field(default_factory=dict)
    holes: int = 0
    tolerance: float = 0.0
    ropes: object = None
    grasps: object = None
    grasps3d: tuple | None = None
    error: BaseException | None = None
    seconds: float = 0.0

    @property
    def ok(self) -> bool:
        return self.error is None


def _message(exc: BaseException, where: str) -> str:
    """The error's message, naming the file or part if it does not already."""
    msg = str(exc) or type(exc).__name__
    return msg if where in msg else f"{where}: {msg}"


class _ItemError(Exception):
    """An error with its message made to name its place."""

    def __init__(self, exc: BaseException, where: str):
        super().__init__(_message(exc, where))
        self.original = exc


def _failed(item: int, index, source: str, kind: str, name: str, exc: BaseException,
            seconds: float, **kw) -> PartOutcome:
    return PartOutcome(item, index, source, kind, name, error=_ItemError(exc, name),
                       seconds=seconds, **kw)


def _polygon_records(opts: BatchOptions, records, item: int, source: str, fmt: str,
                     t_read: float) -> list[PartOutcome]:
    out = []
    share = t_read / max(1, len(records))
    search = opts.search(0.0)
    for rec in records:
        kw = {"format": fmt, "properties": dict(rec.properties), "holes": rec.holes,
              "tolerance": float(rec.tol)}
        if rec.error is not None:
            out.append(_failed(item, rec.index, source, "polygon", rec.name, rec.error, share,
                               **kw))
            continue
        t0 = time.perf_counter()
        try:
            r = ropes(rec.vertices, validate=opts.validate)
            g = grasps(r, opts.gripper, tol=rec.tol, **search) if opts.grasps else None
        except Exception as exc:  # noqa: BLE001 - one bad part never stops the others
            out.append(_failed(item, rec.index, source, "polygon", rec.name, exc,
                               share + time.perf_counter() - t0, **kw))
            continue
        out.append(PartOutcome(item, rec.index, source, "polygon", rec.name, ropes=r, grasps=g,
                               seconds=share + time.perf_counter() - t0, **kw))
    return out


def _polygon_file(opts: BatchOptions, item: int, path: str) -> list[PartOutcome]:
    t0 = time.perf_counter()
    try:
        res = cio.read(path, opts.format, scale=opts.scale, tolerance=opts.tolerance,
                       flip_y=opts.flip_y)
    except Exception as exc:  # noqa: BLE001
        return [_failed(item, None, path, "polygon", path, exc, time.perf_counter() - t0)]
    return _polygon_records(opts, res.polygons, item, path, res.format,
                            time.perf_counter() - t0)


def _mesh_file(opts: BatchOptions, item: int, path: str) -> list[PartOutcome]:
    t0 = time.perf_counter()
    try:
        from ..parts import mesh as slicing

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = slicing.analyse_mesh(path, gripper=opts.gripper,
                                       **opts.search(slicing.DEFAULT_ANGLE_TOL))
    except Exception as exc:  # noqa: BLE001
        return [_failed(item, None, path, "mesh", path, exc, time.perf_counter() - t0)]
    share = (time.perf_counter() - t0) / max(1, len(res.sections))
    out = []
    for s in res.sections:
        plane = res.planes[s.plane_index]
        props = {"plane": getattr(plane, "label", None), "plane_index": s.plane_index,
                 "piece": s.piece.piece, "mode": res.mode}
        out.append(PartOutcome(item, s.index, path, "mesh", f"{path}: section {s.index}",
                               format="mesh", properties=props, holes=len(s.piece.holes),
                               tolerance=float(getattr(s.grasps, "tol", 0.0)), ropes=s.ropes,
                               grasps=s.grasps if opts.grasps else None,
                               grasps3d=tuple(s.grasps3d) if opts.grasps else None,
                               seconds=share))
    return out


def _image_file(opts: BatchOptions, item: int, path: str) -> list[PartOutcome]:
    t0 = time.perf_counter()
    try:
        from ..parts import image as images

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = images.analyse_image(path, gripper=opts.gripper,
                                       **opts.search(images.DEFAULT_ANGLE_TOL))
    except Exception as exc:  # noqa: BLE001
        return [_failed(item, None, path, "image", path, exc, time.perf_counter() - t0)]
    share = (time.perf_counter() - t0) / max(1, len(res.contours))
    out = []
    for c in res.contours:
        props = {"area_px": c.area_px, "touches_border": c.touches_border,
                 "raw_points": c.raw_points}
        out.append(PartOutcome(item, c.index, path, "image", f"{path}: contour {c.index}",
                               format="image", properties=props, holes=c.holes,
                               tolerance=float(getattr(c.grasps, "tol", 0.0)), ropes=c.ropes,
                               grasps=c.grasps if opts.grasps else None, seconds=share))
    return out


def _table_rows(opts: BatchOptions, seg: Segment) -> list[PartOutcome]:
    path = seg.source.path
    t0 = time.perf_counter()
    try:
        geoms, ids = table_geometries(path, seg.start, seg.count, opts.geometry_column,
                                      opts.id_column)
    except Exception as exc:  # noqa: BLE001 - the whole range fails, row by row
        t = (time.perf_counter() - t0) / seg.count
        return [_failed(seg.first + k, None, path, "polygon", f"{path}: row {seg.start + k}",
                        exc, t) for k in range(seg.count)]
    share = (time.perf_counter() - t0) / max(1, seg.count)
    out = []
    for k in range(seg.count):
        row = seg.start + k
        item = seg.first + k
        label = f"{path}: row {row}"
        props = {"row": row}
        if ids is not None:
            v = ids[k]
            if not (v is None or isinstance(v, (str, int, float, bool))):
                v = str(v)  # a date, a decimal: kept as its text
            props[opts.id_column] = v
            label += f" ({opts.id_column} {v!r})"
        t1 = time.perf_counter()
        wkb = geoms[k] if k < len(geoms) else None
        try:
            if wkb is None:
                raise cio.ParseError("null geometry", source=label)
            res = cio.parse(wkb, "wkb", name=label, scale=opts.scale, flip_y=opts.flip_y)
        except Exception as exc:  # noqa: BLE001
            out.append(_failed(item, None, path, "polygon", label, exc,
                               share + time.perf_counter() - t1, properties=props))
            continue
        for rec in res.polygons:
            rec.properties = {**props, **rec.properties}
            if len(res.polygons) > 1:
                rec.name = f"{label}: polygon {rec.index}"
            else:
                rec.name = label
        out.extend(_polygon_records(opts, res.polygons, item, path, "wkb",
                                    share + time.perf_counter() - t1))
    return out


def analyse_segments(opts: BatchOptions, segments) -> list[PartOutcome]:
    """Every part of the items of ``segments``, in item order."""
    out: list[PartOutcome] = []
    for seg in segments:
        src = seg.source
        if src.kind == "table":
            out.extend(_table_rows(opts, seg))
        elif src.kind == "mesh":
            out.extend(_mesh_file(opts, seg.first, src.path))
        elif src.kind == "image":
            out.extend(_image_file(opts, seg.first, src.path))
        else:
            out.extend(_polygon_file(opts, seg.first, src.path))
    return out


def warm_up() -> float:
    """Compile (or load from numba's cache) the kernels of the polygon
    analysis once in this process; returns the seconds it took."""
    t0 = time.perf_counter()
    with jit_mode("compiled"):  # a batch is long work: never interpret
        g = grasps(ropes([(0, 0), (4, 0), (4, 3), (2, 1), (0, 3)]), Gripper())
        len(g)
    return time.perf_counter() - t0
