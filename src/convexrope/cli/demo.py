"""``convexrope demo``: built-in parts, their ropes, best grasps and a figure."""

from __future__ import annotations

import click

from .. import plotting
from ..core import ropes
from ..errors import MissingDependencyError
from ..examples import DEMO_PARTS
from ..grasp import Gripper, grasps
from ..io import documents
from ..io.formats import PolygonRecord
from . import _common as common
from ._options import common_options, output_options
from ._output import JsonOut, echo_lines
from .grasps import grasps_table
from .ropes import ropes_summary

__all__ = ["demo_cmd"]


@click.command("demo", epilog=common.EPILOG)
@click.option("--part", "part_names", type=click.Choice(sorted(common.BUILTIN)), multiple=True,
              help="Built-in part(s) to analyse [default: " + ", ".join(DEMO_PARTS) + "].")
@click.option("-o", "--output", default="convexrope-demo.png", show_default=True,
              help="The figure to write (.png, .svg or .pdf).")
@click.option("--no-figure", is_flag=True, help="Do not write the figure.")
@click.option("--top", type=click.IntRange(min=1), default=5, show_default=True,
              help="How many grasps to list per part.")
@output_options("Print the results as JSON.", indent=None)
@click.option("--dpi", type=click.IntRange(min=10, max=2400), default=100, show_default=True)
@common_options
def demo_cmd(part_names, output, no_figure, top, as_json, indent, dpi) -> None:
    """Analyse built-in parts: ropes, best grasps, and a figure.

    The default parts are a yoke whose best grasps touch each jaw at two
    vertices not joined by an edge (virtual surfaces, Fig. 1) and which has
    a pocket with hidden vertices, and a hook whose tip hides part of its
    bowl.
    """
    names = list(part_names) or list(DEMO_PARTS)
    with common.guard():
        common.compile_notice()
        gripper = Gripper()
        rs = {n: ropes(common.BUILTIN[n]) for n in names}
        gs = {n: grasps(rs[n], gripper, top=top) for n in names}
        fig_path = None
        if not no_figure:
            try:
                fig = plotting.demo_figure(rs, gs, dpi=dpi)
            except MissingDependencyError as exc:
                common.say(f"note: no figure: {exc}")
            else:
                plotting.save(fig, output)
                fig_path = output
        if as_json:
            out = []
            for k, n in enumerate(names):
                rec = PolygonRecord(rs[n].vertices, name=f"example {n!r}",
                                    source=f"<example {n}>", index=k,
                                    properties={"example": n})
                d = documents.result_base(rec, fmt="builtin")
                d["ropes"] = documents.ropes_record(rs[n])
                d["tol"] = documents.number(gs[n].tol)
                d["grasps"] = documents.grasp_records(gs[n])
                out.append(d)
            JsonOut("demo", as_json, indent).echo(documents.document(
                "demo", out, gripper=documents.gripper_record(gripper),
                options={"top": top}, figure=fig_path))
            return
        for k, n in enumerate(names):
            if k:
                click.echo("")
            r = rs[n]
            click.echo(f"== {n} ({r.n} vertices) ==")
            echo_lines(ropes_summary(r))
            virt = sum(1 for g in gs[n] if all(c.surface == "virtual" for c in g.contacts))
            click.echo(f"best {len(gs[n])} grasps ({virt} on two virtual surfaces):")
            if len(gs[n]):
                grasps_table(gs[n]).echo()
        if fig_path:
            click.echo("")
            click.echo(f"figure written to {fig_path}")
