"""Parallel-jaw grasps of a polygon from its convex ropes.

Peshkin and Sanderson (Sec. I) plan a grasp in three steps: (1) generate only
the surfaces a single straight finger can reach -- the rope segments
``(j, source_j)`` of Sec. III, which :func:`convexrope.ropes` computes; (2) pair
them so that the geometric requirements hold; (3) choose among the pairs "on
the basis of stability or other goals".  The paper does (1), explains how (2)
follows ("a surface (j, source_j) is matched with a parallel surface from the
opposite class ... surfaces are parallel if their rays (j, source_j) are
parallel"), and leaves (3) open.  This module does (2) and (3).

Units and conventions
---------------------
Lengths are in the polygon's own units, angles in radians.  Vertex indices are
the caller's numbering (edge ``k`` joins vertex ``k`` and ``(k + 1) % n``).
CCW and CW are geometric (x to the right, y up), whatever the input order.

The gripper model
-----------------
A :class:`Gripper` has two straight, infinitely thin, parallel fingers of
equal length ``finger_length``, joined at their bases by the *palm*, a
segment perpendicular to them.  A grasp is approached by translating the
gripper from infinity along the *approach* direction ``u`` (unit, from the
palm toward the part), with the jaws already set to the grasp opening: each
finger slides along its own line (the paper's reachability test, Sec. III),
and the palm sweeps the strip between the two finger lines.

* A finger is the half-line that ends at its tip; its tip depth is ``T``.
  It must not enter the part's interior (it may touch the boundary), and it
  must touch the part from one side only: the part lies locally on the same
  side of the finger line at every point the finger touches (matter
  distribution, Sec. I).  The tip may rest on the part (the paper's "marginal
  collision"): a tip depth at which the tip touches an obstruction is
  allowed.
* The two fingertips are level: both at depth ``T``.
* ``min_opening <= width <= max_opening`` (inclusive), ``width > 0``.
* With a finite ``finger_length`` L, no point of the part in the closed
  strip between the finger lines may lie more than L toward the palm from
  the tips (the palm would hit it on the way in).
* Not modelled: finger thickness, the jaws opening or closing during the
  approach, the gripper body beyond the palm segment.

Contacts
--------
What one finger touches is a :class:`Contact`; its ``sense`` is the paper's
class: ``'ccw'`` when the part lies on the *left* of the approach direction
(the rope segment ``(j, ccw_source[j])``), ``'cw'`` when on the right.  Its
``surface`` is

``'edge'``
    one straight piece of boundary (a collinear run of edges is merged: the
    contact lists all its vertices);
``'virtual'``
    several separate pieces on one line (Fig. 1): the finger bridges gaps;
``'vertex'``
    a single vertex.

Surface contacts (``'edge'``, ``'virtual'``) are the rope segments: for
each visible vertex ``j`` and sense, the ray from ``j`` through its source
bounds ``j``'s free arc, so a finger along it reaches ``j`` from infinity
(Sec. III).  The contact is the whole collinear run of the rope beyond the
source, and the tip may go past ``j`` by its shadow clearance (Fig. 7); see
:class:`Surfaces`.  Where the paper is silent or too permissive:

* a rope segment whose ray runs on along an edge at ``j`` is part of a
  longer run and is merged into it;
* a rope segment can touch ``source_j`` from one side and ``j`` from the
  other (a finger threading a slot diagonally, when ``j``'s free arc is
  narrower than pi); it violates the matter distribution requirement and is
  dropped (only ``j`` can be on the wrong side);
* the paper pairs surfaces only.  We add single-vertex contacts: a finger
  touching a strictly convex visible vertex ``v`` alone, locally supporting
  the part there, with its palm side inside ``v``'s free arc.  Their
  directions form an open arc per vertex and sense, so they are only
  generated for the direction of a partner surface (surface--vertex grasps;
  a triangle has nothing else).  Vertex--vertex pairs form a continuum of
  directions and are not generated.

A contact can be made for tip depths from where its deepest piece begins
(the head ``j`` for a virtual surface or a vertex, the start of the last
edge run for an edge) up to the first point of the part ahead of the tip.
When that point begins another contact on the same line (the finger then
touches more), the end depth belongs to that contact and is excluded;
otherwise (the tip meets an obstruction) it is included.

Pairing
-------
A grasp pairs one ``'ccw'`` and one ``'cw'`` contact whose approach
directions are *exactly* equal (parallel, not anti-parallel: reachable from
the same side).  Surface directions are sorted with an exact comparator
(half-plane, then the sign of a cross product) and grouped, so the pairs are
enumerated without testing all pairs.  The surfaces a vertex contact can
face are those whose direction lies in the vertex's arc: a cyclic range of
the sorted directions, found by two exact binary searches.  The
*kind* follows from which side of the ``'ccw'`` finger the ``'cw'`` finger
lies on: on its left (the part between the jaws) a ``'squeeze'``, on its
right (the jaws inside a pocket, pushing outward) an ``'expansion'``.  With
``angle_tol > 0`` nearly parallel surfaces are paired too (see below).

Frame, depth and pose
---------------------
``approach``
    ``u``, unit, from the palm toward the part, along the fingers.
``closing``
    Unit normal to ``u`` pointing from finger 0's line to finger 1's line.
    ``contacts[0]`` is always the ``'ccw'`` contact, so ``closing`` is the
    left normal of ``u`` for a squeeze and the right normal for an
    expansion.  Finger 0 pushes the part along ``closing`` for a squeeze,
    against it for an expansion.
``width``
    Distance between the two finger lines.
``depth``
    ``(t_min, t_max)``: the feasible tip depths.  A depth ``t`` is the
    position of the fingertips along ``u``, measured from the first point of
    the part the fingers touch (the shallowest point of either contact), so
    ``t_min >= 0``; ``t_max`` may be ``inf``.  ``t_max`` is the nearest of
    the obstructions ahead of the two tips and, with a finite finger, the
    palm limit.
``pose_depth``
    The depth of the reported pose: the shallowest depth at which both
    contacts are complete (both heads reached), clamped into ``depth``.
``pose``
    ``(x, y, theta, width)``: ``(x, y)`` is the tool centre point, midway
    between the two fingertips at ``pose_depth``; ``theta = atan2(u_y,
    u_x)``; the fingertips are ``(x, y) -+ width/2 * closing``
    (:meth:`Grasp.fingertips`).
``center``
    The grasp centre: midway between the finger lines, and along ``u`` in
    the middle of the overlap of the two contact regions at the pose (of the
    gap between them if they do not overlap) -- where the squeeze acts.

Stability measures and score
----------------------------
All measured at the pose.  Each contact's *region* is the part of its finger
line in contact: from its first contact point to ``min(pose_depth, head)``.

``overlap``
    Length, along ``u``, of the overlap of the two regions; negative: minus
    the gap between them.
``force_closure``
    Two-finger force closure with Coulomb friction ``mu`` (Nguyen's
    criterion: some segment joining the two regions lies inside both
    friction cones): ``atan(gap / width) + misalignment / 2 < atan(mu)``,
    with ``gap = max(0, -overlap)``; for exactly parallel contacts, ``mu > 0``
    and ``gap < mu * width``.
``centroid_offset``
    Distance of the grasp line (the line through ``center`` along the
    closing axis, which joins the two contacts) from the part's area
    centroid, divided by the part's size ``R`` (the largest distance from the
    centroid to a vertex): the lever arm of gravity and inertial loads about
    the grasp, so smaller is better; 0 when the line passes through the
    centroid.
``width_margin``
    Stroke left to make contact: ``max_opening - width`` for a squeeze (the
    jaws must open wider than the part before closing), ``width -
    min_opening`` for an expansion (they must close tighter before opening);
    may be ``inf``.
``misalignment``
    Angle between the two contacts' directions: 0 for exact pairs.
``score``
    A ranking in [0, 1]; every force-closure grasp ranks above every other::

        score = 0.5 * force_closure + 0.5 * cos(misalignment) * (q_c + q_o + q_m + q_d) / 4
        q_c = max(0, 1 - centroid_offset)        # already divided by the part size R
        q_o = max(0, overlap) / (max(0, overlap) + width)
        q_m = width_margin / (width_margin + width)      (1 if inf)
        q_d = slack / (slack + width), slack = t_max - t_min  (1 if inf)

    Grasps are sorted by decreasing score, then squeeze before expansion,
    then by their contacts (deterministic).

Exactness
---------
Every decision with ``angle_tol = 0`` is exact: parallelism and direction
order, the kind, which pocket a vertex contact's tip ray enters and what it
hits, the one-sidedness of contacts, and the comparisons of depths, of the
width with the openings and of the palm with the finger length.  Depth and
width comparisons are made in floats with a static error filter; the few
candidates it cannot decide are decided again with ``fractions.Fraction`` on
the input coordinates.  Floats are only used for reported values.  With
``angle_tol > 0``, the additional nearly parallel pairs are evaluated in
floats in the frame of the bisector of the two directions (each finger line
represented by the mean offset of its run's end vertices): an approximation
of a finger that complies to the small angle.

Complexity
----------
With ``m <= 2n`` surfaces, ``a <= 2n`` vertex arcs and ``k`` candidate
pairs: O(n) for the surfaces (given the ropes), O(m log m) to sort the
directions, O(a log m) for the arcs' ranges, plus one evaluation per
candidate.  Surface candidates are exactly the pairs with equal directions
(no all-pairs test); vertex candidates are the (surface, vertex) pairs whose
direction lies in the vertex's arc.  A vertex contact's tip ray is shot into
one pocket of the vertex's cardioid hull (c edges): by a scan, O(c), or,
when the vertex has more than about 2 log2(c) candidates in a batch, from a
polar envelope of the pocket built for it in O(c log c) and queried in
O(log c).  A finite ``finger_length`` adds an O(n) palm scan per feasible
candidate.  ``top=K`` keeps at most K grasps plus one batch of candidates in
memory; :func:`iter_grasps` streams them.

Examples
--------
A rectangle gives exactly its two pairs of opposite sides, each approached
from both ends:

>>> from convexrope.grasp import grasps, Gripper
>>> G = grasps([(0, 0), (4, 0), (4, 2), (0, 2)])
>>> for g in G:
...     print(g.kind, [c.vertices for c in g.contacts], g.approach, g.width)
squeeze [(0, 1), (3, 2)] (1.0, 0.0) 2.0
squeeze [(2, 3), (1, 0)] (-1.0, 0.0) 2.0
squeeze [(3, 0), (2, 1)] (0.0, -1.0) 4.0
squeeze [(1, 2), (0, 3)] (0.0, 1.0) 4.0
>>> sorted({tuple(sorted(tuple(sorted(c.vertices)) for c in g.contacts)) for g in G})
[((0, 1), (2, 3)), ((0, 3), (1, 2))]
>>> g = G[0]
>>> g.pose, g.depth, g.pose_depth, g.overlap, g.force_closure, round(g.score, 4)
((4.0, 1.0, 0.0, 2.0), (0.0, inf), 4.0, 4.0, True, 0.9583)
>>> G.to_dicts()[0]["depth"], G.to_dicts()[0]["contacts"][1]["sense"]
([0.0, 'inf'], 'cw')

A jaw opening of at most 3 keeps the narrow pair only:

>>> [g.width for g in grasps([(0, 0), (4, 0), (4, 2), (0, 2)], Gripper(max_opening=3))]
[2.0, 2.0]

Fig. 1: two virtual surfaces, each touching two vertices not joined by an
edge:

>>> G = grasps([(0, 0), (2, 1), (4, 0), (4, 4), (2, 3), (0, 4)])
>>> [[c.vertices for c in g.contacts] for g in G
...  if [c.surface for c in g.contacts] == ["virtual", "virtual"]]
[[(0, 2), (5, 3)], [(3, 5), (2, 0)]]

A triangle has no parallel sides: every grasp is an edge against the
opposite vertex:

>>> T = grasps([(0, 0), (4, 0), (0, 3)])
>>> len(T), {tuple(sorted(c.surface for c in g.contacts)) for g in T}
(6, {('edge', 'vertex')})

A U-shaped part: the jaws inside the slot, approached from above, opening
against the inner walls:

>>> U = [(0, 0), (6, 0), (6, 5), (4, 5), (4, 1), (2, 1), (2, 5), (0, 5)]
>>> [(g.width, g.approach, g.depth) for g in grasps(U, kinds="expansion")]
[(2.0, (0.0, -1.0), (0.0, 4.0))]
"""

from __future__ import annotations

import math
import numbers
import weakref
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..core.analysis import ropes as _ropes
from ..core.result import Ropes
from . import _kernels as GK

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
         self.s_ek, self.s_ea, self.s_eb, self.s_cl, self.rec_status) = GK.build_surfaces(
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
        self._arc_rows = None
        self.hull = np.ascontiguousarray(r.hull, dtype=np.int64)
        n_ = self.n
        pos = np.empty(n_, np.int64)
        walk = np.arange(n_) if r.input_ccw else (-np.arange(n_)) % n_
        pos[(r.start + walk) % n_] = np.arange(n_)
        self.pos = pos  # CCW position of each vertex, from the start vertex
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

    # -- vertex contacts: for each arc, a cyclic range of sorted surfaces ----
    def arc_rows(self):
        """(rows, lo, count, target): arc ``rows[i]`` pairs with the surfaces
        ``target[lo[i] : lo[i] + count[i]]`` (a wrapping range is split in
        two rows); rows are grouped by vertex."""
        if self._arc_rows is None:
            srt = self.s_order
            srt_c = np.ascontiguousarray(srt[self.s_sense[srt] == 0])
            srt_w = np.ascontiguousarray(srt[self.s_sense[srt] == 1])
            lo, hi, cnt = GK.arc_ranges(self.X, self.Y, srt_c, srt_w, self.s_h, self.s_q,
                                        self.a_sense, self.a_l0, self.a_l1, self.a_u0,
                                        self.a_u1, self.a_wraps)
            target = np.concatenate([srt_c, srt_w])
            base = np.where(self.a_sense == 0, srt_c.shape[0], 0)  # ccw arc: cw surfaces
            M = np.where(self.a_sense == 0, srt_w.shape[0], srt_c.shape[0])
            wrap = self.a_wraps & (cnt > 0)
            na = self.a_v.shape[0]
            # first piece: [lo, hi) or [lo, M); second piece (wraps): [0, hi)
            r1 = np.arange(na)
            lo1 = base + lo
            c1 = np.where(wrap, M - lo, cnt)
            r2 = r1[wrap]
            lo2 = base[wrap]
            c2 = hi[wrap]
            rows = np.concatenate([r1, r2])
            los = np.concatenate([lo1, lo2])
            cs = np.concatenate([c1, c2])
            o = np.argsort(rows, kind="stable")
            self._arc_rows = (rows[o], los[o], cs[o], target, cnt)
        return self._arc_rows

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
    open_end : (m,) bool
        Whether ``depth[:, 1]`` itself is excluded: there the tip reaches a
        vertex where the next contact on the same finger line begins (the
        finger then makes that contact instead).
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
        left = np.stack([-d[:, 1], d[:, 0]], axis=1)
        self.normal = np.where((ctx.s_sense == 0)[:, None], left, -left) + 0.0
        self.approach = d + 0.0
        far = P[ctx.s_far]
        head = P[ctx.s_h]
        self.length = np.einsum("ij,ij->i", head - far, d)
        start = np.einsum("ij,ij->i", P[ctx.s_st] - far, d)
        self.clearance = ctx.s_cl.copy()
        self.depth = np.stack([start, self.length + self.clearance], axis=1)
        self.open_end = ctx.s_ek == 4
        for a in (self.sense, self.head, self.source, self.surface, self.approach,
                  self.normal, self.length, self.clearance, self.depth, self.open_end):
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
                "open_end": bool(self.open_end[k]),
            })
        return out


def surfaces(ropes: Ropes) -> Surfaces:
    """The reachable grasping surfaces of ``ropes`` (see :class:`Surfaces`).

    Examples
    --------
    >>> import convexrope
    >>> s = convexrope.surfaces(convexrope.ropes([(0, 0), (4, 0), (4, 2), (0, 2)]))
    >>> [(str(a), int(h), int(q)) for a, h, q in zip(s.sense, s.head, s.source)]
    [('ccw', 0, 3), ('ccw', 1, 0), ('ccw', 2, 1), ('ccw', 3, 2),
     ('cw', 0, 1), ('cw', 1, 2), ('cw', 2, 3), ('cw', 3, 0)]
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
        Distance of the grasp line from the part's area centroid, divided
        by the part's size (the largest centroid-vertex distance).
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

    def __init__(self, ctx: _Context, gripper: Gripper, F: np.ndarray, IN: np.ndarray,
                 total: int, angle_tol: float, kinds: tuple):
        self._ctx = ctx
        self.ropes = ctx.ropes
        self.gripper = gripper
        self._F = F
        self._I = IN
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


def _record(ctx: _Context, rec: int):
    """(vertices, surface type) of a record id."""
    if rec < ctx.m:
        return ctx.chain(rec), ("edge" if ctx.s_edge[rec] else "virtual")
    return (rec - ctx.m,), "vertex"


def _make_grasp(ctx: _Context, f: np.ndarray, i: np.ndarray) -> Grasp:
    f = f + 0.0  # no negative zeros in reported values
    P = ctx.ropes.vertices
    cons = []
    for z, (rc, col) in enumerate(((i[GK.I_REC0], GK.F_R0), (i[GK.I_REC1], GK.F_R1))):
        vs, typ = _record(ctx, int(rc))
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


def _to_array(ctx: _Context, F: np.ndarray, IN: np.ndarray) -> np.ndarray:
    k = F.shape[0]
    a = np.zeros(k, dtype=_ARRAY_DTYPE)
    a["kind"] = np.array(KINDS, dtype="<U9")[IN[:, GK.I_KIND]] if k else a["kind"]
    m = ctx.m
    for z, rc in ((0, IN[:, GK.I_REC0]), (1, IN[:, GK.I_REC1])):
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
    for name in ("approach", "closing", "center", "pose"):
        a[name] += 0.0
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
    if ctx.a_v.shape[0]:
        rows, lo, cnt, target, _ = ctx.arc_rows()
        for a, b in _expand_rows(rows, lo, cnt, target, chunk):
            # a: arc index, b: surface -> (surface, vertex), grouped by vertex
            yield "sv", b, ctx.a_v[a]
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
    if ek in (1, 2, 4):
        zx, zy = _frac_pt(ctx, o if ek == 1 else ea)
        d = (zx - yx) * ux + (zy - yy) * uy
        return d > 0 if ek == 4 else d >= 0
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


def _rec_tuple(ctx: _Context, rid: int, row: np.ndarray, qs: int, hs: int):
    """(head, dir_from, dir_to, start vertex, end kind, end a, end b) of a
    record id; a vertex contact takes the direction of its surface (qs, hs)
    and the end the kernel shot for it (stored in ``row``)."""
    if rid < ctx.m:
        return (int(ctx.s_h[rid]), int(ctx.s_q[rid]), int(ctx.s_h[rid]), int(ctx.s_st[rid]),
                int(ctx.s_ek[rid]), int(ctx.s_ea[rid]), int(ctx.s_eb[rid]))
    v = rid - ctx.m
    return (v, qs, hs, v, int(row[GK.I_VEK]), int(row[GK.I_VEA]), int(row[GK.I_VEB]))


def _resolve(ctx: _Context, gripper: Gripper, cs, co, cv, IN) -> None:
    """Decide, with Fractions, the tests the float filter left open (bits of
    ``I_UNC``): 1/2 the openings, 4/8 the overlap of the depth ranges, 16
    the palm."""
    for t in np.flatnonzero(IN[:, GK.I_STATUS] == 2):
        row = IN[t]
        unc = int(row[GK.I_UNC])
        si = int(cs[t])
        hs, qs = int(ctx.s_h[si]), int(ctx.s_q[si])
        r0 = _rec_tuple(ctx, int(row[GK.I_REC0]), row, qs, hs)
        r1 = _rec_tuple(ctx, int(row[GK.I_REC1]), row, qs, hs)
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
        if ok and unc & 4:
            ok = _exact_le_end(ctx, r0[3], r1[4], r1[5], r1[6], r1[0], r1[1], r1[2])
        if ok and unc & 8:
            ok = _exact_le_end(ctx, r1[3], r0[4], r0[5], r0[6], r0[0], r0[1], r0[2])
        if ok and unc & 16:
            ok = _exact_palm(ctx, qs, hs, r0[0], r1[0], r0[3], r1[3], gripper.finger_length)
        row[GK.I_STATUS] = 1 if ok else 0


def _evaluate(ctx: _Context, gripper: Gripper, kinds: tuple, mode, a, b):
    N = a.shape[0]
    F = np.empty((N, GK.N_F))
    IN = np.empty((N, GK.N_I), np.int64)
    sq = "squeeze" in kinds
    ex = "expansion" in kinds
    g = gripper
    cg = ctx.centroid
    if mode == "tol":
        GK.evaluate_tol(ctx.PX, ctx.PY, ctx.s_h, ctx.s_q, ctx.s_far, ctx.s_st, ctx.s_ek,
                        ctx.s_ea, ctx.s_eb, ctx.s_cl, ctx.s_pt, a, b, g.min_opening,
                        g.max_opening, g.finger_length, g.mu, sq, ex, cg[0], cg[1],
                        ctx.radius, F, IN)
    else:
        isv = np.full(N, mode == "sv")
        GK.evaluate(ctx.X, ctx.Y, ctx.PX, ctx.PY, ctx.nxt, ctx.prv, ctx.src_c, ctx.src_w,
                    ctx.pos, ctx.rec_status,
                    ctx.s_h, ctx.s_q, ctx.s_sense, ctx.s_far, ctx.s_st, ctx.s_ek, ctx.s_ea,
                    ctx.s_eb, ctx.s_cl, a, b, isv, g.min_opening, g.max_opening,
                    g.finger_length, g.mu, sq, ex, cg[0], cg[1], ctx.radius, ctx.extent,
                    ctx.hull, F, IN)
        if (IN[:, GK.I_STATUS] == 2).any():
            _resolve(ctx, gripper, a, b, isv, IN)
    keep = IN[:, GK.I_STATUS] == 1
    return F[keep], IN[keep]


def _feasible_chunks(ctx, gripper, angle_tol, kinds, chunk):
    for mode, a, b in _candidates(ctx, angle_tol, chunk):
        F, IN = _evaluate(ctx, gripper, kinds, mode, a, b)
        if F.shape[0]:
            yield F, IN


def _order(F: np.ndarray, IN: np.ndarray) -> np.ndarray:
    """Best first: score desc, squeeze first, then by contact records."""
    return np.lexsort((IN[:, GK.I_REC1], IN[:, GK.I_REC0], IN[:, GK.I_KIND], -F[:, GK.F_SCORE]))


def grasps(polygon_or_ropes, gripper: Gripper = Gripper(), *, angle_tol: float = 0.0,
           kinds=KINDS, top: int | None = None, chunk_size: int = _DEFAULT_CHUNK) -> Grasps:
    """All parallel-jaw grasps of a polygon, best first.

    Parameters
    ----------
    polygon_or_ropes : array_like, shapely geometry or Ropes
        Anything :func:`convexrope.ropes` accepts, or its result.
    gripper : Gripper, default Gripper()
        The gripper model (module docstring); lengths in the polygon's units.
    angle_tol : float, default 0
        Largest angle, in radians (below pi/4), between two surfaces that are
        still paired.  0: exactly parallel surfaces only (exact decisions).
        Larger: nearly parallel pairs are added, evaluated approximately
        (``misalignment`` > 0).
    kinds : sequence of {'squeeze', 'expansion'} or one of them
        Which grasp kinds to keep.
    top : int, optional
        Keep only the ``top`` best grasps (the first ``top`` of the full
        list, same order).  Memory stays bounded by ``top`` plus one chunk of
        candidates; ``Grasps.total`` still counts every feasible grasp.
    chunk_size : int
        Candidates evaluated per batch (memory / speed trade-off only).

    Returns
    -------
    Grasps

    Raises
    ------
    InvalidPolygonError
        If the polygon is invalid (see :func:`convexrope.ropes`).
    ValueError, TypeError
        For invalid arguments.

    Examples
    --------
    >>> from convexrope.grasp import grasps
    >>> G = grasps([(0, 0), (4, 0), (4, 2), (0, 2)], top=1)
    >>> len(G), G.total, G[0].width
    (1, 4, 2.0)
    """
    angle_tol, kinds, top = _check_args(gripper, angle_tol, kinds, top)
    r = _as_ropes(polygon_or_ropes)
    ctx = _context(r)
    chunk = max(1, int(chunk_size))
    keepF = np.zeros((0, GK.N_F))
    keepI = np.zeros((0, GK.N_I), np.int64)
    parts_F, parts_I = [], []
    total = 0
    for F, IN in _feasible_chunks(ctx, gripper, angle_tol, kinds, chunk):
        total += F.shape[0]
        if top is None:
            parts_F.append(F)
            parts_I.append(IN)
        elif top > 0:
            if keepF.shape[0] == top:
                # only rows that can enter the best `top` (ties resolved below)
                sel = F[:, GK.F_SCORE] >= keepF[-1, GK.F_SCORE]
                F, IN = F[sel], IN[sel]
                if not F.shape[0]:
                    continue
            F2 = np.concatenate([keepF, F])
            I2 = np.concatenate([keepI, IN])
            if F2.shape[0] > 4 * top + 1024:
                # cut to the rows scoring at least the top-th best, then sort
                kth = np.partition(-F2[:, GK.F_SCORE], top - 1)[top - 1]
                sel = -F2[:, GK.F_SCORE] <= kth
                F2, I2 = F2[sel], I2[sel]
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
    (not sorted by score, but deterministic), holding about ``chunk_size``
    candidates in memory at a time: for outputs too large to keep.

    Examples
    --------
    >>> from convexrope.grasp import iter_grasps
    >>> sum(1 for g in iter_grasps([(0, 0), (4, 0), (4, 2), (0, 2)]) if g.width == 2)
    2
    """
    angle_tol, kinds, _ = _check_args(gripper, angle_tol, kinds, None)
    ctx = _context(_as_ropes(polygon_or_ropes))
    for F, IN in _feasible_chunks(ctx, gripper, angle_tol, kinds, max(1, int(chunk_size))):
        for k in range(F.shape[0]):
            yield _make_grasp(ctx, F[k], IN[k])
