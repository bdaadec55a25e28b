"""Studies: parameter studies over scenes, reduced to one dataset, figures and a report (the
Snakemake workflow's rules call these).

- ``design``: a study config (config/config.yaml) turned into cases and their resolved scenes;
- ``reduce``: per-case measurements (measure/) to netCDF, stacked to the study dataset, the
  summary table;
- ``plots``: figures of runs and of the study dataset (``python -m scoursph.study.plots``: the
  dam-break front of one run);
- ``report``: results/report.md.
"""
