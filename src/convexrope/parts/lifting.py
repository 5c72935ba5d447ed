"""Planar grasps of a section lifted into 3D gripper poses (numpy only).

Gripper pose
------------
A planar grasp (see :func:`convexrope.grasps`) has an approach direction
``a`` (unit, from the palm toward the part), a closing axis ``c`` (unit,
perpendicular to ``a``, from finger 0's line toward finger 1's) and a width.
Its 3D pose is the 4x4 homogeneous matrix ``T`` whose columns are

* ``T[:3, 0] = c`` (x: the closing axis),
* ``T[:3, 1] = a x c`` (y: the section plane's normal, up to sign: the
  direction of the jaws' thickness),
* ``T[:3, 2] = a`` (z: the approach, from the palm toward the part),
* ``T[:3, 3]`` = the grasp point: midway between the two finger lines, in
  the section plane, at the depth along ``a`` nearest the middle of the two
  contacts' overlap at which both fingers touch the part's boundary,

so ``T`` maps gripper coordinates to world coordinates and is a proper
rigid motion; the jaw opening ``width`` is reported beside it.  This is the
usual parallel-jaw convention (z along the approach, x along the closing
line, the fingertip contacts at ``x = -+ width/2``).  When both fingers touch
the part on one closing line (``on_surface``, the usual case for contacts
that overlap along the approach) the points ``T @ (-+width/2, 0, 0, 1)`` are
on the part's surface; in every case ``finger_points`` are points where the
fingers touch it (never in the gap of a virtual surface).  ``tips`` are the
fingertips at the planar grasp's pose depth (both contacts complete).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from .frames import PlaneFrame

if TYPE_CHECKING:
    from ..grasp import Grasp

__all__ = ["Grasp3D", "finger_points_2d", "grasps3d_arrays", "lift_grasp"]


def _contact_points(c) -> np.ndarray:
    """The points of a :class:`~convexrope.grasp.Contact` as a (k, 2) array."""
    return np.asarray(c.points, dtype=np.float64).reshape(-1, 2)


def _nearest_on_segment(p, a, b) -> np.ndarray:
    d = b - a
    dd = float(d @ d)
    if dd == 0.0:
        return a.copy()
    t = min(1.0, max(0.0, float((p - a) @ d) / dd))
    return a + t * d


def _contact_pieces(con, n: int | None):
    """The pieces of boundary a contact touches: segments between consecutive
    contact vertices joined by a polygon edge, and isolated vertices."""
    pts = _contact_points(con)
    vs = list(con.vertices)
    pieces = []
    used = set()
    for k in range(len(vs) - 1):
        a, b = int(vs[k]), int(vs[k + 1])
        if n is not None and (a - b) % n in (1, n - 1):
            pieces.append((pts[k], pts[k + 1]))
            used.update((k, k + 1))
    for k in range(len(vs)):
        if k not in used:
            pieces.append((pts[k], pts[k]))
    return pieces


def _point_at_depth(a, b, c, u, t):
    """The point of segment ab whose depth ``(q - c) . u`` is nearest ``t``."""
    sa, sb = float((a - c) @ u), float((b - c) @ u)
    if sa == sb:
        return a.copy()
    x = min(1.0, max(0.0, (t - sa) / (sb - sa)))
    return a + x * (b - a)


def finger_points_2d(g, n: int | None = None):
    """Where the two fingers touch the part, and the depth of the pose origin.

    Each contact touches the part along pieces of boundary: its edges
    (consecutive contact vertices joined by a polygon edge; ``n`` is the
    polygon's vertex count) and its vertices, never the gap of a virtual
    surface.  Depths ``t`` are measured along the approach from the grasp's
    ``center``.  If some depth is touched by both contacts, ``t`` is the one
    nearest 0 and the two points at that depth are returned (they are
    ``center + t*approach -+ (width/2)*closing``); otherwise ``t = 0`` and
    each finger's point is its touched point of depth nearest 0.

    Parameters
    ----------
    g : convexrope.grasp.Grasp
    n : int, optional

    Returns
    -------
    (points, t, both)
        ``points`` (2, 2), the depth ``t``, and whether one closing line
        touches both contacts.
    """
    u = np.asarray(g.approach, dtype=np.float64)
    c = np.asarray(g.center, dtype=np.float64)
    pieces = [_contact_pieces(con, n) for con in g.contacts]

    def spans(ps):
        out = []
        for a, b in ps:
            sa, sb = float((a - c) @ u), float((b - c) @ u)
            out.append((min(sa, sb), max(sa, sb), a, b))
        return out

    s0, s1 = spans(pieces[0]), spans(pieces[1])
    best = None
    for lo0, hi0, _, _ in s0:
        for lo1, hi1, _, _ in s1:
            lo, hi = max(lo0, lo1), min(hi0, hi1)
            if lo <= hi:
                t = min(max(0.0, lo), hi)
                if best is None or abs(t) < abs(best):
                    best = t
    both = best is not None
    t = best if both else 0.0
    out = np.empty((2, 2))
    for k, sp in enumerate((s0, s1)):
        cand = []
        for lo, hi, a, b in sp:
            d = 0.0 if lo <= t <= hi else min(abs(lo - t), abs(hi - t))
            cand.append((d, a, b))
        d, a, b = min(cand, key=lambda q: q[0])
        out[k] = _point_at_depth(a, b, c, u, t)
    return out, t, both


@dataclass(frozen=True, eq=False)
class Grasp3D:
    """A planar grasp of a section, lifted into 3D.

    Attributes
    ----------
    planar : convexrope.grasp.Grasp
        The planar grasp, in the section's 2D coordinates and vertex
        numbering.
    kind : str
        ``'squeeze'`` or ``'expansion'``.
    score : float
        The planar grasp's score (higher is better).
    section : int
        Index of the section (in the analysis) the grasp belongs to.
    contacts : tuple of two (k, 3) arrays
        The 3D points of each finger's contact vertices (a segment when
        ``k >= 2``, a single point when the finger touches one vertex).
    finger_points : (2, 3)
        Where each finger touches the part (on its surface; see
        :func:`finger_points_2d`).
    on_surface : bool
        Whether ``center -+ (width/2) * closing`` are both on the part's
        surface (``finger_points`` are then these two points).
    tips : (2, 3)
        The two fingertips at the planar grasp's pose depth
        (``Grasp.fingertips()``): where the jaws' tips are when both
        contacts are complete.
    approach, closing, normal : (3,)
        The approach direction (palm toward part), the closing axis and the
        section plane's normal.
    width : float
        Jaw opening at the grasp.
    center : (3,)
        The pose origin: midway between the two finger lines, at the depth
        nearest the planar grasp's ``center`` (the middle of the contacts'
        overlap) at which both fingers touch the part's boundary, if there is
        one (``on_surface``), else at the planar ``center``.
    pose : (4, 4)
        Gripper pose (columns: closing, approach x closing, approach, center).
    axis : (3,) or None
        For a section of an extrusion, its axis; the grasp holds with the
        fingers anywhere along it between ``axis_range[0]`` and
        ``axis_range[1]`` (positions ``p . axis``), over the whole length of
        the extruded contact faces.
    axis_range : (2,) or None
    contact_faces : tuple of two tuples of (4, 3) arrays, or None
        For an extrusion, per finger: each piece of boundary it touches (an
        edge, or a vertex) swept along the axis over ``axis_range``: the
        side faces (or, for a vertex, the side edge given as a degenerate
        quad) the finger lies against, corners in order.
    """

    planar: Grasp
    kind: str
    score: float
    section: int
    contacts: tuple
    finger_points: np.ndarray
    on_surface: bool
    tips: np.ndarray
    approach: np.ndarray
    closing: np.ndarray
    normal: np.ndarray
    width: float
    center: np.ndarray
    pose: np.ndarray
    axis: np.ndarray | None = None
    axis_range: tuple | None = None
    contact_faces: tuple | None = field(default=None, repr=False)

    def to_dict(self) -> dict:
        """JSON-ready dict (schema ``$defs/grasp3d``); ``grasp_2d`` is the
        planar grasp's record."""
        from ..io.documents import grasp_record, jsonable

        return jsonable({
            "kind": self.kind,
            "score": self.score,
            "section": self.section,
            "width": self.width,
            "center": self.center,
            "approach": self.approach,
            "closing": self.closing,
            "normal": self.normal,
            "finger_points": self.finger_points,
            "on_surface": self.on_surface,
            "tips": self.tips,
            "contacts": list(self.contacts),
            "pose": self.pose,
            "axis": self.axis,
            "axis_range": self.axis_range,
            "contact_faces": self.contact_faces,
            "grasp_2d": grasp_record(self.planar),
        })


def lift_grasp(g: Grasp, frame: PlaneFrame, *, n: int | None = None, section: int = 0,
               axis=None, axis_range=None) -> Grasp3D:
    """Lift the planar grasp ``g`` of a section in ``frame`` into 3D.

    Parameters
    ----------
    g : convexrope.grasp.Grasp
        In the plane's 2D coordinates.
    frame : PlaneFrame
    n : int, optional
        The section polygon's vertex count (to tell a contact's edges from
        the gaps of a virtual surface).
    section : int
        Recorded as :attr:`Grasp3D.section`.
    axis, axis_range : optional
        An extrusion whose axis is normal to the plane (see :class:`Grasp3D`).

    Returns
    -------
    Grasp3D
    """
    fp2, t, both = finger_points_2d(g, n)
    fp = frame.to_3d(fp2)
    a = frame.vector_to_3d(g.approach)
    a = a / np.linalg.norm(a)
    c = frame.vector_to_3d(g.closing)
    c = c - (c @ a) * a
    c = c / np.linalg.norm(c)
    y = np.cross(a, c)
    center = frame.to_3d(np.asarray(g.center, dtype=np.float64))[0] + t * a
    pose2 = np.asarray(g.pose, dtype=np.float64)
    c2 = np.asarray(g.closing, dtype=np.float64)
    w = float(g.width)
    tips = frame.to_3d(np.array([pose2[:2] - 0.5 * w * c2, pose2[:2] + 0.5 * w * c2]))
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = c, y, a, center
    contacts = tuple(frame.to_3d(_contact_points(con)) for con in g.contacts)
    faces = None
    ax_arr = None
    if axis is not None and axis_range is not None:
        ax_arr = np.asarray(axis, dtype=np.float64)
        lo, hi = float(axis_range[0]), float(axis_range[1])
        faces = []
        for con in g.contacts:
            quads = []
            for p0, p1 in _contact_pieces(con, n):
                # the touched piece, moved along the axis to the two caps
                q0, q1 = frame.to_3d(np.array([p0, p1]))
                q0 = q0 + (lo - q0 @ ax_arr) * ax_arr
                q1 = q1 + (lo - q1 @ ax_arr) * ax_arr
                quads.append(np.array([q0, q1, q1 + (hi - lo) * ax_arr,
                                       q0 + (hi - lo) * ax_arr]))
            faces.append(tuple(quads))
        faces = tuple(faces)
        axis_range = (lo, hi)
    return Grasp3D(
        planar=g,
        kind=str(g.kind),
        score=float(g.score),
        section=int(section),
        contacts=contacts,
        finger_points=fp,
        on_surface=both,
        tips=tips,
        approach=a,
        closing=c,
        normal=frame.normal.copy(),
        width=w,
        center=center,
        pose=pose,
        axis=ax_arr,
        axis_range=axis_range,
        contact_faces=faces,
    )


def grasps3d_arrays(gs) -> dict:
    """The lifted grasps ``gs`` as numpy arrays (one row per grasp): ``pose``
    (k, 4, 4), ``width`` (k,), ``finger_points`` (k, 2, 3), ``approach``,
    ``closing``, ``center`` (k, 3), ``score`` (k,), ``section`` (k,) int,
    ``kind`` (k,) str, ``axis_range`` (k, 2) (NaN when not an extrusion)."""
    gs = list(gs)
    k = len(gs)

    def stack(name, shape):
        if not k:
            return np.zeros((0, *shape))
        return np.stack([np.asarray(getattr(g, name), dtype=np.float64) for g in gs])

    ar = np.full((k, 2), np.nan)
    for i, g in enumerate(gs):
        if g.axis_range is not None:
            ar[i] = g.axis_range
    return {
        "pose": stack("pose", (4, 4)),
        "width": np.array([g.width for g in gs], dtype=np.float64),
        "finger_points": stack("finger_points", (2, 3)),
        "approach": stack("approach", (3,)),
        "closing": stack("closing", (3,)),
        "center": stack("center", (3,)),
        "score": np.array([g.score for g in gs], dtype=np.float64),
        "section": np.array([g.section for g in gs], dtype=np.int64),
        "kind": np.array([g.kind for g in gs], dtype="<U9"),
        "axis_range": ar,
    }
