"""Reading meshes with trimesh (extra ``[mesh]``), and the facts reported about them."""

from __future__ import annotations

import os
import warnings

import numpy as np

from ..errors import MeshError, MissingDependencyError, require

__all__ = ["load_mesh", "mesh_info", "mesh_scale"]


def load_mesh(source, *, file_type: str | None = None):
    """A ``trimesh.Trimesh`` from a path, an open file (give ``file_type``),
    a ``Trimesh`` (returned as is) or a ``trimesh.Scene`` (its meshes
    concatenated, transforms applied).

    Raises
    ------
    MeshError
        If the file does not exist, cannot be parsed, or holds no triangles.
    """
    trimesh = require("trimesh", "mesh", "convexrope.parts.mesh")
    name = source if isinstance(source, (str, os.PathLike)) else "<mesh>"
    if isinstance(source, trimesh.Trimesh):
        mesh = source
    elif isinstance(source, trimesh.Scene):
        mesh = source.to_mesh()
    else:
        if isinstance(source, (str, os.PathLike)):
            path = os.fspath(source)
            if not os.path.exists(path):
                raise MeshError(f"{path}: no such file")
            if os.path.isdir(path):
                raise MeshError(f"{path}: is a directory, not a mesh file")
            if file_type is None and "." not in os.path.basename(path):
                raise MeshError(
                    f"{path}: cannot tell the mesh format without a file extension "
                    "(.stl, .obj, .ply, .off, .glb, .gltf, .3mf, .step, ...)"
                )
            _refuse_wrong_kind(path)
        ext = file_type or ""
        if not ext and isinstance(source, (str, os.PathLike)):
            ext = os.path.splitext(os.fspath(source))[1]
        if ext.lower().lstrip(".") in _CAD:
            ext = ext.lower().lstrip(".")
            require("cascadio", "step", f"reading {ext.upper()} files (OpenCASCADE)")
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                mesh = trimesh.load_mesh(source, file_type=file_type)
        except MeshError:
            raise
        except ImportError as exc:  # e.g. lxml for 3MF
            raise MissingDependencyError(
                f"{name}: reading this format needs a package that is not installed: "
                f"{exc} (pip install 'convexrope[mesh]')"
            ) from None
        except Exception as exc:  # trimesh raises many kinds for bad files
            msg = str(exc) or type(exc).__name__
            raise MeshError(f"{name}: cannot read a mesh: {msg}") from None
    if not isinstance(mesh, trimesh.Trimesh):
        raise MeshError(f"{name}: holds no triangle mesh (got {type(mesh).__name__})")
    if len(mesh.faces) == 0:
        raise MeshError(f"{name}: the mesh has no triangles")
    if not np.all(np.isfinite(mesh.vertices)):
        raise MeshError(f"{name}: the mesh has non-finite vertex coordinates")
    return mesh


#: CAD exchange formats trimesh reads through cascadio (extra ``[step]``).
_CAD = ("step", "stp", "iges", "igs")
_IMAGES = (".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp", ".gif", ".webp")


def _refuse_wrong_kind(path: str) -> None:
    """A 2D drawing or an image given where a mesh is expected: say which
    command reads it."""
    from ..io.formats import by_extension

    low = path.lower()
    if low.endswith(_IMAGES):
        raise MeshError(f"{path}: an image, not a 3D mesh: use `convexrope image {path}`")
    fmt = by_extension(path)
    if fmt is not None:
        raise MeshError(f"{path}: a {fmt.title} file holds 2D outlines, not a 3D mesh: use "
                        f"`convexrope grasps {path}` (or `convexrope ropes`)")


def mesh_scale(mesh) -> float:
    """The diagonal of the mesh's bounding box (the length tolerances are
    relative to)."""
    lo, hi = mesh.bounds
    return float(np.linalg.norm(hi - lo))


def mesh_info(mesh, source: str) -> dict:
    """What a report says about a mesh: ``source``, ``faces``, ``vertices``,
    ``watertight``, ``bounds``, ``area``, ``volume`` (closed meshes, else
    None) and ``units``."""
    lo, hi = mesh.bounds
    info = {
        "source": source,
        "faces": len(mesh.faces),
        "vertices": len(mesh.vertices),
        "watertight": bool(mesh.is_watertight),
        "bounds": [lo.tolist(), hi.tolist()],
        "area": float(mesh.area),
        "volume": float(mesh.volume) if mesh.is_volume else None,
        "units": getattr(mesh, "units", None),
    }
    return info
