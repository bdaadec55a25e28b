"""Benchmarks: speed and accuracy of the engine on the validation scenes, one system.

- ``common``: what every benchmark shares: the one timing of a stepping (``time_stepping``, to a
  simulated time or over a number of steps, output off), config paths, the machine, the fastest
  of repeated timings, JSON output;
- ``dam_break``: ``scoursph bench``, the dam-break speed and front accuracy, with the coupled
  Darcy permeameter rows;
- ``soil`` (``scoursph bench --soil``), ``scour`` (``scoursph bench --scour``): the granular
  collapse against water, the scour case with and without soil substeps;
- ``speed``, ``accuracy``, ``stability``: the workflow's bench_speed, bench_accuracy and
  bench_stability targets.
"""
