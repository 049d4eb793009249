# Not part of `all`: the follow-up study (config followup; docs/followup.md) — loop detectors on the
# ring and the open road, the synchronized-flow criterion with its controls, the open road calibrated
# on the exact TASEP currents and its (alpha, beta) phase diagram.  Its logic is nsos.followup's:
# one job per part of the study writes that part's tables, one job the report and the figures.


# the study's own provenance record: made again when its simulations or its config change
rule followup_provenance:
    output:
        paths.FOLLOWUP_PROVENANCE,
    log:
        paths.log("followup", "provenance"),
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        study=WF.config["followup"],
        code=WF.followup_hash,
    script:
        "../scripts/provenance.py"


rule warm_numba_followup:
    output:
        touch(paths.warm_flag(WF.followup_hash, "followup")),
    log:
        paths.log("followup", "warm_numba"),
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        code=WF.followup_hash,
        followup=True,
    script:
        "../scripts/warm_numba.py"


for _part, _tables in WF.followup_parts().items():

    rule:
        name:
            f"followup_{_part}"
        input:
            paths.warm_flag(WF.followup_hash, "followup"),
        output:
            _tables,
        log:
            paths.log("followup", _part),
        conda:
            "../envs/nsos.yaml"
        params:
            part=_part,
            study=WF.config["followup"],
            code=WF.followup_hash,
        script:
            "../scripts/followup_part.py"


rule followup_report:
    input:
        tables=[t for ts in WF.followup_parts().values() for t in ts],
        provenance=paths.FOLLOWUP_PROVENANCE,
    output:
        report=paths.FOLLOWUP_REPORT,
        json=paths.FOLLOWUP_JSON,
        figures=WF.followup_figures(),
    log:
        paths.log("followup", "report"),
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        study=WF.config["followup"],
        code=WF.followup_report_hash,
    script:
        "../scripts/followup_report.py"


rule followup:
    input:
        WF.followup_targets(),
    localrule: True
