"""The typed results of the planner: :class:`Contact`, :class:`Grasp`, and
:class:`Grasps`, the sequence of one call's grasps over the evaluation
tables (columns in :mod:`convexrope.grasp.codes`), with its structured-array
view.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from . import codes as K
from ._context import _Context
from .gripper import Gripper
from .surfaces import Surfaces

__all__ = ["Contact", "Grasp", "Grasps"]


@dataclass(frozen=True)
class Contact:
    """One finger's contact with the part.

    Attributes
    ----------
    vertices : tuple of int
        Every polygon vertex on the finger at full contact, from the palm
        side to the deepest; a merged collinear run gives all its vertices.
    points : tuple of (x, y)
        Their coordinates.
    sense : {'ccw', 'cw'}
        The class of the contact (Sec. III): ``'ccw'`` when the part lies on
        the left of the approach direction, ``'cw'`` on the right.
    surface : {'edge', 'virtual', 'vertex'}
        A straight piece of boundary, a virtual surface (several separate
        pieces on one line, Fig. 1), or a single vertex.
    region : ((x0, y0), (x1, y1))
        The part of the finger line in contact at the reported pose: from
        the first contact to the deepest touched point (equal points for a
        single contact point).
    """

    vertices: tuple
    points: tuple
    sense: str
    surface: str
    region: tuple


@dataclass(frozen=True)
class Grasp:
    """One parallel-jaw grasp (see :mod:`convexrope.grasp` for every convention).

    Attributes
    ----------
    kind : {'squeeze', 'expansion'}
    contacts : (Contact, Contact)
        ``contacts[0]`` is the ``'ccw'`` contact, ``contacts[1]`` the ``'cw'``.
    approach : (ux, uy)
        Unit direction from the palm toward the part, along the fingers.
    closing : (cx, cy)
        Unit vector perpendicular to ``approach`` from finger 0's line to
        finger 1's line.
    width : float
        Distance between the two finger lines (the jaw opening).
    center : (x, y)
        Midway between the finger lines, in the middle of the overlap of the
        two contact regions along the approach (of the gap, if they do not
        overlap).
    pose : (x, y, theta, width)
        The gripper placement: ``(x, y)`` midway between the two fingertips
        at the reported depth, ``theta = atan2(approach)``, the opening.
    depth : (t_min, t_max)
        Feasible fingertip depths, measured along ``approach`` from the
        first point of the part the fingers touch (``t_max`` may be inf).
    pose_depth : float
        The depth of ``pose``: the shallowest at which both contacts are
        complete, or ``t_max`` if they never both are.
    overlap : float
        Length of the overlap, along the approach, of the two contact
        regions at the pose (negative: the gap between them).
    force_closure : bool
    centroid_offset : float
        Distance of the grasp line from the part's area centroid, divided
        by the part's size (the largest centroid-vertex distance).
    width_margin : float
        Stroke left to make contact: ``max_opening - width`` for a squeeze,
        ``width - min_opening`` for an expansion (may be inf).
    misalignment : float
        Angle in radians between the two surfaces (0 for exactly parallel).
    score : float
        Ranking in [0, 1] (see :mod:`convexrope.grasp`).
    merged : int
        How many feasible grasps this one stands for, itself included: 1
        with ``tol = 0``; more when grasps whose contacts coincide within
        ``tol`` were merged into it (it is the most complete, then the best
        of them).
    placement : int
        The jaw placement: grasps of one list with the same ``placement``
        put the jaws on the same pair of contacts, approached from the two
        sides (palm on either side); numbered from 0 in list order.
    reverse : Grasp or None
        The same jaw placement approached from the other side (its
        ``approach`` is about the opposite of this one's), if that is
        feasible; its own ``reverse`` is None.
    """

    kind: str
    contacts: tuple
    approach: tuple
    closing: tuple
    width: float
    center: tuple
    pose: tuple
    depth: tuple
    pose_depth: float
    overlap: float
    force_closure: bool
    centroid_offset: float
    width_margin: float
    misalignment: float
    score: float
    merged: int = 1
    placement: int = 0
    reverse: Grasp | None = None

    def fingertips(self, t: float | None = None) -> tuple:
        """The two fingertip points ``(tip0, tip1)`` at depth ``t`` (default:
        the pose depth)."""
        t = self.pose_depth if t is None else float(t)
        ux, uy = self.approach
        cx, cy = self.closing
        x, y = self.pose[0], self.pose[1]
        dt = t - self.pose_depth
        h = 0.5 * self.width
        return ((x + dt * ux - h * cx, y + dt * uy - h * cy),
                (x + dt * ux + h * cx, y + dt * uy + h * cy))


_ARRAY_DTYPE = np.dtype([
    ("kind", "<U9"),
    ("c0_surface", "<U7"), ("c0_first", np.int64), ("c0_head", np.int64), ("c0_count", np.int64),
    ("c1_surface", "<U7"), ("c1_first", np.int64), ("c1_head", np.int64), ("c1_count", np.int64),
    ("approach", np.float64, (2,)), ("closing", np.float64, (2,)), ("width", np.float64),
    ("center", np.float64, (2,)), ("pose", np.float64, (4,)), ("depth", np.float64, (2,)),
    ("pose_depth", np.float64), ("overlap", np.float64), ("force_closure", np.bool_),
    ("centroid_offset", np.float64), ("width_margin", np.float64),
    ("misalignment", np.float64), ("score", np.float64), ("merged", np.int64),
    ("placement", np.int64),
])


class Grasps(Sequence):
    """The grasps of one polygon for one gripper, best first.

    A read-only sequence of :class:`Grasp` (built on access); the order is
    deterministic: decreasing ``score``, then squeeze before expansion, then
    by contact records.  Without ``top`` both approach directions of a jaw
    placement are listed (each grasp's ``reverse`` is the other); with
    ``top=K`` the K best distinct jaw placements are, each by its better
    direction.

    Attributes
    ----------
    ropes : Ropes
    gripper : Gripper
        The gripper used (with ``tol > 0`` and no minimum opening given, the
        default one: a small multiple of ``tol``).
    surfaces : Surfaces
    total : int or None
        Number of grasps in the full list; more than ``len(self)`` when
        ``top`` cut it; None when ``top`` pruned the search (exact input:
        candidates that cannot enter the best placements are not evaluated,
        so the full list is not counted).
    tol : float
        The length tolerance of the part (0: exact data).
    """

    def __init__(self, ctx: _Context, gripper: Gripper, F: np.ndarray, IN: np.ndarray,
                 total: int, angle_tol: float, kinds: tuple, *, tol: float = 0.0,
                 merged=None, sets=None, listed=None, rev=None, place=None):
        self._ctx = ctx
        self.ropes = ctx.ropes
        self.gripper = gripper
        k = F.shape[0]
        self._F = F  # every row of the table (listed ones and their reverses)
        self._I = IN
        self._merged = np.ones(k, np.int64) if merged is None else merged
        self._sets = sets  # None, or (vs0, vs1) per row under tol
        self._listed = np.arange(k) if listed is None else listed
        self._rev = np.full(k, -1, np.int64) if rev is None else rev
        self._place = np.arange(k) if place is None else place
        self.total = None if total is None else int(total)
        self.angle_tol = angle_tol
        self.kinds = kinds
        self.tol = float(tol)

    @property
    def surfaces(self) -> Surfaces:
        return Surfaces(self._ctx)

    def __len__(self) -> int:
        return self._listed.shape[0]

    def _grasp(self, j: int, reverse: bool = True) -> Grasp:
        r = int(self._rev[j]) if reverse else -1
        back = self._grasp(r, False) if r >= 0 else None
        sets = None if self._sets is None else self._sets[j]
        return _make_grasp(self._ctx, self._F[j], self._I[j], merged=int(self._merged[j]),
                           placement=int(self._place[j]), reverse=back, sets=sets)

    def __getitem__(self, k):
        if isinstance(k, slice):
            g = Grasps.__new__(Grasps)
            g.__dict__.update(self.__dict__)
            g._listed = self._listed[k]
            return g
        k = int(k)
        if not -len(self) <= k < len(self):
            raise IndexError(f"grasp {k} out of range ({len(self)} grasps)")
        return self._grasp(int(self._listed[k]))

    def __iter__(self) -> Iterator[Grasp]:
        for j in self._listed.tolist():
            yield self._grasp(j)

    def __repr__(self) -> str:
        of = "?" if self.total is None else self.total
        return (f"Grasps({len(self)} of {of} grasps, polygon of {self._ctx.n} vertices, "
                f"{self.gripper!r})")

    def to_array(self) -> np.ndarray:
        """A numpy structured array, one row per grasp (contacts summarised
        by surface type, first and head vertex and vertex count; under
        ``tol`` by the contacts under ``tol``)."""
        j = self._listed
        a = _to_array(self._ctx, self._F[j], self._I[j])
        a["merged"] = self._merged[j]
        a["placement"] = self._place[j]
        if self._sets is not None:
            for row, jj in enumerate(j.tolist()):
                g = self._grasp(jj, False)
                for z, c in enumerate(g.contacts):
                    a[row][f"c{z}_surface"] = c.surface
                    a[row][f"c{z}_first"] = c.vertices[0]
                    a[row][f"c{z}_head"] = c.vertices[-1]
                    a[row][f"c{z}_count"] = len(c.vertices)
        return a


def _record(ctx: _Context, rec: int):
    """(vertices, surface type) of a record id."""
    if rec < ctx.m:
        return ctx.chain(rec), ("edge" if ctx.S.edge[rec] else "virtual")
    return (rec - ctx.m,), "vertex"


def _make_grasp(ctx: _Context, f: np.ndarray, i: np.ndarray, *, merged: int = 1,
                placement: int = 0, reverse: Grasp | None = None, sets=None) -> Grasp:
    """The :class:`Grasp` of one feasible row (``f`` of F, ``i`` of IN);
    ``sets``: the contacts under tol (vertices of each finger), if any."""
    from . import _tolerance as KT

    f = f + 0.0  # no negative zeros in reported values
    P = ctx.ropes.vertices
    w = float(f[K.F_WIDTH])
    u = (float(f[K.F_UX]), float(f[K.F_UY]))
    h = 0.5 * w
    cl = (float(f[K.F_CLX]), float(f[K.F_CLY]))
    tips = ((float(f[K.F_PX]) - h * cl[0], float(f[K.F_PY]) - h * cl[1]),
            (float(f[K.F_PX]) + h * cl[0], float(f[K.F_PY]) + h * cl[1]))
    cons = []
    for z, (rc, col) in enumerate(((i[K.I_REC0], K.F_R0), (i[K.I_REC1], K.F_R1))):
        if sets is None:
            vs, typ = _record(ctx, int(rc))
            reg = ((float(f[col]), float(f[col + 1])), (float(f[col + 2]), float(f[col + 3])))
        else:
            vs = sets[z]
            typ = KT.surface_type(ctx, vs)
            reg = KT.region(ctx, vs, tips[z], u)
        cons.append(Contact(
            vertices=vs,
            points=tuple((float(P[v, 0]), float(P[v, 1])) for v in vs),
            sense=K.SENSES[z],
            surface=typ,
            region=reg,
        ))
    return Grasp(
        kind=K.KINDS[int(i[K.I_KIND])],
        contacts=tuple(cons),
        approach=u,
        closing=cl,
        width=w,
        center=(float(f[K.F_MX]), float(f[K.F_MY])),
        pose=(float(f[K.F_PX]), float(f[K.F_PY]), float(f[K.F_THETA]), w),
        depth=(float(f[K.F_TMIN]), float(f[K.F_TMAX])),
        pose_depth=float(f[K.F_TSTAR]),
        overlap=float(f[K.F_OVERLAP]),
        force_closure=bool(f[K.F_FC] > 0.5),
        centroid_offset=float(f[K.F_COFF]),
        width_margin=float(f[K.F_MARGIN]),
        misalignment=float(f[K.F_MISAL]),
        score=float(f[K.F_SCORE]),
        merged=merged,
        placement=placement,
        reverse=reverse,
    )


def _to_array(ctx: _Context, F: np.ndarray, IN: np.ndarray) -> np.ndarray:
    """The structured array of :meth:`Grasps.to_array`."""
    k = F.shape[0]
    a = np.zeros(k, dtype=_ARRAY_DTYPE)
    a["kind"] = np.array(K.KINDS, dtype="<U9")[IN[:, K.I_KIND]] if k else a["kind"]
    m = ctx.m
    for z, rc in ((0, IN[:, K.I_REC0]), (1, IN[:, K.I_REC1])):
        isv = rc >= m
        sidx = np.where(isv, 0, rc)
        if m:
            typ = np.where(ctx.S.edge[sidx], "edge", "virtual")
            first = np.where(isv, rc - m, ctx.S.far[sidx])
            head = np.where(isv, rc - m, ctx.S.head[sidx])
            cnt = np.where(isv, 1, ctx.S.length[sidx])
            typ = np.where(isv, "vertex", typ)
        else:
            typ, first, head, cnt = "vertex", rc, rc, 1
        a[f"c{z}_surface"] = typ
        a[f"c{z}_first"] = first
        a[f"c{z}_head"] = head
        a[f"c{z}_count"] = cnt
    a["approach"] = F[:, [K.F_UX, K.F_UY]]
    a["closing"] = F[:, [K.F_CLX, K.F_CLY]]
    a["width"] = F[:, K.F_WIDTH]
    a["center"] = F[:, [K.F_MX, K.F_MY]]
    a["pose"] = F[:, [K.F_PX, K.F_PY, K.F_THETA, K.F_WIDTH]]
    a["depth"] = F[:, [K.F_TMIN, K.F_TMAX]]
    a["pose_depth"] = F[:, K.F_TSTAR]
    a["overlap"] = F[:, K.F_OVERLAP]
    a["force_closure"] = F[:, K.F_FC] > 0.5
    a["centroid_offset"] = F[:, K.F_COFF]
    a["width_margin"] = F[:, K.F_MARGIN]
    a["misalignment"] = F[:, K.F_MISAL]
    a["score"] = F[:, K.F_SCORE]
    for name in ("approach", "closing", "center", "pose"):
        a[name] += 0.0
    return a
