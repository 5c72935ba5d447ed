"""How the subcommands print: tables, numbers in text and CSV, JSON documents.

Tables and CSV rows are built from the typed results (:class:`~convexrope.Ropes`,
:class:`~convexrope.grasp.Grasp`, ...); JSON goes through
:mod:`convexrope.io.documents`, the one encoder of infinities, NaN and the
gripper.  Everything here writes to standard output; notes and errors go to
standard error (:mod:`convexrope.cli._common`).
"""

from __future__ import annotations

import csv
import io
import math
import os
import sys

import click

from ..io import documents

#: The image formats figures are written in.
IMAGE_FORMATS = ("png", "svg", "pdf")

#: Rows formatted at once when a long table or CSV is streamed.
CHUNK_ROWS = documents.CHUNK_ROWS

#: Tables longer than this print as text even on a colour terminal (rich
#: lays a table out whole, in memory).
RICH_MAX_ROWS = 5_000

#: Outputs of at least this many vertices get a note on standard error
#: before they are written (as :data:`~convexrope.cli._common.PROGRESS_MIN_VERTICES`).
BIG_OUTPUT_VERTICES = 20_000


# --------------------------------------------------------------------------
# Numbers as text
# --------------------------------------------------------------------------
#: Beyond this magnitude :func:`fixed` writes a number in exponent form, so a
#: part measured in 1e300 units still prints in a readable column.
FIXED_MAX = 1e10


def fixed(v, nd: int = 3) -> str:
    """``v`` with ``nd`` decimals; ``"-"`` for an absent value (None, NaN),
    ``"inf"`` / ``"-inf"`` for the infinities.  A magnitude from
    :data:`FIXED_MAX` up, or a nonzero one that would print as zero, is
    written with ``nd + 1`` significant digits in exponent form instead.

    >>> fixed(3.14159), fixed(-0.0), fixed(4e154), fixed(2**-300), fixed(float("nan"))
    ('3.142', '-0.000', '4.000e+154', '4.909e-91', '-')
    """
    if v is None or v != v:
        return "-"
    a = abs(v)
    if a != math.inf and (a >= FIXED_MAX or 0 < a < 0.5 * 10.0**-nd):
        return f"{v:.{nd}e}"
    return f"{v:.{nd}f}"


def coordinate(v) -> str:
    """A coordinate, compactly (six significant digits)."""
    return f"{v:.6g}"


def short(v, nd: int = 4) -> str:
    """``v`` to ``nd`` significant digits, never ``"-0"``; ``"-"`` for NaN."""
    v = float(v) + 0.0
    if v != v:
        return "-"
    return f"{v:.{nd}g}"


def vector(v, nd: int = 4) -> str:
    """``(x, y, ...)`` with :func:`short` components."""
    return "(" + ", ".join(short(x, nd) for x in v) + ")"


def csv_number(v) -> str:
    """A number in a CSV cell: exact (``repr``), integers without ``.0``,
    empty for NaN, ``inf`` / ``-inf`` for the infinities."""
    v = float(v)
    if v != v:
        return ""
    return str(int(v)) if v.is_integer() else repr(v)


def contact_text(c, sense: bool = True) -> str:
    """A :class:`~convexrope.grasp.Contact` as ``"3+4 (edge, ccw)"`` (the
    vertices, the surface type and, with ``sense``, the class)."""
    vs = "+".join(str(v) for v in c.vertices)
    return f"{vs} ({c.surface}, {c.sense})" if sense else f"{vs} ({c.surface})"


# --------------------------------------------------------------------------
# Tables
# --------------------------------------------------------------------------
def _use_rich() -> bool:
    if not (hasattr(sys.stdout, "isatty") and sys.stdout.isatty()):
        return False
    if os.environ.get("NO_COLOR") is not None:
        return False
    try:
        import rich  # noqa: F401
    except ImportError:
        return False
    return True


class Table:
    """A simple table that prints as aligned text, or with rich on a terminal.

    Parameters
    ----------
    columns : list of str
        The column heads.
    title : str, optional
        A line above the table.
    align : list of {'l', 'r'}, optional
        Per column; default: all right-aligned.
    gap : str
        Between two columns in the text form.
    rule : {'line', 'columns'}
        Under the heads: one line as long as they are, or one run of dashes
        per column.
    """

    def __init__(self, columns, title=None, align=None, gap=" ", rule="line"):
        self.columns = list(columns)
        self.rows: list[list[str]] = []
        self.title = title
        self.align = align or ["r"] * len(self.columns)
        self.gap = gap
        self.rule = rule

    def add(self, *cells) -> None:
        """Append a row (cells as ``str``)."""
        self.rows.append([str(c) for c in cells])

    def text(self) -> str:
        """The table as aligned lines of text."""
        widths = [max([len(c)] + [len(r[k]) for r in self.rows]) for k, c in
                  enumerate(self.columns)]

        def fmt(cells):
            out = []
            for k, c in enumerate(cells):
                out.append(c.rjust(widths[k]) if self.align[k] == "r" else c.ljust(widths[k]))
            return self.gap.join(out).rstrip()

        head = fmt(self.columns)
        rule = ("-" * len(head) if self.rule == "line" else
                self.gap.join("-" * w for w in widths))
        lines = ([self.title] if self.title else []) + [head, rule]
        lines += [fmt(r) for r in self.rows]
        return "\n".join(lines)

    def rich(self, console=None) -> bool:
        """Print the table with rich (on ``console``, default: a new one),
        if it fits the console's width whole; otherwise print nothing and
        return ``False`` (rich would truncate cells: ``-11...`` for -111.8)."""
        from rich.console import Console
        from rich.measure import Measurement
        from rich.table import Table as RTable

        console = console or Console()
        t = RTable(title=self.title, title_justify="left", header_style="bold")
        for k, c in enumerate(self.columns):
            t.add_column(c, justify="right" if self.align[k] == "r" else "left",
                         no_wrap=True, overflow="fold")
        for r in self.rows:
            t.add_row(*r)
        need = Measurement.get(console, console.options.update_width(1 << 20), t).maximum
        if need > console.width:
            return False
        console.print(t)
        return True

    def echo(self) -> None:
        """Print the table: with rich on a colour terminal wide enough for
        it, else as aligned text (never a truncated number)."""
        if not (_use_rich() and self.rich()):
            click.echo(self.text())


# --------------------------------------------------------------------------
# Standard output
# --------------------------------------------------------------------------
def echo_lines(lines) -> None:
    """Print each line."""
    for line in lines:
        click.echo(line)


def write_text(text: str) -> None:
    """Write ``text`` to standard output as it is (no line end added)."""
    click.echo(text, nl=False, color=True)  # color=True: no scan for ANSI codes


def write_pieces(pieces, chars: int = documents.WRITE_CHARS) -> None:
    """Write the strings ``pieces`` to standard output, joined into blocks of
    about ``chars`` characters (memory: one block, not the whole output)."""
    documents.write_blocks(pieces, write_text, chars)


def csv_text(rows) -> str:
    """``rows`` as CSV lines (``\\n`` line ends)."""
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(rows)
    return buf.getvalue()


def echo_csv(header: list[str], rows=(), chunks=()) -> None:
    """Print ``header`` and ``rows`` as CSV (``\\n`` line ends), then the
    CSV text ``chunks``; streamed by :data:`CHUNK_ROWS` rows."""

    def pieces():
        yield csv_text([header])
        block = []
        for row in rows:
            block.append(row)
            if len(block) >= CHUNK_ROWS:
                yield csv_text(block)
                block = []
        if block:
            yield csv_text(block)
        yield from chunks

    write_pieces(pieces())


def write_stdout_bytes(data: bytes) -> None:
    """Write binary ``data`` (an image, a WKB file) to standard output."""
    out = getattr(sys.stdout, "buffer", None)
    if out is None:  # pragma: no cover - a text-only stdout
        raise click.UsageError("standard output does not take binary data here")
    sys.stdout.flush()
    out.write(data)
    out.flush()


def image_format(path: str, hint: str, forced: str | None = None,
                 force_option: str | None = None) -> str:
    """The image format to write ``path`` in: ``forced``, else its extension.

    Parameters
    ----------
    path : str
        The image's name.
    hint : str
        The option that named ``path``, for the error message.
    forced : str, optional
        The format asked for.
    force_option : str, optional
        The option that forces a format, suggested by the error message.

    Raises
    ------
    click.BadParameter
        When neither says png, svg or pdf.
    """
    if forced:
        return forced.lower()
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in IMAGE_FORMATS:
        how = "a .png, .svg or .pdf name" + (f" or {force_option}" if force_option else "")
        raise click.BadParameter(f"cannot tell the image format from {path!r}: use {how}",
                                 param_hint=hint)
    return ext


def result_records(res, results: list, kind: str, record, polygon, lazy: bool = False) -> list:
    """The results of a polygon document, one per polygon of ``res``.

    Parameters
    ----------
    res : ReadResult
    results : list
        Of :func:`convexrope.cli._common.analyse`.
    kind : str
        The field holding each analysis (``"ropes"``, ``"grasps"``).
    record : callable
        An analysis to its JSON (:mod:`convexrope.io.documents`).
    polygon : callable
        An analysis to the vertices it analysed.
    lazy : bool
        The polygons' vertices as :class:`~convexrope.io.documents.Column`
        (for :func:`~convexrope.io.documents.write_json`).
    """
    out = []
    for rec, value, err in results:
        d = documents.result_base(rec, fmt=res.format, error=err, lazy=lazy,
                                  vertices=None if value is None else polygon(value))
        if kind == "grasps":  # the length tolerance the grasps were planned under
            d["tol"] = documents.number(getattr(value if value is not None else rec, "tol", 0.0))
        elif kind == "ropes":  # the part's tolerance as read (the analysis is exact)
            d["tol"] = documents.number(getattr(rec, "tol", 0.0))
        d[kind] = None if value is None else record(value)
        out.append(d)
    return out


def big_output_note(results, what: str) -> None:
    """A note on standard error before writing ``what`` of many vertices
    (:data:`BIG_OUTPUT_VERTICES`; silenced by --quiet)."""
    from ._common import say

    n = sum(len(rec.vertices) for rec, v, _ in results if v is not None)
    if n >= BIG_OUTPUT_VERTICES:
        say(f"note: writing {what} of {n:,} vertices")


def echo_results(res, results, out: JsonOut, as_csv: bool, *, polygon, record,
                 csv_header, csv_rows, text, csv_chunks=None) -> None:
    """Print the analyses of a file: one document under ``--json``, the CSV
    rows under ``--csv``, else ``text(record, analysis)`` of each polygon
    analysed, a blank line between two.

    Parameters
    ----------
    res : ReadResult
    results : list
        Of :func:`convexrope.cli._common.analyse`.
    out : JsonOut
    as_csv : bool
    polygon, record : callable
        An analysis to the vertices it analysed, and to its JSON.
    csv_header : list of str
    csv_rows : callable
        ``(polygon index, analysis)`` to rows.
    text : callable
        ``(record, analysis)``: prints its text.
    csv_chunks : callable, optional
        ``(polygon index, analysis)`` to CSV text in pieces, instead of
        ``csv_rows``.

    JSON and CSV are written as they are made (a few thousand rows at a
    time): the record may hold :class:`~convexrope.io.documents.Column`
    arrays.
    """
    if out.as_json:
        big_output_note(results, "the JSON document")
        out.results(result_records(res, results, out.kind, record, polygon, lazy=True))
    elif as_csv:
        big_output_note(results, "the CSV")
        good = [(rec, v) for rec, v, _ in results if v is not None]
        if csv_chunks is not None:
            echo_csv(csv_header, chunks=(c for rec, v in good for c in csv_chunks(rec.index, v)))
        else:
            echo_csv(csv_header, (row for rec, v in good for row in csv_rows(rec.index, v)))
    else:
        good = [(rec, v) for rec, v, _ in results if v is not None]
        for k, (rec, v) in enumerate(good):
            if k:
                click.echo("")
            text(rec, v)


class JsonOut:
    """The ``--json`` output of one command: one document of the versioned
    schema on standard output.

    When the command fails with exit code 1 before its document is printed,
    :meth:`failed` prints a valid document of the same kind instead: for a
    polygon kind (``ropes``, ``grasps``) one failed result named after the
    input, on one line whatever ``--indent`` says; for a part kind
    (``mesh``, ``image``) only ``source`` and ``error``.

    Parameters
    ----------
    kind : str
        The document kind.
    as_json : bool
        Whether ``--json`` was given (without it nothing is printed).
    indent : int or None
    source : str or None
        The input, named in a failure document.
    **extra
        Fields after ``results`` in a polygon document (``gripper``,
        ``options``).
    """

    def __init__(self, kind: str, as_json: bool, indent: int | None = None,
                 source: str | None = None, **extra):
        self.kind, self.as_json, self.indent = kind, as_json, indent
        self.source = source
        self.extra = extra
        self.printed = False

    def echo(self, doc: dict) -> None:
        """Print ``doc``, indented as ``--indent`` says; written as it is
        encoded (:func:`~convexrope.io.documents.write_json`), so its
        :class:`~convexrope.io.documents.Column` arrays are never whole text."""
        self.printed = True
        documents.write_json(doc, write_text, self.indent)
        write_text("\n")

    def results(self, results: list) -> None:
        """Print a polygon document of ``results`` (with the extra fields)."""
        self.echo(documents.document(self.kind, results, **self.extra))

    def failed(self, exc: BaseException) -> None:
        """The document of a failure, unless one was printed already."""
        if not self.as_json or self.printed:
            return
        source = str(self.source)
        if self.kind in documents.RESULT_KINDS:
            res = documents.result_base(name=source, source=source, error=exc)
            if self.kind in ("grasps", "demo"):
                res["tol"] = 0.0
            res[self.kind] = None
            click.echo(documents.dumps(documents.document(self.kind, [res], **self.extra)))
            self.printed = True
        else:
            self.echo(documents.document(self.kind, source=source,
                                         error=documents.error_record(exc)))
