"""Planar frames, and planar grasps lifted into 3D (shared by
:mod:`convexrope.parts.mesh` and :mod:`convexrope.parts.image`; numpy only).

Plane frame
-----------
A plane is stored as a point ``origin`` and an orthonormal right-handed
basis ``(u, v, normal)`` with ``normal = u x v``.  The 2D point ``(x, y)`` of a
section is the 3D point ``origin + x*u + y*v``; conversely ``x = (p - origin).u``
and ``y = (p - origin).v``.  :func:`plane_frame` builds the frame of the plane
``{p : p.normal = d}`` with

* ``origin = d * normal``: the point of the plane nearest the world origin,
  so that ``x = p.u`` and ``y = p.v`` exactly (for a plane normal to a world
  axis the section coordinates are the mesh's own coordinates, bit for bit);
* ``u`` = the first world axis (in the order x, y, z) least aligned with the
  normal, with its normal component removed and normalised;
  ``v = normal x u``.  For ``normal = +z`` this is ``u = x``, ``v = y``; for
  ``+x``: ``u = y``, ``v = z``; for ``+y``: ``u = x``, ``v = -z``.

Counterclockwise in the section's 2D coordinates is counterclockwise seen from
the side the normal points to (looking along ``-normal``).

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

import math
from dataclasses import dataclass, field

import numpy as np

_AXES = np.eye(3)


def _unit(v, what: str = "vector") -> np.ndarray:
    v = np.asarray(v, dtype=np.float64).reshape(-1)
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise ValueError(f"{what} must be three finite numbers, got {v.tolist()}")
    n = math.sqrt(float(v @ v))
    if n == 0.0:
        raise ValueError(f"{what} must not be the zero vector")
    if n == 1.0:
        return v.copy()
    return v / n


def canonical_direction(v) -> np.ndarray:
    """``v`` as a unit vector whose largest-magnitude component (the first one
    on ties) is positive: one representative for a direction up to sign."""
    v = _unit(v)
    k = int(np.argmax(np.abs(v)))
    return -v if v[k] < 0 else v


def _fmt_vec(v) -> str:
    return "(" + ", ".join(f"{float(x):.6g}" for x in v) + ")"


@dataclass(frozen=True, eq=False)
class PlaneFrame:
    """An oriented plane with an orthonormal basis (see the module notes).

    Attributes
    ----------
    origin, u, v, normal : (3,) float64
        ``p = origin + x*u + y*v`` for the section point ``(x, y)``;
        ``normal = u x v``.
    offset : float
        ``origin . normal``: the plane is ``{p : p . normal = offset}``.
    label : str
        How the plane was chosen (used in warnings and reports).
    """

    origin: np.ndarray
    u: np.ndarray
    v: np.ndarray
    normal: np.ndarray
    label: str = ""

    @property
    def offset(self) -> float:
        return float(self.origin @ self.normal)

    @property
    def matrix(self) -> np.ndarray:
        """4x4 homogeneous transform from plane coordinates ``(x, y, z)`` (z
        along the normal) to world coordinates: columns ``u, v, normal,
        origin``."""
        m = np.eye(4)
        m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = self.u, self.v, self.normal, self.origin
        return m

    def to_3d(self, xy) -> np.ndarray:
        """``(k, 2)`` plane coordinates -> ``(k, 3)`` world points."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        return self.origin + xy[:, :1] * self.u + xy[:, 1:2] * self.v

    def vector_to_3d(self, d) -> np.ndarray:
        """A 2D direction ``(dx, dy)`` in the plane as a 3D vector."""
        d = np.asarray(d, dtype=np.float64).reshape(2)
        return d[0] * self.u + d[1] * self.v

    def to_2d(self, points) -> np.ndarray:
        """``(k, 3)`` world points -> ``(k, 2)`` plane coordinates (the
        component along the normal is dropped)."""
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3) - self.origin
        return np.stack([p @ self.u, p @ self.v], axis=1)

    def describe(self) -> str:
        s = f"plane through {_fmt_vec(self.origin)} with normal {_fmt_vec(self.normal)}"
        return f"{self.label} ({s})" if self.label else s

    def to_dict(self) -> dict:
        return {
            "label": self.label,
            "origin": self.origin.tolist(),
            "normal": self.normal.tolist(),
            "u": self.u.tolist(),
            "v": self.v.tolist(),
            "offset": self.offset,
            "matrix": self.matrix.tolist(),
        }


def plane_frame(normal, origin=(0.0, 0.0, 0.0), label: str = "") -> PlaneFrame:
    """The frame of the plane through ``origin`` with unit normal ``normal``
    (normalised here); the stored origin is the plane's point nearest the
    world origin (see the module notes)."""
    n = _unit(normal, "the plane normal")
    o = np.asarray(origin, dtype=np.float64).reshape(-1)
    if o.shape != (3,) or not np.all(np.isfinite(o)):
        raise ValueError(f"the plane origin must be three finite numbers, got {o.tolist()}")
    d = float(o @ n)
    k = int(np.argmin(np.abs(n)))
    a = _AXES[k]
    u = a - (a @ n) * n
    u = u / math.sqrt(float(u @ u))
    v = np.cross(n, u)
    v = v / math.sqrt(float(v @ v))
    return PlaneFrame(d * n, u, v, n, label)


# -- rings ---------------------------------------------------------------


def _signed_area(p: np.ndarray) -> float:
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def _seg_dist(p, a, b):
    d = b - a
    dd = np.einsum("ij,ij->i", d, d)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.where(dd > 0, np.einsum("ij,ij->i", p - a, d) / np.where(dd > 0, dd, 1), 0.0)
    t = np.clip(t, 0.0, 1.0)
    q = a + t[:, None] * d
    return np.linalg.norm(p - q, axis=1)


def clean_ring(points, tol: float) -> np.ndarray:
    """Remove from the closed ring ``points`` every vertex within ``tol`` of
    the segment joining its two neighbours (repeated points, collinear points,
    spikes shorter than ``tol``), repeatedly, until none is left, never two
    neighbours in one pass (so a finely tessellated curve keeps its shape to
    about ``tol``); a repeated closing point is dropped.  Returns ``(m, 2)``,
    ``m < 3`` for a ring without area."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    if len(p) >= 2 and np.linalg.norm(p[0] - p[-1]) <= tol:
        p = p[:-1]
    while len(p) >= 3:
        dist = _seg_dist(p, np.roll(p, 1, axis=0), np.roll(p, -1, axis=0))
        cand = dist <= tol
        if not cand.any():
            break
        if cand.all():
            # every vertex is within tol of its neighbours' chord (a finely
            # tessellated curve, or no area at all): drop every other one
            p = p[::2]
            continue
        # rotate so that vertex 0 is kept, then remove every other vertex
        # of each run of candidates (never two neighbours at once)
        k0 = int(np.flatnonzero(~cand)[0])
        cand = np.roll(cand, -k0)
        p = np.roll(p, -k0, axis=0)
        starts = cand & ~np.roll(cand, 1)
        run = np.cumsum(starts)
        first = np.zeros(len(p), dtype=np.int64)
        idx = np.flatnonzero(starts)
        first[idx] = idx
        first = np.maximum.accumulate(first)
        pos = np.arange(len(p)) - first
        rm = cand & (pos % 2 == 0) & (run > 0)
        p = p[~rm]
    return p


def _canonical_ring(p: np.ndarray) -> np.ndarray:
    if _signed_area(p) < 0:
        p = p[::-1]
    k = int(np.lexsort((p[:, 1], p[:, 0]))[0])
    return np.ascontiguousarray(np.roll(p, -k, axis=0))



def analyse_polygon(polygon, *, gripper=None, angle_tol=0.0, kinds=("squeeze", "expansion"),
                    top=None):
    """``(ropes, grasps, dicts)`` of one planar polygon (shared with
    :mod:`convexrope.parts.image`)."""
    from ..core.analysis import ropes
    from ..grasp.planner import Gripper
    from ..grasp.planner import grasps as find_grasps

    r = ropes(polygon)
    gs = find_grasps(r, gripper if gripper is not None else Gripper(),
                     angle_tol=angle_tol, kinds=tuple(kinds), top=top)
    return r, gs, list(gs.to_dicts())


# -- planar grasp records ------------------------------------------------


def _num(v) -> float:
    if isinstance(v, str):
        return math.inf if v == "inf" else -math.inf if v == "-inf" else float(v)
    return math.nan if v is None else float(v)


def grasp_dict(g) -> dict:
    """The JSON-ready dict of one planar grasp (a ``Grasp`` or its dict)."""
    if isinstance(g, dict):
        return g
    if hasattr(g, "to_dict"):
        return g.to_dict()
    raise TypeError(f"not a grasp: {type(g).__name__}")


def _contact_points(c) -> np.ndarray:
    pts = c["points"] if isinstance(c, dict) else c.points
    return np.asarray(pts, dtype=np.float64).reshape(-1, 2)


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
    vs = list(con["vertices"] if isinstance(con, dict) else con.vertices)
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


def finger_points_2d(g: dict, n: int | None = None):
    """Where the two fingers touch the part, and the depth of the pose origin.

    Each contact touches the part along pieces of boundary: its edges
    (consecutive contact vertices joined by a polygon edge; ``n`` is the
    polygon's vertex count) and its vertices, never the gap of a virtual
    surface.  Depths ``t`` are measured along the approach from the grasp's
    ``center``.  If some depth is touched by both contacts, ``t`` is the one
    nearest 0 and the two points at that depth are returned (they are
    ``center + t*approach -+ (width/2)*closing``); otherwise ``t = 0`` and
    each finger's point is its touched point of depth nearest 0.

    Returns
    -------
    (points, t, both)
        ``points`` (2, 2), the depth ``t``, and whether one closing line
        touches both contacts.
    """
    u = np.asarray(g["approach"], dtype=np.float64)
    c = np.asarray(g["center"], dtype=np.float64)
    pieces = [_contact_pieces(con, n) for con in g["contacts"]]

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
    grasp : dict
        The planar grasp's dict (``Grasp.to_dict()``), in the section's 2D
        coordinates and vertex numbering.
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

    grasp: dict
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
        d = {
            "kind": self.kind,
            "score": self.score,
            "section": self.section,
            "width": self.width,
            "center": self.center.tolist(),
            "approach": self.approach.tolist(),
            "closing": self.closing.tolist(),
            "normal": self.normal.tolist(),
            "finger_points": self.finger_points.tolist(),
            "on_surface": self.on_surface,
            "tips": self.tips.tolist(),
            "contacts": [c.tolist() for c in self.contacts],
            "pose": self.pose.tolist(),
            "axis": None if self.axis is None else self.axis.tolist(),
            "axis_range": None if self.axis_range is None else list(self.axis_range),
            "contact_faces": (
                None if self.contact_faces is None
                else [[q.tolist() for q in f] for f in self.contact_faces]
            ),
            "grasp_2d": self.grasp,
        }
        return d


def lift_grasp(g, frame: PlaneFrame, *, n: int | None = None, section: int = 0, axis=None,
               axis_range=None) -> Grasp3D:
    """Lift the planar grasp ``g`` (a ``Grasp`` or its dict) of a section in
    ``frame`` into 3D; ``n`` is the section polygon's vertex count (to tell
    a contact's edges from the gaps of a virtual surface); ``axis`` and
    ``axis_range`` describe an extrusion whose axis is normal to the plane
    (see :class:`Grasp3D`)."""
    d = grasp_dict(g)
    fp2, t, both = finger_points_2d(d, n)
    fp = frame.to_3d(fp2)
    a = frame.vector_to_3d(d["approach"])
    a = a / np.linalg.norm(a)
    c = frame.vector_to_3d(d["closing"])
    c = c - (c @ a) * a
    c = c / np.linalg.norm(c)
    y = np.cross(a, c)
    center = frame.to_3d(np.asarray(d["center"], dtype=np.float64))[0] + t * a
    pose2 = np.asarray([_num(x) for x in d["pose"]], dtype=np.float64)
    c2 = np.asarray(d["closing"], dtype=np.float64)
    w = _num(d["width"])
    tips = frame.to_3d(np.array([pose2[:2] - 0.5 * w * c2, pose2[:2] + 0.5 * w * c2]))
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = c, y, a, center
    contacts = tuple(frame.to_3d(_contact_points(con)) for con in d["contacts"])
    faces = None
    ax_arr = None
    if axis is not None and axis_range is not None:
        ax_arr = np.asarray(axis, dtype=np.float64)
        lo, hi = float(axis_range[0]), float(axis_range[1])
        faces = []
        for con in d["contacts"]:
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
        grasp=d,
        kind=str(d["kind"]),
        score=_num(d["score"]),
        section=int(section),
        contacts=contacts,
        finger_points=fp,
        on_surface=both,
        tips=tips,
        approach=a,
        closing=c,
        normal=frame.normal.copy(),
        width=_num(d["width"]),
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
