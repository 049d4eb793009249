# nsos: every figure of Su et al., EPJ B 89 (2016) from the nsos package.
#   snakemake -j2 all                                # paper fidelity (config.yaml)
#   snakemake -j2 --configfile config/ci.yaml all    # reduced
#   snakemake -j2 variants                           # the claims under the other readings of rule II
#   snakemake -j2 <study>                            # a study beyond the paper (nsos.studies: followup, vdr, theory, jams)
# The config is validated against src/nsos/point/config.schema.yaml by nsos.point.config (workflow/rules/common.smk).
from snakemake.utils import min_version

min_version("9.0")


configfile: "config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/aggregate.smk"
include: "workflow/rules/analysis.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/variants.smk"
include: "workflow/rules/studies.smk"


rule all:
    default_target: True
    input:
        WF.all_targets(),
    localrule: True
