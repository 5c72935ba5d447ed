"""The ``convexrope mesh`` and ``convexrope image`` subcommands.

Plain click commands (:data:`mesh_cmd`, :data:`image_cmd`), registered into
the ``convexrope`` group by ``main.add_command(...)``; they also run on their
own (``click.testing.CliRunner().invoke(mesh_cmd, [...])``).

Output: a table on standard output, or with ``--json`` one JSON document of
the versioned schema (``convexrope/schema/convexrope.schema.json``, ``"kind":
"mesh"`` or ``"image"``; for a part that cannot be analysed, a document with
only ``source`` and ``error``); warnings and notes go to standard error.
Exit codes as for the other commands: 0 success, 1 invalid input (a file that
cannot be read, a mesh with no usable section, an image with no object), 2
usage error (bad option, optional extra not installed).  No traceback unless
``--debug``.

Angles on the command line are in degrees (``--angle-tol``), as for
``convexrope grasps``.
"""

from __future__ import annotations

import contextlib
import math
import os
import sys
import traceback
import warnings

import click

EXIT_OK, EXIT_INVALID, EXIT_USAGE = 0, 1, 2

_CTX = {"help_option_names": ["-h", "--help"]}

__all__ = ["image_cmd", "mesh_cmd"]


# -- shared ----------------------------------------------------------------


def _root_flag(name: str) -> bool:
    ctx = click.get_current_context(silent=True)
    if ctx is None:
        return False
    return bool(getattr(ctx.find_root().obj, name, False))


class _MissingExtra(Exception):
    pass


class _JsonOut:
    """The ``--json`` output of one command: the analysis document, or, when
    the part cannot be analysed (exit code 1), a valid document of the same
    kind with only ``source`` and ``error`` (as the other commands print a
    failed result), unless the analysis document was printed already."""

    def __init__(self, kind: str, source: str, as_json: bool, indent):
        self.kind, self.source, self.as_json, self.indent = kind, source, as_json, indent
        self.printed = False

    def echo(self, doc: dict) -> None:
        from ..io import documents as _json

        click.echo(_json.dumps(doc, self.indent))
        self.printed = True

    def failed(self, exc: BaseException) -> None:
        if not self.as_json or self.printed:
            return
        from ..io import documents as _json

        self.echo(_json.document(self.kind, source=self.source,
                                 error=_json.error_record(exc)))


@contextlib.contextmanager
def _guard(debug: bool, out: _JsonOut | None = None):
    """Exceptions to one-line messages and exit codes (and, with ``out``, to
    a failure document under ``--json`` for exit code 1)."""
    debug = debug or _root_flag("debug")
    try:
        yield
    except (click.exceptions.Exit, click.ClickException, click.Abort):
        raise
    except (_MissingExtra, ImportError) as exc:
        if debug:
            traceback.print_exc()
        click.echo(f"error: {exc}", err=True)
        sys.exit(EXIT_USAGE)
    except (ValueError, OSError) as exc:  # MeshError, SectionError, ImageError, ...
        if debug:
            traceback.print_exc()
        click.echo(f"error: {exc}", err=True)
        if out is not None:
            out.failed(exc)
        sys.exit(EXIT_INVALID)
    except Exception as exc:  # noqa: BLE001 - last line of defence
        if debug:
            traceback.print_exc()
        click.echo(f"error: {type(exc).__name__}: {exc} (run with --debug for the traceback)",
                   err=True)
        if out is not None:
            out.failed(exc)
        sys.exit(EXIT_INVALID)


def _need(module: str, extra: str, what: str):
    try:
        __import__(module)
    except ImportError as exc:
        raise _MissingExtra(f"{what} needs the optional extra [{extra}]: "
                            f"pip install 'convexrope[{extra}]' ({exc})") from None


def _apply(f, options):
    """Apply click options so that --help lists them in the given order."""
    for opt in reversed(options):
        f = opt(f)
    return f


def _gripper_options(default_angle_deg: float, angle_note: str | None = None):
    def deco(f):
        return _apply(f, [
            click.option("--min-opening", type=float, default=0.0, show_default=True,
                         help="Smallest jaw opening."),
            click.option("--max-opening", type=float, default=math.inf,
                         help="Largest jaw opening [default: unlimited]."),
            click.option("--finger-length", type=float, default=math.inf,
                         help="Finger length, palm to fingertip [default: unlimited]."),
            click.option("--mu", type=click.FloatRange(min=0), default=0.5, show_default=True,
                         help="Friction coefficient at the contacts."),
            click.option("--angle-tol", type=click.FloatRange(min=0), default=default_angle_deg,
                         show_default=angle_note or True,
                         help="Largest angle in degrees between two contact surfaces "
                              "still taken as parallel."),
            click.option("--top", "top", type=click.IntRange(min=1), default=None,
                         metavar="K", help="Keep only the K best grasps of each section "
                                           "or contour."),
            click.option("--kind", "grasp_kind",
                         type=click.Choice(["squeeze", "expansion", "all"],
                                           case_sensitive=False),
                         default="all", show_default=True,
                         help="Squeeze (jaws close on the part), expansion (jaws open "
                              "inside a pocket), or all."),
        ])
    return deco


def _output_options(f):
    return _apply(f, [
        click.option("--json", "as_json", is_flag=True, help="Print the result as JSON."),
        click.option("--indent", type=click.IntRange(min=0), default=None,
                     help="Indent the JSON by this many spaces."),
        click.option("--plot", "plot_path", default=None, metavar="PATH.png|svg|pdf",
                     help="Write a figure of the grasps."),
        click.option("--plot-top", type=click.IntRange(min=0), default=3, show_default=True,
                     help="Grasps drawn in the figure."),
        click.option("-q", "--quiet", is_flag=True,
                     help="No warnings or notes on standard error."),
        click.option("--debug", is_flag=True, help="Show the traceback of an error."),
    ])


def _gripper(min_opening, max_opening, finger_length, mu):
    from ..grasp.planner import Gripper

    try:
        return Gripper(min_opening=min_opening, max_opening=max_opening,
                       finger_length=finger_length, mu=mu)
    except (ValueError, TypeError) as exc:
        raise click.UsageError(f"invalid gripper: {exc}") from None


def _kinds(grasp_kind: str) -> tuple:
    k = grasp_kind.lower()
    return ("squeeze", "expansion") if k == "all" else (k,)


def _plot_format(path: str) -> str:
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in ("png", "svg", "pdf"):
        raise click.BadParameter(f"cannot tell the image format from {path!r}: use a .png, "
                                 ".svg or .pdf name", param_hint="--plot")
    return ext


def _g(v, nd: int = 4) -> str:
    v = float(v) + 0.0  # no "-0"
    if v != v:
        return "-"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return f"{v:.{nd}g}"


def _vec(v, nd: int = 4) -> str:
    return "(" + ", ".join(_g(x, nd) for x in v) + ")"


def _table(head: list[str], rows: list[list[str]]) -> str:
    cols = list(zip(head, *rows, strict=False)) if rows else [(h,) for h in head]
    width = [max(len(str(c)) for c in col) for col in cols]
    lines = ["  ".join(str(h).ljust(w) for h, w in zip(head, width, strict=True)).rstrip()]
    lines.append("  ".join("-" * w for w in width))
    for r in rows:
        lines.append("  ".join(str(c).ljust(w) for c, w in zip(r, width, strict=True)).rstrip())
    return "\n".join(lines)


def _echo_warnings(msgs, quiet: bool) -> None:
    if quiet or _root_flag("quiet"):
        return
    for m in msgs:
        click.echo(f"warning: {m}", err=True)


def _contact_text(c: dict) -> str:
    return "+".join(str(v) for v in c["vertices"]) + f" ({c['surface']})"


# -- mesh ------------------------------------------------------------------


def _heights(text: str) -> list[float]:
    """``"1,2,3"``, ``"1 2 3"`` or ``"START:STOP:COUNT"`` (COUNT evenly spaced
    heights from START to STOP inclusive)."""
    t = text.strip()
    try:
        if t.count(":") == 2:
            a, b, n = (float(x) for x in t.split(":"))
            count = int(n)
            if count < 1 or count != n:
                raise ValueError
            step = 0.0 if count == 1 else (b - a) / (count - 1)
            vals = [a + step * k for k in range(count)]
        else:
            vals = [float(x) for x in t.replace(",", " ").split()]
    except ValueError:
        raise click.BadParameter(
            f"expected heights such as '1,2,3' or START:STOP:COUNT, got {text!r}",
            param_hint="--heights") from None
    if not vals or not all(math.isfinite(v) for v in vals):
        raise click.BadParameter(f"expected finite heights, got {text!r}",
                                 param_hint="--heights")
    return vals


def mesh_table(res) -> str:
    """Human-readable report of a :class:`~convexrope.parts.mesh.MeshAnalysis`."""
    info = res.info
    lines = [
        f"mesh: {info['source']}: {info['faces']} faces, {info['vertices']} vertices, "
        f"{'closed' if info['watertight'] else 'open'}; bounds {_vec(info['bounds'][0])} "
        f"to {_vec(info['bounds'][1])}",
    ]
    if res.extrusion is not None:
        e = res.extrusion
        lines.append(f"extrusion: axis {_vec(e.axis)}, from {_g(e.start)} to {_g(e.end)} "
                     f"(length {_g(e.length)}), cross-section area {_g(e.cap_area)}")
    else:
        lines.append("extrusion: none (not a prism)")
    lines.append(f"mode: {res.mode}; {len(res.planes)} plane(s), {len(res.sections)} "
                 "section polygon(s)")
    lines.append("pose: x = closing axis, z = approach (palm toward part), y = z x x; "
                 "origin (center) midway between the fingers where both touch the part")
    for s in res.sections:
        r = s.ropes
        p = s.plane
        lines.append("")
        lines.append(f"== section {s.index}: {p.label or p.describe()}, piece {s.piece.piece} ==")
        lines.append(f"plane origin {_vec(p.origin)}, u {_vec(p.u)}, v {_vec(p.v)}, normal "
                     f"{_vec(p.normal)}")
        lines.append(f"polygon: {r.n} vertices, {len(s.piece.holes)} hole(s), area "
                     f"{_g(s.piece.area)}; visible {int(r.visible.sum())} of {r.n}"
                     + ("" if r.visible.all() else
                        f" (hidden: {' '.join(map(str, r.hidden.tolist()))})"))
        if s.extrusion is not None:
            lines.append(f"every grasp holds along the axis from {_g(s.extrusion.start)} "
                         f"to {_g(s.extrusion.end)}")
        rows = []
        for k, g in enumerate(s.grasps3d, start=1):
            d = g.grasp
            rows.append([str(k), g.kind, _g(g.width), _vec(g.center), _vec(g.approach, 3),
                         _vec(g.closing, 3), _contact_text(d["contacts"][0]),
                         _contact_text(d["contacts"][1]),
                         "yes" if d.get("force_closure") else "no", _g(g.score)])
        lines.append(f"{len(rows)} grasp(s)")
        if rows:
            lines.append(_table(["#", "kind", "width", "center", "approach", "closing",
                                 "contact A", "contact B", "FC", "score"], rows))
    return "\n".join(lines)


@click.command("mesh", context_settings=_CTX)
@click.argument("part", type=click.Path(dir_okay=False))
@click.option("--origin", type=float, nargs=3, default=None, metavar="X Y Z",
              help="A point of the cutting plane [default: the centre of the mesh's "
                   "bounding box]; with --heights, the point the heights are measured "
                   "from [default: 0 0 0].")
@click.option("--normal", type=float, nargs=3, default=None, metavar="X Y Z",
              help="Normal of the cutting plane(s) [default with --heights: 0 0 1].")
@click.option("--heights", default=None, metavar="H1,H2,...|START:STOP:COUNT",
              help="Cut with parallel planes at these signed distances along the normal.")
@click.option("--auto", "auto", is_flag=True,
              help="Choose the planes automatically (the default): the constant "
                   "cross-section of an extrusion or punched part, else three planes "
                   "through the centroid normal to the principal axes.")
@click.option("--tolerance", type=click.FloatRange(min=0), default=None,
              help="Section cleaning tolerance in mesh units [default: 1e-6 x the "
                   "bounding-box diagonal].")
@_gripper_options(math.degrees(1e-4), "0.0057, i.e. 1e-4 rad")
@click.option("--npz", "npz_path", default=None, metavar="PATH.npz",
              help="Also write the 3D grasps as numpy arrays (pose, width, finger_points, "
                   "approach, closing, center, score, section, kind, axis_range).")
@_output_options
def mesh_cmd(part, origin, normal, heights, auto, tolerance, min_opening, max_opening,
             finger_length, mu, angle_tol, top, grasp_kind, npz_path, as_json, indent,
             plot_path, plot_top, debug, quiet) -> None:
    """Grasps of a 3D part (STL, OBJ, PLY, OFF, GLB/GLTF, 3MF) through cross-sections.

    Each closed section piece is analysed like a polygon; its grasps are
    lifted back to 3D with a 4x4 gripper pose (x: closing axis, z: approach
    from the palm toward the part, origin midway between the fingers where
    both touch the part)
    and the width.  For an extrusion the report says over which range along
    the axis the grasps hold.
    """
    if auto and (origin is not None or normal is not None or heights is not None):
        raise click.UsageError("--auto chooses the planes itself: give it without --origin, "
                               "--normal or --heights")
    hs = _heights(heights) if heights is not None else None
    if plot_path is not None:
        _plot_format(plot_path)
    out = _JsonOut("mesh", part, as_json, indent)
    with _guard(debug, out):
        _need("trimesh", "mesh", "convexrope mesh")
        from ..parts import mesh as slicing

        gripper = _gripper(min_opening, max_opening, finger_length, mu)
        mesh = slicing.load_mesh(part)
        if hs is not None:
            planes = slicing.parallel_planes(normal or (0.0, 0.0, 1.0), hs,
                                             origin or (0.0, 0.0, 0.0))
        elif origin is not None or normal is not None:
            if normal is None:
                raise click.UsageError("--origin needs --normal (or use --heights)")
            o = origin if origin is not None else mesh.bounds.mean(axis=0)
            planes = slicing.plane(o, normal)
        else:
            planes = "auto"
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", slicing.SectionWarning)
            res = slicing.analyse_mesh(
                mesh, planes, gripper=gripper, angle_tol=math.radians(angle_tol),
                kinds=_kinds(grasp_kind), top=top, tolerance=tolerance, name=part)
        _echo_warnings(res.warnings, quiet)
        if as_json:
            out.echo(res.to_dict())
        else:
            click.echo(mesh_table(res))
        if npz_path is not None:
            res.save_npz(npz_path)
            if not (quiet or _root_flag("quiet")):
                click.echo(f"note: wrote {npz_path}", err=True)
        if plot_path is not None:
            _need("matplotlib", "plot", "--plot")
            fig = slicing.figure(res, top=plot_top)
            fig.savefig(plot_path, format=_plot_format(plot_path))
            if not (quiet or _root_flag("quiet")):
                click.echo(f"note: wrote {plot_path}", err=True)


# -- image -----------------------------------------------------------------


def _threshold(text):
    if text is None or str(text).lower() == "otsu":
        return None
    try:
        t = float(text)
    except ValueError:
        raise click.BadParameter(f"expected 'otsu' or a fraction in [0, 1], got {text!r}",
                                 param_hint="--threshold") from None
    if not 0.0 <= t <= 1.0:
        raise click.BadParameter(f"the threshold is a fraction of full scale in [0, 1], got {t}",
                                 param_hint="--threshold")
    return t


def image_table(res) -> str:
    """Human-readable report of an :class:`~convexrope.parts.image.ImageAnalysis`."""
    seg = res.segmentation
    thr = "binary image" if seg["method"] == "binary" else (
        f"{seg['method']} threshold {_g(seg['threshold'])} of full scale")
    lines = [
        f"image: {res.source}: {res.shape[1]} x {res.shape[0]} pixels, segmented on "
        f"{seg['source']} ({thr}), object {seg['object']}",
        f"coordinates: x = column, y = row (y down), in {res.unit}"
        + ("" if res.scale == 1 else f" ({_g(res.scale)} {res.unit} per pixel)"),
    ]
    for c in res.contours:
        r = c.ropes
        lines.append("")
        lines.append(f"== contour {c.index}: {r.n} vertices (from {c.raw_points} contour "
                     f"points, tolerance {_g(c.tolerance)} px), {c.area_px} pixels, "
                     f"{c.holes} hole(s) ==")
        lines.append(f"visible {int(r.visible.sum())} of {r.n}"
                     + ("" if r.visible.all() else
                        f" (hidden: {' '.join(map(str, r.hidden.tolist()))})"))
        rows = []
        for k, g in enumerate(c.grasp_dicts, start=1):
            cx, cy = g["center"]
            ux, uy = g["approach"]
            ang = round(math.degrees(math.atan2(uy, ux)), 1) + 0.0
            rows.append([str(k), g["kind"], _g(g["width"]), f"({_g(cx)}, {_g(cy)})", f"{ang:.1f}",
                         _contact_text(g["contacts"][0]), _contact_text(g["contacts"][1]),
                         "yes" if g.get("force_closure") else "no",
                         f"{math.degrees(float(g.get('misalignment') or 0.0)):.2f}",
                         _g(g["score"])])
        lines.append(f"{len(rows)} grasp(s)")
        if rows:
            lines.append(_table(["#", "kind", "width", "center", "approach_deg", "contact A",
                                 "contact B", "FC", "misalign_deg", "score"], rows))
    return "\n".join(lines)


@click.command("image", context_settings=_CTX)
@click.argument("part", type=click.Path(dir_okay=False))
@click.option("--threshold", default=None, metavar="otsu|FRACTION",
              help="Grey-level threshold as a fraction of full scale [default: Otsu; a "
                   "binary image needs none].")
@click.option("--object", "object_side", type=click.Choice(["auto", "dark", "light"],
              case_sensitive=False), default="auto", show_default=True,
              help="Which side of the threshold is the part; auto: the side that covers "
                   "less of the image border.")
@click.option("--tolerance", type=click.FloatRange(min=0), default=1.0, show_default=True,
              help="Contour simplification tolerance in pixels (Douglas-Peucker, kept "
                   "simple).")
@click.option("--scale", type=click.FloatRange(min=0, min_open=True), default=None,
              help="Physical units per pixel; coordinates, widths and gripper dimensions "
                   "are then in those units [default: pixels].")
@click.option("--unit", default=None, help="Name of the unit of --scale, for reports.")
@click.option("--min-area", type=click.IntRange(min=1), default=16, show_default=True,
              help="Ignore pieces smaller than this many pixels.")
@click.option("--max-contours", type=click.IntRange(min=1), default=None,
              help="Analyse only the largest pieces.")
@_gripper_options(3.0)
@_output_options
def image_cmd(part, threshold, object_side, tolerance, scale, unit, min_area, max_contours,
              min_opening, max_opening, finger_length, mu, angle_tol, top, grasp_kind,
              as_json, indent, plot_path, plot_top, debug, quiet) -> None:
    """Grasps of the silhouette(s) in an image (PNG, JPEG, TIFF).

    The image is thresholded (Otsu by default), the outer contour of each
    piece traced by marching squares and simplified to --tolerance pixels,
    and each polygon analysed.  Coordinates: x = column, y = row (y down),
    times --scale.
    """
    t = _threshold(threshold)
    if plot_path is not None:
        _plot_format(plot_path)
    out = _JsonOut("image", part, as_json, indent)
    with _guard(debug, out):
        _need("skimage", "image", "convexrope image")
        from ..parts import image as images

        gripper = _gripper(min_opening, max_opening, finger_length, mu)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", images.ImageWarning)
            res = images.analyse_image(
                part, threshold=t, object=object_side.lower(), tolerance=tolerance,
                scale=scale, unit=unit, min_area=min_area, max_contours=max_contours,
                gripper=gripper, angle_tol=math.radians(angle_tol), kinds=_kinds(grasp_kind),
                top=top)
        _echo_warnings(res.warnings, quiet)
        if as_json:
            out.echo(res.to_dict())
        else:
            click.echo(image_table(res))
        if plot_path is not None:
            _need("matplotlib", "plot", "--plot")
            fig = images.figure(res, top=plot_top)
            fig.savefig(plot_path, format=_plot_format(plot_path))
            if not (quiet or _root_flag("quiet")):
                click.echo(f"note: wrote {plot_path}", err=True)
