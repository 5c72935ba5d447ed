"""A function over a data frame's geometry column, for pipelines that
already have their parts in ``pandas``/``geopandas`` or ``dask.dataframe``/
``dask-geopandas`` (``ddf.map_partitions(analyse_frame, meta=frame_meta())``).
"""

from __future__ import annotations

from ..errors import require
from ._work import BatchOptions, _polygon_records

__all__ = ["FRAME_COLUMNS", "analyse_frame", "frame_meta"]

#: The columns of :func:`analyse_frame` (name, pandas dtype).
FRAME_COLUMNS = (
    ("status", "object"), ("polygons", "int64"), ("n", "Int64"), ("hull", "Int64"),
    ("visible", "Int64"), ("grasps", "Int64"), ("best_score", "float64"),
    ("best_width", "float64"), ("error_type", "object"), ("error_message", "object"),
)


def frame_meta():
    """An empty frame with the columns and dtypes of :func:`analyse_frame`
    (the ``meta`` of ``map_partitions``)."""
    pd = require("pandas", "batch", "analysing data frames")
    return pd.DataFrame({n: pd.Series(dtype=t) for n, t in FRAME_COLUMNS})


def _wkb(g):
    if g is None:
        return None
    if isinstance(g, (bytes, bytearray, memoryview)):
        return bytes(g)
    if isinstance(g, str):
        return g.encode("ascii")  # hex WKB
    wkb = getattr(g, "wkb", None)  # a shapely geometry
    if wkb is None:
        raise TypeError(f"expected WKB bytes, hex WKB or a shapely geometry, got "
                        f"{type(g).__name__}")
    return wkb


def analyse_frame(df, geometry: str = "geometry", options: BatchOptions | None = None,
                  **kw):
    """One summary row per row of ``df``: the analysis of its geometry.

    Parameters
    ----------
    df : pandas.DataFrame or geopandas.GeoDataFrame
    geometry : str
        The column of WKB bytes, hex WKB or shapely geometries.
    options : BatchOptions, optional
        Or its fields as keywords (``top``, ``gripper``, ``angle_tol``, ...).

    Returns
    -------
    pandas.DataFrame
        With ``df``'s index and :data:`FRAME_COLUMNS`: ``status`` (``'ok'`` or
        ``'error'``), ``polygons`` (a MultiPolygon row has several), and over
        them the sums of ``n``, ``hull``, ``visible`` (externally visible
        vertices) and ``grasps`` (feasible grasps), the ``best_score`` and the
        width of that best grasp.  A row that cannot be read or analysed has
        status ``error`` and its error; the other rows are unaffected.  The
        numbers are those of :func:`convexrope.ropes` and
        :func:`convexrope.grasps` on each polygon.

    Examples
    --------
    >>> import pandas as pd
    >>> wkt = "POLYGON ((0 0, 4 0, 4 4, 2 1, 0 4, 0 0))"
    >>> import shapely
    >>> df = pd.DataFrame({"geometry": [shapely.from_wkt(wkt).wkb, b"junk"]})
    >>> res = analyse_frame(df)
    >>> res[["status", "n", "visible", "grasps"]].to_dict("list")
    {'status': ['ok', 'error'], 'n': [5, None], 'visible': [5, None], 'grasps': [8, None]}
    """
    pd = require("pandas", "batch", "analysing data frames")
    from .. import io as cio

    opts = options if options is not None else BatchOptions(**kw)
    col = df[geometry]
    if hasattr(col, "to_wkb"):  # a GeoSeries
        col = col.to_wkb()
    rows = {n: [] for n, _ in FRAME_COLUMNS}
    for k, g in enumerate(col.tolist()):
        label = f"row {df.index[k]!r}"
        try:
            data = _wkb(g)
            if data is None:
                raise cio.ParseError("null geometry", source=label)
            res = cio.parse(data, "wkb", name=label, scale=opts.scale, flip_y=opts.flip_y)
            outs = _polygon_records(opts, res.polygons, k, label, "wkb", 0.0)
        except Exception as exc:  # noqa: BLE001 - one bad row never stops the others
            from ._work import _message

            outs = None
            err = (type(exc).__name__, _message(exc, label))
        else:
            bad = [o for o in outs if o.error is not None]
            if bad:
                e = bad[0].error
                err = (type(getattr(e, "original", e)).__name__, str(e))
        if outs is None or bad:
            for name, v in (("status", "error"), ("polygons", 0 if outs is None else len(outs)),
                            ("n", None), ("hull", None), ("visible", None), ("grasps", None),
                            ("best_score", float("nan")), ("best_width", float("nan")),
                            ("error_type", err[0]), ("error_message", err[1])):
                rows[name].append(v)
            continue
        best = None
        for o in outs:
            g = o.grasps
            if g is not None and len(g) and (best is None or g[0].score > best.score):
                best = g[0]
        for name, v in (
                ("status", "ok"), ("polygons", len(outs)),
                ("n", sum(int(o.ropes.n) for o in outs)),
                ("hull", sum(len(o.ropes.hull) for o in outs)),
                ("visible", sum(int(o.ropes.visible.sum()) for o in outs)),
                ("grasps", _total(outs) if opts.grasps else None),
                ("best_score", float("nan") if best is None else best.score),
                ("best_width", float("nan") if best is None else best.width),
                ("error_type", None), ("error_message", None)):
            rows[name].append(v)
    return pd.DataFrame({n: pd.Series(rows[n], dtype=t, index=df.index)
                         for n, t in FRAME_COLUMNS})


def _total(outs):
    """Every feasible grasp of the parts counted, or None where ``top``
    pruned (the planner then does not count the full list)."""
    totals = [o.grasps.total for o in outs]
    return None if any(t is None for t in totals) else sum(int(t) for t in totals)
