# scoursph study workflow.  For now it runs the water-engine demo (a dam break and its
# surge-front figure against Martin & Moyce 1952); the parameter-study rules of the scour
# cases come with the scour issue.  Run: snakemake --cores 2
configfile: "config/config.yaml"

include: "workflow/rules/dam_break.smk"


rule all:
    input:
        expand("results/{case}/front.png", case=config["dam_break_cases"]),
