"""``convexrope plot``: the paper's figures for any polygon."""

from __future__ import annotations

import io
import os

import click

from .. import io as cio
from .. import plotting
from ..core import ropes
from ..grasp import grasps
from . import _common as common
from ._options import common_options, gripper_options, input_options, parse_size
from ._output import image_format as format_of
from ._output import write_stdout_bytes

__all__ = ["plot_cmd"]

PLOT_KINDS = ["polygon", "ccw-tree", "cw-tree", "trees", "vertex", "arcs", "grasps", "all"]


def _outputs(output: str, n: int) -> list[str]:
    """The image names of ``n`` figures: OUT-0.png, OUT-1.png, ... for several."""
    if n == 1 or output == "-":
        return [output] * n
    root, ext = os.path.splitext(output)
    return [f"{root}-{k}{ext}" for k in range(n)]


@click.command("plot", epilog=common.EPILOG)
@click.argument("file", required=False)
@click.option("-o", "--output", required=True, metavar="OUT.png|svg|pdf",
              help="The image to write ('-' for standard output with --image-format). "
                   "With several polygons, OUT-0.png, OUT-1.png, ...")
@click.option("-k", "--kind", "kinds", type=click.Choice(PLOT_KINDS, case_sensitive=False),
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
@input_options
@gripper_options(kind_flag="--grasp-kind")
@common_options
def plot_cmd(file, output, kinds, vertex, polygon_index, size, dpi, labels, title,
             image_format, inp, grip) -> None:
    """Draw the paper's figures for any polygon.

    Prints the name of each image written.
    """
    size_in = parse_size(size)
    imgfmt = format_of(output, "-o", image_format, "--image-format")
    with common.guard():
        kinds = plotting.expand_kinds(list(kinds) or ["polygon"])
        gripper = grip.gripper() if "grasps" in kinds else None
        res = common.load(file, inp)
        recs = list(res)
        if polygon_index is not None:
            if polygon_index >= len(recs):
                raise click.BadParameter(f"the file has {len(recs)} polygon(s)",
                                         param_hint="--polygon")
            recs = [recs[polygon_index]]
        res = cio.ReadResult(recs, res.format, res.source)

        def draw(rec):
            r = ropes(rec.vertices, validate=inp.validate)
            common.check_vertex(vertex, r.n, rec.name)
            gs = grasps(r, gripper, **grip.search()) if gripper is not None else None
            return plotting.figure(r, kinds, vertex=vertex, grasps=gs, top=grip.top or 3,
                                   labels="auto" if labels is None else labels,
                                   size=size_in, dpi=dpi, title=title)

        figs = common.analyse(res, draw, "drawing")
        for (_rec, fig, _), name in zip(figs, _outputs(output, len(figs)), strict=True):
            if fig is None:
                continue
            if name == "-":
                buf = io.BytesIO()
                plotting.save(fig, buf, format=imgfmt)
                write_stdout_bytes(buf.getvalue())
            else:
                plotting.save(fig, name, format=imgfmt)
                click.echo(name)
