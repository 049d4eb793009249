# Not part of `all`: the slow-to-start study (config vdr; docs/vdr.md) — the hysteresis loop of
# velocity-dependent randomization from the homogeneous and the jammed start, its window of
# metastability and the lifetime of the homogeneous state, under NS and under NSOS at each q and
# reading.  Its logic is nsos.vdr's: one job per part writes that part's table, one job the report
# (vdr.md and vdr.json), one job per figure of its registry.


rule vdr_provenance:
    output:
        paths.VDR_PROVENANCE,
    log:
        paths.log("vdr", "provenance"),
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        study=WF.study_config("vdr"),
        code=WF.vdr_hash,
    script:
        "../scripts/vdr_provenance.py"


rule warm_numba_vdr:
    output:
        touch(paths.warm_flag(WF.vdr_hash, "vdr")),
    log:
        paths.log("vdr", "warm_numba"),
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        code=WF.vdr_hash,
    script:
        "../scripts/vdr_warm.py"


for _part, _tables in WF.vdr_parts().items():

    rule:
        name:
            f"vdr_{_part}"
        input:
            paths.warm_flag(WF.vdr_hash, "vdr"),
        output:
            _tables,
        log:
            paths.log("vdr", _part),
        priority: WF.vdr_priority(_part)
        conda:
            "../envs/nsos.yaml"
        params:
            part=_part,
            study=WF.study_config("vdr"),
            code=WF.vdr_hash,
        script:
            "../scripts/vdr_part.py"


rule vdr_report:
    input:
        tables=[t for ts in WF.vdr_parts().values() for t in ts],
        provenance=paths.VDR_PROVENANCE,
    output:
        report=paths.VDR_REPORT,
        json=paths.VDR_JSON,
    log:
        paths.log("vdr", "report"),
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        study=WF.study_config("vdr"),
        code=WF.vdr_report_hash,
    script:
        "../scripts/vdr_report.py"


# one rule per figure of the study's registry (nsos.vdr.plots.FIGURES)
for _name in WF.vdr_figure_names():

    rule:
        name:
            f"vdr_figure_{_name}"
        input:
            tables=WF.vdr_figure_tables(_name),
            json=paths.VDR_JSON,
            provenance=paths.VDR_PROVENANCE,
        output:
            pdf=paths.vdr_figure(_name, "pdf"),
            png=paths.vdr_figure(_name, "png"),
        log:
            paths.log("vdr", f"figure_{_name}"),
        localrule: True
        conda:
            "../envs/nsos.yaml"
        params:
            name=_name,
            study=WF.study_config("vdr"),
            code=WF.vdr_plot_hash,
        script:
            "../scripts/vdr_figure.py"


rule vdr:
    input:
        WF.vdr_targets(),
    localrule: True
