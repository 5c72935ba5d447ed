"""DOCSTRING PLACEHOLDER"""

from __future__ import annotations

import math
import numbers
import weakref
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from . import _grasp_kernels as GK
from .ropes import Ropes
from .ropes import ropes as _ropes

__all__ = [
    "Gripper",
    "Contact",
    "Grasp",
    "Grasps",
    "Surfaces",
    "grasps",
    "iter_grasps",
    "surfaces",
    "KINDS",
]

#: The two grasp kinds: fingers closing onto the part from outside, or
#: opening against it from inside (Sec. I, the matter distribution requirement).
KINDS = ("squeeze", "expansion")
_SENSES = ("ccw", "cw")
_DEFAULT_CHUNK = 1 << 17


# --------------------------------------------------------------------------
# the gripper
# --------------------------------------------------------------------------


def _real(name: str, v) -> float:
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise ValueError(f"Gripper.{name} must be a real number, got {v!r}")
    v = float(v)
    if math.isnan(v):
        raise ValueError(f"Gripper.{name} must not be NaN")
    return v


@dataclass(frozen=True)
class Gripper:
    """A parallel-jaw gripper with two straight, infinitely thin, parallel
    fingers (see the module docstring for the model).

    Lengths are in the polygon's own units.

    Parameters
    ----------
    min_opening : float, default 0
        Smallest distance the jaws can close to.  A grasp needs
        ``min_opening <= width``.
    max_opening : float, default inf
        Largest distance the jaws can open to.  A grasp needs
        ``width <= max_opening``.
    finger_length : float, default inf
        Length of each finger from the palm to its tip.  The palm (the
        segment joining the finger bases) must not meet the part while the
        gripper moves in; ``inf`` ignores the palm.
    mu : float, default 0.5
        Coulomb friction coefficient between finger and part, used by the
        force-closure test (``mu = 0``: no grasp is force closure).

    Raises
    ------
    ValueError
        If a value is not a number, is NaN, negative, or inconsistent.

    Examples
    --------
    >>> Gripper(max_opening=30.0, finger_length=12.0)
    Gripper(min_opening=0.0, max_opening=30.0, finger_length=12.0, mu=0.5)
    >>> Gripper(min_opening=5, max_opening=2)
    Traceback (most recent call last):
    ...
    ValueError: Gripper.max_opening (2.0) must be at least min_opening (5.0)
    """

    min_opening: float = 0.0
    max_opening: float = math.inf
    finger_length: float = math.inf
    mu: float = 0.5

    def __post_init__(self) -> None:
        lo = _real("min_opening", self.min_opening)
        hi = _real("max_opening", self.max_opening)
        fl = _real("finger_length", self.finger_length)
        mu = _real("mu", self.mu)
        if lo < 0 or math.isinf(lo):
            raise ValueError(
                f"Gripper.min_opening must be a finite length >= 0, got {lo!r}"
            )
        if hi <= 0:
            raise ValueError(f"Gripper.max_opening must be > 0, got {hi!r}")
        if hi < lo:
            raise ValueError(
                f"Gripper.max_opening ({hi!r}) must be at least min_opening ({lo!r})"
            )
        if fl <= 0:
            raise ValueError(
                f"Gripper.finger_length must be > 0 (inf for unlimited), got {fl!r}"
            )
        if mu < 0 or math.isinf(mu):
            raise ValueError(f"Gripper.mu must be a finite friction coefficient >= 0, got {mu!r}")
        object.__setattr__(self, "min_opening", lo)
        object.__setattr__(self, "max_opening", hi)
        object.__setattr__(self, "finger_length", fl)
        object.__setattr__(self, "mu", mu)

    def to_dict(self) -> dict:
        """JSON-ready dict (``"inf"`` for infinite lengths)."""
        return {k: _json_float(getattr(self, k)) for k in
                ("min_opening", "max_opening", "finger_length", "mu")}


def _json_float(v: float):
    v = float(v)
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    if v != v:  # pragma: no cover - never produced
        raise ValueError("NaN in a grasp record")
    return v


# --------------------------------------------------------------------------
# per-Ropes context: surfaces, vertex arcs, sorted directions
# --------------------------------------------------------------------------


class _Context:
    """Everything about one polygon that does not depend on the gripper."""

    def __init__(self, r: Ropes):
        self.ropes = r
        n = r.n
        self.n = n
        P = np.ascontiguousarray(r.vertices, dtype=np.float64)
        self.PX = np.ascontiguousarray(P[:, 0])
        self.PY = np.ascontiguousarray(P[:, 1])
        amax = float(np.abs(P).max())
        _, e = math.frexp(amax)
        self.scale_pow2 = math.ldexp(1.0, -e)
        self.X = self.PX * self.scale_pow2
        self.Y = self.PY * self.scale_pow2
        ar = np.arange(n, dtype=np.int64)
        if r.input_ccw:
            self.nxt, self.prv = (ar + 1) % n, (ar - 1) % n
        else:
            self.nxt, self.prv = (ar - 1) % n, (ar + 1) % n
        self.nxt = np.ascontiguousarray(self.nxt)
        self.prv = np.ascontiguousarray(self.prv)
        vis = np.ascontiguousarray(r.visible)
        self.src_c = np.ascontiguousarray(r.ccw_source, dtype=np.int64)
        self.src_w = np.ascontiguousarray(r.cw_source, dtype=np.int64)
        cs, ws = r.ccw_shadow, r.cw_shadow
        (self.s_h, self.s_q, self.s_sense, self.s_len, self.s_far, self.s_st, self.s_edge,
         self.s_ek, self.s_ea, self.s_eb, self.s_cl) = GK.build_surfaces(
            self.X, self.Y, self.nxt, self.prv, vis, self.src_c, self.src_w,
            np.ascontiguousarray(cs.vertex, dtype=np.int64),
            np.ascontiguousarray(cs.edge, dtype=np.int64),
            np.ascontiguousarray(cs.clearance, dtype=np.float64),
            np.ascontiguousarray(ws.vertex, dtype=np.int64),
            np.ascontiguousarray(ws.edge, dtype=np.int64),
            np.ascontiguousarray(ws.clearance, dtype=np.float64),
        )
        m = self.s_h.shape[0]
        self.m = m
        # tip-limit points of the surfaces (floats, for the angle_tol path)
        pt = np.full((m, 2), np.nan)
        for sn, sh in ((0, cs), (1, ws)):
            sel = np.flatnonzero(self.s_sense == sn)
            pt[sel] = sh.point[self.s_h[sel]]
        zero = self.s_ek == 1
        pt[zero, 0] = self.PX[self.s_h[zero]]
        pt[zero, 1] = self.PY[self.s_h[zero]]
        self.s_pt = np.ascontiguousarray(pt)
        # palm directions (head -> source), exact order and groups
        h, q = self.s_h, self.s_q
        X, Y = self.X, self.Y
        self.s_order = GK.sort_directions(X[h], Y[h], X[q], Y[q], np.arange(m, dtype=np.int64))
        groups_sorted = GK.direction_groups(X[h], Y[h], X[q], Y[q], self.s_order)
        gid = np.empty(m, np.int64)
        gid[self.s_order] = groups_sorted
        self.s_gid = gid
        # vertex contact arcs
        (self.a_v, self.a_sense, self.a_l0, self.a_l1, self.a_u0, self.a_u1) = GK.vertex_arcs(
            X, Y, self.nxt, self.prv, vis, self.src_c, self.src_w
        )
        self.a_wraps = GK.arc_wraps(X, Y, self.a_l0, self.a_l1, self.a_u0, self.a_u1)
        self._events = None
        # part centroid and radius (floats)
        x0, y0 = self.PX[0], self.PY[0]
        xs, ys = self.PX - x0, self.PY - y0
        xn, yn = np.roll(xs, -1), np.roll(ys, -1)
        cr = xs * yn - xn * ys
        area2 = cr.sum()
        self.area = 0.5 * abs(float(area2))
        self.centroid = (
            float(((xs + xn) * cr).sum() / (3.0 * area2) + x0),
            float(((ys + yn) * cr).sum() / (3.0 * area2) + y0),
        )
        self.radius = float(np.hypot(self.PX - self.centroid[0], self.PY - self.centroid[1]).max())
        self.extent = float(np.abs(P).max())

    # -- stabbing events: arcs of vertex contacts vs surface directions -----
    def events(self):
        if self._events is None:
            X, Y = self.X, self.Y
            na, m = self.a_v.shape[0], self.m
            fr = np.concatenate([self.a_u0, self.s_h, self.a_l0])
            to = np.concatenate([self.a_u1, self.s_q, self.a_l1])
            ty = np.concatenate([np.zeros(na, np.int64), np.ones(m, np.int64),
                                 np.full(na, 2, np.int64)])
            ids = np.concatenate([np.arange(na), np.arange(m), np.arange(na)]).astype(np.int64)
            big = max(na, m) + 1
            rank = ty * big + ids
            order = GK.sort_directions(X[fr], Y[fr], X[to], Y[to], rank)
            self._events = (order, ty, ids)
        return self._events

    # -- record helpers ---------------------------------------------------
    def chain(self, k: int) -> tuple[int, ...]:
        """Vertices of surface record k, from the palm side to the head."""
        src = self.src_c if self.s_sense[k] == 0 else self.src_w
        out = [int(self.s_h[k])]
        x = int(self.s_q[k])
        out.append(x)
        for _ in range(int(self.s_len[k]) - 2):
            x = int(src[x])
            out.append(x)
        return tuple(out[::-1])


_CONTEXTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _context(r: Ropes) -> _Context:
    ctx = _CONTEXTS.get(r)
    if ctx is None:
        ctx = _Context(r)
        _CONTEXTS[r] = ctx
    return ctx


def _as_ropes(polygon_or_ropes) -> Ropes:
    if isinstance(polygon_or_ropes, Ropes):
        return polygon_or_ropes
    return _ropes(polygon_or_ropes)


# --------------------------------------------------------------------------
# surfaces
# --------------------------------------------------------------------------


class Surfaces:
    """The reachable grasping surfaces of a polygon (Sec. III): one record
    per maximal collinear run a single straight finger can touch, with its
    sense.  Build with :func:`surfaces` or :attr:`Ropes.surfaces`.

    Arrays have one row per surface, in a fixed order (ccw sense first, then
    by head vertex).

    Attributes
    ----------
    ropes : Ropes
    sense : (m,) str
        ``'ccw'`` (the part lies on the left of the approach direction, the
        rope segment ``(j, ccw_source[j])``) or ``'cw'`` (on the right).
    head : (m,) int
        The contact vertex ``j`` whose rope segment defines the surface: the
        deepest contact along the approach.
    source : (m,) int
        ``ccw_source[j]`` (resp. ``cw_source[j]``): the next contact toward
        the palm.
    surface : (m,) str
        ``'edge'`` when the contacts form one straight piece of boundary,
        ``'virtual'`` when the run has a gap (a virtual surface, Fig. 1).
    approach : (m, 2) float
        Unit direction from the palm toward the part (from ``source`` to
        ``head``).
    normal : (m, 2) float
        Unit direction in which a finger on this surface pushes the part.
    length : (m,) float
        Distance from the first contact (palm side) to the head.
    clearance : (m,) float
        How far the fingertip can pass the head before it touches the part
        (``inf``: never; 0: the finger line enters the part at the head).
    depth : (m, 2) float
        The fingertip depths, measured along ``approach`` from the first
        contact, at which the finger touches this surface (and nothing
        else): from where its deepest piece begins (the head for a virtual
        surface, the start of the last edge run otherwise) to
        ``length + clearance``.
    """

    def __init__(self, ctx: _Context):
        self._ctx = ctx
        self.ropes = ctx.ropes
        m = ctx.m
        self.sense = np.array(_SENSES, dtype="<U3")[ctx.s_sense] if m else np.empty(0, "<U3")
        self.head = ctx.s_h.copy()
        self.source = ctx.s_q.copy()
        self.surface = (np.where(ctx.s_edge, "edge", "virtual").astype("<U7")
                        if m else np.empty(0, "<U7"))
        P = np.asarray(ctx.ropes.vertices, dtype=float)
        d = P[ctx.s_h] - P[ctx.s_q]
        d /= np.hypot(d[:, 0], d[:, 1])[:, None]
        self.approach = d
        left = np.stack([-d[:, 1], d[:, 0]], axis=1)
        self.normal = np.where((ctx.s_sense == 0)[:, None], left, -left)
        far = P[ctx.s_far]
        head = P[ctx.s_h]
        self.length = np.einsum("ij,ij->i", head - far, d)
        start = np.einsum("ij,ij->i", P[ctx.s_st] - far, d)
        self.clearance = ctx.s_cl.copy()
        self.depth = np.stack([start, self.length + self.clearance], axis=1)
        for a in (self.sense, self.head, self.source, self.surface, self.approach,
                  self.normal, self.length, self.clearance, self.depth):
            a.setflags(write=False)

    def __len__(self) -> int:
        return self._ctx.m

    def __repr__(self) -> str:
        return f"Surfaces({len(self)} surfaces of a polygon with {self._ctx.n} vertices)"

    def vertices(self, k: int) -> tuple[int, ...]:
        """All vertices of surface ``k`` on the finger line, from the palm side
        (first contact) to the head."""
        if not -len(self) <= k < len(self):
            raise IndexError(f"surface {k} out of range ({len(self)} surfaces)")
        return self._ctx.chain(k % len(self))

    def to_dicts(self) -> list[dict]:
        """One JSON-ready dict per surface (``"inf"`` for infinities)."""
        P = self.ropes.vertices
        out = []
        for k in range(len(self)):
            vs = self.vertices(k)
            out.append({
                "sense": str(self.sense[k]),
                "surface": str(self.surface[k]),
                "head": int(self.head[k]),
                "source": int(self.source[k]),
                "vertices": list(vs),
                "points": [[float(P[v, 0]), float(P[v, 1])] for v in vs],
                "approach": [float(self.approach[k, 0]), float(self.approach[k, 1])],
                "normal": [float(self.normal[k, 0]), float(self.normal[k, 1])],
                "length": float(self.length[k]),
                "clearance": _json_float(self.clearance[k]),
                "depth": [_json_float(self.depth[k, 0]), _json_float(self.depth[k, 1])],
            })
        return out


def surfaces(ropes: Ropes) -> Surfaces:
    """The reachable grasping surfaces of ``ropes`` (see :class:`Surfaces`).

    Examples
    --------
    >>> import convexrope
    >>> s = convexrope.surfaces(convexrope.ropes([(0, 0), (4, 0), (4, 2), (0, 2)]))
    >>> [(str(a), int(h), int(q)) for a, h, q in zip(s.sense, s.head, s.source)]
    [('ccw', 0, 3), ('ccw', 1, 0), ('ccw', 2, 1), ('ccw', 3, 2), ('cw', 0, 1), ('cw', 1, 2), ('cw', 2, 3), ('cw', 3, 0)]
    """
    if not isinstance(ropes, Ropes):
        raise TypeError(f"surfaces() takes a Ropes object (convexrope.ropes(...)), got "
                        f"{type(ropes).__name__}")
    return Surfaces(_context(ropes))


# --------------------------------------------------------------------------
# grasp records
# --------------------------------------------------------------------------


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

    def to_dict(self) -> dict:
        return {
            "vertices": list(self.vertices),
            "points": [list(p) for p in self.points],
            "sense": self.sense,
            "surface": self.surface,
            "region": [list(p) for p in self.region],
        }


@dataclass(frozen=True)
class Grasp:
    """One parallel-jaw grasp (see the module docstring for every convention).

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
        Distance from the part's area centroid to ``center``.
    width_margin : float
        Stroke left to make contact: ``max_opening - width`` for a squeeze,
        ``width - min_opening`` for an expansion (may be inf).
    misalignment : float
        Angle in radians between the two surfaces (0 for exactly parallel).
    score : float
        Ranking in [0, 1] (module docstring).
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

    def to_dict(self) -> dict:
        """JSON-ready dict: plain Python types, ``"inf"`` for infinities."""
        return {
            "kind": self.kind,
            "contacts": [c.to_dict() for c in self.contacts],
            "approach": list(self.approach),
            "closing": list(self.closing),
            "width": self.width,
            "center": list(self.center),
            "pose": list(self.pose),
            "depth": [_json_float(self.depth[0]), _json_float(self.depth[1])],
            "pose_depth": self.pose_depth,
            "overlap": self.overlap,
            "force_closure": self.force_closure,
            "centroid_offset": self.centroid_offset,
            "width_margin": _json_float(self.width_margin),
            "misalignment": self.misalignment,
            "score": self.score,
        }


_ARRAY_DTYPE = np.dtype([
    ("kind", "<U9"),
    ("c0_surface", "<U7"), ("c0_first", np.int64), ("c0_head", np.int64), ("c0_count", np.int64),
    ("c1_surface", "<U7"), ("c1_first", np.int64), ("c1_head", np.int64), ("c1_count", np.int64),
    ("approach", np.float64, (2,)), ("closing", np.float64, (2,)), ("width", np.float64),
    ("center", np.float64, (2,)), ("pose", np.float64, (4,)), ("depth", np.float64, (2,)),
    ("pose_depth", np.float64), ("overlap", np.float64), ("force_closure", np.bool_),
    ("centroid_offset", np.float64), ("width_margin", np.float64),
    ("misalignment", np.float64), ("score", np.float64),
])


class Grasps(Sequence):
    """The grasps of one polygon for one gripper, best first.

    A read-only sequence of :class:`Grasp` (built on access); the order is
    deterministic: decreasing ``score``, then squeeze before expansion, then
    by contact records.

    Attributes
    ----------
    ropes : Ropes
    gripper : Gripper
    surfaces : Surfaces
    total : int
        Number of feasible grasps found; more than ``len(self)`` when
        ``top`` cut the list.
    """

    def __init__(self, ctx: _Context, gripper: Gripper, F: np.ndarray, I: np.ndarray,
                 total: int, angle_tol: float, kinds: tuple):
        self._ctx = ctx
        self.ropes = ctx.ropes
        self.gripper = gripper
        self._F = F
        self._I = I
        self.total = int(total)
        self.angle_tol = angle_tol
        self.kinds = kinds

    @property
    def surfaces(self) -> Surfaces:
        return Surfaces(self._ctx)

    def __len__(self) -> int:
        return self._F.shape[0]

    def __getitem__(self, k):
        if isinstance(k, slice):
            return Grasps(self._ctx, self.gripper, self._F[k], self._I[k], self.total,
                          self.angle_tol, self.kinds)
        k = int(k)
        if not -len(self) <= k < len(self):
            raise IndexError(f"grasp {k} out of range ({len(self)} grasps)")
        return _make_grasp(self._ctx, self._F[k], self._I[k])

    def __iter__(self) -> Iterator[Grasp]:
        for k in range(len(self)):
            yield _make_grasp(self._ctx, self._F[k], self._I[k])

    def __repr__(self) -> str:
        return (f"Grasps({len(self)} of {self.total} grasps, polygon of {self._ctx.n} vertices, "
                f"{self.gripper!r})")

    def to_dicts(self) -> list[dict]:
        """One JSON-ready dict per grasp (see :meth:`Grasp.to_dict`)."""
        return [g.to_dict() for g in self]

    def to_array(self) -> np.ndarray:
        """A numpy structured array, one row per grasp (contacts summarised
        by surface type, first and head vertex and vertex count)."""
        return _to_array(self._ctx, self._F, self._I)


def _record(ctx: _Context, rec: int, partner: int):
    """(vertices, surface type) of a record id."""
    if rec < ctx.m:
        return ctx.chain(rec), ("edge" if ctx.s_edge[rec] else "virtual")
    return (rec - ctx.m,), "vertex"


def _make_grasp(ctx: _Context, f: np.ndarray, i: np.ndarray) -> Grasp:
    P = ctx.ropes.vertices
    cons = []
    for z, (rc, col) in enumerate(((i[GK.I_REC0], GK.F_R0), (i[GK.I_REC1], GK.F_R1))):
        vs, typ = _record(ctx, int(rc), 0)
        cons.append(Contact(
            vertices=vs,
            points=tuple((float(P[v, 0]), float(P[v, 1])) for v in vs),
            sense=_SENSES[z],
            surface=typ,
            region=((float(f[col]), float(f[col + 1])), (float(f[col + 2]), float(f[col + 3]))),
        ))
    w = float(f[GK.F_WIDTH])
    return Grasp(
        kind=KINDS[int(i[GK.I_KIND])],
        contacts=tuple(cons),
        approach=(float(f[GK.F_UX]), float(f[GK.F_UY])),
        closing=(float(f[GK.F_CLX]), float(f[GK.F_CLY])),
        width=w,
        center=(float(f[GK.F_MX]), float(f[GK.F_MY])),
        pose=(float(f[GK.F_PX]), float(f[GK.F_PY]), float(f[GK.F_THETA]), w),
        depth=(float(f[GK.F_TMIN]), float(f[GK.F_TMAX])),
        pose_depth=float(f[GK.F_TSTAR]),
        overlap=float(f[GK.F_OVERLAP]),
        force_closure=bool(f[GK.F_FC] > 0.5),
        centroid_offset=float(f[GK.F_COFF]),
        width_margin=float(f[GK.F_MARGIN]),
        misalignment=float(f[GK.F_MISAL]),
        score=float(f[GK.F_SCORE]),
    )


def _to_array(ctx: _Context, F: np.ndarray, I: np.ndarray) -> np.ndarray:
    k = F.shape[0]
    a = np.zeros(k, dtype=_ARRAY_DTYPE)
    a["kind"] = np.array(KINDS, dtype="<U9")[I[:, GK.I_KIND]] if k else a["kind"]
    m = ctx.m
    for z, rc in ((0, I[:, GK.I_REC0]), (1, I[:, GK.I_REC1])):
        isv = rc >= m
        sidx = np.where(isv, 0, rc)
        if m:
            typ = np.where(ctx.s_edge[sidx], "edge", "virtual")
            first = np.where(isv, rc - m, ctx.s_far[sidx])
            head = np.where(isv, rc - m, ctx.s_h[sidx])
            cnt = np.where(isv, 1, ctx.s_len[sidx])
            typ = np.where(isv, "vertex", typ)
        else:
            typ, first, head, cnt = "vertex", rc, rc, 1
        a[f"c{z}_surface"] = typ
        a[f"c{z}_first"] = first
        a[f"c{z}_head"] = head
        a[f"c{z}_count"] = cnt
    a["approach"] = F[:, [GK.F_UX, GK.F_UY]]
    a["closing"] = F[:, [GK.F_CLX, GK.F_CLY]]
    a["width"] = F[:, GK.F_WIDTH]
    a["center"] = F[:, [GK.F_MX, GK.F_MY]]
    a["pose"] = F[:, [GK.F_PX, GK.F_PY, GK.F_THETA, GK.F_WIDTH]]
    a["depth"] = F[:, [GK.F_TMIN, GK.F_TMAX]]
    a["pose_depth"] = F[:, GK.F_TSTAR]
    a["overlap"] = F[:, GK.F_OVERLAP]
    a["force_closure"] = F[:, GK.F_FC] > 0.5
    a["centroid_offset"] = F[:, GK.F_COFF]
    a["width_margin"] = F[:, GK.F_MARGIN]
    a["misalignment"] = F[:, GK.F_MISAL]
    a["score"] = F[:, GK.F_SCORE]
    return a


# --------------------------------------------------------------------------
# enumeration
# --------------------------------------------------------------------------


def _check_args(gripper, angle_tol, kinds, top):
    if not isinstance(gripper, Gripper):
        raise TypeError(f"gripper must be a Gripper, got {type(gripper).__name__}")
    if isinstance(angle_tol, bool) or not isinstance(angle_tol, numbers.Real):
        raise ValueError(f"angle_tol must be a number of radians, got {angle_tol!r}")
    angle_tol = float(angle_tol)
    if not 0.0 <= angle_tol < math.pi / 4:
        raise ValueError(f"angle_tol must be in [0, pi/4) radians, got {angle_tol!r}")
    if isinstance(kinds, str):
        kinds = (kinds,)
    kinds = tuple(kinds)
    bad = [k for k in kinds if k not in KINDS]
    if bad or not kinds:
        raise ValueError(f"kinds must be a non-empty subset of {KINDS}, got {kinds!r}")
    if top is not None:
        if isinstance(top, bool) or not isinstance(top, numbers.Integral) or top < 0:
            raise ValueError(f"top must be None or an integer >= 0, got {top!r}")
        top = int(top)
    return angle_tol, kinds, top


def _ss_rows(ctx: _Context):
    """For each ccw surface: the slice of cw surfaces with exactly the same
    palm direction (the pairing of Sec. III by sorted directions)."""
    sense, gid = ctx.s_sense, ctx.s_gid
    cw = np.flatnonzero(sense == 1)
    cw = cw[np.argsort(gid[cw], kind="stable")]
    ng = int(gid.max()) + 1 if ctx.m else 0
    lo = np.searchsorted(gid[cw], np.arange(ng), side="left")
    hi = np.searchsorted(gid[cw], np.arange(ng), side="right")
    rows = np.flatnonzero(sense == 0)
    return rows, lo[gid[rows]], hi[gid[rows]] - lo[gid[rows]], cw


def _expand_rows(rows, lo, cnt, target, chunk):
    """Yield (a, b) index arrays for the row-wise pairs (row, target[lo:lo+cnt]),
    about ``chunk`` pairs at a time."""
    k = 0
    R = rows.shape[0]
    csum = np.concatenate([[0], np.cumsum(cnt)])
    while k < R:
        # rows k..e-1 with about chunk pairs, at least one row
        e = int(np.searchsorted(csum, csum[k] + chunk, side="right"))
        e = max(e - 1, k + 1)
        e = min(e, R)
        c = cnt[k:e]
        tot = int(c.sum())
        if tot:
            a = np.repeat(rows[k:e], c)
            start = np.repeat(csum[k:e] - csum[k], c)
            offs = np.arange(tot) - start + np.repeat(lo[k:e], c)
            yield a, target[offs]
        k = e


def _candidates(ctx: _Context, angle_tol: float, chunk: int):
    """Yield (mode, a, b) candidate arrays: mode 'ss' (ccw surface a, cw
    surface b, exactly parallel), 'sv' (surface a, vertex b), 'tol' (ccw a,
    cw b, nearly parallel)."""
    if ctx.m == 0:
        return
    rows, lo, cnt, cw = _ss_rows(ctx)
    for a, b in _expand_rows(rows, lo, cnt, cw, chunk):
        yield "ss", a, b
    na = ctx.a_v.shape[0]
    if na:
        order, ty, ids = ctx.events()
        nx, pv = GK.sweep_init(na, ctx.a_wraps, ctx.a_sense)
        out_s = np.empty(chunk + na + 1, np.int64)
        out_v = np.empty(chunk + na + 1, np.int64)
        ptr = 0
        E = order.shape[0]
        while ptr < E:
            ptr, c = GK.sweep_step(order, ty, ids, ctx.a_sense, ctx.a_v, ctx.s_sense, nx, pv,
                                   ptr, chunk, out_s, out_v)
            if c:
                yield "sv", out_s[:c].copy(), out_v[:c].copy()
    if angle_tol > 0:
        d = np.stack([ctx.PX[ctx.s_q] - ctx.PX[ctx.s_h], ctx.PY[ctx.s_q] - ctx.PY[ctx.s_h]], 1)
        th = np.arctan2(d[:, 1], d[:, 0])
        cwi = np.flatnonzero(ctx.s_sense == 1)
        cwi = cwi[np.argsort(th[cwi], kind="stable")]
        tc = th[cwi]
        ext_t = np.concatenate([tc - 2 * np.pi, tc, tc + 2 * np.pi])
        ext_i = np.concatenate([cwi, cwi, cwi])
        rws = np.flatnonzero(ctx.s_sense == 0)
        lo = np.searchsorted(ext_t, th[rws] - angle_tol, side="left")
        hi = np.searchsorted(ext_t, th[rws] + angle_tol, side="right")
        for a, b in _expand_rows(rws, lo, hi - lo, ext_i, chunk):
            keep = ctx.s_gid[a] != ctx.s_gid[b]
            if keep.any():
                yield "tol", a[keep], b[keep]


def _frac_pt(ctx, v):
    return Fraction(float(ctx.PX[v])), Fraction(float(ctx.PY[v]))


def _exact_le_end(ctx, y, ek, ea, eb, o, dq, dh) -> bool:
    """Exact (Fractions) version of ``_grasp_kernels._le_end``."""
    if ek == 0:
        return True
    qx, qy = _frac_pt(ctx, dq)
    hx, hy = _frac_pt(ctx, dh)
    ux, uy = hx - qx, hy - qy
    yx, yy = _frac_pt(ctx, y)
    if ek in (1, 2):
        zx, zy = _frac_pt(ctx, o if ek == 1 else ea)
        return (zx - yx) * ux + (zy - yy) * uy >= 0
    cx, cy = _frac_pt(ctx, ea)
    ex, ey = _frac_pt(ctx, eb)
    ox, oy = _frac_pt(ctx, o)
    bx, by = ex - cx, ey - cy
    t = ((ox - cx) * uy - (oy - cy) * ux) / (bx * uy - by * ux)
    px, py = cx + t * bx, cy + t * by
    return (px - yx) * ux + (py - yy) * uy >= 0


def _exact_palm(ctx, dq, dh, h0, h1, st0, st1, flen) -> bool:
    """Exact palm test: no point of the polygon in the closed strip between
    the finger lines (through h0 and h1, direction p_dh - p_dq) lies more
    than ``flen`` toward the palm from the deeper of the two start depths."""
    qx, qy = _frac_pt(ctx, dq)
    hx, hy = _frac_pt(ctx, dh)
    ux, uy = hx - qx, hy - qy

    def off(p):
        return ux * p[1] - uy * p[0]

    def lam(p):
        return ux * p[0] + uy * p[1]

    P = [_frac_pt(ctx, v) for v in range(ctx.n)]
    a, b = off(P[h0]), off(P[h1])
    lo, hi = min(a, b), max(a, b)
    best = None
    for k in range(ctx.n):
        p, q = P[k], P[(k + 1) % ctx.n]
        op, oq = off(p), off(q)
        cands = [p] if lo <= op <= hi else []
        for c in (lo, hi):
            if (op - c) * (oq - c) < 0:
                s = (c - op) / (oq - op)
                cands.append((p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])))
        for z in cands:
            lz = lam(z)
            if best is None or lz < best:
                best = lz
    tmin = max(lam(P[st0]), lam(P[st1]))
    diff = tmin - best  # |u| times the distance
    L = Fraction(flen)
    return diff <= 0 or diff * diff <= L * L * (ux * ux + uy * uy)


def _resolve(ctx: _Context, gripper: Gripper, cs, co, cv, I) -> None:
    """Decide the candidates the float filter left open, with Fractions."""
    m = ctx.m
    for t in np.flatnonzero(I[:, GK.I_STATUS] == 2):
        unc = int(I[t, GK.I_UNC])
        si = int(cs[t])
        hs, qs = int(ctx.s_h[si]), int(ctx.s_q[si])

        def rec(rid):
            if rid < m:
                return (int(ctx.s_h[rid]), int(ctx.s_q[rid]), int(ctx.s_st[rid]),
                        int(ctx.s_ek[rid]), int(ctx.s_ea[rid]), int(ctx.s_eb[rid]))
            v = rid - m
            return (v, None, v, int(I[t, GK.I_VEK]), int(I[t, GK.I_VEA]), int(I[t, GK.I_VEB]))

        r0 = rec(int(I[t, GK.I_REC0]))
        r1 = rec(int(I[t, GK.I_REC1]))
        ok = True
        if unc & 3:
            qx, qy = _frac_pt(ctx, qs)
            hx, hy = _frac_pt(ctx, hs)
            ux, uy = hx - qx, hy - qy
            ax, ay = _frac_pt(ctx, r0[0])
            bx, by = _frac_pt(ctx, r1[0])
            cr = ux * (by - ay) - uy * (bx - ax)
            w2 = cr * cr / (ux * ux + uy * uy)
            if unc & 1 and w2 < Fraction(gripper.min_opening) ** 2:
                ok = False
            if unc & 2 and w2 > Fraction(gripper.max_opening) ** 2:
                ok = False

        def direction(r):
            if r[1] is None:
                return qs, hs
            return r[1], r[0]

        if ok and unc & 4:
            dq, dh = direction(r1)
            ok = _exact_le_end(ctx, r0[2], r1[3], r1[4], r1[5], r1[0], dq, dh)
        if ok and unc & 8:
            dq, dh = direction(r0)
            ok = _exact_le_end(ctx, r1[2], r0[3], r0[4], r0[5], r0[0], dq, dh)
        if ok and unc & 16:
            ok = _exact_palm(ctx, qs, hs, r0[0], r1[0], r0[2], r1[2], gripper.finger_length)
        I[t, GK.I_STATUS] = 1 if ok else 0


def _evaluate(ctx: _Context, gripper: Gripper, kinds: tuple, mode, a, b):
    N = a.shape[0]
    F = np.zeros((N, GK.N_F))
    I = np.zeros((N, GK.N_I), np.int64)
    sq = "squeeze" in kinds
    ex = "expansion" in kinds
    g = gripper
    cg = ctx.centroid
    if mode == "tol":
        GK.evaluate_tol(ctx.PX, ctx.PY, ctx.s_h, ctx.s_q, ctx.s_far, ctx.s_st, ctx.s_ek,
                        ctx.s_ea, ctx.s_eb, ctx.s_cl, ctx.s_pt, a, b, g.min_opening,
                        g.max_opening, g.finger_length, g.mu, sq, ex, cg[0], cg[1],
                        ctx.radius, F, I)
    else:
        isv = np.full(N, mode == "sv")
        GK.evaluate(ctx.X, ctx.Y, ctx.PX, ctx.PY, ctx.nxt, ctx.prv, ctx.src_c, ctx.src_w,
                    ctx.s_h, ctx.s_q, ctx.s_sense, ctx.s_far, ctx.s_st, ctx.s_ek, ctx.s_ea,
                    ctx.s_eb, ctx.s_cl, a, b, isv, g.min_opening, g.max_opening,
                    g.finger_length, g.mu, sq, ex, cg[0], cg[1], ctx.radius, ctx.extent,
                    F, I)
        if (I[:, GK.I_STATUS] == 2).any():
            _resolve(ctx, gripper, a, b, isv, I)
    keep = I[:, GK.I_STATUS] == 1
    return F[keep], I[keep]


def _feasible_chunks(ctx, gripper, angle_tol, kinds, chunk):
    for mode, a, b in _candidates(ctx, angle_tol, chunk):
        F, I = _evaluate(ctx, gripper, kinds, mode, a, b)
        if F.shape[0]:
            yield F, I


def _order(F: np.ndarray, I: np.ndarray) -> np.ndarray:
    """Best first: score desc, squeeze first, then by contact records."""
    return np.lexsort((I[:, GK.I_REC1], I[:, GK.I_REC0], I[:, GK.I_KIND], -F[:, GK.F_SCORE]))


def grasps(polygon_or_ropes, gripper: Gripper = Gripper(), *, angle_tol: float = 0.0,
           kinds=KINDS, top: int | None = None, chunk_size: int = _DEFAULT_CHUNK) -> Grasps:
    """All parallel-jaw grasps of a polygon, best first.

    PLACEHOLDER
    """
    angle_tol, kinds, top = _check_args(gripper, angle_tol, kinds, top)
    r = _as_ropes(polygon_or_ropes)
    ctx = _context(r)
    chunk = max(1, int(chunk_size))
    keepF = np.zeros((0, GK.N_F))
    keepI = np.zeros((0, GK.N_I), np.int64)
    parts_F, parts_I = [], []
    total = 0
    for F, I in _feasible_chunks(ctx, gripper, angle_tol, kinds, chunk):
        total += F.shape[0]
        if top is None:
            parts_F.append(F)
            parts_I.append(I)
        else:
            F2 = np.concatenate([keepF, F])
            I2 = np.concatenate([keepI, I])
            o = _order(F2, I2)[:top]
            keepF, keepI = F2[o], I2[o]
    if top is None:
        if parts_F:
            keepF = np.concatenate(parts_F)
            keepI = np.concatenate(parts_I)
        o = _order(keepF, keepI)
        keepF, keepI = keepF[o], keepI[o]
    return Grasps(ctx, gripper, keepF, keepI, total, angle_tol, kinds)


def iter_grasps(polygon_or_ropes, gripper: Gripper = Gripper(), *, angle_tol: float = 0.0,
                kinds=KINDS, chunk_size: int = _DEFAULT_CHUNK) -> Iterator[Grasp]:
    """The grasps of :func:`grasps`, generated lazily in enumeration order
    (not sorted), holding about ``chunk_size`` candidates in memory at a time.

    PLACEHOLDER
    """
    angle_tol, kinds, _ = _check_args(gripper, angle_tol, kinds, None)
    ctx = _context(_as_ropes(polygon_or_ropes))
    for F, I in _feasible_chunks(ctx, gripper, angle_tol, kinds, max(1, int(chunk_size))):
        for k in range(F.shape[0]):
            yield _make_grasp(ctx, F[k], I[k])
