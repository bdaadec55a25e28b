# Dam-break demo: simulate a scene config, then plot the surge front against the reference.


rule simulate_dam_break:
    input:
        config="config/{case}.yaml",
    output:
        h5="results/{case}/{case}.h5",
        xdmf="results/{case}/{case}.xdmf",
    log:
        "results/logs/simulate/{case}.log",
    benchmark:
        "results/benchmarks/simulate/{case}.tsv"
    threads: 2
    shell:
        "python -m scoursph run {input.config} --out results/{wildcards.case} --threads {threads} > {log} 2>&1"


rule plot_dam_break_front:
    input:
        h5="results/{case}/{case}.h5",
        ref=config["martin_moyce_front"],
    output:
        png="results/{case}/front.png",
    log:
        "results/logs/plot/{case}.log",
    benchmark:
        "results/benchmarks/plot/{case}.tsv"
    threads: 1
    shell:
        "python -m scoursph.plots {input.h5} {input.ref} {output.png} > {log} 2>&1"
