"""The engine: the C core driven through its cffi extension, and its output read back.

- ``simulation``: :class:`Simulation`, a resolved scene (scene/) turned into particles in the C
  core, stepped, probed and written to HDF5 (with checkpoints and restart);
- ``preflight``: what a run of a prepared Simulation will take (``scoursph check``): particles per
  kind, the time step and the condition that binds, estimates of steps, wall time, memory, output;
- ``reader``: a run's HDF5 output read into xarray (:func:`open_run`).
"""
