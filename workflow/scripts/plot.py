"""Rule plot: figures of results/study.nc (scoursph.study.plots.study_figures)."""
import sys

from scoursph.study.plots import study_figures

log = sys.stderr = open(snakemake.log[0], "w")  # the traceback of a failure goes to the log too
reference = snakemake.input.reference if "reference" in snakemake.input.keys() else None
out = study_figures(snakemake.input.nc, reference, dict(zip(snakemake.params.names, snakemake.output)))
print("\n".join(map(str, out)), file=log)
