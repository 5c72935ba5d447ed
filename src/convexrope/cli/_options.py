"""The option sets the subcommands share, each one decorator.

* :func:`common_options`: ``-q/--quiet`` and ``--debug`` (on the group and on
  every subcommand; they set the invocation's :class:`~convexrope.cli._common.State`).
* :func:`input_options`: how FILE is read; the command receives them as one
  :class:`InputOptions` ``inp``.
* :func:`gripper_options`: the gripper and the grasp search, as one
  :class:`GraspOptions` ``grip`` (used by ``grasps``, ``plot``, ``mesh`` and
  ``image``; the defaults that differ are parameters).
* :func:`output_options`: ``--json``, ``--csv``, ``--indent``.

Options are listed in ``--help`` in the order given here.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass

import click

from .. import io as cio
from ..examples import DEMO_PARTS
from ..grasp import Gripper
from ..io.formats import FORMATS
from ._common import BUILTIN, state

QUIET_HELP = "No progress or notes on standard error."
INDENT_HELP = "Indent the JSON by this many spaces."


def apply(f, options):
    """Apply click options to ``f`` so that --help lists them in the given order."""
    for opt in reversed(options):
        f = opt(f)
    return f


def _packed(name: str, cls, options):
    """A decorator adding ``options`` and handing their values to the
    command as one ``cls`` keyword argument ``name``."""
    fields = [f.name for f in dataclasses.fields(cls)]

    def deco(f):
        @functools.wraps(f)
        def command(*args, **kw):
            kw[name] = cls(**{k: kw.pop(k) for k in fields})
            return f(*args, **kw)
        return apply(command, options)
    return deco


# --------------------------------------------------------------------------
# -q, --debug
# --------------------------------------------------------------------------
def _set_flag(ctx: click.Context, param: click.Parameter, value: bool) -> None:
    st = state(ctx)
    setattr(st, param.name, getattr(st, param.name) or value)


def common_options(f=None, *, quiet_help: str = QUIET_HELP, debug_first: bool = False):
    """``-q/--quiet`` and ``--debug``; also accepted before the subcommand.

    Parameters
    ----------
    f : callable
        The command (when used as ``@common_options``).
    quiet_help : str
        The help of ``--quiet``.
    debug_first : bool
        List ``--debug`` first (as the group does).
    """
    options = [
        click.option("-q", "--quiet", is_flag=True, expose_value=False, callback=_set_flag,
                     help=quiet_help),
        click.option("--debug", is_flag=True, expose_value=False, callback=_set_flag,
                     help="Show the traceback of an error."),
    ]

    def deco(f):
        return apply(f, options[::-1] if debug_first else options)
    return deco if f is None else deco(f)


# --------------------------------------------------------------------------
# Input
# --------------------------------------------------------------------------
@dataclass(frozen=True)
class InputOptions:
    """How FILE is read (:func:`convexrope.cli._common.load`).

    Attributes
    ----------
    no_validate : bool
        Skip the simplicity check.
    example : str or None
        The built-in part used without FILE.
    flip_y : bool
        Mirror y.
    tolerance : float
        Curve flattening tolerance.
    scale : str
        ``FACTOR`` or ``FROM:TO``.
    fmt : str or None
        The format forced.
    layers : tuple of str
        DXF or GIS layers kept (all when empty).
    units : str or None
        DXF, SVG: the unit to convert the drawing to.
    gap : float or None
        DXF: the gap tolerance of chaining (default: ``tolerance``).
    strokes : bool
        SVG: read stroke-only shapes as outlines without a warning.
    """

    no_validate: bool
    example: str | None
    flip_y: bool
    tolerance: float
    scale: str
    fmt: str | None
    layers: tuple = ()
    units: str | None = None
    gap: float | None = None
    strokes: bool = False

    def reader_options(self) -> dict:
        """The format-specific keywords of :func:`convexrope.io.read`."""
        return {"layers": list(self.layers) or None, "units": self.units, "gap": self.gap,
                "strokes": self.strokes}

    @property
    def validate(self) -> bool:
        """Whether polygons are checked for simplicity."""
        return not self.no_validate


input_options = _packed("inp", InputOptions, [
    click.option("--no-validate", is_flag=True,
                 help="Skip the simplicity check (trusted input)."),
    click.option("--example", type=click.Choice(sorted(BUILTIN)), default=None,
                 help="Built-in part to use when no FILE is given [default: bracket; "
                      "demo parts: " + ", ".join(DEMO_PARTS) + "]."),
    click.option("--flip-y", is_flag=True,
                 help="Mirror y to -y (SVG and image coordinates point y down)."),
    click.option("--tolerance", type=click.FloatRange(min=0, min_open=True),
                 default=cio.DEFAULT_TOLERANCE, show_default=True,
                 help="Curve flattening tolerance for SVG and DXF, in the file's units."),
    click.option("--scale", default="1", show_default=True, metavar="FACTOR|FROM:TO",
                 help="Multiply coordinates by FACTOR, or convert units, e.g. in:mm (units: "
                      + ", ".join(cio.UNITS) + ")."),
    click.option("-f", "--format", "fmt", type=click.Choice(list(FORMATS),
                 case_sensitive=False), default=None,
                 help="Read FILE as this format (default: by extension, else by content)."),
    click.option("--layer", "layers", multiple=True, metavar="NAME",
                 help="DXF: read only entities on this layer; GIS: read only this layer "
                      "(repeat for several)."),
    click.option("--units", type=click.Choice(list(cio.UNITS), case_sensitive=False),
                 default=None,
                 help="DXF: convert from the drawing's $INSUNITS to these units; SVG: "
                      "from the unit its width and viewBox give."),
    click.option("--gap", type=click.FloatRange(min=0), default=None,
                 help="DXF: join curve ends at most this far apart, in drawing units "
                      "[default: --tolerance]."),
    click.option("--strokes", is_flag=True,
                 help="SVG: read stroke-only (unfilled) shapes as outlines, without a "
                      "warning."),
])
"""FILE's reading options, handed to the command as ``inp`` (:class:`InputOptions`)."""


# --------------------------------------------------------------------------
# Gripper and grasp search
# --------------------------------------------------------------------------
@dataclass(frozen=True)
class GraspOptions:
    """The gripper and the grasp search of the command line.

    Attributes
    ----------
    min_opening, max_opening, finger_length, mu : float
        The :class:`~convexrope.grasp.Gripper`.
    angle_tol : float
        In degrees.
    top : int or None
    grasp_kind : {'squeeze', 'expansion', 'all'}
    """

    min_opening: float
    max_opening: float
    finger_length: float
    mu: float
    angle_tol: float
    top: int | None
    grasp_kind: str

    def gripper(self) -> Gripper:
        """The :class:`~convexrope.grasp.Gripper` (a usage error if invalid)."""
        try:
            return Gripper(min_opening=self.min_opening, max_opening=self.max_opening,
                           finger_length=self.finger_length, mu=self.mu)
        except (ValueError, TypeError) as exc:
            raise click.UsageError(f"invalid gripper: {exc}") from None

    @property
    def kinds(self) -> tuple:
        """The grasp kinds searched for."""
        k = self.grasp_kind.lower()
        return ("squeeze", "expansion") if k == "all" else (k,)

    @property
    def angle_tol_rad(self) -> float:
        """``angle_tol`` in radians."""
        return math.radians(self.angle_tol)

    def search(self, top: int | None = None) -> dict:
        """Keywords of :func:`convexrope.grasp.grasps`, keeping the ``top`` best."""
        return {"angle_tol": self.angle_tol_rad, "kinds": self.kinds, "top": top}

    def record(self) -> dict:
        """The ``options`` of a ``grasps`` document."""
        return {"angle_tol": self.angle_tol_rad, "kinds": list(self.kinds), "top": self.top}


def gripper_options(*, kind_flag: str = "--kind", angle_default: float = 0.0,
                    angle_shown: str | bool = True, angle_max: float | None = 45,
                    top_help: str = "Keep only the K best grasps.",
                    reverse: bool = True):
    """The gripper and grasp-search options, handed to the command as
    ``grip`` (:class:`GraspOptions`).

    Parameters
    ----------
    kind_flag : str
        The name of the grasp-kind option (``plot`` has its own ``--kind``).
    angle_default : float
        The default ``--angle-tol``, in degrees.
    angle_shown : str or bool
        How --help shows that default.
    angle_max : float or None
        The (excluded) largest ``--angle-tol``.
    top_help : str
        The help of ``--top``.
    reverse : bool
        List them grip kind first (as ``grasps`` and ``plot`` do), else
        openings first (``mesh`` and ``image``).
    """
    options = [
        click.option("--min-opening", type=float, default=0.0, show_default=True,
                     help="Smallest jaw opening."),
        click.option("--max-opening", type=float, default=math.inf,
                     help="Largest jaw opening [default: unlimited]."),
        click.option("--finger-length", type=float, default=math.inf,
                     help="Finger length, palm to fingertip [default: unlimited]."),
        click.option("--mu", type=click.FloatRange(min=0), default=0.5, show_default=True,
                     help="Friction coefficient at the contacts."),
        click.option("--angle-tol", type=click.FloatRange(min=0, max=angle_max,
                                                           max_open=angle_max is not None),
                     default=angle_default, show_default=angle_shown,
                     help="Largest angle in degrees between two contact surfaces still "
                          "taken as parallel."),
        click.option("--top", "top", type=click.IntRange(min=1), default=None, metavar="K",
                     help=top_help),
        click.option(kind_flag, "grasp_kind",
                     type=click.Choice(["squeeze", "expansion", "all"], case_sensitive=False),
                     default="all", show_default=True,
                     help="Squeeze (jaws close on the part), expansion (jaws open inside "
                          "a pocket), or all."),
    ]
    return _packed("grip", GraspOptions, options[::-1] if reverse else options)


# --------------------------------------------------------------------------
# Output
# --------------------------------------------------------------------------
def output_options(json_help: str, csv_help: str | None = None,
                   indent: str | bool | None = INDENT_HELP):
    """``--json`` (``as_json``), with ``csv_help`` ``--csv`` (``as_csv``), and
    ``--indent`` (``indent``; ``indent`` is its help, None for none, False
    for no such option)."""
    options = [click.option("--json", "as_json", is_flag=True, help=json_help)]
    if csv_help is not None:
        options.append(click.option("--csv", "as_csv", is_flag=True, help=csv_help))
    if indent is not False:
        options.append(click.option("--indent", type=click.IntRange(min=0), default=None,
                                    help=indent))
    return lambda f: apply(f, options)


def one_output(as_json: bool, as_csv: bool) -> None:
    """``--json`` and ``--csv`` exclude each other (a usage error)."""
    if as_json and as_csv:
        raise click.UsageError("choose one of --json and --csv")


def parse_size(text: str | None) -> tuple[float, float] | None:
    """``--size WxH`` in inches (a usage error unless two positive numbers)."""
    if text is None:
        return None
    try:
        w, h = (float(t) for t in text.lower().split("x"))
    except ValueError:
        raise click.BadParameter(f"expected WIDTHxHEIGHT in inches such as 8x6, got "
                                 f"{text!r}", param_hint="--size") from None
    if not (w > 0 and h > 0 and math.isfinite(w) and math.isfinite(h)):
        raise click.BadParameter("the size must be positive", param_hint="--size")
    return (w, h)
