"""Parts beyond a polygon: planar frames and lifting to 3D, meshes, images.

* :mod:`.frames`: planar frames of a plane in space, ring cleaning, lifting a
  planar :class:`~convexrope.grasp.Grasp` to a 3D gripper pose;
* :mod:`.mesh`: cross-sections of a mesh (needs the ``mesh`` extra);
* :mod:`.image`: silhouettes of an image (needs the ``image`` extra).

The submodules are imported on demand: importing this package loads no
optional dependency.
"""
