"""The engine: the C core driven through its cffi extension, and its output read back.

- ``simulation``: :class:`Simulation`, a resolved scene (scene/) turned into particles in the C
  core, stepped, probed and written to HDF5 (with checkpoints and restart);
- ``reader``: a run's HDF5 output read into xarray (:func:`open_run`).
"""
