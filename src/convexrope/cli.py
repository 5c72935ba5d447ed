"""The ``convexrope`` command line.

One command group, one function per subcommand; ``--json`` output goes to
stdout so commands pipe.  Exit codes: 0 success, 1 invalid input, 2 usage.
"""

from __future__ import annotations

import json
import math
import sys

import click

from . import __version__
from ._validate import InvalidPolygonError
from .examples import EXAMPLES
from .io import read_xy
from .ropes import Ropes, ropes


def _fmt(v: float, nd: int = 3) -> str:
    if v != v:
        return "-"
    if math.isinf(v):
        return "inf"
    return f"{v:.{nd}f}"


def ropes_table(r: Ropes) -> str:
    """A human-readable table of a :class:`Ropes` result."""
    lines = [
        f"polygon: {r.n} vertices, input {'CCW' if r.input_ccw else 'CW'}, start vertex {r.start}",
        f"hull corners ({len(r.hull)}): {' '.join(map(str, r.hull.tolist()))}",
        f"visible: {int(r.visible.sum())} of {r.n}; hidden: "
        + (" ".join(map(str, r.hidden.tolist())) or "none"),
        "",
    ]
    head = (
        f"{'v':>4} {'x':>10} {'y':>10} {'vis':>3} {'ccw_src':>7} {'cw_src':>6} "
        f"{'arc_from':>8} {'arc_deg':>7} {'ccw_edge':>8} {'ccw_clear':>9} "
        f"{'cw_edge':>7} {'cw_clear':>9}"
    )
    lines.append(head)
    lines.append("-" * len(head))
    for j in range(r.n):
        x, y = r.vertices[j]
        if r.visible[j]:
            a0, a1 = r.arc_angles[j]
            arc = f"{math.degrees(a0):8.1f} {math.degrees(a1 - a0):7.1f}"
            cs, ws = r.ccw_shadow, r.cw_shadow
            sh = (
                f"{cs.edge[j]:>8} {_fmt(cs.clearance[j]):>9} "
                f"{ws.edge[j]:>7} {_fmt(ws.clearance[j]):>9}"
            )
            lines.append(
                f"{j:>4} {x:>10.4g} {y:>10.4g} {'yes':>3} {r.ccw_source[j]:>7} "
                f"{r.cw_source[j]:>6} {arc} {sh}"
            )
        else:
            lines.append(f"{j:>4} {x:>10.4g} {y:>10.4g} {'no':>3}")
    return "\n".join(lines)


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="convexrope")
def main() -> None:
    """Exact convex ropes, external visibility and reachable grasps of polygons."""


@main.command("ropes")
@click.argument("file", required=False)
@click.option("--json", "as_json", is_flag=True, help="Print the full result as JSON.")
@click.option(
    "--example",
    type=click.Choice(sorted(EXAMPLES)),
    default="bracket",
    show_default=True,
    help="Built-in part to analyse when no FILE is given.",
)
@click.option("--no-validate", is_flag=True, help="Skip the simplicity check (trusted input).")
def ropes_cmd(file: str | None, as_json: bool, example: str, no_validate: bool) -> None:
    """Hull, visible vertices, sources, free arcs, shadows and clearances.

    FILE holds one "x y" pair per line ('-' reads standard input); without
    FILE a built-in example part is analysed.
    """
    try:
        pts = read_xy(file) if file else EXAMPLES[example]
        r = ropes(pts, validate=not no_validate)
    except InvalidPolygonError as exc:
        click.echo(f"error: {exc}", err=True)
        sys.exit(1)
    if as_json:
        click.echo(json.dumps(r.to_dict()))
    else:
        click.echo(ropes_table(r))


if __name__ == "__main__":  # pragma: no cover
    main()
