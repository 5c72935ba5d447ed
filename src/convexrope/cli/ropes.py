"""``convexrope ropes``: hull, visibility, sources, free arcs, shadows."""

from __future__ import annotations

import functools
import math

import click
import numpy as np

from ..core import Ropes, ropes
from ..io import documents
from . import _common as common
from ._options import common_options, input_options, one_output, output_options
from ._output import (
    CHUNK_ROWS,
    FIXED_MAX,
    RICH_MAX_ROWS,
    JsonOut,
    Table,
    _use_rich,
    coordinate,
    csv_number,
    echo_lines,
    echo_results,
    fixed,
    write_pieces,
)

__all__ = ["ropes_cmd", "ropes_summary", "ropes_summary_text", "ropes_table",
           "ropes_vertex_table", "ropes_vertex_text", "vertex_csv_text", "vertex_details"]


def ropes_summary(r: Ropes) -> list[str]:
    """The polygon, its hull corners and its hidden vertices, as lines of text."""
    return [
        f"polygon: {r.n} vertices, input {'CCW' if r.input_ccw else 'CW'}, start vertex "
        f"{r.start}" + (f", {r.holes_ignored} hole(s) ignored" if r.holes_ignored else ""),
        f"hull corners ({len(r.hull)}): {' '.join(map(str, r.hull.tolist()))}",
        f"visible: {int(r.visible.sum())} of {r.n}; hidden: "
        + (" ".join(map(str, r.hidden.tolist())) or "none"),
    ]


def _ints_text(a, empty: str = ""):
    """The integers of ``a`` joined by spaces, in pieces (``empty`` for none)."""
    if len(a) == 0:
        yield empty
    for start in range(0, len(a), CHUNK_ROWS):
        yield (" " if start else "") + " ".join(map(str, a[start:start + CHUNK_ROWS].tolist()))


def ropes_summary_text(r: Ropes):
    """The lines of :func:`ropes_summary`, each with its line end, in pieces
    (a long hull or list of hidden vertices is never one string)."""
    yield (f"polygon: {r.n} vertices, input {'CCW' if r.input_ccw else 'CW'}, start vertex "
           f"{r.start}" + (f", {r.holes_ignored} hole(s) ignored" if r.holes_ignored else "")
           + "\n")
    yield f"hull corners ({len(r.hull)}): "
    yield from _ints_text(r.hull)
    yield f"\nvisible: {int(r.visible.sum())} of {r.n}; hidden: "
    yield from _ints_text(r.hidden, "none")
    yield "\n"


VERTEX_COLUMNS = ["v", "x", "y", "vis", "ccw_src", "cw_src", "arc_from", "arc_deg", "ccw_edge",
                  "ccw_clear", "cw_edge", "cw_clear"]
"""The columns of the per-vertex table (:func:`ropes_vertex_table`)."""

#: ``math.degrees`` is ``x * (180 / pi)`` with this very factor: the same
#: numbers elementwise.
_RAD2DEG = math.degrees(1.0)


def _int_width(a) -> int:
    return max(len(str(int(a.min()))), len(str(int(a.max())))) if len(a) else 0


def _point(v: float, nd: int) -> str:
    return f"{v:.{nd}f}"


def _fixed_width(a, nd: int, nan: str, fmt=fixed) -> int:
    """The longest ``fmt(v, nd)`` text (:func:`fixed` unless told) of ``a``
    (``nan`` for a NaN), from its extremes: of each sign, the largest and the
    smallest nonzero magnitude and the largest below :data:`FIXED_MAX` (a
    fixed-point text grows with the magnitude, an exponent-form one with the
    exponent's digits), zero or ``-0.0``, and the infinities."""
    a = np.asarray(a, dtype=float)
    if not len(a):
        return 0
    fin = a[np.isfinite(a)]
    pos, neg = fin[fin > 0], fin[fin < 0]
    cand = [v for v in (np.inf, -np.inf) if np.any(a == v)]
    for part in (pos, neg):
        mag = np.abs(part)
        if len(part):
            cand += [part[mag.argmin()], part[mag.argmax()]]
        below = part[mag < FIXED_MAX]
        if len(below):  # the longest fixed-point text, when larger ones go to exponents
            cand.append(below[np.abs(below).argmax()])
    if np.any(fin == 0):
        cand.append(-0.0 if np.any((fin == 0) & np.signbit(fin)) else 0.0)
    texts = [fmt(float(v), nd) for v in cand] + ([nan] if np.isnan(a).any() else [])
    return max(map(len, texts))


def _vertex_cells(r: Ropes, sl: slice):
    """The numbers of the table's rows ``sl``: visible, hull, degrees, clearances."""
    vis = np.asarray(r.visible[sl], dtype=bool)
    arc = np.asarray(r.arc_angles[sl], dtype=float)
    return (vis, arc[:, 0] * _RAD2DEG, (arc[:, 1] - arc[:, 0]) * _RAD2DEG,
            np.asarray(r.ccw_shadow.clearance[sl], dtype=float),
            np.asarray(r.cw_shadow.clearance[sl], dtype=float))


def _vertex_widths(r: Ropes, hb) -> list[int]:
    """The widths of the table's columns, chunk by chunk (as :class:`Table`
    measures its cells, without holding them)."""
    widths = [len(c) for c in VERTEX_COLUMNS]
    if r.n:
        widths[0] = max(widths[0], len(str(r.n - 1)))
    for start in range(0, r.n, CHUNK_ROWS):
        sl = slice(start, start + CHUNK_ROWS)
        vis, a0, aw, ccl, wcl = _vertex_cells(r, sl)
        h = hb[sl]
        words = ((["hull"] if (vis & h).any() else []) + (["yes"] if (vis & ~h).any() else [])
                 + (["no"] if not vis.all() else []))
        w = [0, max(len(f"{x:.4g}") for x in r.vertices[sl, 0].tolist()),
             max(len(f"{y:.4g}") for y in r.vertices[sl, 1].tolist()), max(map(len, words)),
             _int_width(r.ccw_source[sl][vis]), _int_width(r.cw_source[sl][vis]),
             _fixed_width(a0[vis], 1, "nan", _point), _fixed_width(aw[vis], 1, "nan", _point),
             _int_width(r.ccw_shadow.edge[sl][vis]), _fixed_width(ccl[vis], 3, "-"),
             _int_width(r.cw_shadow.edge[sl][vis]), _fixed_width(wcl[vis], 3, "-")]
        if not vis.all():
            w[4:] = [max(x, 1) for x in w[4:]]
        widths = [max(a, b) for a, b in zip(widths, w, strict=True)]
    return widths


def ropes_vertex_text(r: Ropes, gap: str = " "):
    """The text of :func:`ropes_vertex_table` (``.text()`` and a line end)
    in pieces of :data:`CHUNK_ROWS` rows: the column widths come from the
    arrays first, then the rows are formatted chunk by chunk."""
    hb = np.zeros(r.n, dtype=bool)
    hb[r.hull_boundary] = True
    cs, ws = r.ccw_shadow, r.cw_shadow
    widths = _vertex_widths(r, hb)
    head = gap.join(c.rjust(w) for c, w in zip(VERTEX_COLUMNS, widths, strict=True)).rstrip()
    yield head + "\n" + "-" * len(head) + "\n"
    row = gap.join(f"%{w}s" for w in widths)
    hrow = (gap.join(f"%{w}s" for w in widths[:3]) + gap
            + gap.join(c.rjust(w) for c, w in zip(["no"] + ["-"] * 8, widths[3:], strict=True)))
    for start in range(0, r.n, CHUNK_ROWS):
        stop = min(start + CHUNK_ROWS, r.n)
        sl = slice(start, stop)
        v, a0, aw, ccl, wcl = _vertex_cells(r, sl)
        xs = [f"{x:.4g}" for x in r.vertices[sl, 0].tolist()]
        ys = [f"{y:.4g}" for y in r.vertices[sl, 1].tolist()]
        lines = [hrow % c for c in zip(range(start, stop), xs, ys, strict=True)]
        iv = np.flatnonzero(v)
        if len(iv):
            g = iv + start
            il = iv.tolist()
            cells = zip(
                g.tolist(), [xs[i] for i in il], [ys[i] for i in il],
                np.where(hb[g], "hull", "yes").tolist(), r.ccw_source[g].tolist(),
                r.cw_source[g].tolist(), [f"{d:.1f}" for d in a0[iv].tolist()],
                [f"{d:.1f}" for d in aw[iv].tolist()], cs.edge[g].tolist(),
                [fixed(c) for c in ccl[iv].tolist()], ws.edge[g].tolist(),
                [fixed(c) for c in wcl[iv].tolist()], strict=True)
            for i, c in zip(iv.tolist(), cells, strict=True):
                lines[i] = row % c
        yield "\n".join([line.rstrip() for line in lines]) + "\n"


def ropes_vertex_table(r: Ropes, title=None) -> Table:
    """The per-vertex table: position, visibility, sources, free arc, and per
    sense the shadowed edge and clearance (for a long table
    :func:`ropes_vertex_text` gives its text without building it)."""
    t = Table(VERTEX_COLUMNS, title=title)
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


def _csv_numbers(a) -> list[str]:
    """:func:`csv_number` of each of ``a``, vectorised."""
    a = np.asarray(a, dtype=float)
    if not len(a):
        return []
    out = documents.Column(a, "number")._compact(a).split(", ")  # repr of each; NaN: fixed below
    odd = ~np.isfinite(a)
    odd[~odd] = a[~odd] == np.floor(a[~odd])  # integers: without ".0"
    for i in np.flatnonzero(odd).tolist():
        out[i] = csv_number(a[i])
    return out


def vertex_csv_text(k: int, r: Ropes):
    """The :data:`VERTEX_CSV` rows of polygon ``k`` as CSV text (what
    :func:`vertex_csv_rows` gives), by :data:`CHUNK_ROWS` rows."""
    hb = np.zeros(r.n, dtype=bool)
    hb[r.hull_boundary] = True
    vis = np.asarray(r.visible, dtype=bool)
    arc = np.asarray(r.arc_angles, dtype=float)
    sk = str(k)
    for start in range(0, r.n, CHUNK_ROWS):
        sl = slice(start, min(start + CHUNK_ROWS, r.n))
        v = vis[sl]
        m = len(v)
        a0, a1 = arc[sl, 0], arc[sl, 1]
        start_deg = _csv_numbers(a0 * _RAD2DEG)
        width_deg = _csv_numbers((a1 - a0) * _RAD2DEG)
        for i in np.flatnonzero(~v).tolist():
            start_deg[i] = width_deg[i] = ""
        cols = [[sk] * m, list(map(str, range(sl.start, sl.stop))),
                _csv_numbers(r.vertices[sl, 0]), _csv_numbers(r.vertices[sl, 1]),
                np.where(v, "1", "0").tolist(), np.where(hb[sl], "1", "0").tolist(),
                list(map(str, r.ccw_source[sl].tolist())),
                list(map(str, r.cw_source[sl].tolist())), start_deg, width_deg]
        for sh in (r.ccw_shadow, r.cw_shadow):
            cols += [list(map(str, sh.edge[sl].tolist())), list(map(str, sh.vertex[sl].tolist())),
                     _csv_numbers(sh.point[sl, 0]), _csv_numbers(sh.point[sl, 1]),
                     _csv_numbers(np.asarray(sh.clearance[sl], dtype=float))]
        yield "\n".join(map(",".join, zip(*cols, strict=True))) + "\n"


def vertex_csv_rows(k: int, r: Ropes):
    """The :data:`VERTEX_CSV` rows of polygon ``k`` (cells; ``ropes --csv``
    prints :func:`vertex_csv_text`, the same rows as text)."""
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
            if r.n <= RICH_MAX_ROWS and _use_rich():
                echo_lines(ropes_summary(r))
                click.echo("")
                ropes_vertex_table(r).echo()
            else:  # streamed: the same text as the table's, by chunks of rows
                if r.n >= common.PROGRESS_MIN_VERTICES:
                    common.say(f"note: writing the table of {r.n:,} vertices")
                write_pieces(_text_pieces(r))
            for j in vertices:
                click.echo("")
                echo_lines(vertex_details(r, j))

        echo_results(res, results, out, as_csv, polygon=lambda r: r.vertices,
                     record=functools.partial(documents.ropes_record, lazy=True),
                     csv_header=VERTEX_CSV, csv_rows=vertex_csv_rows,
                     csv_chunks=vertex_csv_text, text=text)


def _text_pieces(r: Ropes):
    yield from ropes_summary_text(r)
    yield "\n"
    yield from ropes_vertex_text(r)
