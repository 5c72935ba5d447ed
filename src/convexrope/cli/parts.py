"""The ``convexrope mesh`` and ``convexrope image`` subcommands.

Plain click commands (:data:`mesh_cmd`, :data:`image_cmd`), registered into
the ``convexrope`` group; they also run on their own
(``click.testing.CliRunner().invoke(mesh_cmd, [...])``).

Output: a table on standard output, or with ``--json`` one JSON document of
the versioned schema (``convexrope/schema/convexrope.schema.json``, ``"kind":
"mesh"`` or ``"image"``; for a part that cannot be analysed, a document with
only ``source`` and ``error``); warnings and notes go to standard error.
Exit codes as for the other commands (:mod:`convexrope.cli._common`): 0
success, 1 invalid input (a file that cannot be read, a mesh with no usable
section, an image with no object), 2 usage error (bad option, optional
extra not installed).  No traceback unless ``--debug``.

Angles on the command line are in degrees (``--angle-tol``), as for
``convexrope grasps``.
"""

from __future__ import annotations

import math
import warnings

import click

from .. import plotting
from ..errors import ImageWarning, SectionWarning, require
from . import _common as common
from ._options import apply, common_options, gripper_options, output_options
from ._output import JsonOut, Table, contact_text, image_format, short, vector

__all__ = ["image_cmd", "mesh_cmd"]


def _part_options(f):
    """``--json``, ``--indent``, ``--plot``, ``--plot-top``, ``-q``, ``--debug``."""
    f = common_options(f, quiet_help="No warnings or notes on standard error.")
    f = apply(f, [
        click.option("--plot", "plot_path", default=None, metavar="PATH.png|svg|pdf",
                     help="Write a figure of the grasps."),
        click.option("--plot-top", type=click.IntRange(min=0), default=3, show_default=True,
                     help="Grasps drawn in the figure."),
    ])
    return output_options("Print the result as JSON.")(f)


def _part_gripper_options(angle_default: float, angle_shown: str | bool = True):
    """The gripper options of ``mesh`` and ``image``: any angle tolerance, its
    own default, ``--top`` per section or contour."""
    return gripper_options(angle_default=angle_default, angle_shown=angle_shown,
                           angle_max=None, reverse=False,
                           top_help="Keep only the K best grasps of each section or contour.")


def _write_figure(draw, analysis, path: str, top: int) -> None:
    """Write ``draw(analysis, top=top)`` (a figure of :mod:`convexrope.plotting`)
    to ``path`` (``--plot``)."""
    require("matplotlib", "plot", "--plot")
    draw(analysis, top=top).savefig(path, format=image_format(path, "--plot"))
    common.say(f"note: wrote {path}")


def _grasp_lines(columns: list[str], rows, tol: float) -> list[str]:
    """The grasps of a section or contour: how many, under which length
    tolerance, and their table."""
    t = Table(columns, align=["l"] * len(columns), gap="  ", rule="columns")
    for row in rows:
        t.add(*row)
    return [f"{len(t.rows)} grasp(s), tol {short(tol)}"] + ([t.text()] if t.rows else [])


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
        f"{'closed' if info['watertight'] else 'open'}; bounds {vector(info['bounds'][0])} "
        f"to {vector(info['bounds'][1])}",
    ]
    if res.extrusion is not None:
        e = res.extrusion
        lines.append(f"extrusion: axis {vector(e.axis)}, from {short(e.start)} to "
                     f"{short(e.end)} (length {short(e.length)}), cross-section area "
                     f"{short(e.cap_area)}")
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
        lines.append(f"plane origin {vector(p.origin)}, u {vector(p.u)}, v {vector(p.v)}, "
                     f"normal {vector(p.normal)}")
        lines.append(f"polygon: {r.n} vertices, {len(s.piece.holes)} hole(s), area "
                     f"{short(s.piece.area)}; visible {int(r.visible.sum())} of {r.n}"
                     + ("" if r.visible.all() else
                        f" (hidden: {' '.join(map(str, r.hidden.tolist()))})"))
        if s.extrusion is not None:
            lines.append(f"every grasp holds along the axis from {short(s.extrusion.start)} "
                         f"to {short(s.extrusion.end)}")
        rows = []
        for k, g in enumerate(s.grasps3d, start=1):
            a, b = g.planar.contacts
            rows.append([k, g.kind, short(g.width), vector(g.center), vector(g.approach, 3),
                         vector(g.closing, 3), contact_text(a, sense=False),
                         contact_text(b, sense=False),
                         "yes" if g.planar.force_closure else "no", short(g.score)])
        lines += _grasp_lines(["#", "kind", "width", "center", "approach", "closing",
                               "contact A", "contact B", "FC", "score"], rows, s.grasps.tol)
    return "\n".join(lines)


@click.command("mesh", context_settings=common.CONTEXT_SETTINGS)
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
@_part_gripper_options(math.degrees(1e-4), "0.0057, i.e. 1e-4 rad")
@click.option("--npz", "npz_path", default=None, metavar="PATH.npz",
              help="Also write the 3D grasps as numpy arrays (pose, width, finger_points, "
                   "approach, closing, center, score, section, kind, axis_range).")
@_part_options
def mesh_cmd(part, origin, normal, heights, auto, tolerance, grip, npz_path, as_json, indent,
             plot_path, plot_top) -> None:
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
        image_format(plot_path, "--plot")
    out = JsonOut("mesh", as_json, indent, source=part)
    with common.guard(out, usage=common.PART_USAGE_ERRORS, invalid=common.PART_INPUT_ERRORS):
        common.compile_notice()
        require("trimesh", "mesh", "convexrope mesh")
        from ..parts import mesh as slicing

        gripper = grip.gripper()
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
            warnings.simplefilter("ignore", SectionWarning)
            res = slicing.analyse_mesh(
                mesh, planes, gripper=gripper, angle_tol=grip.angle_tol_rad,
                kinds=grip.kinds, top=grip.top, tolerance=tolerance, name=part)
        common.warn(res.warnings)
        if as_json:
            out.echo(res.to_dict())
        else:
            click.echo(mesh_table(res))
        if npz_path is not None:
            res.save_npz(npz_path)
            common.say(f"note: wrote {npz_path}")
        if plot_path is not None:
            _write_figure(plotting.mesh_figure, res, plot_path, plot_top)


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
        f"{seg['method']} threshold {short(seg['threshold'])} of full scale")
    lines = [
        f"image: {res.source}: {res.shape[1]} x {res.shape[0]} pixels, segmented on "
        f"{seg['source']} ({thr}), object {seg['object']}"
        + (f" ({seg['reason']})" if "alpha" in seg.get("reason", "") else ""),
        f"coordinates: x = column, y = row (y down), in {res.unit}"
        + ("" if res.scale == 1 else f" ({short(res.scale)} {res.unit} per pixel)"),
    ]
    for c in res.contours:
        r = c.ropes
        lines.append("")
        lines.append(f"== contour {c.index}: {r.n} vertices (from {c.raw_points} contour "
                     f"points, tolerance {short(c.tolerance)} px), {c.area_px} pixels, "
                     f"{c.holes} hole(s) ==")
        lines.append(f"visible {int(r.visible.sum())} of {r.n}"
                     + ("" if r.visible.all() else
                        f" (hidden: {' '.join(map(str, r.hidden.tolist()))})"))
        rows = []
        for k, g in enumerate(c.grasps, start=1):
            cx, cy = g.center
            ux, uy = g.approach
            ang = round(math.degrees(math.atan2(uy, ux)), 1) + 0.0
            a, b = g.contacts
            rows.append([k, g.kind, short(g.width), f"({short(cx)}, {short(cy)})", f"{ang:.1f}",
                         contact_text(a, sense=False), contact_text(b, sense=False),
                         "yes" if g.force_closure else "no",
                         f"{math.degrees(g.misalignment):.2f}", short(g.score)])
        lines += _grasp_lines(["#", "kind", "width", "center", "approach_deg", "contact A",
                               "contact B", "FC", "misalign_deg", "score"], rows, c.grasps.tol)
    return "\n".join(lines)


@click.command("image", context_settings=common.CONTEXT_SETTINGS)
@click.argument("part", type=click.Path(dir_okay=False))
@click.option("--threshold", default=None, metavar="otsu|FRACTION",
              help="Grey-level threshold as a fraction of full scale [default: Otsu; a "
                   "binary image needs none].")
@click.option("--object", "object_side", type=click.Choice(["auto", "dark", "light"],
              case_sensitive=False), default="auto", show_default=True,
              help="Which side of the threshold is the part; auto: the side that covers "
                   "less of the image border (on alpha: the opaque side).")
@click.option("--alpha", "alpha", type=click.Choice(["auto", "use", "ignore"],
              case_sensitive=False), default="auto", show_default=True,
              help="Segment the alpha channel: auto uses it only when it cuts an object out "
                   "of a transparent background.")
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
@_part_gripper_options(3.0)
@_part_options
def image_cmd(part, threshold, object_side, alpha, tolerance, scale, unit, min_area,
              max_contours, grip, as_json, indent, plot_path, plot_top) -> None:
    """Grasps of the silhouette(s) in an image (PNG, JPEG, TIFF).

    The image is thresholded (Otsu by default), the outer contour of each
    piece traced by marching squares and simplified to --tolerance pixels,
    and each polygon analysed.  Coordinates: x = column, y = row (y down),
    times --scale.
    """
    t = _threshold(threshold)
    if plot_path is not None:
        image_format(plot_path, "--plot")
    out = JsonOut("image", as_json, indent, source=part)
    with common.guard(out, usage=common.PART_USAGE_ERRORS, invalid=common.PART_INPUT_ERRORS):
        common.compile_notice()
        require("skimage", "image", "convexrope image", "scikit-image")
        from ..parts import image as images

        gripper = grip.gripper()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ImageWarning)
            res = images.analyse_image(
                part, threshold=t, object=object_side.lower(), alpha=alpha.lower(),
                tolerance=tolerance,
                scale=scale, unit=unit, min_area=min_area, max_contours=max_contours,
                gripper=gripper, angle_tol=grip.angle_tol_rad, kinds=grip.kinds, top=grip.top)
        common.warn(res.warnings)
        if as_json:
            out.echo(res.to_dict())
        else:
            click.echo(image_table(res))
        if plot_path is not None:
            _write_figure(plotting.image_figure, res, plot_path, plot_top)
