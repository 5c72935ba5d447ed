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
     constant cross-section; for a thin plate (thickness at most
     :data:`~convexrope.parts.planes.THIN_PLATE_RATIO` of its smallest
     extent across), also the principal planes across the thickness, whose
     sections are thin strips for squeezing the plate across its thickness;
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
4. Every planar grasp is lifted back to 3D (:class:`~convexrope.parts.lifting.Grasp3D`):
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

The steps live in :mod:`._mesh_loading` (1), :mod:`.planes` (2),
:mod:`.sections` (3) and :mod:`.lifting` (4); this module runs them
(:func:`analyse_mesh`) and holds the results (:class:`MeshAnalysis`,
:class:`Section`).  Every public name of those steps is importable from here.
Figures: :func:`convexrope.plotting.mesh_figure`.

Example (needs the ``mesh`` extra)::

    import trimesh
    from convexrope.parts import mesh as slicing

    bar = trimesh.creation.box((30.0, 10.0, 4.0))
    res = slicing.analyse_mesh(bar)
    res.mode                        # 'auto-extrusion'
    res.sections[0].polygon         # the 30 x 10 rectangle, in the plane's frame
    res.grasps[0].pose              # 4x4 gripper pose of the best grasp
"""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass, field

import numpy as np

from ..core.result import Ropes
from ..errors import InvalidPolygonError, MeshError, SectionError, SectionWarning
from ..io.documents import document, jsonable, ropes_record
from ._mesh_loading import load_mesh, mesh_info, mesh_scale
from .frames import PlaneFrame, analyse_polygon, options_record
from .lifting import Grasp3D, grasps3d_arrays, lift_grasp
from .planes import (
    DEFAULT_EXTRUSION_TOL,
    Extrusion,
    auto_planes,
    detect_extrusions,
    parallel_planes,
    plane,
    principal_planes,
)
from .sections import (
    DEFAULT_RELATIVE_TOLERANCE,
    SectionPolygon,
    _warn,
    cut,
    trimesh_plane_segments,
)

__all__ = [
    "DEFAULT_ANGLE_TOL",
    "DEFAULT_EXTRUSION_TOL",
    "DEFAULT_RELATIVE_TOLERANCE",
    "Extrusion",
    "Grasp3D",
    "MESH_TOL_ULPS",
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
    "mesh_info",
    "mesh_scale",
    "parallel_planes",
    "plane",
    "principal_planes",
    "section_tol",
    "trimesh_plane_segments",
]

#: Default parallelism tolerance (radians) for grasps on mesh sections: the
#: section of a rotated part, or of a mesh stored in single precision (STL),
#: has parallel faces parallel only to rounding.  0 asks for exact parallelism.
DEFAULT_ANGLE_TOL = 1e-4

#: The length tolerance of a section, in units in the last place of a
#: float32 coordinate of the mesh's largest magnitude (meshes are stored in
#: single precision: STL always, most binary PLY/GLB), unless the cleaning
#: tolerance of :func:`cut` is larger.
MESH_TOL_ULPS = 8


def section_tol(mesh, tolerance: float | None = None) -> float:
    """The length tolerance of the sections of ``mesh``: the larger of
    :data:`MESH_TOL_ULPS` float32 ulps of its largest coordinate and the
    section cleaning tolerance (vertices within it of their neighbours'
    segment are removed, so the polygon is that close to the section)."""
    clean = DEFAULT_RELATIVE_TOLERANCE * mesh_scale(mesh) if tolerance is None else float(tolerance)
    big = float(np.abs(np.asarray(mesh.vertices)).max())
    return max(clean, MESH_TOL_ULPS * big * 2.0**-23)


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
                "tol": self.grasps.tol,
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
        ``angle_tol``, ``kinds``, ``top``, ``tolerance``.
    mesh : trimesh.Trimesh
    gripper : convexrope.grasp.Gripper
        The gripper every section was analysed with.
    """

    info: dict
    mode: str
    planes: tuple
    extrusion: Extrusion | None
    sections: tuple
    warnings: tuple
    options: dict
    mesh: object = field(repr=False, default=None)
    gripper: object = None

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
        :func:`convexrope.parts.lifting.grasps3d_arrays`)."""
        return grasps3d_arrays(self.grasps)

    def save_npz(self, path) -> None:
        """Write :meth:`to_arrays` to an ``.npz`` file."""
        np.savez(path, **self.to_arrays())

    def to_dict(self) -> dict:
        """The ``mesh`` JSON document (schema version
        :data:`convexrope.io.documents.SCHEMA_VERSION`, ``$defs/mesh_document``)."""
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
                options=options_record(self.options, self.gripper),
                warnings=list(self.warnings),
                sections=[s.to_dict() for s in self.sections],
                grasps=[{"rank": i + 1, **g.to_dict()} for i, g in enumerate(self.grasps)],
            )
        )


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
    tol = section_tol(mesh, tolerance)
    for pi, fr in enumerate(frames):
        ext = next((e for e in extrusions if e.holds(fr, extrusion_tol)), None)
        for piece in cut(mesh, fr, tolerance=tolerance, messages=msgs):
            label = f"{fr.describe()}, piece {piece.piece}"  # for messages
            try:
                r, gs = analyse_polygon(piece.polygon, gripper=gripper, angle_tol=angle_tol,
                                        kinds=kinds, top=top, tol=tol)
            except InvalidPolygonError as exc:
                _warn(msgs, f"{label}: the section polygon cannot be analysed: {exc}; skipped")
                continue
            idx = len(sections)
            axis = None if ext is None else ext.axis
            rng = None if ext is None else (ext.start, ext.end)
            g3 = tuple(lift_grasp(g, fr, n=r.n, section=idx, axis=axis, axis_range=rng)
                       for g in gs)
            sections.append(Section(idx, pi, piece, r, gs, g3, ext))
    if not sections:
        reasons = "; ".join(msgs) if msgs else "no plane given"
        raise SectionError(f"{name}: no section polygon to analyse: {reasons}")
    opts = {
        "angle_tol": angle_tol,
        "kinds": list(kinds),
        "top": top,
        "tolerance": (DEFAULT_RELATIVE_TOLERANCE * mesh_scale(mesh) if tolerance is None
                      else float(tolerance)),
    }
    return MeshAnalysis(
        info=mesh_info(mesh, name),
        mode=mode,
        planes=tuple(frames),
        extrusion=extrusion,
        sections=tuple(sections),
        warnings=tuple(msgs),
        options=opts,
        mesh=mesh,
        gripper=gripper,
    )
