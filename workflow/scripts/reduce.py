"""Rule reduce: every run's measure.nc -> results/study.nc and results/summary.csv."""
import sys
from pathlib import Path

from scoursph.study.reduce import reduce_cases, summary_table, write_netcdf, write_summary_csv

log = sys.stderr = open(snakemake.log[0], "w")  # the traceback of a failure goes to the log too
paths = {Path(p).parent.name: p for p in snakemake.input.measures}
cases = {c: snakemake.params.cases[c] for c in snakemake.params.order}  # the study's order
ds = reduce_cases(paths, cases, study=snakemake.params.study, runs=snakemake.params.runs,
                  compare=snakemake.params.compare)
write_netcdf(ds, snakemake.output.nc)
rows = summary_table(ds)
write_summary_csv(rows, snakemake.output.csv)
for r in rows:
    print(r, file=log)
