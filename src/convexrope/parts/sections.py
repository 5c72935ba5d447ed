"""Cutting a mesh by a plane: segments joined into loops, loops cleaned and
nested into section pieces (outer boundary and holes).

See step 3 of :mod:`convexrope.parts.mesh`.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from ..core.rings import point_in_ring
from ..errors import SectionWarning, require
from ._mesh_loading import load_mesh, mesh_scale
from .frames import PlaneFrame, _canonical_ring, _signed_area, clean_ring

__all__ = ["DEFAULT_RELATIVE_TOLERANCE", "SectionPolygon", "cut", "trimesh_plane_segments"]

#: Default cleaning tolerance, relative to the diagonal of the mesh's
#: bounding box (see :func:`cut`).
DEFAULT_RELATIVE_TOLERANCE = 1e-6


@dataclass(frozen=True, eq=False)
class SectionPolygon:
    """One connected piece of a plane's section.

    Attributes
    ----------
    plane : PlaneFrame
    piece : int
        Index of the piece within its plane (largest area first).
    polygon : (n, 2) float64
        The outer boundary, counterclockwise in the plane's frame, starting at
        its lexicographically smallest vertex.
    holes : tuple of (k, 2) arrays
        The loops directly inside it (clockwise).
    area : float
        Area enclosed by the outer boundary (holes not subtracted).
    """

    plane: PlaneFrame
    piece: int
    polygon: np.ndarray
    holes: tuple
    area: float

    @property
    def polygon_3d(self) -> np.ndarray:
        return self.plane.to_3d(self.polygon)

    @property
    def net_area(self) -> float:
        return self.area - sum(abs(_signed_area(h)) for h in self.holes)


def _warn(msgs: list, text: str) -> None:
    msgs.append(text)
    warnings.warn(text, SectionWarning, stacklevel=3)


def trimesh_plane_segments(mesh, frame: PlaneFrame) -> np.ndarray:
    """The segments ``(m, 2, 3)`` where the plane cuts the mesh's faces
    (``trimesh.intersections.mesh_plane``)."""
    from trimesh.intersections import mesh_plane

    lines = mesh_plane(mesh, plane_normal=frame.normal, plane_origin=frame.origin)
    return np.asarray(lines, dtype=np.float64).reshape(-1, 2, 3)


def _fmt_pt(p) -> str:
    return "(" + ", ".join(f"{float(x):.6g}" for x in p) + ")"


def _loops_from_segments(lines: np.ndarray, merge_tol: float):
    """Closed loops from unordered section segments ``(m, 2, 3)``.

    Endpoints closer than ``merge_tol`` are one vertex; repeated and
    zero-length segments are dropped.  Every connected component whose
    vertices all have two segments is a loop; the others are returned as
    problems (open chains end at degree-1 vertices, loops touch or branch
    at vertices of degree 3 or more) and not as loops.

    Returns
    -------
    (loops, problems)
        ``loops``: list of ``(k, 3)`` vertex arrays in order;
        ``problems``: list of ``(kind, point)`` with kind ``'open'`` or
        ``'branch'``.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    pts = lines.reshape(-1, 3)
    m = len(pts)
    if m == 0:
        return [], []
    pairs = cKDTree(pts).query_pairs(merge_tol, output_type="ndarray")
    if len(pairs):
        g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(m, m))
        _, vid = connected_components(g, directed=False)
    else:
        vid = np.arange(m)
    # representative coordinates: the first point of each group
    _, first = np.unique(vid, return_index=True)
    coords = pts[first]
    remap = np.empty(vid.max() + 1, dtype=np.int64)
    remap[vid[first]] = np.arange(len(first))
    vid = remap[vid]
    seg = vid.reshape(-1, 2)
    seg = seg[seg[:, 0] != seg[:, 1]]
    if len(seg) == 0:
        return [], []
    seg = np.unique(np.sort(seg, axis=1), axis=0)
    nv = len(coords)
    deg = np.bincount(seg.ravel(), minlength=nv)
    adj = coo_matrix((np.ones(len(seg)), (seg[:, 0], seg[:, 1])), shape=(nv, nv))
    ncomp, comp = connected_components(adj, directed=False)
    nbr = [[] for _ in range(nv)]
    for a, b in seg.tolist():
        nbr[a].append(b)
        nbr[b].append(a)
    loops, problems = [], []
    used = np.bincount(comp[seg[:, 0]], minlength=ncomp) > 0
    for c in range(ncomp):
        if not used[c]:
            continue
        members = np.flatnonzero(comp == c)
        bad = members[deg[members] != 2]
        if len(bad):
            for v in bad.tolist():
                problems.append(("open" if deg[v] == 1 else "branch", coords[v]))
            continue
        start = int(members[0])
        order = [start]
        prev, cur = -1, start
        while True:
            a, b = nbr[cur]
            nxt = a if a != prev else b
            if nxt == start:
                break
            order.append(nxt)
            prev, cur = cur, nxt
        loops.append(coords[order])
    return loops, problems


def cut(mesh, frame: PlaneFrame, *, tolerance: float | None = None, messages=None):
    """The section of ``mesh`` by one plane, as :class:`SectionPolygon` pieces.

    The plane's segments through the mesh's faces
    (``trimesh.intersections.mesh_plane``) are joined into loops here: a
    connected set of segments in which some vertex ends one segment only (an
    open chain) or joins more than two (pieces touching, a non-manifold
    mesh) is reported and skipped rather than guessed at.

    ``tolerance`` (mesh units; default :data:`DEFAULT_RELATIVE_TOLERANCE`
    times the bounding-box diagonal) is used by :func:`clean_ring`.  Problems
    (no intersection, open chains, loops of no area, non-simple loops) are
    reported as :class:`SectionWarning` naming the plane, and appended to the
    list ``messages`` when given; the affected loops are skipped.  Outer
    boundaries are checked for simplicity (exactly) here.
    """
    mesh = load_mesh(mesh)
    msgs = messages if messages is not None else []
    tol = DEFAULT_RELATIVE_TOLERANCE * mesh_scale(mesh) if tolerance is None else float(tolerance)
    where = frame.describe()
    scale = mesh_scale(mesh)
    for module in ("scipy.sparse.csgraph", "scipy.spatial"):
        require(module, "mesh", "cutting meshes", "scipy")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            lines = trimesh_plane_segments(mesh, frame)
            loops3, problems = _loops_from_segments(lines, 1e-9 * max(scale, 1e-300))
    except Exception as exc:  # trimesh failing on degenerate input
        _warn(msgs, f"{where}: trimesh could not cut the mesh ({type(exc).__name__}: {exc}); "
                    "plane skipped")
        return []
    if len(lines) == 0:
        s = np.asarray(mesh.vertices) @ frame.normal
        lo, hi = float(s.min()), float(s.max())
        off = frame.offset
        eps = 1e-9 * max(1.0, scale)
        if off < lo - eps or off > hi + eps:
            why = (f"does not meet the mesh (the mesh spans {lo:.6g} to {hi:.6g} along the "
                   f"normal, the plane is at {off:.6g})")
        elif off <= lo + eps or off >= hi - eps:
            why = (f"only touches the mesh at its extreme along the normal ({off:.6g}), "
                   "where its faces lie in the plane: the section is empty")
        else:
            why = ("gives an empty section (it only touches the mesh, or meets it only in "
                   "faces lying in the plane)")
        _warn(msgs, f"{where} {why}; plane skipped")
        return []
    ends = [p for kind, p in problems if kind == "open"]
    branches = [p for kind, p in problems if kind == "branch"]
    if ends:
        _warn(
            msgs,
            f"{where}: the section has open chains ending at "
            f"{', '.join(_fmt_pt(p) for p in ends[:4])}{' ...' if len(ends) > 4 else ''} "
            "(the mesh is open or broken there, or the plane runs along a face); "
            "the pieces they belong to are skipped",
        )
    if branches:
        _warn(
            msgs,
            f"{where}: section loops touch or branch at "
            f"{', '.join(_fmt_pt(p) for p in branches[:4])}"
            f"{' ...' if len(branches) > 4 else ''} (pieces of the part meet there, or "
            "the mesh is not a closed manifold); the pieces they belong to are skipped",
        )
    dangling = bool(problems)
    loops = []
    for k, l3 in enumerate(loops3):
        ring = clean_ring(frame.to_2d(np.asarray(l3, dtype=np.float64)), tol)
        if len(ring) < 3 or abs(_signed_area(ring)) <= tol * tol:
            _warn(msgs, f"{where}: section loop {k} encloses no area; skipped")
            continue
        loops.append((k, _canonical_ring(ring)))
    if not loops:
        if not dangling:
            _warn(msgs, f"{where}: the section has no closed loop; plane skipped")
        return []
    # nesting: depth = how many other loops contain it (loops are disjoint)
    depth = []
    parent = []
    for i, (_, ring) in enumerate(loops):
        inside = [j for j, (_, other) in enumerate(loops)
                  if j != i and point_in_ring(ring[0], other)]
        depth.append(len(inside))
        parent.append(min(inside, key=lambda j: abs(_signed_area(loops[j][1])))
                      if inside else -1)
    pieces = []
    for i, (k, ring) in enumerate(loops):
        if depth[i] % 2:
            continue
        holes = tuple(loops[j][1][::-1].copy() for j in range(len(loops))
                      if parent[j] == i and depth[j] % 2)
        pieces.append((k, ring, holes))
    pieces.sort(key=lambda t: (-_signed_area(t[1]), t[0]))
    out = []
    for _k, ring, holes in pieces:
        out.append(SectionPolygon(frame, len(out), ring, holes, _signed_area(ring)))
    return out
