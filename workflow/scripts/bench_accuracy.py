"""Rule bench_accuracy: error against wall time per validation case (scoursph.bench.accuracy)."""
import sys
from pathlib import Path

from scoursph.bench.common import write_json
from scoursph.bench.accuracy import accuracy_figure, accuracy_rows, accuracy_table, run_accuracy
from scoursph.study.reduce import write_summary_csv

log = sys.stderr = open(snakemake.log[0], "w")  # the traceback of a failure goes to the log too
result = run_accuracy(dict(snakemake.params.grid), log=lambda m: print(m, file=log, flush=True))
write_json(result, snakemake.output.json)
write_summary_csv(accuracy_rows(result), snakemake.output.csv)
Path(snakemake.output.table).write_text(accuracy_table(result) + "\n")
accuracy_figure(result, snakemake.output.figure)
