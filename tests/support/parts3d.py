"""Test data for the mesh and image paths, made here (no downloads).

Profiles are simple polygons given as lists of (x, y), counterclockwise,
with exact (integer) coordinates.  Meshes are built with trimesh
(``trimesh.creation.extrude_polygon``, which triangulates caps with
mapbox-earcut); images are rasterized from known polygons with
``skimage.draw.polygon`` (a pixel is inside when its centre is).

Makers
------
extruded(name, height=20.0)       prism of PROFILES[name], z from 0 to height
plate_with_slot(thickness=3.0)    punched plate: outline PLATE, hole SLOT
tapered_l(height=20.0, top=0.7)   non-extruded solid: the L-bracket's top cap
                                  shrunk toward its centroid (drafted sides)
two_blocks()                      two disjoint boxes: a prism along y only,
                                  with a two-piece section
rigid(seed)                       a deterministic 4x4 rotation + translation
rasterize(polygon, shape, ...)    uint8 image of a polygon (x = col, y = row)
"""

from __future__ import annotations

import math

import numpy as np

#: An L-bracket: a 40 x 5 foot and a 5 x 30 upright.
L_BRACKET = [(0, 0), (40, 0), (40, 5), (5, 5), (5, 30), (0, 30)]

#: A U-channel 30 wide, 20 high, walls 5 thick: squeeze outside, expansion inside.
U_CHANNEL = [(0, 0), (30, 0), (30, 20), (25, 20), (25, 5), (5, 5), (5, 20), (0, 20)]


def comb_profile(teeth: int = 4, pitch: int = 10, tooth: int = 4, depth: int = 12,
                 back: int = 6) -> list:
    """A comb: a back bar of height ``back`` on top of ``teeth`` rectangular
    teeth (``tooth`` wide, ``depth`` long, every ``pitch``) pointing down,
    CCW; the gaps between the teeth are pockets for expansion grasps."""
    w = pitch * (teeth - 1) + tooth
    pts = [(0, 0), (tooth, 0)]
    for k in range(1, teeth):
        x = k * pitch
        pts += [(x - pitch + tooth, depth), (x, depth), (x, 0), (x + tooth, 0)]
    pts += [(w, depth + back), (0, depth + back)]
    return pts


COMB = comb_profile()

#: A plate 50 x 30 with a punched slot 30 x 10.
PLATE = [(0, 0), (50, 0), (50, 30), (0, 30)]
SLOT = [(10, 10), (40, 10), (40, 20), (10, 20)]

PROFILES = {"l_bracket": L_BRACKET, "u_channel": U_CHANNEL, "comb": COMB}


def _trimesh():
    import trimesh

    return trimesh


def extruded(name_or_profile, height: float = 20.0, holes=()):
    """Prism over a profile (name in PROFILES, or a list of points), caps at
    z = 0 and z = height."""
    import shapely.geometry as sg

    prof = PROFILES[name_or_profile] if isinstance(name_or_profile, str) else name_or_profile
    poly = sg.Polygon(prof, [list(h) for h in holes])
    return _trimesh().creation.extrude_polygon(poly, height=height)


def plate_with_slot(thickness: float = 3.0):
    return extruded(PLATE, thickness, holes=[SLOT])


def tapered_l(height: float = 20.0, top: float = 0.7):
    """The L-bracket prism with its top cap scaled by ``top`` about the
    profile's centroid: every side face is inclined, so it is no prism."""
    m = extruded("l_bracket", height)
    v = m.vertices.copy()
    c = np.mean(np.array(L_BRACKET, dtype=float), axis=0)
    up = v[:, 2] > height / 2
    v[up, :2] = c + top * (v[up, :2] - c)
    return _trimesh().Trimesh(v, m.faces.copy(), process=True)


def two_blocks():
    """Two disjoint boxes, 10 x 10 x 10 and 10 x 10 x 20, side by side along x
    (same y range): a prism only along y, whose section has two pieces."""
    trimesh = _trimesh()
    a = trimesh.creation.box(bounds=[[0, 0, 0], [10, 10, 10]])
    b = trimesh.creation.box(bounds=[[20, 0, 0], [30, 10, 20]])
    return trimesh.util.concatenate([a, b])


def rigid(seed: int) -> np.ndarray:
    """A deterministic proper rigid motion (rotation + translation)."""
    rng = np.random.default_rng(seed)
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    t = np.eye(4)
    t[:3, :3] = q
    t[:3, 3] = rng.uniform(-50, 50, size=3)
    return t


def transformed(mesh, seed: int):
    m = mesh.copy()
    t = rigid(seed)
    m.apply_transform(t)
    return m, t


def rasterize(polygon, shape, *, inside: int = 20, outside: int = 235, holes=()):
    """A uint8 image (rows, cols) = ``shape`` where the pixels whose centres
    lie in ``polygon`` (x = col, y = row) are ``inside`` and the others
    ``outside``."""
    from skimage.draw import polygon as fill

    img = np.full(shape, outside, dtype=np.uint8)
    p = np.asarray(polygon, dtype=float)
    rr, cc = fill(p[:, 1], p[:, 0], shape)
    img[rr, cc] = inside
    for h in holes:
        h = np.asarray(h, dtype=float)
        rr, cc = fill(h[:, 1], h[:, 0], shape)
        img[rr, cc] = outside
    return img


def turn_angle(poly, j) -> float:
    """Exterior turning angle at vertex j (radians, in [0, pi])."""
    p = np.asarray(poly, dtype=float)
    n = len(p)
    a = p[j] - p[j - 1]
    b = p[(j + 1) % n] - p[j]
    c = float(np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b)))
    return math.acos(max(-1.0, min(1.0, c)))
