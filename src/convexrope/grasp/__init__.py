"""Parallel-jaw grasps of a polygon from its convex ropes (above
:mod:`convexrope.core`).

Peshkin and Sanderson (Sec. I) plan a grasp in three steps: (1) generate only
the surfaces a single straight finger can reach -- the rope segments
``(j, source_j)`` of Sec. III, which :func:`convexrope.ropes` computes; (2) pair
them so that the geometric requirements hold; (3) choose among the pairs "on
the basis of stability or other goals".  The paper does (1), explains how (2)
follows ("a surface (j, source_j) is matched with a parallel surface from the
opposite class ... surfaces are parallel if their rays (j, source_j) are
parallel"), and leaves (3) open.  This package does (2) and (3).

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

Tolerance
---------
Rounded data (float32 meshes, image contours, flattened curves) carries a
length tolerance ``tol`` in its units (``grasps(..., tol=)``, by default the
record's, else 0).  With ``tol > 0`` each contact takes every vertex within
``tol`` of its finger line (an exact predicate on the scaled coordinates) and
at most ``tol`` deeper than the deepest feasible tip; grasps of one kind and
side whose contacts lie within a more complete one's are merged into it
(``Grasp.merged`` counts them); the default minimum opening is ``4 tol``; no
expansion of width <= ``tol`` and no grasp whose tip depths span ``tol`` or
less is kept.  Whatever ``tol``, the two approach directions of one jaw
placement share ``Grasp.placement`` and each is the other's
``Grasp.reverse``; ``top=K`` counts placements.  ``tol = 0`` leaves the full
list exactly as the exact planner gives it.  See docs/grasps.md.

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
candidate.  ``top=K`` evaluates candidates in decreasing order of an upper
bound of their score (:mod:`._prune`) and stops when none left can enter the
first K jaw placements; :func:`iter_grasps` streams every grasp.

Layout
------
Public: :mod:`.gripper` (:class:`Gripper`), :mod:`.surfaces`
(:class:`Surfaces`, step 1), :mod:`.records` (:class:`Contact`,
:class:`Grasp`, :class:`Grasps`), :mod:`.planner` (:func:`grasps`,
:func:`iter_grasps`, the candidates, steps 2 and 3), :mod:`.exact` (the
Fraction fallbacks), :mod:`._tolerance` (contacts under ``tol``, merging, jaw
placements) and :mod:`.codes` (the named codes and table columns,
usable inside numba).  Private: :mod:`._context` (the per-polygon context),
:mod:`._bundles` (the named bundles of arrays the kernels take) and the
numba kernels, which take arrays and never validate: :mod:`._order` (exact
direction order, the one merge sort), :mod:`._surface_kernels` (surfaces and
vertex arcs), :mod:`._envelope` (vertex-contact tip rays on the core ray
engine, polar envelopes) and :mod:`._evaluate` (the gripper model's tests,
the reported values and the score).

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
>>> from convexrope.io.documents import grasp_record  # JSON is made at the boundary
>>> grasp_record(G[0])["depth"], grasp_record(G[0])["contacts"][1]["sense"]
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

from .codes import KINDS
from .gripper import Gripper
from .planner import grasps, iter_grasps
from .records import Contact, Grasp, Grasps
from .surfaces import Surfaces, surfaces

__all__ = ["KINDS", "Contact", "Grasp", "Grasps", "Gripper", "Surfaces", "grasps",
           "iter_grasps", "surfaces"]
