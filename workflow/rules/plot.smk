# Figures of the study dataset; axis labels come from the variables' long_name and units.


rule plot:
    input:
        unpack(reference_input),
        nc="results/study.nc",
    output:
        [
            report(f, caption=f"../report/{Path(f).stem}.rst", category="Figures")
            for f in STUDY_FIGURES
        ],
    log:
        "results/logs/plot/study.log",
    benchmark:
        "results/benchmarks/plot/study.tsv"
    threads: 1
    params:
        names=STUDY.figure_names(),
    script:
        "../scripts/plot.py"


# Scour studies: each case's maximum shear strain, water velocity and seepage force at the
# study's plot.snapshot_times (scoursph.study.plots.scour_snapshots).
rule snapshots:
    input:
        h5="results/cases/{case}/{case}.h5",
    output:
        png=report(
            "results/figures/snapshots/{case}.png",
            caption="../report/snapshots.rst",
            category="Snapshots",
            subcategory="{case}",
        ),
    log:
        "results/logs/snapshots/{case}.log",
    benchmark:
        "results/benchmarks/snapshots/{case}.tsv"
    threads: 1
    params:
        times=config.get("plot", {}).get("snapshot_times", [0.5, 1.0, 2.0]),
    script:
        "../scripts/snapshots.py"
