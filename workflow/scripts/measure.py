"""Rule measure: one case's run -> measure.nc (scoursph.study.reduce.measure_case).

An output its run did not close (still written by a run, killed, interrupted, torn) is
refused: the reason goes to the log and the rule fails with exit 1, no traceback."""
import sys

from scoursph.engine.reader import OutputNotFinished
from scoursph.study.reduce import measure_case, write_netcdf

log = sys.stderr = open(snakemake.log[0], "w")  # the traceback of a failure goes to the log too
measure = dict(snakemake.params.measure)
if "reference" in snakemake.input.keys():  # the quantity's reference file, resolved (common.smk)
    measure["reference"] = snakemake.input.reference
try:
    ds = measure_case(snakemake.input.h5, snakemake.input.summary, snakemake.wildcards.case,
                      snakemake.params.values, measure, study=snakemake.config["study"]["name"],
                      member=snakemake.params.member)
except OutputNotFinished as e:
    print(f"measure {snakemake.wildcards.case}: {e}", file=log)
    log.close()
    sys.exit(1)
write_netcdf(ds, snakemake.output.nc)
print(f"{snakemake.wildcards.case}: status {ds.attrs['status']}, variables {', '.join(ds.data_vars)}", file=log)
