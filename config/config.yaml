# Study configuration of the Snakemake workflow (see Snakefile).
# Scene configs config/<case>.yaml to run as dam-break demos:
dam_break_cases: [dam_break]
# Martin & Moyce (1952) surge-front data (shared reference data, source in its header):
martin_moyce_front: ../shared/reference/martin_moyce_1952_front.csv
