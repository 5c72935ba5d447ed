"""``convexrope formats`` and ``convexrope convert``: the file formats."""

from __future__ import annotations

import click

from .. import io as cio
from ..core import ropes
from ..errors import InvalidPolygonError
from ..io import documents
from ..io.formats import FORMATS
from . import _common as common
from ._options import common_options, input_options, output_options
from ._output import JsonOut, Table, write_stdout_bytes

__all__ = ["convert_cmd", "formats_cmd"]


@click.command("formats", epilog=common.EPILOG)
@output_options("Print the list as JSON.", indent=False)
@common_options
def formats_cmd(as_json) -> None:
    """What can be read and written, and what each format needs."""
    info = cio.formats()
    if as_json:
        JsonOut("formats", as_json).echo(
            documents.document("formats", [], formats=info, units=cio.UNITS))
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
    click.echo("Output: --json (schema " + documents.SCHEMA_VERSION + ", "
               "convexrope/schema/" + documents.SCHEMA_FILE + ") and --csv for ropes and "
               "grasps; plot writes PNG, SVG or PDF; convert writes every format above.")


@click.command("convert", epilog=common.EPILOG)
@click.argument("file", required=False)
@click.option("-o", "--output", required=True,
              help="The file to write ('-' for standard output, with --to).")
@click.option("-t", "--to", "to_fmt", type=click.Choice(list(FORMATS), case_sensitive=False),
              default=None, help="Format to write [default: from the output name].")
@input_options
@common_options
def convert_cmd(file, output, to_fmt, inp) -> None:
    """Rewrite the polygons of FILE in another format (exact coordinates).

    Polygons that cannot be read are reported and left out.
    """
    with common.guard():
        if output == "-" and to_fmt is None:
            raise click.UsageError("writing to standard output needs --to FORMAT")
        res = common.load(file, inp)
        good = []
        for rec in res:
            if rec.error is not None:
                common.error(str(rec.error))
                continue
            if inp.validate:
                try:
                    ropes(rec.vertices)
                except InvalidPolygonError as exc:
                    common.error(f"{rec.name}: {exc}")
                    continue
            good.append(rec)
        if not good:
            return
        if output == "-":
            write_stdout_bytes(cio.dumps(good, to_fmt))
        else:
            used = cio.write(good, output, to_fmt)
            common.say(f"wrote {len(good)} polygon(s) to {output} ({used})")
