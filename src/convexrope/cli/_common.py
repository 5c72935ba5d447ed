"""What every ``convexrope`` subcommand shares: exit codes, the one error
guard, notes and progress on standard error, reading the input.

Exit codes
----------
0  success
1  invalid input: a file that cannot be read or parsed, or a polygon that is
   not valid (when a file holds several polygons, the others are still
   analysed and printed, and the exit code is 1 at the end); a mesh with no
   usable section, an image with no object; also any unexpected failure
   (one line; the traceback with ``--debug``)
2  usage error: an unknown option or format, a bad option value, or a
   format or figure that needs an optional extra that is not installed
"""

from __future__ import annotations

import contextlib
import os
import sys
import traceback

import click

from .. import io as cio
from ..config import set_compile_notice
from ..errors import (
    ConfigurationError,
    ConvexRopeError,
    InvalidPolygonError,
    MissingDependencyError,
    UnknownFormatError,
)
from ..examples import DEMO_PARTS, EXAMPLES
from ..io.formats import PolygonRecord

EXIT_OK, EXIT_INVALID, EXIT_USAGE = 0, 1, 2

#: The parts ``--example`` and ``demo --part`` name.
BUILTIN = {**EXAMPLES, **DEMO_PARTS}

#: Polygons with more vertices than this count as "long work" for progress.
PROGRESS_MIN_VERTICES = 20_000

#: ``-h`` as well as ``--help``.
CONTEXT_SETTINGS = {"help_option_names": ["-h", "--help"]}

EPILOG = (
    "Exit codes: 0 success; 1 invalid input (unreadable file, parse error, invalid "
    "polygon; other polygons of the file are still printed); 2 usage error (bad "
    "option, unknown format, missing optional extra)."
)

#: Errors that are the caller's usage (exit code 2).
USAGE_ERRORS: tuple = (MissingDependencyError, UnknownFormatError, ConfigurationError)
#: Errors of the input (exit code 1, the message alone).
INPUT_ERRORS: tuple = (ConvexRopeError, OSError)
#: For ``mesh`` and ``image``, whose readers (trimesh, scikit-image, Pillow)
#: report a file they cannot read as a ``ValueError`` and an optional module
#: of theirs that is missing as an ``ImportError``.
PART_USAGE_ERRORS: tuple = (*USAGE_ERRORS, ImportError)
PART_INPUT_ERRORS: tuple = (*INPUT_ERRORS, ValueError)


# --------------------------------------------------------------------------
# State: --debug, --quiet, and whether an error was reported
# --------------------------------------------------------------------------
class State:
    """The flags of one invocation, kept on the root context.

    Attributes
    ----------
    debug : bool
        Show tracebacks.
    quiet : bool
        No progress, notes or warnings on standard error.
    failed : bool
        An error was reported and the command goes on: exit code 1 at the end.
    compile_noted : bool
        The first-compile notice was considered (:func:`compile_notice`).
    """

    def __init__(self, debug: bool = False, quiet: bool = False):
        self.debug = debug
        self.quiet = quiet
        self.failed = False
        self.compile_noted = False


def state(ctx: click.Context | None = None) -> State:
    """The :class:`State` of the current invocation (created on first use)."""
    root = (ctx or click.get_current_context()).find_root()
    if root.obj is None:
        root.obj = State()
    return root.obj


def say(msg: str) -> None:
    """A note on standard error (silenced by --quiet)."""
    if not state().quiet:
        click.echo(msg, err=True)


def warn(messages) -> None:
    """Each message as a ``warning:`` line on standard error (silenced by --quiet)."""
    for m in messages:
        say(f"warning: {m}")


def error(msg: str) -> None:
    """An error on standard error; the command goes on and exits with 1."""
    state().failed = True
    click.echo(f"error: {msg}", err=True)


@contextlib.contextmanager
def guard(out=None, *, usage: tuple = USAGE_ERRORS, invalid: tuple = INPUT_ERRORS):
    """Turn exceptions into one-line messages and exit codes.

    Click's own exceptions pass through (usage errors: exit code 2); a reader
    that went away (``| head``) ends the command quietly with 1; ``usage``
    errors exit with 2, ``invalid`` ones and anything unexpected with 1
    (unexpected ones name their type).  With ``--debug`` the traceback is
    printed first.  When an error was reported along the way
    (:func:`error`) the exit code is 1 at the end.

    Parameters
    ----------
    out : JsonOut, optional
        The command's ``--json`` output: on exit code 1 it prints a failure
        document (:meth:`~convexrope.cli._output.JsonOut.failed`).
    usage, invalid : tuple of exception types
        What counts as a usage error and as invalid input.
    """
    st = state()
    try:
        yield
    except (click.exceptions.Exit, click.ClickException, click.Abort):
        raise
    except BrokenPipeError:  # the reader went away (`| head`): stop quietly
        with contextlib.suppress(OSError):
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
        sys.exit(EXIT_INVALID)
    except Exception as exc:  # noqa: BLE001 - the CLI's last line of defence
        if st.debug:
            traceback.print_exc()
        if isinstance(exc, usage):
            click.echo(f"error: {exc}", err=True)
            sys.exit(EXIT_USAGE)
        if isinstance(exc, invalid):
            click.echo(f"error: {exc}", err=True)
        else:
            click.echo(f"error: {type(exc).__name__}: {exc} (run with --debug for the "
                       "traceback)", err=True)
        if out is not None:
            out.failed(exc)
        sys.exit(EXIT_INVALID)
    if st.failed:
        sys.exit(EXIT_INVALID)


# --------------------------------------------------------------------------
# Input
# --------------------------------------------------------------------------
def _scale_value(scale: str) -> float:
    try:
        return cio.parse_scale(scale)
    except ValueError as exc:
        raise click.BadParameter(str(exc), param_hint="--scale") from None


def load(file, inp) -> cio.ReadResult:
    """The polygons of ``file`` ('-' = stdin), or a built-in part.

    Parameters
    ----------
    file : str or None
        The FILE argument; None for ``inp.example`` (default: bracket).
    inp : InputOptions
        The input options (:mod:`convexrope.cli._options`).
    """
    s = _scale_value(inp.scale)
    if file is None and inp.example is None:
        piped = _piped_stdin()
        if piped is not None:  # `cat part.xy | convexrope ropes` reads the pipe
            return _read_piped(piped, inp, s)
    if file is None:
        name = inp.example or "bracket"
        v = BUILTIN[name] * [s, -s if inp.flip_y else s]
        rec = PolygonRecord(v, name=f"example {name!r}", source=f"<example {name}>",
                            properties={"example": name} if s == 1 else
                            {"example": name, "scale": s})
        return cio.ReadResult([rec], "builtin", rec.source)
    if inp.example is not None:
        raise click.UsageError("give either FILE or --example, not both")
    res = cio.read(file, inp.fmt, scale=s, tolerance=inp.tolerance, flip_y=inp.flip_y,
                   **_reader_options(inp))
    for note in res.notes:
        say(f"note: {note}")
    for w in res.warnings:
        say(f"warning: {w}")
    return res


def _reader_options(inp) -> dict:
    get = getattr(inp, "reader_options", None)
    return get() if get is not None else {}


def _piped_stdin() -> bytes | None:
    """Standard input's bytes when it is a pipe or a file (not a terminal)
    and holds something; ``None`` otherwise (then the built-in example is
    analysed, as before)."""
    stream = sys.stdin
    if stream is None or (hasattr(stream, "isatty") and stream.isatty()):
        return None
    try:
        data = stream.buffer.read() if hasattr(stream, "buffer") else stream.read()
    except (OSError, ValueError):
        return None
    if isinstance(data, str):
        data = data.encode("utf-8")
    return data if data.strip() else None


def _read_piped(data: bytes, inp, s: float) -> cio.ReadResult:
    say("note: reading standard input (no FILE given; use --example for a built-in part)")
    res = cio.parse(data, inp.fmt, name="<stdin>", scale=s, tolerance=inp.tolerance,
                    flip_y=inp.flip_y, **_reader_options(inp))
    for note in res.notes:
        say(f"note: {note}")
    for w in res.warnings:
        say(f"warning: {w}")
    return res


def compile_notice() -> None:
    """Route the one-line compile notice of :func:`convexrope.config.kernel`
    to standard error as a note (nothing with --quiet).  Small work runs the
    kernels interpreted and compiles nothing; the note comes only when a
    kernel must be compiled without numba's cache (tens of seconds, once)."""
    st = state()
    if st.compile_noted:
        return
    st.compile_noted = True
    set_compile_notice(None if st.quiet else _note)


def _note(message: str) -> None:
    click.echo(f"note: {message}", err=True)


def _bar_shown(items, total_vertices: int) -> bool:
    """Whether :func:`progress` draws a bar for ``items``."""
    tty = hasattr(sys.stderr, "isatty") and sys.stderr.isatty()
    return not (state().quiet or not tty
                or (len(items) < 2 and total_vertices < PROGRESS_MIN_VERTICES))


def progress(items, label: str, total_vertices: int):
    """Items, with a progress bar on a terminal for long work."""
    if not _bar_shown(items, total_vertices):
        yield from items
        return
    with click.progressbar(items, label=label, file=sys.stderr, show_pos=True) as bar:
        yield from bar


def analyse(res: cio.ReadResult, fn, label: str = "analysing") -> list:
    """``fn`` of every polygon of ``res``.

    Returns
    -------
    list of (PolygonRecord, value or None, exception or None)
        Errors (unreadable polygons, invalid ones) are reported and make the
        exit code 1; the other polygons go on.
    """
    out = []
    items = list(res)
    total = sum(len(r.vertices) for r in items if r.vertices is not None)
    compile_notice()
    # One polygon: a note before long work (a bar of one item says nothing);
    # several: the bar on a terminal, else a note before each long one.
    bar = len(items) > 1 and _bar_shown(items, total)
    for rec in (progress(items, label, total) if len(items) > 1 else items):
        if rec.error is not None:
            error(str(rec.error))
            out.append((rec, None, rec.error))
            continue
        n = len(rec.vertices)
        if n >= PROGRESS_MIN_VERTICES and not bar:
            say(f"{label} {rec.name}: {n:,} vertices")
        try:
            out.append((rec, fn(rec), None))
        except InvalidPolygonError as exc:
            error(f"{rec.name}: {exc}")
            out.append((rec, None, exc))
    return out


def check_vertex(j: int | None, n: int, name: str) -> None:
    """A ``--vertex J`` that polygon ``name`` of ``n`` vertices has (usage error otherwise)."""
    if j is not None and not -n <= j < n:
        raise click.BadParameter(f"vertex {j} is out of range for {name} ({n} vertices)",
                                 param_hint="--vertex")
