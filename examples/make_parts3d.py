"""Regenerate the example part files used by the README and docs/parts3d.md.

    python examples/make_parts3d.py

* ``bracket.stl``: the built-in punched bracket (``convexrope.examples.BRACKET``,
  millimetres) extruded 8 mm along +z (binary STL).
* ``bracket.png``: its silhouette, black on white, 5 pixels per millimetre
  with a 10 pixel margin, drawn upright (image row = 10 + 5 * (50 - y)).
  Analyse it with ``--scale 0.2 --unit mm`` for millimetres (y then points
  down, as in the image).

Needs the ``mesh`` and ``image`` extras (trimesh with mapbox-earcut for the
cap triangulation, scikit-image).
"""

from __future__ import annotations

import os

import numpy as np


def main() -> None:
    import shapely.geometry as sg
    import trimesh
    from skimage.draw import polygon as fill
    from skimage.io import imsave

    from convexrope.examples import BRACKET

    here = os.path.dirname(os.path.abspath(__file__))
    mesh = trimesh.creation.extrude_polygon(sg.Polygon(BRACKET), height=8.0)
    mesh.export(os.path.join(here, "bracket.stl"))

    px, margin = 5, 10
    h = int(margin * 2 + px * np.ptp(BRACKET[:, 1])) + 1
    w = int(margin * 2 + px * np.ptp(BRACKET[:, 0])) + 1
    cols = margin + px * BRACKET[:, 0]
    rows = margin + px * (BRACKET[:, 1].max() - BRACKET[:, 1])
    img = np.full((h, w), 255, dtype=np.uint8)
    rr, cc = fill(rows, cols, img.shape)
    img[rr, cc] = 0
    imsave(os.path.join(here, "bracket.png"), img, check_contrast=False)


if __name__ == "__main__":
    main()
