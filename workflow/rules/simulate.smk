# Per run (a case's member): the resolved scene config, the run (resumed from its checkpoint
# when there is one), and its measurement as netCDF.


rule scene:
    input:
        scene=config["study"]["scene"],
    output:
        config="results/cases/{case}/config.yaml",
    log:
        "results/logs/scene/{case}.log",
    benchmark:
        "results/benchmarks/scene/{case}.tsv"
    threads: 1
    params:
        signature=case_signature,
    script:
        "../scripts/scene.py"


# --resume continues from results/cases/{case}/{case}.ckpt when a killed run left one, so
# `snakemake --rerun-incomplete` loses no finished steps.  Exit code 3 = the run went
# unstable: its HDF5 holds the last state and the reason, and the case is reported as
# failed downstream instead of stopping the workflow.  Paths are quoted (:q), so a checkout
# path with a space works.
rule simulate:
    input:
        config="results/cases/{case}/config.yaml",
    output:
        h5="results/cases/{case}/{case}.h5",
        xdmf="results/cases/{case}/{case}.xdmf",
        summary="results/cases/{case}/run.json",
    log:
        "results/logs/simulate/{case}.log",
    benchmark:
        "results/benchmarks/simulate/{case}.tsv"
    threads: 2
    resources:
        runtime=60,
        mem_mb=2000,
    params:
        python=PYTHON,
        out=case_dir,
        checkpoint_every=config["simulate"]["checkpoint_every"],
    shell:
        "{params.python:q} -m scoursph run {input.config:q} --out {params.out:q} --threads {threads} --resume"
        " --checkpoint-every {params.checkpoint_every} --summary {output.summary:q} > {log:q} 2>&1"
        " || [ $? -eq 3 ]"


rule measure:
    input:
        unpack(reference_input),
        h5="results/cases/{case}/{case}.h5",
        summary="results/cases/{case}/run.json",
    output:
        nc="results/cases/{case}/measure.nc",
    log:
        "results/logs/measure/{case}.log",
    benchmark:
        "results/benchmarks/measure/{case}.tsv"
    threads: 1
    params:
        values=case_values,
        member=run_member,
        measure=config["measure"],
    script:
        "../scripts/measure.py"
