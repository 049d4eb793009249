# nsos: every figure of Su et al., EPJ B 89 (2016) from the nsos package.
#   snakemake -j2 all                                # paper fidelity (config.yaml)
#   snakemake -j2 --configfile config/ci.yaml all    # reduced
#   snakemake -j2 variants                           # the claims under the other readings of rule II
from snakemake.utils import min_version, validate

min_version("9.0")


configfile: "config.yaml"


validate(config, "workflow/schemas/config.schema.yaml")


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/aggregate.smk"
include: "workflow/rules/analysis.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/variants.smk"


rule all:
    default_target: True
    input:
        figures=all_figures(),
        report="results/reproduction.md",
    localrule: True
