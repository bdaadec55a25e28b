# All runs -> results/study.nc (dims case, member, time; the members' statistics over case, time) and the tidy summary results/summary.csv.


rule reduce:
    input:
        measures=expand("results/cases/{case}/measure.nc", case=RUNS),
        summaries=expand("results/cases/{case}/run.json", case=RUNS),
    output:
        nc="results/study.nc",
        csv=report(
            "results/summary.csv", caption="../report/summary.rst", category="Study"
        ),
    log:
        "results/logs/reduce/study.log",
    benchmark:
        "results/benchmarks/reduce/study.tsv"
    threads: 1
    params:
        cases={c: STUDY.axis_values(c) for c in CASES},
        order=CASES,
        runs={r: list(ck) for r, ck in STUDY.runs.items()},
        compare=STUDY.compare,
        study=STUDY.name,
    script:
        "../scripts/reduce.py"
