"""Constants shared across layers and the one JIT policy of the package.

Every numba kernel is compiled through :func:`jit`: ``cache=True`` (compiled
code is kept on disk, so a second process starts in well under a second)
and never ``fastmath`` (it reassociates the error-free transformations of
:mod:`convexrope.core.predicates` and silently breaks them).  Kernels are
module-level functions: a kernel made by a factory, or one that takes a
function, never hits numba's cache.

Shells call kernels through :func:`kernel`, which runs a kernel not yet
compiled as its interpreted twin while that is cheaper than compiling it
(see "Compile only what a call needs" below and ``docs/architecture.md``);
numba is imported only when the first kernel is compiled.
"""

from __future__ import annotations

import contextlib
import functools
import os
import sys
import threading

from .errors import ConfigurationError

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
    ``fastmath``, ``cache`` and ``parallel`` cannot be set.  Until a kernel
    has to be compiled, numba is not even imported: the kernel is a
    :class:`Kernel`, which becomes a numba dispatcher everywhere at once the
    first time any kernel is compiled (:func:`compiled`).
    """
    bad = [k for k in options if k in _FORBIDDEN]
    if bad:
        raise TypeError(f"the JIT policy fixes {', '.join(bad)}; do not pass it")
    options["cache"] = True

    def make(f):
        if _NUMBA.disabled:  # numba's own switch: plain Python functions
            return f
        if _NUMBA.njit is not None:
            return _NUMBA.njit(**options)(f)
        k = Kernel(f, options)
        _NUMBA.lazy.append(k)
        return k

    return make if func is None else make(func)


class Kernel:
    """A kernel before numba is needed: its Python function and its options.

    Calling it, or asking it for a numba attribute (``signatures``,
    ``overloads``, ...), makes every kernel a dispatcher (:func:`compiled`)
    and forwards to its own.
    """

    def __init__(self, func, options):
        self.py_func = func
        self.options = options
        self.dispatcher = None
        functools.update_wrapper(self, func)

    def __call__(self, *args):
        return compiled(self)(*args)

    def __getattr__(self, name):
        if name.startswith("__") or name in ("py_func", "options", "dispatcher"):
            raise AttributeError(name)
        return getattr(compiled(self), name)

    def __reduce__(self):
        return (_by_name, (self.py_func.__module__, self.py_func.__qualname__))

    def __repr__(self):
        return f"<convexrope kernel {self.py_func.__module__}.{self.py_func.__qualname__}>"


def _by_name(module: str, name: str):
    import importlib

    return getattr(importlib.import_module(module), name)


class _Numba:
    """numba, once imported, and the kernels made before."""

    def __init__(self):
        self.njit = None
        self.lazy: list[Kernel] = []
        self.lock = threading.Lock()
        self.disabled = os.environ.get("NUMBA_DISABLE_JIT", "0").strip() not in ("", "0")


_NUMBA = _Numba()


def compiled(k):
    """The numba dispatcher of the kernel ``k`` (a :class:`Kernel` or a
    dispatcher already).  The first call imports numba, makes a dispatcher
    of every kernel and puts it in place of the :class:`Kernel` in every
    module of the package, so that kernels compiled later find each other
    as numba expects; nothing is compiled until a dispatcher is called."""
    if not isinstance(k, Kernel):
        return k
    if k.dispatcher is None:
        with _NUMBA.lock:
            if _NUMBA.njit is None:
                from numba import njit

                for lk in _NUMBA.lazy:
                    lk.dispatcher = njit(**lk.options)(lk.py_func)
                for name, mod in list(sys.modules.items()):
                    if mod is None or not (name == __package__
                                           or name.startswith(__package__ + ".")):
                        continue
                    g = vars(mod)
                    for key, v in list(g.items()):
                        if isinstance(v, Kernel) and v.dispatcher is not None:
                            g[key] = v.dispatcher
                _NUMBA.njit = njit
                _NUMBA.lazy = []
    return k.dispatcher


# ---------------------------------------------------------------------------
# Compile only what a call needs
# ---------------------------------------------------------------------------
#
# Compiling the kernels costs tens of seconds once per installation, and
# loading them from numba's cache still costs about a second per process; a
# polygon of a few hundred vertices is analysed by the same code, run by the
# Python interpreter, in a few milliseconds.  So a kernel that is not yet
# compiled in this process is run interpreted while that is cheaper than
# compiling it: every call first estimates its interpreted time from its work
# (vertices, or surfaces for the grasp kernels), and the process interprets
# until the time it has spent interpreting would exceed what compiling costs
# (the ski-rental rule: never more than about twice the better choice made
# with hindsight).  Both run the same function on the same IEEE doubles, so
# the results are bit for bit the same (tests/test_jit.py checks it on every
# generator of the tests); only the time differs.

#: Environment variable choosing the policy: ``auto`` (default), ``compiled``
#: (always compile or load the kernels: what long runs and the batch workers
#: want) or ``interpreted`` (never compile).
JIT_ENV = "CONVEXROPE_JIT"
JIT_MODES = ("auto", "compiled", "interpreted")

#: Interpreted seconds per unit of work (a vertex of ``ropes()``; measured on
#: random stars and the built-in parts, see benchmarks/bench_start.py).
INTERPRETED_SECONDS_PER_WORK = 150e-6

#: Interpreted seconds a process may spend before it compiles its kernels
#: when numba's cache holds them (loading costs about a second) and when it
#: does not (compiling costs tens of seconds).
INTERPRET_BUDGET_CACHED = 0.5
INTERPRET_BUDGET_COLD = 10.0

_TWINS: dict = {}
_NAMESPACES: dict = {}


class _Policy:
    """The per-process state of :func:`kernel`."""

    def __init__(self):
        self.spent = 0.0  # seconds spent interpreting
        self.noted = False  # the compile notice was given
        self.mode = None  # None: read JIT_ENV on first use
        self.notice = _stderr_notice

    def current(self) -> str:
        if self.mode is None:
            mode = os.environ.get(JIT_ENV, "auto").strip().lower() or "auto"
            if mode not in JIT_MODES:
                raise ConfigurationError(
                    f"the environment variable {JIT_ENV}={mode!r} must be one of "
                    f"{', '.join(JIT_MODES)}")
            self.mode = mode
        return self.mode


def _stderr_notice(message: str) -> None:
    print(f"convexrope: {message}", file=sys.stderr, flush=True)


_POLICY = _Policy()


def set_jit_mode(mode: str | None) -> None:
    """Choose how kernels run in this process: ``"auto"``, ``"compiled"`` or
    ``"interpreted"`` (see :data:`JIT_MODES`); ``None`` reads
    :data:`JIT_ENV` again."""
    if mode is not None and mode not in JIT_MODES:
        raise ValueError(f"JIT mode must be one of {', '.join(JIT_MODES)}, got {mode!r}")
    _POLICY.mode = mode


@contextlib.contextmanager
def jit_mode(mode: str):
    """Run the enclosed calls with the JIT mode ``mode`` (see
    :func:`set_jit_mode`), then restore the previous one.

    Examples
    --------
    >>> import convexrope
    >>> with jit_mode("interpreted"):
    ...     convexrope.ropes([(0, 0), (2, 0), (1, 1)]).hull.tolist()
    [0, 1, 2]
    """
    before = _POLICY.mode
    set_jit_mode(mode)
    try:
        yield
    finally:
        _POLICY.mode = before


def set_compile_notice(fn) -> None:
    """Where the one-line compile notice goes: a function taking the message,
    or ``None`` for no notice.  The default prints it on standard error."""
    _POLICY.notice = fn


def _is_cached(k) -> bool:
    """Whether numba's on-disk cache has an index for the kernel ``k``."""
    try:
        return os.path.exists(compiled(k)._cache._cache_file._index_path)
    except AttributeError:  # another numba layout, or NUMBA_DISABLE_JIT
        return False


def _is_kernel(v) -> bool:
    if isinstance(v, Kernel):
        return True
    if _NUMBA.njit is None:
        return False
    from numba.core.dispatcher import Dispatcher

    return isinstance(v, Dispatcher)


def interpreted(k):
    """The pure-Python twin of the kernel ``k``: its own function, whose
    calls to other kernels go to their twins (so nothing is compiled).

    A twin's globals are a copy of its module's, taken on first use, with
    every kernel replaced by its twin.
    """
    import types

    f = getattr(k, "py_func", k)
    twin = _TWINS.get(id(f))
    if twin is None:
        g = f.__globals__
        ns = _NAMESPACES.get(g["__name__"])
        fill = ns is None
        if fill:
            ns = _NAMESPACES[g["__name__"]] = dict(g)
        twin = types.FunctionType(f.__code__, ns, f.__name__, f.__defaults__, f.__closure__)
        twin.__kwdefaults__ = f.__kwdefaults__
        twin.__doc__ = f.__doc__
        _TWINS[id(f)] = twin
        if fill:  # after registering: kernels of one module call each other
            for key, v in g.items():
                if _is_kernel(v):
                    ns[key] = interpreted(v)
    return twin


def _timed(twin):
    import time

    def run(*args):
        t0 = time.perf_counter()
        try:
            return twin(*args)
        finally:
            _POLICY.spent += time.perf_counter() - t0

    return run


def kernel(k, work: int):
    """The kernel ``k`` to call for ``work`` units of work: the compiled
    kernel, or its interpreted twin while that is cheaper (see above).

    The first kernel that must be compiled in a process without numba's
    cache gives one line on standard error (:func:`set_compile_notice`).
    """
    mode = _POLICY.current()
    if mode == "compiled":
        return _compiled(k)
    if mode == "interpreted":
        return interpreted(k)
    d = k.dispatcher if isinstance(k, Kernel) else k
    if d is not None:
        if getattr(d, "overloads", None) is None:  # NUMBA_DISABLE_JIT: a plain function
            return d
        if d.overloads:
            return d
    need = _POLICY.spent + work * INTERPRETED_SECONDS_PER_WORK
    if need <= INTERPRET_BUDGET_CACHED:  # cheaper than loading: numba is not needed
        return _timed(interpreted(k))
    cached = _is_cached(k)
    if need <= (INTERPRET_BUDGET_CACHED if cached else INTERPRET_BUDGET_COLD):
        return _timed(interpreted(k))
    return _compiled(k, cached)


def _compiled(k, cached: bool | None = None):
    d = compiled(k)
    if not _POLICY.noted and getattr(d, "overloads", None) == {}:
        if cached is None:
            cached = _is_cached(k)
        if not cached:
            _POLICY.noted = True
            if _POLICY.notice is not None:
                _POLICY.notice(
                    "compiling the numba kernels (once per installation "
                    "and numba cache; about 25 s, 60 s with the grasp kernels)")
    return d
