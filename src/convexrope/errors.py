"""Every error and warning convexrope raises, and the optional-extra helper.

One hierarchy, so that a caller can catch everything the library reports
about its input with one ``except ConvexRopeError`` (and, since it derives
from ``ValueError``, code written against plain ``ValueError`` keeps
working)::

    ConvexRopeError (ValueError)
    |-- InvalidPolygonError      not a simple polygon the engine can analyse
    |-- ParseError               a file could not be read as polygons
    |-- UnknownFormatError       a format name or extension nobody reads
    |-- MissingDependencyError   (also ImportError) an optional extra is missing
    |-- MeshError                a mesh cannot be read or holds no triangles
    |-- SectionError             no plane gave an analysable section
    |-- ImageError               an image cannot be read or holds no object
    `-- CertificateError         (also AssertionError) a result fails its
                                 certificate (convexrope.testing.check_ropes)

    ConvexRopeWarning (UserWarning)
    |-- SectionWarning           a plane or a loop of its section was skipped
    `-- ImageWarning             a contour was skipped or is suspect

This module imports nothing of the package: every layer may use it.

Examples
--------
>>> import convexrope
>>> try:
...     convexrope.ropes([(0, 0), (1, 0)])
... except convexrope.ConvexRopeError as exc:
...     print(type(exc).__name__, exc)
InvalidPolygonError a polygon needs at least 3 distinct vertices, got 2
"""

from __future__ import annotations

import importlib
from types import ModuleType

__all__ = [
    "ConvexRopeError", "InvalidPolygonError", "ParseError", "UnknownFormatError",
    "MissingDependencyError", "MeshError", "SectionError", "ImageError", "CertificateError",
    "ConfigurationError", "ConvexRopeWarning", "SectionWarning", "ImageWarning", "missing",
    "require",
]


class ConvexRopeError(ValueError):
    """Base of every error convexrope raises about its input or environment."""


class InvalidPolygonError(ConvexRopeError):
    """The input is not a polygon the library can analyse.

    The message says what is wrong and names the vertex or edge indices
    involved, in the caller's numbering.
    """


class ParseError(ConvexRopeError):
    """A file could not be read as polygons.

    The message names the file and, where it applies, the line and column
    (or, for binary formats, the byte offset) and what was expected there.
    The same facts are kept as attributes: ``source``, ``line``, ``column``
    (1-based; ``None`` where they do not apply), ``offset`` (a byte offset
    in binary files) and ``detail`` (the message without the place).
    """

    def __init__(
        self,
        message: str,
        *,
        source: str | None = None,
        line: int | None = None,
        column: int | None = None,
        offset: int | None = None,
    ):
        self.source = source
        self.line = line
        self.column = column
        self.offset = offset
        self.detail = message
        where = []
        if source is not None:
            where.append(str(source))
        if line is not None:
            where.append(f"line {line}")
        if column is not None:
            where.append(f"column {column}")
        if offset is not None:
            where.append(f"byte {offset}")
        super().__init__(f"{', '.join(where)}: {message}" if where else message)


class UnknownFormatError(ConvexRopeError):
    """A format name or file extension that no reader or writer knows.

    The message lists the known formats.
    """


class MissingDependencyError(ConvexRopeError, ImportError):
    """An optional dependency is not installed; the message names the package
    and the extra that brings it (e.g. ``pip install 'convexrope[svg]'``).

    It is also an ``ImportError``, so ``except ImportError`` catches it.
    """


class MeshError(ConvexRopeError):
    """A mesh file cannot be read, or holds no triangles."""


class SectionError(ConvexRopeError):
    """No plane gave a section polygon that could be analysed."""


class ImageError(ConvexRopeError):
    """An image cannot be read, or holds no object to analyse."""


class CertificateError(ConvexRopeError, AssertionError):
    """A result violates one of the invariants that
    :func:`convexrope.testing.check_ropes` certifies (a corrupted result, or a
    bug: please report it).  It is also an ``AssertionError``, so test
    runners report it as a failed check."""


class ConfigurationError(ConvexRopeError):
    """A setting of convexrope (an environment variable such as
    ``CONVEXROPE_JIT``) has a value it does not know."""


class ConvexRopeWarning(UserWarning):
    """Base of every warning convexrope issues."""


class SectionWarning(ConvexRopeWarning):
    """A plane, or one loop of its section, was skipped (the message names it)."""


class ImageWarning(ConvexRopeWarning):
    """A contour was skipped or is suspect (the message names it)."""


def missing(what: str, package: str, extra: str) -> MissingDependencyError:
    """The error saying that ``what`` needs ``package`` and which extra of
    convexrope brings it (raised by :func:`require`, and by the format
    registry when a format's module is not installed)."""
    return MissingDependencyError(f"{what} needs {package}: pip install 'convexrope[{extra}]'")


def require(module: str, extra: str, what: str, package: str | None = None) -> ModuleType:
    """Import ``module``, or raise :class:`MissingDependencyError` saying that
    ``what`` (an activity: "drawing figures") needs ``package`` (default: the
    top-level name of ``module``) and which extra of convexrope brings it.

    Examples
    --------
    >>> require("math", "core", "counting").__name__
    'math'
    >>> try:
    ...     require("no_such_module_here", "plot", "drawing figures", "matplotlib")
    ... except MissingDependencyError as exc:
    ...     print(exc)
    drawing figures needs matplotlib: pip install 'convexrope[plot]'
    """
    try:
        return importlib.import_module(module)
    except ImportError:
        raise missing(what, package or module.split(".")[0], extra) from None
