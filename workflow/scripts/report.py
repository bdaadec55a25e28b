"""Rule report: results/report.md, the summary table and every figure (scoursph.study.report)."""
import sys

from scoursph.study.report import write_markdown_report

log = sys.stderr = open(snakemake.log[0], "w")  # the traceback of a failure goes to the log too
out = write_markdown_report(snakemake.input.csv, snakemake.input.nc, snakemake.input.figures,
                            snakemake.output.md, snakemake.params.study)
print(out, file=log)
