"""Parallel-jaw grasps from the convex ropes (above :mod:`convexrope.core`).

The gripper model, the reachable surfaces, the planner and its typed
results; the numba kernels below them take arrays and never validate.  See
:mod:`convexrope.grasp.planner` for the model and the paper's three steps.
"""

from .planner import (
    KINDS,
    Contact,
    Grasp,
    Grasps,
    Gripper,
    Surfaces,
    grasps,
    iter_grasps,
    surfaces,
)

__all__ = ["KINDS", "Contact", "Grasp", "Grasps", "Gripper", "Surfaces", "grasps",
           "iter_grasps", "surfaces"]
