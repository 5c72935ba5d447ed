"""The ``convexrope`` command line (also ``python -m convexrope``).

One command group, one module per subcommand family, in the style of
rasterio's ``rio``: ``ropes`` (:mod:`.ropes`), ``grasps`` (:mod:`.grasps`),
``plot`` (:mod:`.plot`), ``demo`` (:mod:`.demo`), ``formats`` and
``convert`` (:mod:`.formats`), ``mesh`` and ``image`` (:mod:`.parts`),
``batch`` (:mod:`.batch`).  What
they share is in :mod:`._common` (exit codes, the error guard, reading the
input, notes on standard error), :mod:`._options` (the option sets) and
:mod:`._output` (tables, numbers, JSON documents).

``--json`` output goes to standard output as one document of the versioned
schema (``convexrope/schema/convexrope.schema.json``) so commands pipe;
notes, progress and errors go to standard error.

Exit codes
----------
0  success
1  invalid input: a file that cannot be read or parsed, or a polygon that is
   not valid (when a file holds several polygons, the others are still
   analysed and printed, and the exit code is 1 at the end); also any
   unexpected failure (one line; the traceback with ``--debug``)
2  usage error: an unknown option or format, a bad option value, or a
   format or figure that needs an optional extra that is not installed
"""

from __future__ import annotations

import click

from .._version import __version__
from ._common import CONTEXT_SETTINGS, EPILOG
from ._options import common_options
from .batch import batch_cmd
from .demo import demo_cmd
from .formats import convert_cmd, formats_cmd
from .grasps import grasps_cmd
from .parts import image_cmd, mesh_cmd
from .plot import plot_cmd
from .ropes import ropes_cmd

__all__ = ["main"]


@click.group(context_settings=CONTEXT_SETTINGS, epilog=EPILOG)
@click.version_option(__version__, prog_name="convexrope")
@common_options(debug_first=True)
def main() -> None:
    """Exact convex ropes, external visibility and reachable grasps of polygons.

    Start with `convexrope demo`.  FILE may be in any format of
    `convexrope formats` ('-' reads standard input).
    """


for _command in (ropes_cmd, grasps_cmd, plot_cmd, demo_cmd, formats_cmd, convert_cmd, mesh_cmd,
                 image_cmd, batch_cmd):
    main.add_command(_command)
