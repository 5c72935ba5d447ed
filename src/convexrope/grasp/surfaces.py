"""The reachable grasping surfaces of a polygon (Sec. III): step (1) of the
paper's plan, as a typed result.
"""

from __future__ import annotations

import numpy as np

from ..core.result import Ropes
from ._context import _Context, _context
from .codes import CCW, END_OPEN, SENSES

__all__ = ["Surfaces", "surfaces"]


class Surfaces:
    """The reachable grasping surfaces of a polygon (Sec. III): one record
    per maximal collinear run a single straight finger can touch, with its
    sense.  Build with :func:`surfaces`.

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
        S = ctx.S
        self.sense = np.array(SENSES, dtype="<U3")[S.sense] if m else np.empty(0, "<U3")
        self.head = S.head.copy()
        self.source = S.source.copy()
        self.surface = (np.where(S.edge, "edge", "virtual").astype("<U7")
                        if m else np.empty(0, "<U7"))
        P = np.asarray(ctx.ropes.vertices, dtype=float)
        d = P[S.head] - P[S.source]
        d /= np.hypot(d[:, 0], d[:, 1])[:, None]
        left = np.stack([-d[:, 1], d[:, 0]], axis=1)
        self.normal = np.where((S.sense == CCW)[:, None], left, -left) + 0.0
        self.approach = d + 0.0
        far = P[S.far]
        head = P[S.head]
        self.length = np.einsum("ij,ij->i", head - far, d)
        start = np.einsum("ij,ij->i", P[S.start] - far, d)
        u1, u2 = ctx.unscale
        self.clearance = S.clearance * u1 * u2  # the kernels' units back to the caller's
        self.depth = np.stack([start, self.length + self.clearance], axis=1)
        self.open_end = S.end_kind == END_OPEN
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
