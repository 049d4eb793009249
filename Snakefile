# nsos: every figure of Su et al., EPJ B 89 (2016) from the nsos package.
#   snakemake -j2 all                                # paper fidelity (config.yaml)
#   snakemake -j2 --configfile config/ci.yaml all    # reduced
from snakemake.utils import min_version, validate

min_version("9.0")


configfile: "config.yaml"


validate(config, "workflow/schemas/config.schema.yaml")


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/aggregate.smk"
include: "workflow/rules/analysis.smk"
include: "workflow/rules/figures.smk"


# Light rules stay on the submit host under a cluster executor (no effect on local runs).
localrules:
    all,
    warm_numba,
    table,
    spacetime_table,
    analyse,
    reproduction,
    fig01,
    fig02,
    fig03,
    fig04,
    fig05,
    fig06,
    fig07,
    fig08,
    fig09,
    fig10,
    fig11,
    fig12,
    fig13,
    fig14,


rule all:
    default_target: True
    input:
        figures=all_figures(),
        report="results/reproduction.md",
