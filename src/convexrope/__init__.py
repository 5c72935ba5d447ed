"""convexrope: reachable grasps and external visibility on simple polygons.

An implementation of M. A. Peshkin and A. C. Sanderson, "Reachable grasps on a
polygon: the convex rope algorithm", IEEE Trans. Robotics and Automation 2(1),
1986, with exact predicates and corrected shadows.

The layers, bottom up (each imports only from those below it):
:mod:`convexrope.core` (the exact engine: numpy and numba),
:mod:`convexrope.grasp` (gripper, surfaces, planner),
:mod:`convexrope.io` (formats and the versioned JSON documents),
:mod:`convexrope.parts` (3D sections and images),
:mod:`convexrope.plotting` and :mod:`convexrope.cli`.
"""

from ._version import __version__
from .core import Ropes, Shadow, ropes
from .errors import (
    ConvexRopeError,
    ConvexRopeWarning,
    InvalidPolygonError,
    MissingDependencyError,
    ParseError,
)
from .grasp import Contact, Grasp, Grasps, Gripper, Surfaces, grasps, iter_grasps, surfaces

__all__ = [
    "__version__",
    "ropes", "Ropes", "Shadow",
    "grasps", "iter_grasps", "surfaces", "Gripper", "Grasp", "Grasps", "Contact", "Surfaces",
    "ConvexRopeError", "ConvexRopeWarning", "InvalidPolygonError", "MissingDependencyError",
    "ParseError",
]
