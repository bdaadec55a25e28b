"""Scenes: a config turned into the particles and parameters of a run.

- ``config``: YAML loading, ``--set`` overrides, validation against the schemas (schemas/),
  defaults filled from them, the registry of scenes built from a config section;
- ``builder``: the generic builder of particles and engine parameters of a resolved scene;
- ``breakwater``: the caisson-breakwater geometry and the scour case (``{scour: ...}``, config/scour),
  whose scene builder it registers with ``config`` when this package is imported.
"""
from . import breakwater  # noqa: F401  (registers the scour-case scene builder with config)
