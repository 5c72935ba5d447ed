"""Planar frames of planes in space, closed rings, and the planar analysis
of one polygon (shared by :mod:`convexrope.parts.mesh`,
:mod:`convexrope.parts.image` and :mod:`convexrope.parts.lifting`; numpy only).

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
"""


from __future__ import annotations

import math
from dataclasses import dataclass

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
        """JSON-ready dict (schema ``$defs/plane``)."""
        from ..io.documents import jsonable

        return jsonable({
            "label": self.label,
            "origin": self.origin,
            "normal": self.normal,
            "u": self.u,
            "v": self.v,
            "offset": self.offset,
            "matrix": self.matrix,
        })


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
                    top=None, tol=0.0):
    """The ropes and the grasps of one planar polygon (shared by
    :mod:`convexrope.parts.mesh` and :mod:`convexrope.parts.image`).

    Returns
    -------
    (Ropes, Grasps)
        ``gripper`` defaults to ``Gripper()``; ``angle_tol``, ``kinds``,
        ``top`` and ``tol`` (the polygon's length tolerance) are as for
        :func:`convexrope.grasps`.

    Examples
    --------
    >>> r, gs = analyse_polygon([(0, 0), (4, 0), (4, 2), (0, 2)])
    >>> r.n, gs[0].kind, gs[0].width
    (4, 'squeeze', 2.0)
    """
    from ..core.analysis import ropes
    from ..grasp import Gripper
    from ..grasp import grasps as find_grasps

    r = ropes(polygon)
    gs = find_grasps(r, gripper if gripper is not None else Gripper(),
                     angle_tol=angle_tol, kinds=tuple(kinds), top=top, tol=tol)
    return r, gs


def options_record(options: dict, gripper) -> dict:
    """The ``options`` of a part document: ``options`` and, last, the
    ``gripper`` record (:func:`convexrope.io.documents.gripper_record`)."""
    from ..io.documents import gripper_record

    return {**options, "gripper": None if gripper is None else gripper_record(gripper)}
