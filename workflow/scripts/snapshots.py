"""Rule snapshots: one scour case's field snapshots (scoursph.study.plots.scour_snapshots)."""
import sys

from scoursph.study.plots import scour_snapshots

log = sys.stderr = open(snakemake.log[0], "w")  # the traceback of a failure goes to the log too
out = scour_snapshots(snakemake.input.h5, snakemake.output.png, times=snakemake.params.times)
print(out, file=log)
