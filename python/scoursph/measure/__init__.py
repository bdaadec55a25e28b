"""Measurements: runs (or live simulations) reduced to the quantities the validation cases,
the benchmarks and the studies compare.

- ``dam_break``: the surge front and its error against Martin & Moyce (1952);
- ``collapse``: the end of a granular deposit (run-out);
- ``couette``: the Couette start-up flow's exact solution;
- ``seepage``: pore pressure, hydraulic head and gradient, water levels, Darcy flux, the permeameter;
- ``scour``: the soil surface, scour depth and width and the probe gradients of a scour run;
- ``bearing``: the bearing capacity of a strip footing against Prandtl (``python -m
  scoursph.measure.bearing``: the convergence study).

The cubic kernel and Shepard interpolation they use are scoursph.kernel (shared with the scene
builder).
"""
