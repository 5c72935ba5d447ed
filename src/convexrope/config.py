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

__all__ = ["jit", "PARALLEL_MIN_N", "MIN_RELATIVE_MAGNITUDE", "DEFAULT_TOLERANCE",
           "MAX_NESTING", "FLATTEN_POINTS_PER_BYTE", "FLATTEN_MIN_POINTS", "MAX_CSV_FIELD",
           "DXF_ENTITIES_PER_BYTE", "DXF_MIN_ENTITIES"]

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

# Resource limits of the readers (documented in docs/formats.md).

#: Deepest nesting a reader follows: SVG elements, JSON arrays and objects,
#: WKT and WKB geometry collections.  Real files nest a few levels; deeper
#: input is refused with an error naming the place, never a RecursionError.
MAX_NESTING = 256

#: Curve flattening (SVG curves and arcs, DXF bulges, arcs and splines) may
#: produce this many points per byte of the file, and at least
#: :data:`FLATTEN_MIN_POINTS` in all: a tiny tolerance or a huge curve is
#: refused with an error instead of filling the memory.
FLATTEN_POINTS_PER_BYTE = 100
FLATTEN_MIN_POINTS = 100_000

#: DXF block references (INSERT) may expand to this many entities per byte
#: of the file, and at least :data:`DXF_MIN_ENTITIES` in all: a "block bomb"
#: (blocks inserting blocks, ten times a level) is refused with an error.
DXF_ENTITIES_PER_BYTE = 1
DXF_MIN_ENTITIES = 50_000

#: Longest CSV field, in characters (Python's csv module default).
MAX_CSV_FIELD = 131_072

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
