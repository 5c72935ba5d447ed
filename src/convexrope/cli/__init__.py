"""The ``convexrope`` command line (also ``python -m convexrope``).

One command group, one function per subcommand, in the style of
rasterio's ``rio``.  ``--json`` output goes to standard output as one
document of the versioned schema (``convexrope/schema/convexrope.schema.json``)
so commands pipe; notes, progress and errors go to standard error.

Commands: ``ropes``, ``grasps``, ``plot``, ``demo``, ``formats``, ``convert``.

Exit codes
----------
0  success
1  invalid input: a file that cannot be read or parsed, or a polygon that is
   not valid (when a file holds several polygons, the others are still
   analysed and printed, and the exit code is 1 at the end); also any
   unexpected failure (one line; the traceback with ``--debug``)
2  usage error: an unknown option or format, a bad option value, or a
   format or figure that needs an optional extra that is not installed
"""

from __future__ import annotations

import contextlib
import csv
import io as _io
import math
import os
import sys
import traceback

import click

from .. import io as cio
from .._version import __version__
from ..core import Ropes, ropes
from ..errors import (
    ConvexRopeError,
    InvalidPolygonError,
    MissingDependencyError,
    ParseError,
    UnknownFormatError,
)
from ..examples import DEMO_PARTS, EXAMPLES
from ..io.formats import FORMATS, PolygonRecord

BUILTIN = {**EXAMPLES, **DEMO_PARTS}

EXIT_OK, EXIT_INVALID, EXIT_USAGE = 0, 1, 2

#: Polygons with more vertices than this count as "long work" for progress.
PROGRESS_MIN_VERTICES = 20_000

_EPILOG = (
    "Exit codes: 0 success; 1 invalid input (unreadable file, parse error, invalid "
    "polygon; other polygons of the file are still printed); 2 usage error (bad "
    "option, unknown format, missing optional extra)."
)


# --------------------------------------------------------------------------
# Shared machinery
# --------------------------------------------------------------------------
class _State:
    def __init__(self, debug=False, quiet=False):
        self.debug = debug
        self.quiet = quiet
        self.failed = False


def _state() -> _State:
    ctx = click.get_current_context()
    root = ctx.find_root()
    if root.obj is None:
        root.obj = _State()
    return root.obj


def _set_flags(debug: bool, quiet: bool) -> _State:
    st = _state()
    st.debug = st.debug or debug
    st.quiet = st.quiet or quiet
    return st


def _say(msg: str) -> None:
    """A note on standard error (silenced by --quiet)."""
    if not _state().quiet:
        click.echo(msg, err=True)


def _error(msg: str) -> None:
    _state().failed = True
    click.echo(f"error: {msg}", err=True)


@contextlib.contextmanager
def _guard():
    """Turn exceptions into one-line messages and exit codes."""
    st = _state()
    try:
        yield
    except (click.exceptions.Exit, click.ClickException, click.Abort):
        raise
    except BrokenPipeError:  # the reader went away (`| head`): stop quietly
        with contextlib.suppress(OSError):
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
        sys.exit(EXIT_INVALID)
    except (MissingDependencyError, UnknownFormatError) as exc:
        if st.debug:
            traceback.print_exc()
        click.echo(f"error: {exc}", err=True)
        sys.exit(EXIT_USAGE)
    except (ConvexRopeError, OSError) as exc:
        if st.debug:
            traceback.print_exc()
        click.echo(f"error: {exc}", err=True)
        sys.exit(EXIT_INVALID)
    except Exception as exc:  # noqa: BLE001 - the CLI's last line of defence
        if st.debug:
            traceback.print_exc()
        click.echo(f"error: {type(exc).__name__}: {exc} (run with --debug for the "
                   "traceback)", err=True)
        sys.exit(EXIT_INVALID)
    if st.failed:
        sys.exit(EXIT_INVALID)


def _common(f):
    """--quiet and --debug on every subcommand (also accepted before it)."""
    f = click.option("--debug", is_flag=True, help="Show the traceback of an error.")(f)
    f = click.option("-q", "--quiet", is_flag=True,
                     help="No progress or notes on standard error.")(f)
    return f


def _input_options(f):
    f = click.option("-f", "--format", "fmt", type=click.Choice(list(FORMATS),
                     case_sensitive=False), default=None,
                     help="Read FILE as this format (default: by extension, else by "
                          "content).")(f)
    f = click.option("--scale", default="1", show_default=True, metavar="FACTOR|FROM:TO",
                     help="Multiply coordinates by FACTOR, or convert units, e.g. "
                          "in:mm (units: " + ", ".join(cio.UNITS) + ").")(f)
    f = click.option("--tolerance", type=click.FloatRange(min=0, min_open=True),
                     default=cio.DEFAULT_TOLERANCE, show_default=True,
                     help="Curve flattening tolerance for SVG and DXF, in the file's "
                          "units.")(f)
    f = click.option("--flip-y", is_flag=True,
                     help="Mirror y to -y (SVG and image coordinates point y down).")(f)
    f = click.option("--example", type=click.Choice(sorted(BUILTIN)), default=None,
                     help="Built-in part to use when no FILE is given [default: bracket; "
                          "demo parts: " + ", ".join(DEMO_PARTS) + "].")(f)
    f = click.option("--no-validate", is_flag=True,
                     help="Skip the simplicity check (trusted input).")(f)
    return f


def _gripper_options(f, kind_flag="--kind"):
    f = click.option("--min-opening", type=float, default=0.0, show_default=True,
                     help="Smallest jaw opening.")(f)
    f = click.option("--max-opening", type=float, default=math.inf,
                     help="Largest jaw opening [default: unlimited].")(f)
    f = click.option("--finger-length", type=float, default=math.inf,
                     help="Finger length, palm to fingertip [default: unlimited].")(f)
    f = click.option("--mu", type=click.FloatRange(min=0), default=0.5, show_default=True,
                     help="Friction coefficient at the contacts.")(f)
    f = click.option("--angle-tol", type=click.FloatRange(min=0, max=45, max_open=True),
                     default=0.0,
                     show_default=True,
                     help="Largest angle in degrees between two contact surfaces "
                          "still taken as parallel.")(f)
    f = click.option("--top", "top", type=click.IntRange(min=1), default=None,
                     help="Keep only the K best grasps.", metavar="K")(f)
    f = click.option(kind_flag, "grasp_kind",
                     type=click.Choice(["squeeze", "expansion", "all"], case_sensitive=False),
                     default="all", show_default=True,
                     help="Squeeze (jaws close on the part), expansion (jaws open inside "
                          "a pocket), or all.")(f)
    return f


def _scale_value(scale: str) -> float:
    try:
        return cio.parse_scale(scale)
    except ValueError as exc:
        raise click.BadParameter(str(exc), param_hint="--scale") from None


def _load(file, fmt, scale, tolerance, example, flip_y=False) -> cio.ReadResult:
    """The polygons of FILE ('-' = stdin), or a built-in part."""
    s = _scale_value(scale)
    if file is None:
        name = example or "bracket"
        v = BUILTIN[name] * [s, -s if flip_y else s]
        rec = PolygonRecord(v, name=f"example {name!r}", source=f"<example {name}>",
                            properties={"example": name} if s == 1 else
                            {"example": name, "scale": s})
        return cio.ReadResult([rec], "builtin", rec.source)
    if example is not None:
        raise click.UsageError("give either FILE or --example, not both")
    res = cio.read(file, fmt, scale=s, tolerance=tolerance, flip_y=flip_y)
    for note in res.notes:
        _say(f"note: {note}")
    return res


def _progress(items, label: str, total_vertices: int):
    """Items, with a progress bar on a terminal for long work."""
    st = _state()
    tty = hasattr(sys.stderr, "isatty") and sys.stderr.isatty()
    if st.quiet or not tty or (len(items) < 2 and total_vertices < PROGRESS_MIN_VERTICES):
        yield from items
        return
    with click.progressbar(items, label=label, file=sys.stderr, show_pos=True) as bar:
        yield from bar


def _analyse(res: cio.ReadResult, fn, label="analysing"):
    """``[(record, value or None, error or None)]``; errors are reported and
    remembered (exit code 1), the other polygons go on."""
    out = []
    total = sum(len(r.vertices) for r in res)
    for rec in _progress(list(res), label, total):
        if rec.error is not None:
            _error(str(rec.error))
            out.append((rec, None, rec.error))
            continue
        try:
            out.append((rec, fn(rec), None))
        except InvalidPolygonError as exc:
            _error(f"{rec.name}: {exc}")
            out.append((rec, None, exc))
    return out


def _file_failed(file, exc, kind, as_json, **extra):
    """A whole file could not be read: say so (and print a valid document
    with one failed result under --json)."""
    from ..io import documents as _json

    if _state().debug:
        traceback.print_exception(exc)
    _error(str(exc))
    if as_json:
        res = _json.result_base(name=str(file), source=str(file), error=exc)
        if kind == "ropes":
            res["ropes"] = None
        elif kind == "grasps":
            res["grasps"] = None
        click.echo(_json.dumps(_json.document(kind, [res], **extra)))


def _use_rich() -> bool:
    if not (hasattr(sys.stdout, "isatty") and sys.stdout.isatty()):
        return False
    if os.environ.get("NO_COLOR") is not None:
        return False
    try:
        import rich  # noqa: F401
    except ImportError:
        return False
    return True


class Table:
    """A simple table that prints as aligned text, or with rich on a terminal."""

    def __init__(self, columns, title=None, align=None):
        self.columns = list(columns)
        self.rows: list[list[str]] = []
        self.title = title
        self.align = align or ["r"] * len(self.columns)

    def add(self, *cells):
        self.rows.append([str(c) for c in cells])

    def text(self) -> str:
        widths = [max([len(c)] + [len(r[k]) for r in self.rows]) for k, c in
                  enumerate(self.columns)]

        def fmt(cells):
            out = []
            for k, c in enumerate(cells):
                out.append(c.rjust(widths[k]) if self.align[k] == "r" else c.ljust(widths[k]))
            return " ".join(out).rstrip()

        head = fmt(self.columns)
        lines = ([self.title] if self.title else []) + [head, "-" * len(head)]
        lines += [fmt(r) for r in self.rows]
        return "\n".join(lines)

    def rich(self, console=None) -> None:
        from rich.console import Console
        from rich.table import Table as RTable

        t = RTable(title=self.title, title_justify="left", header_style="bold")
        for k, c in enumerate(self.columns):
            t.add_column(c, justify="right" if self.align[k] == "r" else "left")
        for r in self.rows:
            t.add_row(*r)
        (console or Console()).print(t)

    def echo(self) -> None:
        if _use_rich():
            self.rich()
        else:
            click.echo(self.text())


def _write_stdout_bytes(data: bytes) -> None:
    out = getattr(sys.stdout, "buffer", None)
    if out is None:  # pragma: no cover - a text-only stdout
        raise click.UsageError("standard output does not take binary data here")
    sys.stdout.flush()
    out.write(data)
    out.flush()


def _fmt(v: float, nd: int = 3) -> str:
    if v is None or v != v:
        return "-"
    if isinstance(v, str):
        return v
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return f"{v:.{nd}f}"


def _g(v) -> str:
    """A coordinate, compactly."""
    return f"{v:.6g}"


# --------------------------------------------------------------------------
# ropes
# --------------------------------------------------------------------------
def ropes_summary(r: Ropes) -> list[str]:
    return [
        f"polygon: {r.n} vertices, input {'CCW' if r.input_ccw else 'CW'}, start vertex "
        f"{r.start}" + (f", {r.holes_ignored} hole(s) ignored" if r.holes_ignored else ""),
        f"hull corners ({len(r.hull)}): {' '.join(map(str, r.hull.tolist()))}",
        f"visible: {int(r.visible.sum())} of {r.n}; hidden: "
        + (" ".join(map(str, r.hidden.tolist())) or "none"),
    ]


def ropes_vertex_table(r: Ropes, title=None) -> Table:
    """The per-vertex table: position, visibility, sources, free arc, and per
    sense the shadowed edge and clearance."""
    t = Table(["v", "x", "y", "vis", "ccw_src", "cw_src", "arc_from", "arc_deg", "ccw_edge",
               "ccw_clear", "cw_edge", "cw_clear"], title=title)
    hb = set(r.hull_boundary.tolist())
    for j in range(r.n):
        x, y = r.vertices[j]
        if r.visible[j]:
            a0, a1 = r.arc_angles[j]
            cs, ws = r.ccw_shadow, r.cw_shadow
            t.add(j, f"{x:.4g}", f"{y:.4g}", "hull" if j in hb else "yes", r.ccw_source[j],
                  r.cw_source[j], f"{math.degrees(a0):.1f}", f"{math.degrees(a1 - a0):.1f}",
                  cs.edge[j], _fmt(cs.clearance[j]), ws.edge[j], _fmt(ws.clearance[j]))
        else:
            t.add(j, f"{x:.4g}", f"{y:.4g}", "no", *["-"] * 8)
    return t


def ropes_table(r: Ropes) -> str:
    """A human-readable table of a :class:`Ropes` result."""
    return "\n".join([*ropes_summary(r), "", ropes_vertex_table(r).text()])


def vertex_details(r: Ropes, j: int) -> list[str]:
    """What the paper constructs for vertex ``j``, as lines of text."""
    j = r._check_vertex(j)
    x, y = r.vertices[j]
    lines = [f"vertex {j} at ({_g(x)}, {_g(y)}):"]
    if not r.visible[j]:
        return lines + ["  hidden: no direction reaches it from outside; no convex rope"]
    a0, a1 = r.arc_angles[j]
    a, b = int(r.ccw_source[j]), int(r.cw_source[j])
    lines += [
        f"  CCW rope:      {' '.join(map(str, r.rope(j, 'ccw')))}",
        f"  CW rope:       {' '.join(map(str, r.rope(j, 'cw')))}",
        f"  cardioid hull: {' '.join(map(str, r.cardioid_hull(j)))}",
        f"  free arc:      {math.degrees(a0):.2f} to {math.degrees(a1):.2f} degrees "
        f"({math.degrees(a1 - a0):.2f} wide), obstructed by a={a} (CCW source) and "
        f"b={b} (CW source)",
    ]
    for sense, src, sh in (("CCW", a, r.ccw_shadow), ("CW", b, r.cw_shadow)):
        c = float(sh.clearance[j])
        if math.isinf(c):
            what = "escapes (no shadow: clearance inf)"
        else:
            px, py = sh.point[j]
            hit = (f"vertex {sh.vertex[j]} (edge {sh.edge[j]})" if sh.vertex[j] >= 0
                   else f"edge {sh.edge[j]}")
            what = f"meets {hit} at ({_g(px)}, {_g(py)}); clearance {_fmt(c, 4)}"
        lines.append(f"  {(sense + ' shadow:'):<15}ray from {src} through {j} {what}")
    return lines


_VERTEX_CSV = ["polygon", "vertex", "x", "y", "visible", "hull", "ccw_source", "cw_source",
               "arc_start_deg", "arc_width_deg", "ccw_shadow_edge", "ccw_shadow_vertex",
               "ccw_shadow_x", "ccw_shadow_y", "ccw_clearance", "cw_shadow_edge",
               "cw_shadow_vertex", "cw_shadow_x", "cw_shadow_y", "cw_clearance"]


def _csv_num(v) -> str:
    v = float(v)
    if v != v:
        return ""
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return repr(v) if not v.is_integer() else str(int(v))


def vertex_csv_rows(k: int, r: Ropes):
    hb = set(r.hull_boundary.tolist())
    for j in range(r.n):
        vis = bool(r.visible[j])
        a0, a1 = r.arc_angles[j]
        row = [k, j, _csv_num(r.vertices[j, 0]), _csv_num(r.vertices[j, 1]), int(vis),
               int(j in hb), r.ccw_source[j], r.cw_source[j],
               _csv_num(math.degrees(a0)) if vis else "",
               _csv_num(math.degrees(a1 - a0)) if vis else ""]
        for sh in (r.ccw_shadow, r.cw_shadow):
            row += [sh.edge[j], sh.vertex[j], _csv_num(sh.point[j, 0]),
                    _csv_num(sh.point[j, 1]), _csv_num(sh.clearance[j])]
        yield row


@click.group(context_settings={"help_option_names": ["-h", "--help"]}, epilog=_EPILOG)
@click.version_option(__version__, prog_name="convexrope")
@click.option("--debug", is_flag=True, help="Show the traceback of an error.")
@click.option("-q", "--quiet", is_flag=True, help="No progress or notes on standard error.")
@click.pass_context
def main(ctx: click.Context, debug: bool, quiet: bool) -> None:
    """Exact convex ropes, external visibility and reachable grasps of polygons.

    Start with `convexrope demo`.  FILE may be in any format of
    `convexrope formats` ('-' reads standard input).
    """
    ctx.obj = _State(debug, quiet)


@main.command("ropes", epilog=_EPILOG)
@click.argument("file", required=False)
@_input_options
@click.option("--json", "as_json", is_flag=True, help="Print the full result as JSON.")
@click.option("--csv", "as_csv", is_flag=True, help="Print the per-vertex table as CSV.")
@click.option("--indent", type=click.IntRange(min=0), default=None,
              help="Indent the JSON by this many spaces.")
@click.option("--vertex", "vertices", type=int, multiple=True, metavar="J",
              help="Also print vertex J's ropes, cardioid hull, free arc and shadows "
                   "(repeatable).")
@_common
def ropes_cmd(file, fmt, scale, tolerance, flip_y, example, no_validate, as_json, as_csv, indent,
              vertices, quiet, debug) -> None:
    """Hull, visible vertices, both sources, free arcs, shadows and clearances.

    FILE is a polygon file in any supported format ('-' reads standard
    input); without FILE a built-in example part is analysed.  A file with
    several polygons gives one table (or JSON result) per polygon.
    """
    from ..io import documents as _json

    _set_flags(debug, quiet)
    if as_json and as_csv:
        raise click.UsageError("choose one of --json and --csv")
    with _guard():
        try:
            res = _load(file, fmt, scale, tolerance, example, flip_y)
        except ParseError as exc:
            _file_failed(file, exc, "ropes", as_json)
            return
        results = _analyse(res, lambda rec: ropes(rec.vertices, validate=not no_validate))
        for rec, r, _ in results:
            for j in vertices:
                if r is not None and not -r.n <= j < r.n:
                    raise click.BadParameter(f"vertex {j} is out of range for {rec.name} "
                                             f"({r.n} vertices)", param_hint="--vertex")
        if as_json:
            out = []
            for rec, r, err in results:
                d = _json.result_base(rec, fmt=res.format, error=err,
                                      vertices=None if r is None else r.vertices)
                d["ropes"] = None if r is None else _json.ropes_record(r)
                out.append(d)
            click.echo(_json.dumps(_json.document("ropes", out), indent))
        elif as_csv:
            buf = _io.StringIO()
            w = csv.writer(buf, lineterminator="\n")
            w.writerow(_VERTEX_CSV)
            for rec, r, _ in results:
                if r is not None:
                    w.writerows(vertex_csv_rows(rec.index, r))
            click.echo(buf.getvalue(), nl=False)
        else:
            many = len(results) > 1
            first = True
            for rec, r, _ in results:
                if r is None:
                    continue
                if not first:
                    click.echo("")
                first = False
                if many or file is not None:
                    click.echo(f"== {rec.name} ==")
                for line in ropes_summary(r):
                    click.echo(line)
                click.echo("")
                ropes_vertex_table(r).echo()
                for j in vertices:
                    click.echo("")
                    for line in vertex_details(r, j):
                        click.echo(line)


# --------------------------------------------------------------------------
# grasps
# --------------------------------------------------------------------------
def _grasp_api():
    try:
        from ..grasp.planner import Gripper, grasps
    except ImportError as exc:  # pragma: no cover - until grasps.py exists
        raise MissingDependencyError(
            f"grasp planning is not available in this installation: {exc}") from None
    return Gripper, grasps


def _grasp_setup(min_opening, max_opening, finger_length, mu, angle_tol, top, grasp_kind):
    Gripper, _ = _grasp_api()
    try:
        gripper = Gripper(min_opening=min_opening, max_opening=max_opening,
                          finger_length=finger_length, mu=mu)
    except (ValueError, TypeError) as exc:
        raise click.UsageError(f"invalid gripper: {exc}") from None
    kinds = ("squeeze", "expansion") if grasp_kind.lower() == "all" else (grasp_kind.lower(),)
    kw = {"angle_tol": math.radians(angle_tol), "kinds": kinds, "top": top}
    options = {"angle_tol": math.radians(angle_tol), "kinds": list(kinds), "top": top}
    return gripper, kw, options


def _run_grasps(rec_vertices, gripper, kw, validate=True):
    _, grasps = _grasp_api()
    return grasps(ropes(rec_vertices, validate=validate), gripper, **kw)


def _contact_text(c: dict) -> str:
    vs = "+".join(str(v) for v in c["vertices"])
    return f"{vs} ({c['surface']}, {c['sense']})"


def grasps_table(gs, title=None) -> Table:
    t = Table(["#", "kind", "width", "center", "approach", "contact A", "contact B", "FC",
               "score"], title=title, align=["r", "l", "r", "l", "r", "l", "l", "l", "r"])
    for k, g in enumerate(gs.to_dicts() if hasattr(gs, "to_dicts") else gs, start=1):
        cx, cy = g["center"]
        ux, uy = g["approach"]
        ang = math.degrees(math.atan2(uy, ux))
        t.add(k, g["kind"], _fmt(_num(g["width"])), f"({cx:.4g}, {cy:.4g})", f"{ang:.1f}",
              _contact_text(g["contacts"][0]), _contact_text(g["contacts"][1]),
              "yes" if g["force_closure"] else "no", _fmt(_num(g["score"])))
    return t


def _num(v) -> float:
    if isinstance(v, str):
        return math.inf if v == "inf" else -math.inf if v == "-inf" else float(v)
    return math.nan if v is None else float(v)


_GRASP_CSV = ["polygon", "rank", "kind", "score", "width", "center_x", "center_y",
              "approach_x", "approach_y", "closing_x", "closing_y", "theta", "depth_min",
              "depth_max", "overlap", "force_closure", "centroid_offset", "width_margin",
              "misalignment", "a_vertices", "a_surface", "a_sense", "b_vertices",
              "b_surface", "b_sense"]


def grasp_csv_rows(k: int, gs):
    for rank, g in enumerate(gs.to_dicts(), start=1):
        row = [k, rank, g["kind"], _csv_num(_num(g["score"])), _csv_num(_num(g["width"])),
               _csv_num(g["center"][0]), _csv_num(g["center"][1]),
               _csv_num(g["approach"][0]), _csv_num(g["approach"][1]),
               _csv_num(g["closing"][0]), _csv_num(g["closing"][1]),
               _csv_num(_num(g["pose"][2])), _csv_num(_num(g["depth"][0])),
               _csv_num(_num(g["depth"][1])), _csv_num(_num(g["overlap"])),
               int(bool(g["force_closure"])), _csv_num(_num(g["centroid_offset"])),
               _csv_num(_num(g["width_margin"])), _csv_num(_num(g["misalignment"]))]
        for c in g["contacts"]:
            row += [" ".join(str(v) for v in c["vertices"]), c["surface"], c["sense"]]
        yield row


@main.command("grasps", epilog=_EPILOG)
@click.argument("file", required=False)
@_input_options
@_gripper_options
@click.option("--json", "as_json", is_flag=True, help="Print the grasps as JSON.")
@click.option("--csv", "as_csv", is_flag=True, help="Print the grasps as CSV.")
@click.option("--indent", type=click.IntRange(min=0), default=None,
              help="Indent the JSON by this many spaces.")
@_common
def grasps_cmd(file, fmt, scale, tolerance, flip_y, example, no_validate, min_opening, max_opening,
               finger_length, mu, angle_tol, top, grasp_kind, as_json, as_csv, indent, quiet,
               debug) -> None:
    """Reachable parallel-jaw grasps, best first.

    Squeeze grasps close the jaws on the part; expansion grasps open them
    inside a pocket.  Contacts are real edges, virtual surfaces (two
    vertices a straight finger touches at once) or single vertices.
    """
    from ..io import documents as _json

    _set_flags(debug, quiet)
    if as_json and as_csv:
        raise click.UsageError("choose one of --json and --csv")
    with _guard():
        gripper, kw, options = _grasp_setup(min_opening, max_opening, finger_length, mu,
                                            angle_tol, top, grasp_kind)
        extra = {"gripper": _json.gripper_record(gripper), "options": _json.jsonable(options)}
        try:
            res = _load(file, fmt, scale, tolerance, example, flip_y)
        except ParseError as exc:
            _file_failed(file, exc, "grasps", as_json, **extra)
            return
        results = _analyse(res, lambda rec: _run_grasps(rec.vertices, gripper, kw,
                                                        not no_validate))
        if as_json:
            out = []
            for rec, gs, err in results:
                d = _json.result_base(rec, fmt=res.format, error=err,
                                      vertices=None if gs is None else gs.ropes.vertices)
                d["grasps"] = None if gs is None else _json.grasp_records(gs)
                out.append(d)
            click.echo(_json.dumps(_json.document("grasps", out, **extra), indent))
        elif as_csv:
            buf = _io.StringIO()
            w = csv.writer(buf, lineterminator="\n")
            w.writerow(_GRASP_CSV)
            for rec, gs, _ in results:
                if gs is not None:
                    w.writerows(grasp_csv_rows(rec.index, gs))
            click.echo(buf.getvalue(), nl=False)
        else:
            first = True
            for rec, gs, _ in results:
                if gs is None:
                    continue
                if not first:
                    click.echo("")
                first = False
                click.echo(f"== {rec.name}: {len(gs)} grasp{'s' if len(gs) != 1 else ''} ==")
                if len(gs):
                    grasps_table(gs).echo()


# --------------------------------------------------------------------------
# plot
# --------------------------------------------------------------------------
_PLOT_KINDS = ["polygon", "ccw-tree", "cw-tree", "trees", "vertex", "arcs", "grasps", "all"]


def _parse_size(text):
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


def _outputs(output: str, n: int) -> list[str]:
    if n == 1 or output == "-":
        return [output] * n
    root, ext = os.path.splitext(output)
    return [f"{root}-{k}{ext}" for k in range(n)]


def _image_format(output: str, image_format: str | None) -> str:
    if image_format:
        return image_format.lower()
    ext = os.path.splitext(output)[1].lower().lstrip(".")
    if ext not in ("png", "svg", "pdf"):
        raise click.BadParameter(f"cannot tell the image format from {output!r}: use a "
                                 ".png, .svg or .pdf name or --image-format",
                                 param_hint="-o")
    return ext


@main.command("plot", epilog=_EPILOG)
@click.argument("file", required=False)
@click.option("-o", "--output", required=True, metavar="OUT.png|svg|pdf",
              help="The image to write ('-' for standard output with --image-format). "
                   "With several polygons, OUT-0.png, OUT-1.png, ...")
@click.option("-k", "--kind", "kinds", type=click.Choice(_PLOT_KINDS, case_sensitive=False),
              multiple=True,
              help="Figure panels (repeatable): polygon with hull; ccw-tree / cw-tree / "
                   "trees (Figs. 5-6); vertex: a vertex's ropes, cardioid hull, free arc, "
                   "obstructing vertices and shadow with clearance (Figs. 2, 4, 7); arcs: all "
                   "visible vertices with their free arcs; grasps: the best grasps as jaws "
                   "with palm (Fig. 1); all.  [default: polygon]")
@click.option("--vertex", type=int, default=None, metavar="J",
              help="The vertex of the 'vertex' panel [default: a pocket vertex].")
@click.option("--polygon", "polygon_index", type=click.IntRange(min=0), default=None,
              metavar="I", help="Only the I-th polygon of the file.")
@click.option("--size", default=None, metavar="WxH", help="Figure size in inches.")
@click.option("--dpi", type=click.IntRange(min=10, max=2400), default=100, show_default=True)
@click.option("--labels/--no-labels", default=None,
              help="Vertex numbers [default: for up to 40 vertices].")
@click.option("--title", default=None, help="A title over the figure.")
@click.option("--image-format", type=click.Choice(["png", "svg", "pdf"]), default=None,
              help="Image format [default: from the output name].")
@_input_options
@(lambda f: _gripper_options(f, "--grasp-kind"))
@_common
def plot_cmd(file, output, kinds, vertex, polygon_index, size, dpi, labels, title,
             image_format, fmt, scale, tolerance, flip_y, example, no_validate, min_opening,
             max_opening, finger_length, mu, angle_tol, top, grasp_kind, quiet, debug) -> None:
    """Draw the paper's figures for any polygon.

    Prints the name of each image written.
    """
    _set_flags(debug, quiet)
    size_in = _parse_size(size)
    imgfmt = _image_format(output, image_format)
    with _guard():
        from .. import plotting

        kinds = plotting.expand_kinds(list(kinds) or ["polygon"])
        gripper = kw = None
        if "grasps" in kinds:
            gripper, kw, _ = _grasp_setup(min_opening, max_opening, finger_length, mu,
                                          angle_tol, None, grasp_kind)
        try:
            res = _load(file, fmt, scale, tolerance, example, flip_y)
        except ParseError as exc:
            if _state().debug:
                traceback.print_exception(exc)
            _error(str(exc))
            return
        recs = list(res)
        if polygon_index is not None:
            if polygon_index >= len(recs):
                raise click.BadParameter(f"the file has {len(recs)} polygon(s)",
                                         param_hint="--polygon")
            recs = [recs[polygon_index]]
        res = cio.ReadResult(recs, res.format, res.source)

        def draw(rec):
            r = ropes(rec.vertices, validate=not no_validate)
            if vertex is not None and not -r.n <= vertex < r.n:
                raise click.BadParameter(f"vertex {vertex} is out of range for {rec.name} "
                                         f"({r.n} vertices)", param_hint="--vertex")
            gs = _run_grasps(r.vertices, gripper, kw, False) if gripper is not None else None
            return plotting.figure(r, kinds, vertex=vertex, grasps=gs, top=top or 3,
                                   labels="auto" if labels is None else labels,
                                   size=size_in, dpi=dpi, title=title)

        figs = _analyse(res, draw, "drawing")
        names = _outputs(output, len(figs))
        for (_rec, fig, _), name in zip(figs, names, strict=True):
            if fig is None:
                continue
            if name == "-":
                buf = _io.BytesIO()
                plotting.save(fig, buf, format=imgfmt)
                _write_stdout_bytes(buf.getvalue())
            else:
                plotting.save(fig, name, format=imgfmt)
                click.echo(name)


# --------------------------------------------------------------------------
# demo
# --------------------------------------------------------------------------
def demo_figure(parts: dict, grasps_by_part: dict, dpi=100):
    """The demo's figure: for the first part its best distinct grasps
    (Fig. 1), a pocket vertex's ropes, free arc and shadows (Figs. 2, 4, 7),
    its CCW rope tree (Figs. 5-6) and its free arcs; for the second part (if
    any) its pocket vertex, in a tall panel on the right."""
    from .. import plotting

    plotting._mpl()  # a clear message when matplotlib is missing
    from matplotlib.figure import Figure

    names = list(parts)
    first = names[0]
    r0 = parts[first]
    w, h = plotting.panel_size(r0)
    second = names[1] if len(names) > 1 else None
    extra = 0.0
    if second is not None:
        w2, h2 = plotting.panel_size(parts[second])
        extra = (2 * h) * (w2 / h2)
    fig = Figure(figsize=(2 * w + extra, 2 * h + 0.5), dpi=dpi, layout="constrained")
    gsp = fig.add_gridspec(2, 3 if second else 2,
                           width_ratios=[w, w, extra] if second else [w, w])
    plotting.plot_grasps(grasps_by_part[first], fig.add_subplot(gsp[0, 0]), top=3,
                         distinct=True, title=f"{first}: best grasps (Fig. 1)")
    ax = plotting.plot_vertex(r0, None, fig.add_subplot(gsp[0, 1]))
    ax.set_title(f"{first}: " + ax.get_title(), fontsize=10)
    plotting.plot_tree(r0, "ccw", fig.add_subplot(gsp[1, 0]),
                       title=f"{first}: CCW rope tree (Figs. 5-6)")
    plotting.plot_arcs(r0, fig.add_subplot(gsp[1, 1]),
                       title=f"{first}: free arcs; hidden vertices")
    if second is not None:
        ax = plotting.plot_vertex(parts[second], None, fig.add_subplot(gsp[:, 2]))
        ax.set_title(f"{second}: " + ax.get_title(), fontsize=10)
        plotting.legend_inside(ax, "upper right")
    fig.suptitle("convexrope demo: reachable grasps and convex ropes", fontsize=12)
    return fig


@main.command("demo", epilog=_EPILOG)
@click.option("--part", "part_names", type=click.Choice(sorted(BUILTIN)), multiple=True,
              help="Built-in part(s) to analyse [default: " + ", ".join(DEMO_PARTS) + "].")
@click.option("-o", "--output", default="convexrope-demo.png", show_default=True,
              help="The figure to write (.png, .svg or .pdf).")
@click.option("--no-figure", is_flag=True, help="Do not write the figure.")
@click.option("--top", type=click.IntRange(min=1), default=5, show_default=True,
              help="How many grasps to list per part.")
@click.option("--json", "as_json", is_flag=True, help="Print the results as JSON.")
@click.option("--indent", type=click.IntRange(min=0), default=None)
@click.option("--dpi", type=click.IntRange(min=10, max=2400), default=100, show_default=True)
@_common
def demo_cmd(part_names, output, no_figure, top, as_json, indent, dpi, quiet, debug) -> None:
    """Analyse built-in parts: ropes, best grasps, and a figure.

    The default parts are a yoke whose best grasps touch each jaw at two
    vertices not joined by an edge (virtual surfaces, Fig. 1) and which has
    a pocket with hidden vertices, and a hook whose tip hides part of its
    bowl.
    """
    from ..io import documents as _json

    _set_flags(debug, quiet)
    names = list(part_names) or list(DEMO_PARTS)
    with _guard():
        Gripper, find = _grasp_api()
        gripper = Gripper()
        rs = {n: ropes(BUILTIN[n]) for n in names}
        gs = {n: find(rs[n], gripper, top=top) for n in names}
        fig_path = None
        if not no_figure:
            try:
                fig = demo_figure(rs, gs, dpi=dpi)
            except MissingDependencyError as exc:
                _say(f"note: no figure: {exc}")
            else:
                from .. import plotting

                plotting.save(fig, output)
                fig_path = output
        if as_json:
            out = []
            for k, n in enumerate(names):
                rec = PolygonRecord(rs[n].vertices, name=f"example {n!r}",
                                    source=f"<example {n}>", index=k,
                                    properties={"example": n})
                d = _json.result_base(rec, fmt="builtin")
                d["ropes"] = _json.ropes_record(rs[n])
                d["grasps"] = _json.grasp_records(gs[n])
                out.append(d)
            doc = _json.document("demo", out, gripper=_json.gripper_record(gripper),
                                 options={"top": top}, figure=fig_path)
            click.echo(_json.dumps(doc, indent))
            return
        for k, n in enumerate(names):
            if k:
                click.echo("")
            r = rs[n]
            click.echo(f"== {n} ({r.n} vertices) ==")
            for line in ropes_summary(r):
                click.echo(line)
            virt = sum(1 for g in gs[n].to_dicts()
                       if all(c["surface"] == "virtual" for c in g["contacts"]))
            click.echo(f"best {len(gs[n])} grasps ({virt} on two virtual surfaces):")
            if len(gs[n]):
                grasps_table(gs[n]).echo()
        if fig_path:
            click.echo("")
            click.echo(f"figure written to {fig_path}")


# --------------------------------------------------------------------------
# formats, convert
# --------------------------------------------------------------------------
@main.command("formats", epilog=_EPILOG)
@click.option("--json", "as_json", is_flag=True, help="Print the list as JSON.")
@_common
def formats_cmd(as_json, quiet, debug) -> None:
    """What can be read and written, and what each format needs."""
    from ..io import documents as _json

    _set_flags(debug, quiet)
    info = cio.formats()
    if as_json:
        click.echo(_json.dumps(_json.document("formats", [], formats=info, units=cio.UNITS)))
        return
    t = Table(["format", "extensions", "read", "write", "needs", "ready", "content"],
              align=["l"] * 7)
    for f in info:
        t.add(f["name"], " ".join(f["extensions"]), "yes" if f["read"] else "no",
              "yes" if f["write"] else "no", f"[{f['extra']}]" if f["extra"] else "-",
              "yes" if f["available"] else "no: pip install 'convexrope[" + f["extra"] + "]'",
              f["description"])
    t.echo()
    click.echo("")
    click.echo("Input is recognised by extension, else by content; --format forces one.  "
               "'-' reads standard input.")
    click.echo("--scale FACTOR or FROM:TO converts units for every reader; units: "
               + ", ".join(cio.UNITS) + ".")
    click.echo("Output: --json (schema " + _json.SCHEMA_VERSION + ", "
               "convexrope/schema/" + _json.SCHEMA_FILE + ") and --csv for ropes and grasps; "
               "plot writes PNG, SVG or PDF; convert writes every format above.")


@main.command("convert", epilog=_EPILOG)
@click.argument("file", required=False)
@click.option("-o", "--output", required=True,
              help="The file to write ('-' for standard output, with --to).")
@click.option("-t", "--to", "to_fmt", type=click.Choice(list(FORMATS), case_sensitive=False),
              default=None, help="Format to write [default: from the output name].")
@_input_options
@_common
def convert_cmd(file, output, to_fmt, fmt, scale, tolerance, flip_y, example, no_validate, quiet,
                debug) -> None:
    """Rewrite the polygons of FILE in another format (exact coordinates).

    Polygons that cannot be read are reported and left out.
    """
    _set_flags(debug, quiet)
    with _guard():
        if output == "-" and to_fmt is None:
            raise click.UsageError("writing to standard output needs --to FORMAT")
        try:
            res = _load(file, fmt, scale, tolerance, example, flip_y)
        except ParseError as exc:
            if _state().debug:
                traceback.print_exception(exc)
            _error(str(exc))
            return
        good = []
        for rec in res:
            if rec.error is not None:
                _error(str(rec.error))
                continue
            if not no_validate:
                try:
                    ropes(rec.vertices)
                except InvalidPolygonError as exc:
                    _error(f"{rec.name}: {exc}")
                    continue
            good.append(rec)
        if not good:
            return
        if output == "-":
            data = cio.dumps(good, to_fmt)
            _write_stdout_bytes(data)
        else:
            used = cio.write(good, output, to_fmt)
            _say(f"wrote {len(good)} polygon(s) to {output} ({used})")


if __name__ == "__main__":  # pragma: no cover
    main()


# 3D parts and images (convexrope.parts.mesh, convexrope.parts.image)
from .parts import image_cmd, mesh_cmd  # noqa: E402

main.add_command(mesh_cmd)
main.add_command(image_cmd)
