"""The named bundles of arrays the grasp kernels take.

Each bundle is a ``NamedTuple`` of arrays (and a few scalars), built once by
a Python shell and passed whole to the kernels, which read its fields by
name; numba types a named tuple by its class and field types, so the
kernels stay cached.  Field comments give shape, type and meaning; ``n`` is
the number of vertices, ``m`` the number of surfaces, ``a`` the number of
vertex arcs, ``N`` the number of candidates of one batch.

Two coordinate sets are carried (see :mod:`convexrope.grasp._order`):
``X, Y`` scaled by a power of two for every decision, ``PX, PY`` the
caller's own for reported floats.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class PolygonData(NamedTuple):
    """One polygon and its ropes, as the kernels read them."""

    X: np.ndarray  # (n,) float: x scaled by a power of two (exact): decisions
    Y: np.ndarray  # (n,) float: y, same scale
    PX: np.ndarray  # (n,) float: x for the float measures (widths, depths,
    #                 points): the same scaled coordinates; the shell scales
    #                 lengths and points back to the caller's units
    PY: np.ndarray  # (n,) float: y, the same
    nxt: np.ndarray  # (n,) int: the CCW successor of each vertex
    prv: np.ndarray  # (n,) int: the CCW predecessor (CW successor)
    visible: np.ndarray  # (n,) bool: reachable from infinity (Sec. III)
    src_c: np.ndarray  # (n,) int: ccw source of each vertex (-1 hidden)
    src_w: np.ndarray  # (n,) int: cw source of each vertex (-1 hidden)
    pos: np.ndarray  # (n,) int: CCW position of each vertex from the start vertex
    order: np.ndarray  # (n,) int: the vertex at each CCW position (pos inverted)
    CX: np.ndarray  # (n+1,) float: X[order], then X[order[0]] again: the
    #                 layout of convexrope.core.shooting
    CY: np.ndarray  # (n+1,) float: Y[order], closed the same way
    hull: np.ndarray  # (h,) int: convex hull vertices
    cgx: float  # area centroid, x (scaled units, as everything here)
    cgy: float  # area centroid, y
    radius: float  # part size R: largest centroid-vertex distance
    extent: float  # largest |coordinate|: the scale of the float filters


class ShadowData(NamedTuple):
    """The shadow of every vertex in one sense (Sec. VI, Fig. 7), from
    :class:`convexrope.core.result.Shadow`."""

    vertex: np.ndarray  # (n,) int: vertex the shadow ray hits, or -1
    edge: np.ndarray  # (n,) int: edge it crosses, or -1
    clearance: np.ndarray  # (n,) float: tip clearance beyond the vertex (inf: escapes)


class SurfaceData(NamedTuple):
    """The reachable grasping surfaces of both senses, one row per surface
    (ccw sense first, then by head vertex)."""

    head: np.ndarray  # (m,) int: contact vertex j, the deepest along the approach
    source: np.ndarray  # (m,) int: its source: the approach is source -> head
    sense: np.ndarray  # (m,) int: codes.CCW or codes.CW
    length: np.ndarray  # (m,) int: vertices in the collinear run
    far: np.ndarray  # (m,) int: the run's farthest (palm-side) vertex
    start: np.ndarray  # (m,) int: the vertex where the contact's depth range begins
    edge: np.ndarray  # (m,) bool: every consecutive pair of the run is an edge
    end_kind: np.ndarray  # (m,) int: codes.END_*: where the tip ray meets the part
    end_a: np.ndarray  # (m,) int: the vertex hit, or the edge crossed (first end)
    end_b: np.ndarray  # (m,) int: the edge's other end, or -1
    clearance: np.ndarray  # (m,) float: how far the tip may pass the head
    status: np.ndarray  # (2n,) int: codes.SEG_* of each (sense, vertex), sense * n + v
    tip: np.ndarray  # (m, 2) float: the tip-limit point (NaN: none; angle_tol path)


class ArcData(NamedTuple):
    """Single-vertex contacts: per strictly convex visible vertex and sense,
    the open arc of palm directions in which a finger touches it alone.
    Each bound is a direction ``from -> to`` given by two vertex indices."""

    vertex: np.ndarray  # (a,) int: the contact vertex v
    sense: np.ndarray  # (a,) int: codes.CCW or codes.CW
    lo_from: np.ndarray  # (a,) int: the arc's lower bound, from vertex
    lo_to: np.ndarray  # (a,) int: ... to vertex
    hi_from: np.ndarray  # (a,) int: the arc's upper bound, from vertex
    hi_to: np.ndarray  # (a,) int: ... to vertex
    wraps: np.ndarray  # (a,) bool: the arc contains the angle 0


class GripperData(NamedTuple):
    """The gripper model and the kinds asked for, as plain scalars."""

    min_opening: float  # smallest jaw opening
    max_opening: float  # largest jaw opening (inf: unlimited)
    finger_length: float  # palm to tip (inf: the palm is ignored)
    mu: float  # Coulomb friction coefficient
    squeeze: bool  # keep squeeze grasps
    expansion: bool  # keep expansion grasps


class Candidates(NamedTuple):
    """One batch of candidate pairs."""

    surface: np.ndarray  # (N,) int: a surface (the ccw one of a surface pair)
    other: np.ndarray  # (N,) int: the partner surface, or the vertex of a vertex contact
    vertex: np.ndarray  # (N,) bool: ``other`` is a vertex contact


class EnvelopeWork(NamedTuple):
    """Work arrays of the polar envelopes of one vertex's two pockets
    (:func:`convexrope.grasp._envelope.vertex_envelopes`), reused from
    vertex to vertex."""

    chain: np.ndarray  # (n+1,) int: the pocket chain being processed
    group_of: np.ndarray  # (n,) int: group of each chain vertex, -1 elsewhere
    dirs0: np.ndarray  # (n+1,) int: pocket 0: one vertex per direction group, sorted
    seg0: np.ndarray  # (n+1,) int: pocket 0: nearest edge just after each group
    dirs1: np.ndarray  # (n+1,) int: pocket 1, the same
    seg1: np.ndarray  # (n+1,) int


def envelope_work(n: int) -> EnvelopeWork:
    """Fresh work arrays for a polygon of ``n`` vertices."""
    return EnvelopeWork(
        chain=np.empty(n + 1, np.int64),
        group_of=np.full(n, -1, np.int64),
        dirs0=np.empty(n + 1, np.int64),
        seg0=np.empty(n + 1, np.int64),
        dirs1=np.empty(n + 1, np.int64),
        seg1=np.empty(n + 1, np.int64),
    )
