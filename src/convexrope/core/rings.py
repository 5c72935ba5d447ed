"""Exact tests on rings of points that the readers and sections share.

:func:`point_in_ring` decides ring nesting (outer rings and holes) for the SVG
reader and for mesh sections, exactly: the crossing-number test with every
"is the crossing to the right of the point" decided by one exact
``orient2d`` instead of a float division.
"""

from __future__ import annotations

import numpy as np

from ..config import jit, kernel
from .predicates import orient_xy

__all__ = ["point_in_ring"]


@jit
def _crossings_right(px, py, x, y):
    """Parity of the crossings, right of ``(px, py)``, of the horizontal line
    through it with the ring ``x, y`` (half-open rule on y)."""
    n = x.shape[0]
    inside = False
    for k in range(n):
        x0 = x[k]
        y0 = y[k]
        k1 = k + 1 if k + 1 < n else 0
        x1 = x[k1]
        y1 = y[k1]
        if (y0 > py) != (y1 > py):
            # the edge crosses the line; the crossing is right of p exactly
            # when p lies left of the edge directed upward
            o = orient_xy(x0, y0, x1, y1, px, py)
            if (o > 0) == (y1 > y0) and o != 0:
                inside = not inside
    return inside


def point_in_ring(point, ring) -> bool:
    """Whether ``point`` lies inside the closed ring ``ring`` (even-odd rule),
    decided exactly; a point on the boundary counts as outside.

    Parameters
    ----------
    point : (2,) array_like
    ring : (n, 2) array_like
        The ring's vertices, either orientation, not repeated at the end.

    Examples
    --------
    >>> point_in_ring((1, 1), [(0, 0), (2, 0), (2, 2), (0, 2)])
    True
    >>> point_in_ring((3, 1), [(0, 0), (2, 0), (2, 2), (0, 2)])
    False
    """
    r = np.asarray(ring, dtype=np.float64).reshape(-1, 2)
    p = np.asarray(point, dtype=np.float64).reshape(2)
    crossings = kernel(_crossings_right, len(r))
    return bool(crossings(float(p[0]), float(p[1]),
                          np.ascontiguousarray(r[:, 0]), np.ascontiguousarray(r[:, 1])))
