"""Rule bench_stability: stability map over CFL, c0/v_max, alpha, artificial stress
(scoursph.bench.stability).  Runs that went on silently wrong are listed at the top of the
table and in the log (the engine's detector missed them); the outputs are kept to inspect."""
import sys
from pathlib import Path

from scoursph.bench.common import write_json
from scoursph.bench.stability import run_stability, stability_figure, stability_table
from scoursph.study.reduce import write_summary_csv

log = sys.stderr = open(snakemake.log[0], "w")  # the traceback of a failure goes to the log too
result = run_stability(**snakemake.params.grid, log=lambda m: print(m, file=log, flush=True))
write_json(result, snakemake.output.json)
cols = ("scene", "swept", "spacing", "t_end", "cfl", "sound_speed_factor", "av_alpha", "soil_as_eps", "status",
        "t_reached", "steps", "particles", "message")
write_summary_csv([{k: r.get(k, "") for k in cols} for r in result["runs"]], snakemake.output.csv)
wrong = [r for r in result["runs"] if r["status"] == "silently_wrong"]
table = (f"**{len(wrong)} run(s) went on silently wrong** (the engine did not stop them):\n\n" + "\n".join(
    f"- {r['scene']}, cfl {r['cfl']:g}, {r['swept']} = {r[r['swept']]:g}: {r['message']}" for r in wrong) + "\n\n"
    if wrong else "No run went on silently wrong.\n\n")
table += stability_table(result)
table += "\n\nLargest stable CFL factor (base knobs): " + ", ".join(
    f"{s}: {c}" for s, c in result["largest_stable_cfl"].items()) + "\n"
Path(snakemake.output.table).write_text(table)
stability_figure(result, snakemake.output.figure)
for r in wrong:
    print(f"SILENTLY WRONG: {r}", file=log)
