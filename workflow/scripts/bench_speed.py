"""Rule bench_speed: particle-steps/s of water, soil and coupled scenes (scoursph.bench.speed)."""
import sys
from pathlib import Path

from scoursph.bench.common import write_json
from scoursph.bench.speed import run_speed, speed_figure, speed_table

log = sys.stderr = open(snakemake.log[0], "w")  # the traceback of a failure goes to the log too
g = snakemake.params.grid
result = run_speed(g["water_spacings"], g["soil_spacings"], g["threads"], g["steps"],
                   log=lambda m: print(m, file=log, flush=True), coupled_spacings=g["coupled_spacings"])
write_json(result, snakemake.output.json)
Path(snakemake.output.table).write_text(speed_table(result) + "\n")
speed_figure(result, snakemake.output.figure)
