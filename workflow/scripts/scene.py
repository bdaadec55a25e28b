"""Rule scene: write one run's resolved scene config (scoursph.study.design)."""
import sys

from scoursph.errors import ConfigError
from scoursph.engine.simulation import Simulation
from scoursph.study.design import Study

log = sys.stderr = open(snakemake.log[0], "w")  # the traceback of a failure goes to the log too
study = Study(snakemake.config)
case = snakemake.wildcards.case
# build the particles and prepare the engine once (geometry, initial state, time step) so a
# case that cannot start fails here, naming the key, before its simulation is scheduled
try:
    Simulation(study.scenes[case])
except ConfigError as e:
    raise ConfigError(f"case {case} {study.cases[study.case_of(case)]}: {e}") from None
path = study.write_case(case, snakemake.output.config)
print(f"case {case}: {study.cases[study.case_of(case)]} -> {path}", file=log)
