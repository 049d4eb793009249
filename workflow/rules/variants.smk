# Not part of `all`: the claims under the other readings of rule 2(II) and on the two-lane road
# (config variants; docs/model.md "Readings of rule II", "The two-lane road").  Every table, fit,
# report and figure of a variant comes from the rules above with its output prefix {variant}; this
# file only names the targets, builds results/variants.md, the claims x the variants, from each
# variant's claims.json, and draws NSOS against the two-lane road.


rule variants_table:
    input:
        claims=list(WF.variants.claims().values()),
        compared=WF.variants.compared_tables(),
    output:
        paths.VARIANTS_TABLE,
    log:
        paths.log("variants", "variants_table"),
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        readings=list(WF.variants.claims()),
        figure=WF.variants.compared().get("figure", ""),
        code=WF.report_hash,
    script:
        "../scripts/variants.py"


if WF.variants.compared():

    rule twolane_compare:
        input:
            one=WF.variants.compared()["one"],
            two=WF.variants.compared()["two"],
            provenance=paths.PROVENANCE,
        output:
            pdf=WF.variants.compared()["pdf"],
            png=WF.variants.compared()["png"],
        log:
            paths.log("variants", "twolane_compare"),
        localrule: True
        conda:
            "../envs/nsos.yaml"
        params:
            code=WF.variants.plot_hash,
        script:
            "../scripts/variants.py"


rule variants:
    input:
        WF.variants.targets(),
    localrule: True
