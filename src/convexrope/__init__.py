"""convexrope: reachable grasps and external visibility on simple polygons.

An implementation of M. A. Peshkin and A. C. Sanderson, "Reachable grasps on a
polygon: the convex rope algorithm", IEEE Trans. Robotics and Automation 2(1),
1986, with exact predicates and corrected shadows.
"""

from ._validate import InvalidPolygonError
from .grasps import Grasp, Grasps, Gripper, Surfaces, grasps, surfaces
from .ropes import Ropes, Shadow, ropes

__version__ = "0.1.0"

__all__ = ["InvalidPolygonError", "Ropes", "Shadow", "ropes", "__version__",
           "Gripper", "Grasp", "Grasps", "grasps", "surfaces", "Surfaces"]
