"""``convexrope batch``: many parts into Parquet tables, on Dask.

Output: the tables under ``--out`` (see :mod:`convexrope.batch`), a summary
on standard output (with ``--json`` the ``batch`` document that is also
``DIR/manifest.json``), a progress bar on standard error.  Exit codes: 0
every part analysed; 1 some parts are error rows (the others are written),
or the inputs cannot be listed; 2 usage error (bad option, the ``batch``
extra missing, an output directory holding another run).
"""

from __future__ import annotations

import math
import sys

import click

from .. import io as cio
from ..io import documents
from ..io.formats import FORMATS
from . import _common as common
from ._options import apply, common_options, gripper_options, output_options

__all__ = ["batch_cmd"]

_OPTIONS = [
    click.option("-o", "--out", "out", required=True, metavar="DIR",
                 help="Output directory (created; a rerun into it resumes)."),
    click.option("--no-grasps", is_flag=True,
                 help="Convex ropes and external visibility only: no grasp planning."),
    click.option("--vertices", is_flag=True,
                 help="Also write the per-vertex ropes table (visible, sources, arcs, "
                      "clearances)."),
    click.option("--chunk-size", type=click.IntRange(min=1), default=256, show_default=True,
                 help="Items (files or table rows) per partition."),
    click.option("--scheduler", default=None, metavar="ADDRESS",
                 help="Dask scheduler to run on (tcp://host:8786); 'local' forces a local "
                      "cluster, 'none' this process [default: this process for small jobs, "
                      "else a local cluster]."),
    click.option("--workers", type=click.IntRange(min=1), default=None,
                 help="Worker processes of the local cluster [default: one per core]."),
    click.option("--max-partitions", type=click.IntRange(min=1), default=None, metavar="N",
                 help="Stop after writing N partitions (a rerun resumes)."),
    click.option("--overwrite", is_flag=True, help="Delete an earlier run in DIR first."),
    click.option("--geometry-column", default=None, metavar="NAME",
                 help="The WKB column of tables [default: GeoParquet's primary column, else "
                      "geometry, geom or wkb]."),
    click.option("--id-column", default=None, metavar="NAME",
                 help="A column of tables naming each row (kept in the properties)."),
    click.option("--no-validate", is_flag=True,
                 help="Skip the simplicity check (trusted input)."),
    click.option("--tolerance", type=click.FloatRange(min=0, min_open=True),
                 default=cio.DEFAULT_TOLERANCE, show_default=True,
                 help="Curve flattening tolerance for SVG and DXF, in the file's units."),
    click.option("--scale", default="1", show_default=True, metavar="FACTOR|FROM:TO",
                 help="Multiply 2D coordinates by FACTOR, or convert units, e.g. in:mm."),
    click.option("--flip-y", is_flag=True, help="Mirror 2D y to -y."),
    click.option("-f", "--format", "fmt", type=click.Choice(list(FORMATS), case_sensitive=False),
                 default=None, help="Read every 2D file as this format."),
]


def _batch_options(f):
    return apply(f, _OPTIONS)


@click.command("batch", epilog=common.EPILOG)
@click.argument("inputs", nargs=-1, required=True, metavar="INPUT...")
@_batch_options
@gripper_options(angle_default=None, angle_shown="0 for polygons; the mesh and image "
                 "defaults for those")
@output_options("Print the run's manifest (a batch document) as JSON.")
@common_options
def batch_cmd(inputs, grip, as_json, indent, **kw) -> None:
    """Analyse many parts into Parquet tables (parts, grasps, ropes).

    INPUT is files, directories or globs of any readable part (2D formats,
    meshes, images) or tables with a WKB geometry column (Parquet,
    GeoParquet, GeoPackage).  Each file or table row is an item; every item
    that cannot be read and every part that fails is one error row.  A rerun
    into the same DIR skips the partitions already written.
    """
    _run(inputs, grip, as_json, indent, **kw)


def _run(inputs, grip, as_json, indent, out, no_grasps, vertices, chunk_size, scheduler, workers,
         max_partitions, overwrite, geometry_column, id_column, no_validate, tolerance,
         scale, flip_y, fmt) -> None:
    st = common.state()
    with common.guard(usage=(*common.USAGE_ERRORS, _mismatch())):
        from .. import batch

        try:
            cio.parse_scale(scale)
        except ValueError as exc:
            raise click.BadParameter(str(exc), param_hint="--scale") from None
        opts = batch.BatchOptions(
            gripper=grip.gripper(), kinds=grip.kinds, top=grip.top,
            angle_tol=None if grip.angle_tol is None else math.radians(grip.angle_tol),
            grasps=not no_grasps, vertices=vertices, validate=not no_validate,
            tolerance=tolerance, scale=scale, flip_y=flip_y, format=fmt,
            geometry_column=geometry_column, id_column=id_column, chunk_size=chunk_size)
        bar = _Bar(enabled=not st.quiet)
        try:
            rep = batch.run(inputs, out, opts, scheduler=scheduler, workers=workers,
                            max_partitions=max_partitions, overwrite=overwrite, progress=bar)
        finally:
            bar.close()
        doc = rep.to_dict()
        if as_json:
            click.echo(documents.dumps(doc, indent))
        else:
            c = doc["counts"]
            click.echo(f"{rep.status}: {_n(c['parts'], 'part')} ({_n(c['errors'], 'error')}), "
                       f"{_n(c['grasps'], 'grasp')} from {_n(rep.items, 'item')} in "
                       f"{_n(rep.partitions, 'partition')} ({rep.written} written, "
                       f"{rep.skipped} already there) in {rep.seconds:.1f} s on "
                       f"{_n(rep.workers, 'worker')} ({rep.engine}) -> {rep.out}")
        if rep.errors:
            common.error(f"{rep.errors} of {rep.parts} parts failed: the rows of status "
                         f"'error' in {rep.out}/parts name them")


def _n(k: int, word: str) -> str:
    return f"{k} {word}{'' if k == 1 else 's'}"


def _mismatch():
    from ..batch import ManifestMismatchError

    return ManifestMismatchError


class _Bar:
    """The progress bar on standard error (created at the first report)."""

    def __init__(self, enabled: bool):
        self.enabled = enabled
        self.bar = None
        self.shown = 0

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled:
            return
        if self.bar is None:
            self.bar = click.progressbar(length=max(total, 1), label="analysing",
                                         file=sys.stderr, show_pos=True, show_eta=True)
            self.bar.__enter__()
        self.bar.update(done - self.shown)
        self.shown = done

    def close(self) -> None:
        if self.bar is not None:
            self.bar.__exit__(None, None, None)
            self.bar = None
