"""Grasps on 3D parts through planar cross-sections (extra ``[mesh]``: trimesh).

The paper (Sec. I) notes that extrusions and punched parts "have one
uninteresting axis": their cross-section holds all the information, and the
rope construction applies to it; more complex solids may be treated through
"well-chosen planes".  This module does both:

1. :func:`load_mesh` reads whatever trimesh reads (STL, OBJ, PLY, OFF,
   GLB/GLTF, 3MF, ...), a scene being flattened into one mesh.
2. Planes: one plane (:func:`plane`), a family of parallel planes
   (:func:`parallel_planes`), or :func:`auto_planes`:

   * for an extrusion or punched part (:func:`detect_extrusions`: every face
     is either parallel to one direction, a *side* face, or perpendicular to
     it, a *cap*, and the caps lie in exactly two planes with equal areas),
     the single plane halfway between the caps, whose section is the
     constant cross-section;
   * otherwise three planes through the centroid (the center of mass of a
     closed mesh, else of its surface), perpendicular to the principal axes
     of inertia, in order of increasing principal moment: the first cuts
     across the part's longest direction, where a parallel-jaw gripper
     usually takes a long part.

3. Each plane is cut through the mesh's faces
   (``trimesh.intersections.mesh_plane``) and the segments are joined into
   closed loops here (a vertex that ends one segment only, or joins more
   than two, is reported, never guessed at); the loops are expressed in
   the plane's 2D frame (:class:`~convexrope.parts.frames.PlaneFrame`:
   ``p = origin + x*u + y*v``), cleaned (vertices within ``tolerance`` of the
   segment joining their neighbours, such as the points where the plane
   crosses the diagonals of a triangulated side face, are removed), sorted
   into outer boundaries and holes by nesting, and each outer boundary (one
   per connected piece of the section) is analysed with
   :func:`convexrope.ropes` and :func:`convexrope.grasps`.  Holes are
   recorded (``Section.piece.holes``) but, as for any polygon here, cannot change
   what is reachable from outside within the plane.
4. Every planar grasp is lifted back to 3D (:class:`~convexrope.parts.frames.Grasp3D`):
   contact points, finger points, approach and closing vectors, width, a 4x4
   gripper pose (x: closing axis, z: approach from the palm toward the part,
   y = z x x, origin midway between the finger lines where both fingers
   touch the part) and, for an extrusion, the range along the axis over
   which the grasp holds.

A plane that misses the mesh, touches it only in a face, or gives open or
non-simple loops (an open or broken mesh) yields a :class:`SectionWarning`
naming the plane, and that loop or plane is skipped;
:class:`SectionError` is raised only when no plane gives any polygon.

Section polygons are counterclockwise in the plane's frame and start at
their lexicographically smallest vertex (min x, then min y); the 2D results
(``Section.ropes``, ``Section.grasps``) use that numbering.

Example (needs the ``mesh`` extra)::

    import trimesh
    from convexrope import slicing

    bar = trimesh.creation.box((30.0, 10.0, 4.0))
    res = slicing.analyse_mesh(bar)
    res.mode                        # 'auto-extrusion'
    res.sections[0].polygon         # the 30 x 10 rectangle, in the plane's frame
    res.grasps[0].pose              # 4x4 gripper pose of the best grasp
"""

from __future__ import annotations

import functools
import os
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..core.result import Ropes
from ..errors import InvalidPolygonError
from .frames import (
    PlaneFrame,
    _canonical_ring,
    _signed_area,
    analyse_polygon,
    canonical_direction,
    clean_ring,
    grasps3d_arrays,
    lift_grasp,
    plane_frame,
)

__all__ = [
    "DEFAULT_ANGLE_TOL",
    "DEFAULT_EXTRUSION_TOL",
    "DEFAULT_RELATIVE_TOLERANCE",
    "Extrusion",
    "MeshAnalysis",
    "MeshError",
    "PlaneFrame",
    "Section",
    "SectionError",
    "SectionPolygon",
    "SectionWarning",
    "analyse_mesh",
    "auto_planes",
    "cut",
    "detect_extrusions",
    "load_mesh",
    "parallel_planes",
    "plane",
    "principal_planes",
]

#: Default parallelism tolerance (radians) for grasps on mesh sections: the
#: section of a rotated part, or of a mesh stored in single precision (STL),
#: has parallel faces parallel only to rounding.  0 asks for exact parallelism.
DEFAULT_ANGLE_TOL = 1e-4

#: Default cleaning tolerance, relative to the diagonal of the mesh's
#: bounding box (see :func:`cut`).
DEFAULT_RELATIVE_TOLERANCE = 1e-6

#: Default tolerance of :func:`detect_extrusions` (on unit-normal dot
#: products, and relative to the bounding-box diagonal for cap positions).
DEFAULT_EXTRUSION_TOL = 1e-4


class MeshError(ValueError):
    """A mesh file cannot be read, or holds no triangles."""


class SectionError(ValueError):
    """No plane gave a section polygon that could be analysed."""


class SectionWarning(UserWarning):
    """A plane, or one loop of its section, was skipped (the message names it)."""


def _trimesh():
    try:
        import trimesh
    except ImportError as exc:  # pragma: no cover - exercised without the extra
        raise ImportError(
            "convexrope.parts.mesh needs trimesh: pip install 'convexrope[mesh]'"
        ) from exc
    return trimesh


# -- loading -------------------------------------------------------------


def load_mesh(source, *, file_type: str | None = None):
    """A ``trimesh.Trimesh`` from a path, an open file (give ``file_type``),
    a ``Trimesh`` (returned as is) or a ``trimesh.Scene`` (its meshes
    concatenated, transforms applied).

    Raises
    ------
    MeshError
        If the file does not exist, cannot be parsed, or holds no triangles.
    """
    trimesh = _trimesh()
    name = source if isinstance(source, (str, os.PathLike)) else "<mesh>"
    if isinstance(source, trimesh.Trimesh):
        mesh = source
    elif isinstance(source, trimesh.Scene):
        mesh = source.to_mesh()
    else:
        if isinstance(source, (str, os.PathLike)):
            path = os.fspath(source)
            if not os.path.exists(path):
                raise MeshError(f"{path}: no such file")
            if os.path.isdir(path):
                raise MeshError(f"{path}: is a directory, not a mesh file")
            if file_type is None and "." not in os.path.basename(path):
                raise MeshError(
                    f"{path}: cannot tell the mesh format without a file extension "
                    "(.stl, .obj, .ply, .off, .glb, .gltf, .3mf, ...)"
                )
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                mesh = trimesh.load_mesh(source, file_type=file_type)
        except MeshError:
            raise
        except ImportError as exc:  # e.g. lxml for 3MF
            raise ImportError(
                f"{name}: reading this format needs a package that is not installed: "
                f"{exc} (pip install 'convexrope[mesh]')"
            ) from None
        except Exception as exc:  # trimesh raises many kinds for bad files
            msg = str(exc) or type(exc).__name__
            raise MeshError(f"{name}: cannot read a mesh: {msg}") from None
    if not isinstance(mesh, trimesh.Trimesh):
        raise MeshError(f"{name}: holds no triangle mesh (got {type(mesh).__name__})")
    if len(mesh.faces) == 0:
        raise MeshError(f"{name}: the mesh has no triangles")
    if not np.all(np.isfinite(mesh.vertices)):
        raise MeshError(f"{name}: the mesh has non-finite vertex coordinates")
    return mesh


def _scale(mesh) -> float:
    lo, hi = mesh.bounds
    return float(np.linalg.norm(hi - lo))


def _mesh_info(mesh, source: str) -> dict:
    lo, hi = mesh.bounds
    info = {
        "source": source,
        "faces": len(mesh.faces),
        "vertices": len(mesh.vertices),
        "watertight": bool(mesh.is_watertight),
        "bounds": [lo.tolist(), hi.tolist()],
        "area": float(mesh.area),
        "volume": float(mesh.volume) if mesh.is_volume else None,
        "units": getattr(mesh, "units", None),
    }
    return info


# -- planes --------------------------------------------------------------


def plane(origin, normal, label: str | None = None) -> PlaneFrame:
    """One plane through ``origin`` with normal ``normal`` (not necessarily unit)."""
    o = np.asarray(origin, dtype=np.float64)
    n = np.asarray(normal, dtype=np.float64)
    return plane_frame(n, o, label or "")


def parallel_planes(normal, heights, origin=(0.0, 0.0, 0.0)) -> list[PlaneFrame]:
    """Planes perpendicular to ``normal`` through ``origin + h * unit(normal)``
    for each ``h`` in ``heights`` (signed distances from ``origin``)."""
    o = np.asarray(origin, dtype=np.float64).reshape(-1)
    nn = np.asarray(normal, dtype=np.float64).reshape(-1)
    fr = plane_frame(nn, o)  # validates and normalises
    hs = np.asarray(heights, dtype=np.float64).reshape(-1)
    if hs.size == 0:
        raise ValueError("parallel_planes needs at least one height")
    if not np.all(np.isfinite(hs)):
        raise ValueError(f"heights must be finite numbers, got {hs.tolist()}")
    out = []
    for h in hs.tolist():
        out.append(
            plane_frame(
                fr.normal,
                o + h * fr.normal,
                f"height {h:.6g} along ({', '.join(f'{x:.6g}' for x in fr.normal)})",
            )
        )
    return out


@dataclass(frozen=True, eq=False)
class Extrusion:
    """A mesh recognised as a prism: an extrusion or a punched part.

    Attributes
    ----------
    axis : (3,) float64
        Unit extrusion direction (:func:`~convexrope.parts.frames.canonical_direction`
        sign: its largest component positive).
    start, end : float
        Positions ``p . axis`` of the two caps, ``start < end``.
    cap_area : float
        Area of one cap: the area of the cross-section.
    side_faces, cap_faces : int
        How many faces are parallel / perpendicular to the axis.
    """

    axis: np.ndarray
    start: float
    end: float
    cap_area: float
    side_faces: int
    cap_faces: int

    @property
    def length(self) -> float:
        return self.end - self.start

    @property
    def mid(self) -> float:
        return 0.5 * (self.start + self.end)

    def mid_plane(self) -> PlaneFrame:
        """The plane halfway between the caps, normal to the axis."""
        a = self.axis
        return plane_frame(
            a,
            self.mid * a,
            f"extrusion mid-plane (axis ({', '.join(f'{x:.6g}' for x in a)}), "
            f"caps at {self.start:.6g} and {self.end:.6g})",
        )

    def holds(self, frame: PlaneFrame, tol: float = DEFAULT_EXTRUSION_TOL) -> bool:
        """Whether ``frame`` is a plane across this extrusion (normal to the
        axis, strictly between the caps)."""
        if abs(float(frame.normal @ self.axis)) < 1.0 - tol:
            return False
        s = float(frame.origin @ self.axis)
        return self.start < s < self.end

    def to_dict(self) -> dict:
        return {
            "axis": self.axis.tolist(),
            "start": self.start,
            "end": self.end,
            "length": self.length,
            "cap_area": self.cap_area,
            "side_faces": self.side_faces,
            "cap_faces": self.cap_faces,
        }


def _canonical_rows(n: np.ndarray) -> np.ndarray:
    k = np.argmax(np.abs(n), axis=1)
    sign = np.where(n[np.arange(len(n)), k] < 0, -1.0, 1.0)
    return n * sign[:, None]


def detect_extrusions(mesh, tol: float = DEFAULT_EXTRUSION_TOL, max_candidates: int = 16):
    """Every direction along which ``mesh`` is a prism, best first.

    A direction ``a`` qualifies when every face of non-zero area is a side
    face (``|n . a| <= tol``) or a cap (``|n . a| >= 1 - tol``), every cap
    vertex lies on one of the two extreme planes ``p . a = min`` or ``max``
    (within ``tol`` times the bounding-box diagonal), both caps have area and
    equal areas (to 0.1 %), and, for a closed mesh, volume = cap area x
    length (to 0.1 %).  Candidates are the face-normal directions, largest
    total area first (at most ``max_candidates``).  Several directions
    qualify only for box-like parts (every face parallel or perpendicular to
    each); they are returned by decreasing cap area (a punched plate's face
    first).

    Returns
    -------
    list of Extrusion
    """
    mesh = load_mesh(mesh)
    normals = np.asarray(mesh.face_normals, dtype=np.float64)
    areas = np.asarray(mesh.area_faces, dtype=np.float64)
    scale = _scale(mesh)
    good = (areas > 0) & np.all(np.isfinite(normals), axis=1)
    good &= np.linalg.norm(normals, axis=1) > 0.5
    if not good.any() or scale == 0:
        return []
    nrm = normals[good]
    ar = areas[good]
    faces = np.asarray(mesh.faces)[good]
    can = _canonical_rows(nrm)
    key = np.round(can / (10.0 * tol)).astype(np.int64)
    _, inv = np.unique(key, axis=0, return_inverse=True)
    inv = inv.reshape(-1)
    cluster_area = np.bincount(inv, weights=ar)
    order = np.argsort(-cluster_area, kind="stable")[:max_candidates]
    verts = np.asarray(mesh.vertices, dtype=np.float64)
    found: list[Extrusion] = []
    for c in order.tolist():
        sel = inv == c
        a = (can[sel] * ar[sel, None]).sum(axis=0)
        a = canonical_direction(a)
        if any(abs(float(a @ e.axis)) >= 1.0 - tol for e in found):
            continue
        d = np.abs(nrm @ a)
        side = d <= tol
        cap = d >= 1.0 - tol
        if not np.all(side | cap):
            continue
        s = verts @ a
        smin, smax = float(s.min()), float(s.max())
        length = smax - smin
        if length <= tol * scale:
            continue
        sc = s[faces[cap]]  # (k, 3)
        lo = np.abs(sc - smin) <= tol * scale
        hi = np.abs(sc - smax) <= tol * scale
        if not np.all(lo | hi):
            continue
        bottom = np.all(lo, axis=1)
        top = np.all(hi, axis=1)
        if not np.all(bottom | top):
            continue
        a_bot = float(ar[cap][bottom].sum())
        a_top = float(ar[cap][top].sum())
        if a_bot <= 0 or a_top <= 0 or abs(a_bot - a_top) > 1e-3 * max(a_bot, a_top):
            continue
        cap_area = 0.5 * (a_bot + a_top)
        if mesh.is_volume:
            vol = abs(float(mesh.volume))
            if abs(vol - cap_area * length) > 1e-3 * max(vol, cap_area * length):
                continue
        found.append(
            Extrusion(a, smin, smax, cap_area, int(side.sum()), int(cap.sum()))
        )
    found.sort(key=lambda e: -e.cap_area)
    return found


def _surface_moments(mesh):
    """Centroid and second-moment matrix about it of the mesh's surface
    (exact for triangles)."""
    tri = np.asarray(mesh.triangles, dtype=np.float64)
    area = np.asarray(mesh.area_faces, dtype=np.float64)
    total = float(area.sum())
    if total <= 0:
        c = np.asarray(mesh.vertices).mean(axis=0)
        return c, np.eye(3)
    cen = tri.mean(axis=1)
    c = (cen * area[:, None]).sum(axis=0) / total
    t = tri - c
    ssum = t.sum(axis=1)
    m = np.einsum("k,kij,kil->jl", area, t, t) + np.einsum("k,ki,kl->il", area, ssum, ssum)
    return c, m / 12.0


def principal_planes(mesh) -> list[PlaneFrame]:
    """Three planes through the centroid perpendicular to the principal axes.

    For a closed mesh the center of mass and the inertia tensor are used,
    otherwise the surface's centroid and second moments.  The planes come in
    order of increasing principal moment of inertia: the first plane's normal
    is the part's long axis, so it cuts across the part."""
    mesh = load_mesh(mesh)
    if mesh.is_volume:
        c = np.asarray(mesh.center_mass, dtype=np.float64)
        inertia = np.asarray(mesh.moment_inertia, dtype=np.float64)
    else:
        c, second = _surface_moments(mesh)
        inertia = np.trace(second) * np.eye(3) - second
    w, vecs = np.linalg.eigh(0.5 * (inertia + inertia.T))
    out = []
    for k in np.argsort(w, kind="stable").tolist():
        a = canonical_direction(vecs[:, k])
        out.append(
            plane_frame(
                a,
                c,
                f"principal plane {len(out) + 1} (through the centroid, normal to the axis "
                f"({', '.join(f'{x:.4g}' for x in a)}) of principal moment {w[k]:.4g})",
            )
        )
    return out


def auto_planes(mesh, tol: float = DEFAULT_EXTRUSION_TOL):
    """The automatic choice of planes (see the module notes).

    Returns
    -------
    (planes, extrusion)
        ``[extrusion.mid_plane()]`` and the :class:`Extrusion` when the mesh
        is a prism, else the three :func:`principal_planes` and ``None``.
    """
    ex = detect_extrusions(mesh, tol)
    if ex:
        return [ex[0].mid_plane()], ex[0]
    return principal_planes(mesh), None


# -- cutting -------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class SectionPolygon:
    """One connected piece of a plane's section.

    Attributes
    ----------
    plane : PlaneFrame
    piece : int
        Index of the piece within its plane (largest area first).
    polygon : (n, 2) float64
        The outer boundary, counterclockwise in the plane's frame, starting at
        its lexicographically smallest vertex.
    holes : tuple of (k, 2) arrays
        The loops directly inside it (clockwise).
    area : float
        Area enclosed by the outer boundary (holes not subtracted).
    """

    plane: PlaneFrame
    piece: int
    polygon: np.ndarray
    holes: tuple
    area: float

    @property
    def polygon_3d(self) -> np.ndarray:
        return self.plane.to_3d(self.polygon)

    @property
    def net_area(self) -> float:
        return self.area - sum(abs(_signed_area(h)) for h in self.holes)


def _inside(pt: np.ndarray, ring: np.ndarray) -> bool:
    """Even-odd point-in-polygon test."""
    x, y = float(pt[0]), float(pt[1])
    a = ring
    b = np.roll(ring, -1, axis=0)
    cond = (a[:, 1] > y) != (b[:, 1] > y)
    with np.errstate(invalid="ignore", divide="ignore"):
        xi = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    return bool(np.count_nonzero(cond & (x < xi)) % 2)


def _warn(msgs: list, text: str) -> None:
    msgs.append(text)
    warnings.warn(text, SectionWarning, stacklevel=3)


def trimesh_plane_segments(mesh, frame: PlaneFrame) -> np.ndarray:
    """The segments ``(m, 2, 3)`` where the plane cuts the mesh's faces
    (``trimesh.intersections.mesh_plane``)."""
    from trimesh.intersections import mesh_plane

    lines = mesh_plane(mesh, plane_normal=frame.normal, plane_origin=frame.origin)
    return np.asarray(lines, dtype=np.float64).reshape(-1, 2, 3)


def _fmt_pt(p) -> str:
    return "(" + ", ".join(f"{float(x):.6g}" for x in p) + ")"


def _loops_from_segments(lines: np.ndarray, merge_tol: float):
    """Closed loops from unordered section segments ``(m, 2, 3)``.

    Endpoints closer than ``merge_tol`` are one vertex; repeated and
    zero-length segments are dropped.  Every connected component whose
    vertices all have two segments is a loop; the others are returned as
    problems (open chains end at degree-1 vertices, loops touch or branch
    at vertices of degree 3 or more) and not as loops.

    Returns
    -------
    (loops, problems)
        ``loops``: list of ``(k, 3)`` vertex arrays in order;
        ``problems``: list of ``(kind, point)`` with kind ``'open'`` or
        ``'branch'``.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    pts = lines.reshape(-1, 3)
    m = len(pts)
    if m == 0:
        return [], []
    pairs = cKDTree(pts).query_pairs(merge_tol, output_type="ndarray")
    if len(pairs):
        g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(m, m))
        _, vid = connected_components(g, directed=False)
    else:
        vid = np.arange(m)
    # representative coordinates: the first point of each group
    _, first = np.unique(vid, return_index=True)
    coords = pts[first]
    remap = np.empty(vid.max() + 1, dtype=np.int64)
    remap[vid[first]] = np.arange(len(first))
    vid = remap[vid]
    seg = vid.reshape(-1, 2)
    seg = seg[seg[:, 0] != seg[:, 1]]
    if len(seg) == 0:
        return [], []
    seg = np.unique(np.sort(seg, axis=1), axis=0)
    nv = len(coords)
    deg = np.bincount(seg.ravel(), minlength=nv)
    adj = coo_matrix((np.ones(len(seg)), (seg[:, 0], seg[:, 1])), shape=(nv, nv))
    ncomp, comp = connected_components(adj, directed=False)
    nbr = [[] for _ in range(nv)]
    for a, b in seg.tolist():
        nbr[a].append(b)
        nbr[b].append(a)
    loops, problems = [], []
    used = np.bincount(comp[seg[:, 0]], minlength=ncomp) > 0
    for c in range(ncomp):
        if not used[c]:
            continue
        members = np.flatnonzero(comp == c)
        bad = members[deg[members] != 2]
        if len(bad):
            for v in bad.tolist():
                problems.append(("open" if deg[v] == 1 else "branch", coords[v]))
            continue
        start = int(members[0])
        order = [start]
        prev, cur = -1, start
        while True:
            a, b = nbr[cur]
            nxt = a if a != prev else b
            if nxt == start:
                break
            order.append(nxt)
            prev, cur = cur, nxt
        loops.append(coords[order])
    return loops, problems


def cut(mesh, frame: PlaneFrame, *, tolerance: float | None = None, messages=None):
    """The section of ``mesh`` by one plane, as :class:`SectionPolygon` pieces.

    The plane's segments through the mesh's faces
    (``trimesh.intersections.mesh_plane``) are joined into loops here: a
    connected set of segments in which some vertex ends one segment only (an
    open chain) or joins more than two (pieces touching, a non-manifold
    mesh) is reported and skipped rather than guessed at.

    ``tolerance`` (mesh units; default :data:`DEFAULT_RELATIVE_TOLERANCE`
    times the bounding-box diagonal) is used by :func:`clean_ring`.  Problems
    (no intersection, open chains, loops of no area, non-simple loops) are
    reported as :class:`SectionWarning` naming the plane, and appended to the
    list ``messages`` when given; the affected loops are skipped.  Outer
    boundaries are checked for simplicity (exactly) here.
    """
    mesh = load_mesh(mesh)
    msgs = messages if messages is not None else []
    tol = DEFAULT_RELATIVE_TOLERANCE * _scale(mesh) if tolerance is None else float(tolerance)
    where = frame.describe()
    scale = _scale(mesh)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            lines = trimesh_plane_segments(mesh, frame)
            loops3, problems = _loops_from_segments(lines, 1e-9 * max(scale, 1e-300))
    except ImportError as exc:  # scipy missing
        raise ImportError(
            f"cutting meshes needs scipy: pip install 'convexrope[mesh]' ({exc})"
        ) from None
    except Exception as exc:  # trimesh failing on degenerate input
        _warn(msgs, f"{where}: trimesh could not cut the mesh ({type(exc).__name__}: {exc}); "
                    "plane skipped")
        return []
    if len(lines) == 0:
        s = np.asarray(mesh.vertices) @ frame.normal
        lo, hi = float(s.min()), float(s.max())
        off = frame.offset
        eps = 1e-9 * max(1.0, scale)
        if off < lo - eps or off > hi + eps:
            why = (f"does not meet the mesh (the mesh spans {lo:.6g} to {hi:.6g} along the "
                   f"normal, the plane is at {off:.6g})")
        elif off <= lo + eps or off >= hi - eps:
            why = (f"only touches the mesh at its extreme along the normal ({off:.6g}), "
                   "where its faces lie in the plane: the section is empty")
        else:
            why = ("gives an empty section (it only touches the mesh, or meets it only in "
                   "faces lying in the plane)")
        _warn(msgs, f"{where} {why}; plane skipped")
        return []
    ends = [p for kind, p in problems if kind == "open"]
    branches = [p for kind, p in problems if kind == "branch"]
    if ends:
        _warn(
            msgs,
            f"{where}: the section has open chains ending at "
            f"{', '.join(_fmt_pt(p) for p in ends[:4])}{' ...' if len(ends) > 4 else ''} "
            "(the mesh is open or broken there, or the plane runs along a face); "
            "the pieces they belong to are skipped",
        )
    if branches:
        _warn(
            msgs,
            f"{where}: section loops touch or branch at "
            f"{', '.join(_fmt_pt(p) for p in branches[:4])}"
            f"{' ...' if len(branches) > 4 else ''} (pieces of the part meet there, or "
            "the mesh is not a closed manifold); the pieces they belong to are skipped",
        )
    dangling = bool(problems)
    loops = []
    for k, l3 in enumerate(loops3):
        ring = clean_ring(frame.to_2d(np.asarray(l3, dtype=np.float64)), tol)
        if len(ring) < 3 or abs(_signed_area(ring)) <= tol * tol:
            _warn(msgs, f"{where}: section loop {k} encloses no area; skipped")
            continue
        loops.append((k, _canonical_ring(ring)))
    if not loops:
        if not dangling:
            _warn(msgs, f"{where}: the section has no closed loop; plane skipped")
        return []
    # nesting: depth = how many other loops contain it (loops are disjoint)
    depth = []
    parent = []
    for i, (_, ring) in enumerate(loops):
        inside = [j for j, (_, other) in enumerate(loops) if j != i and _inside(ring[0], other)]
        depth.append(len(inside))
        parent.append(min(inside, key=lambda j: abs(_signed_area(loops[j][1])))
                      if inside else -1)
    pieces = []
    for i, (k, ring) in enumerate(loops):
        if depth[i] % 2:
            continue
        holes = tuple(loops[j][1][::-1].copy() for j in range(len(loops))
                      if parent[j] == i and depth[j] % 2)
        pieces.append((k, ring, holes))
    pieces.sort(key=lambda t: (-_signed_area(t[1]), t[0]))
    out = []
    for _k, ring, holes in pieces:
        out.append(SectionPolygon(frame, len(out), ring, holes, _signed_area(ring)))
    return out


# -- analysis ------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Section:
    """One analysed piece of a section.

    Attributes
    ----------
    index : int
        Position in :attr:`MeshAnalysis.sections`.
    plane_index : int
        Which of :attr:`MeshAnalysis.planes` it lies in.
    piece : SectionPolygon
    ropes : Ropes
        Ropes of ``piece.polygon`` (the section's own vertex numbering).
    grasps : Grasps
        Planar grasps of ``piece.polygon``, best first.
    grasps3d : tuple of Grasp3D
        The same grasps lifted into 3D, in the same order.
    extrusion : Extrusion or None
        Set when the plane cuts across an extrusion: every grasp then holds
        all along the axis between its caps.
    """

    index: int
    plane_index: int
    piece: SectionPolygon
    ropes: Ropes
    grasps: object
    grasps3d: tuple
    extrusion: Extrusion | None = None

    @property
    def plane(self) -> PlaneFrame:
        return self.piece.plane

    @property
    def polygon(self) -> np.ndarray:
        return self.piece.polygon

    def to_dict(self) -> dict:
        """JSON-ready dict (schema ``$defs/section``): ``ropes`` is the ropes
        record of a ``ropes`` document, ``grasps`` the lifted grasps."""
        from ..io.documents import jsonable, ropes_record

        return jsonable(
            {
                "index": self.index,
                "plane_index": self.plane_index,
                "piece": self.piece.piece,
                "plane": self.plane.to_dict(),
                "polygon": self.polygon.tolist(),
                "polygon_3d": self.piece.polygon_3d.tolist(),
                "area": self.piece.area,
                "holes": [h.tolist() for h in self.piece.holes],
                "extrusion": None if self.extrusion is None else self.extrusion.to_dict(),
                "ropes": ropes_record(self.ropes),
                "grasps": [g.to_dict() for g in self.grasps3d],
            }
        )


@dataclass(frozen=True, eq=False)
class MeshAnalysis:
    """The result of :func:`analyse_mesh`.

    Attributes
    ----------
    info : dict
        The mesh: ``source``, ``faces``, ``vertices``, ``watertight``,
        ``bounds``, ``area``, ``volume`` (closed meshes), ``units``.
    mode : str
        ``'auto-extrusion'``, ``'auto-principal'``, ``'plane'`` or ``'planes'``.
    planes : tuple of PlaneFrame
    extrusion : Extrusion or None
        The prism the mesh was recognised as (also in the explicit modes).
    sections : tuple of Section
        Analysed pieces, plane by plane, largest piece first.
    warnings : tuple of str
        Every :class:`SectionWarning` raised on the way.
    options : dict
        ``angle_tol``, ``kinds``, ``top``, ``tolerance``, ``gripper``.
    """

    info: dict
    mode: str
    planes: tuple
    extrusion: Extrusion | None
    sections: tuple
    warnings: tuple
    options: dict
    mesh: object = field(repr=False, default=None)

    @functools.cached_property
    def grasps(self) -> tuple:
        """All lifted grasps of all sections, best score first (ties: section,
        then rank within the section)."""
        rows = []
        for s in self.sections:
            for r, g in enumerate(s.grasps3d):
                rows.append((-g.score, s.index, r, g))
        rows.sort(key=lambda t: t[:3])
        return tuple(t[3] for t in rows)

    def to_arrays(self) -> dict:
        """Numpy arrays of :attr:`grasps` (see
        :func:`convexrope.parts.frames.grasps3d_arrays`)."""
        return grasps3d_arrays(self.grasps)

    def save_npz(self, path) -> None:
        """Write :meth:`to_arrays` to an ``.npz`` file."""
        np.savez(path, **self.to_arrays())

    def to_dict(self) -> dict:
        """The ``mesh`` JSON document (schema version
        :data:`convexrope.io.documents.SCHEMA_VERSION`, ``$defs/mesh_document``)."""
        from ..io.documents import document, jsonable

        return jsonable(
            document(
                "mesh",
                mesh=self.info,
                mode=self.mode,
                frame_convention=(
                    "section point (x, y) = origin + x*u + y*v, normal = u x v; pose columns: "
                    "x = closing axis, y = approach x closing, z = approach (palm toward part), "
                    "origin = midway between the finger lines where both fingers touch the part"
                ),
                planes=[p.to_dict() for p in self.planes],
                extrusion=None if self.extrusion is None else self.extrusion.to_dict(),
                options=self.options,
                warnings=list(self.warnings),
                sections=[s.to_dict() for s in self.sections],
                grasps=[{"rank": i + 1, **g.to_dict()} for i, g in enumerate(self.grasps)],
            )
        )


def _gripper_dict(g) -> dict:
    return {
        "min_opening": g.min_opening,
        "max_opening": g.max_opening,
        "finger_length": g.finger_length,
        "mu": g.mu,
    }


def analyse_mesh(
    source,
    planes="auto",
    *,
    gripper=None,
    angle_tol: float = DEFAULT_ANGLE_TOL,
    kinds=("squeeze", "expansion"),
    top: int | None = None,
    tolerance: float | None = None,
    extrusion_tol: float = DEFAULT_EXTRUSION_TOL,
    name: str | None = None,
) -> MeshAnalysis:
    """Cut a mesh, analyse every section piece, lift the grasps into 3D.

    Parameters
    ----------
    source : path, Trimesh or Scene
    planes : ``"auto"``, a PlaneFrame, or a sequence of PlaneFrames
        ``"auto"`` uses :func:`auto_planes`; build planes with :func:`plane`
        or :func:`parallel_planes`.
    gripper : convexrope.grasp.Gripper, optional
        Units are the mesh's.
    angle_tol : float
        Parallelism tolerance in radians (default :data:`DEFAULT_ANGLE_TOL`).
    kinds, top
        As for :func:`convexrope.grasps` (``top`` per section).
    tolerance : float, optional
        Section cleaning tolerance in mesh units (see :func:`cut`).
    extrusion_tol : float
        Tolerance of :func:`detect_extrusions`.
    name : str, optional
        How to name the part in reports (default: the path, or ``<mesh>``).

    Raises
    ------
    MeshError
        The mesh cannot be read.
    SectionError
        No plane gave any polygon that could be analysed (the message lists
        the reasons).
    """
    from ..grasp.planner import Gripper

    if name is None:
        name = os.fspath(source) if isinstance(source, (str, os.PathLike)) else "<mesh>"
    mesh = load_mesh(source)
    gripper = gripper if gripper is not None else Gripper()
    msgs: list[str] = []
    extrusions = detect_extrusions(mesh, extrusion_tol)
    if isinstance(planes, str):
        if planes != "auto":
            raise ValueError(
                f"planes must be 'auto', a PlaneFrame or a list of them, not {planes!r}"
            )
        frames, ext = auto_planes(mesh, extrusion_tol)
        mode = "auto-extrusion" if ext is not None else "auto-principal"
    else:
        frames = [planes] if isinstance(planes, PlaneFrame) else list(planes)
        if not frames or not all(isinstance(f, PlaneFrame) for f in frames):
            raise ValueError("planes must be 'auto', a PlaneFrame or a non-empty list of them")
        mode = "plane" if len(frames) == 1 else "planes"
    extrusion = extrusions[0] if extrusions else None
    sections = []
    for pi, fr in enumerate(frames):
        ext = next((e for e in extrusions if e.holds(fr, extrusion_tol)), None)
        for piece in cut(mesh, fr, tolerance=tolerance, messages=msgs):
            label = f"{fr.describe()}, piece {piece.piece}"  # for messages
            try:
                r, gs, dicts = analyse_polygon(piece.polygon, gripper=gripper,
                                               angle_tol=angle_tol, kinds=kinds, top=top)
            except InvalidPolygonError as exc:
                _warn(msgs, f"{label}: the section polygon cannot be analysed: {exc}; skipped")
                continue
            idx = len(sections)
            axis = None if ext is None else ext.axis
            rng = None if ext is None else (ext.start, ext.end)
            g3 = tuple(lift_grasp(d, fr, n=r.n, section=idx, axis=axis, axis_range=rng)
                       for d in dicts)
            sections.append(Section(idx, pi, piece, r, gs, g3, ext))
    if not sections:
        reasons = "; ".join(msgs) if msgs else "no plane given"
        raise SectionError(f"{name}: no section polygon to analyse: {reasons}")
    opts = {
        "angle_tol": angle_tol,
        "kinds": list(kinds),
        "top": top,
        "tolerance": (DEFAULT_RELATIVE_TOLERANCE * _scale(mesh) if tolerance is None
                      else float(tolerance)),
        "gripper": _gripper_dict(gripper),
    }
    return MeshAnalysis(
        info=_mesh_info(mesh, name),
        mode=mode,
        planes=tuple(frames),
        extrusion=extrusion,
        sections=tuple(sections),
        warnings=tuple(msgs),
        options=opts,
        mesh=mesh,
    )


def figure(analysis: MeshAnalysis, **kw):
    """Transitional name of :func:`convexrope.plotting.mesh_figure` (for the
    command line until it calls that; not exported).  Figures belong to
    :mod:`convexrope.plotting`, which this module never imports at import time."""
    from ..plotting import mesh_figure

    return mesh_figure(analysis, **kw)
