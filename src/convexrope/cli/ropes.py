"""``convexrope ropes``: hull, visibility, sources, free arcs, shadows."""

from __future__ import annotations

import math

import click

from ..core import Ropes, ropes
from ..io import documents
from . import _common as common
from ._options import common_options, input_options, one_output, output_options
from ._output import JsonOut, Table, coordinate, csv_number, echo_lines, echo_results, fixed

__all__ = ["ropes_cmd", "ropes_summary", "ropes_table", "ropes_vertex_table", "vertex_details"]


def ropes_summary(r: Ropes) -> list[str]:
    """The polygon, its hull corners and its hidden vertices, as lines of text."""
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
                  cs.edge[j], fixed(cs.clearance[j]), ws.edge[j], fixed(ws.clearance[j]))
        else:
            t.add(j, f"{x:.4g}", f"{y:.4g}", "no", *["-"] * 8)
    return t


def ropes_table(r: Ropes) -> str:
    """A human-readable table of a :class:`~convexrope.Ropes` result."""
    return "\n".join([*ropes_summary(r), "", ropes_vertex_table(r).text()])


def vertex_details(r: Ropes, j: int) -> list[str]:
    """What the paper constructs for vertex ``j``, as lines of text."""
    j = r._check_vertex(j)
    x, y = r.vertices[j]
    lines = [f"vertex {j} at ({coordinate(x)}, {coordinate(y)}):"]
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
            what = (f"meets {hit} at ({coordinate(px)}, {coordinate(py)}); clearance "
                    f"{fixed(c, 4)}")
        lines.append(f"  {(sense + ' shadow:'):<15}ray from {src} through {j} {what}")
    return lines


VERTEX_CSV = ["polygon", "vertex", "x", "y", "visible", "hull", "ccw_source", "cw_source",
              "arc_start_deg", "arc_width_deg", "ccw_shadow_edge", "ccw_shadow_vertex",
              "ccw_shadow_x", "ccw_shadow_y", "ccw_clearance", "cw_shadow_edge",
              "cw_shadow_vertex", "cw_shadow_x", "cw_shadow_y", "cw_clearance"]
"""The columns of ``ropes --csv``, one row per vertex."""


def vertex_csv_rows(k: int, r: Ropes):
    """The :data:`VERTEX_CSV` rows of polygon ``k``."""
    hb = set(r.hull_boundary.tolist())
    for j in range(r.n):
        vis = bool(r.visible[j])
        a0, a1 = r.arc_angles[j]
        row = [k, j, csv_number(r.vertices[j, 0]), csv_number(r.vertices[j, 1]), int(vis),
               int(j in hb), r.ccw_source[j], r.cw_source[j],
               csv_number(math.degrees(a0)) if vis else "",
               csv_number(math.degrees(a1 - a0)) if vis else ""]
        for sh in (r.ccw_shadow, r.cw_shadow):
            row += [sh.edge[j], sh.vertex[j], csv_number(sh.point[j, 0]),
                    csv_number(sh.point[j, 1]), csv_number(sh.clearance[j])]
        yield row


@click.command("ropes", epilog=common.EPILOG)
@click.argument("file", required=False)
@input_options
@output_options("Print the full result as JSON.", "Print the per-vertex table as CSV.")
@click.option("--vertex", "vertices", type=int, multiple=True, metavar="J",
              help="Also print vertex J's ropes, cardioid hull, free arc and shadows "
                   "(repeatable).")
@common_options
def ropes_cmd(file, inp, as_json, as_csv, indent, vertices) -> None:
    """Hull, visible vertices, both sources, free arcs, shadows and clearances.

    FILE is a polygon file in any supported format ('-' reads standard
    input); without FILE a built-in example part is analysed.  A file with
    several polygons gives one table (or JSON result) per polygon.
    """
    one_output(as_json, as_csv)
    out = JsonOut("ropes", as_json, indent, source=file)
    with common.guard(out):
        res = common.load(file, inp)
        results = common.analyse(res, lambda rec: ropes(rec.vertices, validate=inp.validate))
        for rec, r, _ in results:
            for j in vertices:
                if r is not None:
                    common.check_vertex(j, r.n, rec.name)
        titled = len(results) > 1 or res.format != "builtin"

        def text(rec, r):
            if titled:
                click.echo(f"== {rec.name} ==")
            echo_lines(ropes_summary(r))
            click.echo("")
            ropes_vertex_table(r).echo()
            for j in vertices:
                click.echo("")
                echo_lines(vertex_details(r, j))

        echo_results(res, results, out, as_csv, polygon=lambda r: r.vertices,
                     record=documents.ropes_record, csv_header=VERTEX_CSV,
                     csv_rows=vertex_csv_rows, text=text)
