"""Parts beyond a polygon: planar frames and lifting to 3D, meshes, images.

* :mod:`.frames`: planar frames of a plane in space, ring cleaning, the
  planar analysis of one polygon;
* :mod:`.lifting`: a planar :class:`~convexrope.grasp.Grasp` lifted to a 3D
  gripper pose (:class:`~.lifting.Grasp3D`);
* :mod:`.mesh`: cross-sections of a mesh (needs the ``mesh`` extra), run
  over :mod:`._mesh_loading` (reading), :mod:`.planes` (choosing planes,
  extrusions) and :mod:`.sections` (cutting, joining loops);
* :mod:`.image`: silhouettes of an image (needs the ``image`` extra), over
  :mod:`.silhouettes` (reading, segmenting, contours).

Figures of these results are drawn by :mod:`convexrope.plotting`
(:func:`~convexrope.plotting.mesh_figure`,
:func:`~convexrope.plotting.image_figure`); nothing here imports it.  The
submodules are imported on demand: importing this package loads no optional
dependency.
"""
