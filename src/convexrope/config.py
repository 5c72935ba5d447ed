"""Constants shared across layers and the one JIT policy of the package.

Every numba kernel is compiled through :func:`jit`: ``cache=True`` (compiled
code is kept on disk, so a second process starts in well under a second)
and never ``fastmath`` (it reassociates the error-free transformations of
:mod:`convexrope.core.predicates` and silently breaks them).  Kernels are
module-level functions: a kernel made by a factory, or one that takes a
function, never hits numba's cache.
"""

from __future__ import annotations

from numba import njit

__all__ = ["jit", "PARALLEL_MIN_N", "MIN_RELATIVE_MAGNITUDE", "DEFAULT_TOLERANCE"]

#: Polygons with at least this many vertices run the simplicity sweep and the
#: CW pass on a second thread (the kernels release the GIL).
PARALLEL_MIN_N = 20_000

#: Smallest magnitude a non-zero coordinate may have relative to the largest
#: one.  Below it, products in the exact predicates could underflow.
MIN_RELATIVE_MAGNITUDE = 2.0**-400

#: Default curve flattening tolerance of the SVG and DXF readers: the largest
#: distance, in the file's own drawing units, between a curve and the chain
#: of segments that replaces it.
DEFAULT_TOLERANCE = 0.01

_FORBIDDEN = ("fastmath", "cache", "parallel")


def jit(func=None, /, **options):
    """``numba.njit`` with the package's policy: ``cache=True``, no fastmath.

    Use as ``@jit`` or ``@jit(nogil=True)`` / ``@jit(inline="always")``.
    ``fastmath``, ``cache`` and ``parallel`` cannot be set.
    """
    bad = [k for k in options if k in _FORBIDDEN]
    if bad:
        raise TypeError(f"the JIT policy fixes {', '.join(bad)}; do not pass it")
    options["cache"] = True
    if func is None:
        return njit(**options)
    return njit(**options)(func)
