"""Choosing the cutting planes of a mesh: given planes, parallel families,
extrusion (prism) detection and the principal planes of inertia.

:func:`auto_planes` is the automatic choice described in
:mod:`convexrope.parts.mesh`: the mid-plane of an extrusion
(:func:`detect_extrusions`), else the three :func:`principal_planes`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._mesh_loading import load_mesh, mesh_scale
from .frames import PlaneFrame, canonical_direction, plane_frame

__all__ = [
    "DEFAULT_EXTRUSION_TOL", "THIN_PLATE_RATIO", "Extrusion", "auto_planes", "detect_extrusions",
    "parallel_planes", "plane", "principal_planes",
]

#: Default tolerance of :func:`detect_extrusions` (on unit-normal dot
#: products, and relative to the bounding-box diagonal for cap positions).
DEFAULT_EXTRUSION_TOL = 1e-4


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
        """JSON-ready dict (schema ``$defs/extrusion``)."""
        from ..io.documents import jsonable

        return jsonable({
            "axis": self.axis,
            "start": self.start,
            "end": self.end,
            "length": self.length,
            "cap_area": self.cap_area,
            "side_faces": self.side_faces,
            "cap_faces": self.cap_faces,
        })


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
    scale = mesh_scale(mesh)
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


#: A prism is a thin plate when its length along the axis (the thickness) is
#: at most this share of its smallest extent across the axis; the automatic
#: choice then also cuts across the thickness.
THIN_PLATE_RATIO = 0.1


def _across_thickness(mesh, ex: Extrusion) -> list[PlaneFrame]:
    """For a thin plate, the principal planes that contain the plate's axis
    (normals across it): their sections are thin strips, for grasps that
    squeeze the plate across its thickness."""
    mid = ex.mid_plane()
    pts = np.asarray(mesh.vertices, dtype=np.float64) - mid.origin
    ext = [float(np.ptp(pts @ mid.u)), float(np.ptp(pts @ mid.v))]
    if not ex.length <= THIN_PLATE_RATIO * min(ext):
        return []
    out = []
    for fr in principal_planes(mesh):
        if abs(float(fr.normal @ ex.axis)) < 0.5:
            out.append(plane_frame(fr.normal, fr.origin,
                                   f"across the thickness ({ex.length:.4g}) of a thin plate: "
                                   + fr.label))
    return out


def auto_planes(mesh, tol: float = DEFAULT_EXTRUSION_TOL):
    """The automatic choice of planes (see the module notes).

    Returns
    -------
    (planes, extrusion)
        ``[extrusion.mid_plane()]`` and the :class:`Extrusion` when the mesh
        is a prism (for a thin plate, :data:`THIN_PLATE_RATIO`, also the
        principal planes across its thickness), else the three
        :func:`principal_planes` and ``None``.
    """
    ex = detect_extrusions(mesh, tol)
    if ex:
        return [ex[0].mid_plane(), *_across_thickness(load_mesh(mesh), ex[0])], ex[0]
    return principal_planes(mesh), None
