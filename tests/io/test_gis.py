"""GIS vector files written here with pyogrio (GDAL) and pyarrow, read back:
one part per polygon feature, exactly the polygon written, its attributes
carried along."""

from __future__ import annotations

import json

import numpy as np
import pytest

from convexrope import io

pyogrio = pytest.importorskip("pyogrio")
shapely = pytest.importorskip("shapely")
from shapely.geometry import LineString, MultiPolygon, Polygon  # noqa: E402

SQUARE = [(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)]
NOTCH = [(10.0, 0.0), (14.0, 0.0), (14.0, 4.0), (12.0, 1.0), (10.0, 4.0)]
HOLED = Polygon([(20, 0), (30, 0), (30, 10), (20, 10)], [[(22, 2), (24, 2), (24, 4)]])
FEATURES = [
    (Polygon(SQUARE), "square", 1.5),
    (MultiPolygon([Polygon(NOTCH), HOLED]), "pair", 2.0),
    (LineString([(0, 0), (1, 1)]), "a line", 0.0),
]


def _write(path, driver, features=FEATURES, layer="parts"):
    geoms = np.array([shapely.to_wkb(g, output_dimension=2) for g, _, _ in features],
                     dtype=object)
    names = np.array([n for _, n, _ in features], dtype=object)
    weights = np.array([w for _, _, w in features], dtype=np.float64)
    pyogrio.raw.write(str(path), geoms, [names, weights], ["name", "weight"], layer=layer,
                      driver=driver, geometry_type="Unknown", crs="EPSG:3857",
                      append=path.exists() and driver == "GPKG")


def _ring(rec):
    return [tuple(p) for p in rec.vertices.tolist()]


@pytest.mark.parametrize(("ext", "driver"), [("gpkg", "GPKG"), ("shp", "ESRI Shapefile"),
                                             ("fgb", "FlatGeobuf")])
def test_polygon_features_with_their_properties(tmp_path, ext, driver):
    path = tmp_path / f"parts.{ext}"
    if driver == "ESRI Shapefile":  # one geometry type per shapefile: no line
        feats = [(MultiPolygon([g]) if isinstance(g, Polygon) else g, n, w)
                 for g, n, w in FEATURES if not isinstance(g, LineString)]
        geoms = np.array([shapely.to_wkb(g, output_dimension=2) for g, _, _ in feats],
                         dtype=object)
        pyogrio.raw.write(str(path), geoms, [np.array([n for _, n, _ in feats], dtype=object),
                                             np.array([w for *_, w in feats])],
                          ["name", "weight"], driver=driver, geometry_type="MultiPolygon",
                          crs="EPSG:3857")
    else:
        _write(path, driver)
    res = io.read(path)
    assert res.format == "gis"
    assert len(res) == 3  # the square, and the two polygons of the pair
    # (FlatGeobuf's spatial index may order the features its own way)
    sq, notch, holed = sorted(res, key=lambda r: (r.properties["name"] != "square",
                                                  r.properties.get("part", 0)))
    assert _ring(sq)[:4] == SQUARE or sorted(_ring(sq)) == sorted(SQUARE)
    assert sorted(set(_ring(notch))) == sorted(NOTCH)
    assert holed.holes == 1 and notch.holes == 0
    assert sq.properties["name"] == "square" and sq.properties["weight"] == 1.5
    assert notch.properties["name"] == "pair" and notch.properties["part"] == 0
    assert holed.properties["part"] == 1
    assert all(r.tol == 0.0 for r in res)
    if driver != "ESRI Shapefile":
        assert any("without a polygon skipped" in n for n in res.notes)
    # by content alone, as from standard input (not for a shapefile)
    if driver != "ESRI Shapefile":
        again = io.parse(path.read_bytes(), name="<stdin>")
        assert again.format == "gis" and len(again) == 3


def test_layers_of_a_geopackage(tmp_path):
    path = tmp_path / "two.gpkg"
    _write(path, "GPKG", FEATURES[:1], layer="a")
    _write(path, "GPKG", FEATURES[1:2], layer="b")
    res = io.read(path)
    assert [r.properties["layer"] for r in res] == ["a", "b", "b"]
    only = io.read(path, layers=["B"])
    assert len(only) == 2 and {r.properties["layer"] for r in only} == {"b"}
    with pytest.raises(io.ParseError, match="no layer 'c'.*'a', 'b'"):
        io.read(path, layers=["c"])


def test_geoparquet(tmp_path):
    pa = pytest.importorskip("pyarrow")
    import pyarrow.parquet as pq

    geoms = [shapely.to_wkb(g, output_dimension=2) for g, _, _ in FEATURES]
    table = pa.table({"geometry": geoms, "name": [n for _, n, _ in FEATURES]})
    geo = {"version": "1.0.0", "primary_column": "geometry",
           "columns": {"geometry": {"encoding": "WKB", "geometry_types": []}}}
    table = table.replace_schema_metadata({b"geo": json.dumps(geo).encode()})
    path = tmp_path / "parts.parquet"
    pq.write_table(table, path)
    res = io.read(path)
    assert res.format == "geoparquet" and len(res) == 3
    assert res[0].properties == {"feature": 0, "name": "square"}
    assert sorted(_ring(res[0])) == sorted(SQUARE)
    plain = tmp_path / "plain.parquet"
    pq.write_table(pa.table({"x": [1, 2]}), plain)
    with pytest.raises(io.ParseError, match="without GeoParquet 'geo' metadata"):
        io.read(plain)


def test_a_shapefile_needs_its_path():
    with pytest.raises(io.ParseError, match="read from its path"):
        io.parse(b"\x00\x00\x27\x0a" + bytes(96), "gis", name="x.shp")
