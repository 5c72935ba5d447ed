"""The exact engine: numpy and numba only, nothing from the other layers.

* :mod:`.predicates`: the exact sign of ``(a-b)(c-d) - (e-f)(g-h)``;
* :mod:`.validate`: coercion, checks and the internal (scaled, CCW) polygon;
* :mod:`.simple`: the exact Shamos-Hoey simplicity sweep;
* :mod:`.rope_pass`: the paper's rope pass (Sec. V-VI);
* :mod:`.shooting`: exact ray shooting on a pocket chain (the paper engine's
  shadows; also used by the grasp layer);
* :mod:`.raycast`: exact ray shooting on a box tree of the edges (the default
  engine's shadows);
* :mod:`.certify`: the kernels of :func:`convexrope.testing.check_ropes`;
* :mod:`.result`: the typed result, :class:`Ropes` and :class:`Shadow`;
* :mod:`.analysis`: :func:`ropes`, the shell that validates, calls and wraps.
"""

from .analysis import ropes
from .result import Ropes, Sense, Shadow
from .validate import Prepared, prepare

__all__ = ["ropes", "Ropes", "Shadow", "Sense", "Prepared", "prepare"]
