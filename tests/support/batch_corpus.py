"""The batch tests' generated parts and corpus (used by ``tests/batch``).

* ``corpus``: 2,000 generated parts in files of five 2D formats (written by
  the project's writers; DXF through ezdxf), a Parquet table of WKB rows
  (shapely), PNG images (Pillow) and STL meshes (trimesh), plus corrupt
  inputs, each of which must become exactly one error row.
* ``cluster``: a real Dask ``LocalCluster`` of 2 worker processes, started
  once for the tests that need it (they share one xdist group), with the
  numba kernels compiled in this process first so that the workers load
  them from the cache.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from convexrope import io as cio

N_FILES = {"xy": 400, "wkt": 400, "geojson": 300, "svg": 340, "dxf": 50}  # DXF reads slowest
N_TABLE = 490  # good rows of the table (two more are corrupt)
N_IMAGES = 6
N_MESHES = 4
TOP = 5
CHUNK = 50


def star(rng, n: int, cx: float = 0.0, cy: float = 0.0, scale: float = 10.0) -> np.ndarray:
    """A simple polygon of ``n >= 4`` vertices, star-shaped from its centre
    (increasing angles, every gap below pi)."""
    t = (np.arange(n) + rng.uniform(0.0, 0.9, n)) * (2 * np.pi / n)
    r = rng.uniform(0.35, 1.0, n) * scale
    v = np.stack([cx + r * np.cos(t), cy + r * np.sin(t)], axis=1)
    return np.round(v, 6)


@dataclass
class Corpus:
    root: Path
    inputs: list          # what a batch is given, in order
    corrupt: list         # labels (paths, or "table: row K") that must be one error row each
    table: Path
    table_bad_rows: list
    parts: int            # parts expected (good ones)


def _write_corrupt(d: Path) -> list:
    bad = {
        "bad_syntax.wkt": b"POLYGON ((0 0, 1",
        "truncated.geojson": b'{"type": "Polygon", "coordinates": [[[0, 0], [1, 0]]',
        "bad_path.svg": b'<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 L x"/></svg>',
        "garbage.dxf": b"this is not a drawing\n",
        "bowtie.xy": b"0 0\n2 2\n2 0\n0 2\n",
        "empty.xy": b"",
        "noise.png": b"\x89PNG not really",
        "noise.stl": b"solid x\nfacet nonsense\n",
    }
    paths = []
    for name, data in bad.items():
        p = d / name
        p.write_bytes(data)
        paths.append(p)
    return paths


def make_corpus(tmp_path_factory) -> Corpus:
    pa = pytest.importorskip("pyarrow")
    pq = pytest.importorskip("pyarrow.parquet")
    shapely = pytest.importorskip("shapely")
    from PIL import Image, ImageDraw

    rng = np.random.default_rng(20261215)
    root = tmp_path_factory.mktemp("corpus")
    files = root / "files"
    files.mkdir()
    k = 0
    for fmt, count in N_FILES.items():
        sub = files / fmt
        sub.mkdir()
        for _ in range(count):
            v = star(rng, int(rng.integers(6, 40)))
            (sub / f"p{k:05d}.{fmt}").write_bytes(cio.dumps([v], fmt))
            k += 1
    # one file of several polygons
    many = [star(rng, 12, cx=30.0 * j) for j in range(3)]
    (files / "three.geojson").write_bytes(cio.dumps(many, "geojson"))
    images = root / "images"
    images.mkdir()
    for j in range(N_IMAGES):
        im = Image.new("L", (96, 96), 0)
        v = star(rng, 9, cx=48, cy=48, scale=40.0)
        ImageDraw.Draw(im).polygon([tuple(p) for p in v], fill=255)
        im.save(images / f"img{j}.png")
    meshes = root / "meshes"
    meshes.mkdir()
    import trimesh

    for j in range(N_MESHES):
        poly = shapely.Polygon(star(rng, 10, scale=20.0))
        trimesh.creation.extrude_polygon(poly, 5.0 + j).export(meshes / f"m{j}.stl")
    geoms = [shapely.Polygon(star(rng, int(rng.integers(6, 60)))).wkb for _ in range(N_TABLE)]
    bad_rows = [17, 333]
    geoms.insert(bad_rows[0], None)
    geoms.insert(bad_rows[1], b"\x01\x03junk")
    table = root / "footprints.parquet"
    tab = pa.table({"geometry": pa.array(geoms, type=pa.binary()),
                    "fid": pa.array(np.arange(len(geoms)), type=pa.int64())})
    pq.write_table(tab, table, row_group_size=128)
    corrupt_dir = root / "corrupt"
    corrupt_dir.mkdir()
    corrupt = _write_corrupt(corrupt_dir)
    inputs = [str(files), str(images / "*.png"), str(meshes), str(table), str(corrupt_dir),
              str(root / "no_such_file.wkt")]
    labels = [str(p) for p in corrupt] + [str(root / "no_such_file.wkt")]
    labels += [f"{table}: row {r}" for r in bad_rows]
    n_parts = sum(N_FILES.values()) + 3 + N_TABLE
    return Corpus(root, inputs, labels, table, bad_rows, n_parts)
