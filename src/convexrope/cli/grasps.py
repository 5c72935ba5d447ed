"""``convexrope grasps``: reachable parallel-jaw grasps, best first."""

from __future__ import annotations

import math

import click

from ..core import ropes
from ..grasp import Grasps, grasps
from ..io import documents
from . import _common as common
from ._options import (
    common_options,
    gripper_options,
    input_options,
    one_output,
    output_options,
)
from ._output import JsonOut, Table, contact_text, csv_number, echo_results, fixed

__all__ = ["GRASP_CSV", "grasp_csv_rows", "grasps_cmd", "grasps_table"]


def grasps_table(gs, title=None) -> Table:
    """The grasps of a :class:`~convexrope.grasp.Grasps` (or any iterable of
    :class:`~convexrope.grasp.Grasp`), best first, one row each."""
    t = Table(["#", "kind", "width", "center", "approach", "contact A", "contact B", "FC",
               "score"], title=title, align=["r", "l", "r", "l", "r", "l", "l", "l", "r"])
    for k, g in enumerate(gs, start=1):
        cx, cy = g.center
        ux, uy = g.approach
        ang = math.degrees(math.atan2(uy, ux))
        t.add(k, g.kind, fixed(g.width), f"({cx:.4g}, {cy:.4g})", f"{ang:.1f}",
              contact_text(g.contacts[0]), contact_text(g.contacts[1]),
              "yes" if g.force_closure else "no", fixed(g.score))
    return t


GRASP_CSV = ["polygon", "rank", "kind", "score", "width", "center_x", "center_y",
             "approach_x", "approach_y", "closing_x", "closing_y", "theta", "depth_min",
             "depth_max", "overlap", "force_closure", "centroid_offset", "width_margin",
             "misalignment", "a_vertices", "a_surface", "a_sense", "b_vertices",
             "b_surface", "b_sense", "merged", "placement", "tol"]
"""The columns of ``grasps --csv``, one row per grasp."""


def grasp_csv_rows(k: int, gs: Grasps):
    """The :data:`GRASP_CSV` rows of the grasps of polygon ``k``."""
    for rank, g in enumerate(gs, start=1):
        numbers = (g.score, g.width, *g.center, *g.approach, *g.closing, g.pose[2], *g.depth,
                   g.overlap)
        row = [k, rank, g.kind, *map(csv_number, numbers), int(bool(g.force_closure)),
               *map(csv_number, (g.centroid_offset, g.width_margin, g.misalignment))]
        for c in g.contacts:
            row += [" ".join(str(v) for v in c.vertices), c.surface, c.sense]
        yield row + [g.merged, g.placement, csv_number(gs.tol)]


@click.command("grasps", epilog=common.EPILOG)
@click.argument("file", required=False)
@input_options
@gripper_options()
@click.option("--tol", type=click.FloatRange(min=0), default=None,
              help="Length tolerance of the coordinates, in the polygon's units (after "
                   "--scale) [default: the reader's: the flattening tolerance of a polygon "
                   "with curves, else 0].")
@output_options("Print the grasps as JSON.", "Print the grasps as CSV.")
@common_options
def grasps_cmd(file, inp, grip, tol, as_json, as_csv, indent) -> None:
    """Reachable parallel-jaw grasps, best first.

    Squeeze grasps close the jaws on the part; expansion grasps open them
    inside a pocket.  Contacts are real edges, virtual surfaces (two
    vertices a straight finger touches at once) or single vertices.
    """
    one_output(as_json, as_csv)
    out = JsonOut("grasps", as_json, indent, source=file)
    with common.guard(out):
        gripper = grip.gripper()
        out.extra.update(gripper=documents.gripper_record(gripper),
                         options=documents.jsonable(grip.record()))
        res = common.load(file, inp)
        search = grip.search(grip.top)
        results = common.analyse(res, lambda rec: grasps(
            ropes(rec.vertices, validate=inp.validate), gripper,
            tol=rec.tol if tol is None else tol, **search))

        def text(rec, gs):
            click.echo(f"== {rec.name}: {len(gs)} grasp{'s' if len(gs) != 1 else ''} "
                       f"(tol {gs.tol:g}) ==")
            if len(gs):
                grasps_table(gs).echo()

        echo_results(res, results, out, as_csv, polygon=lambda gs: gs.ropes.vertices,
                     record=documents.grasp_records, csv_header=GRASP_CSV,
                     csv_rows=grasp_csv_rows, text=text)
