"""Rule measure: one case's run -> measure.nc (scoursph.study.reduce.measure_case)."""
import sys

from scoursph.study.reduce import measure_case, write_netcdf

log = sys.stderr = open(snakemake.log[0], "w")  # the traceback of a failure goes to the log too
measure = dict(snakemake.params.measure)
if "reference" in snakemake.input.keys():  # the quantity's reference file, resolved (common.smk)
    measure["reference"] = snakemake.input.reference
ds = measure_case(snakemake.input.h5, snakemake.input.summary, snakemake.wildcards.case,
                  snakemake.params.values, measure, study=snakemake.config["study"]["name"])
write_netcdf(ds, snakemake.output.nc)
print(f"{snakemake.wildcards.case}: status {ds.attrs['status']}, variables {', '.join(ds.data_vars)}", file=log)
