# Not part of `all`: the studies beyond the paper (nsos.studies; docs/extending.md, "A study"), each
# declared once in its package.  The same rules serve every study: its provenance record (or the
# main run's), the warm-up of its kernels, one rule per job (each writes its tables and takes as
# its param only the config it reads), its report, one rule per figure, and the target named
# after it (`snakemake -j2 <study>`).


for _study in WF.studies.all():
    _name = _study.name

    if _study.own_provenance:

        # made again when the study's simulations or its config change
        rule:
            name:
                f"{_name}_provenance"
            output:
                paths.study_provenance(_name),
            log:
                paths.log(_name, "provenance"),
            localrule: True
            conda:
                "../envs/nsos.yaml"
            params:
                study=WF.studies.section(_name),
                code=WF.studies.hash(_name),
            script:
                "../scripts/provenance.py"

    rule:
        name:
            f"warm_numba_{_name}"
        output:
            touch(paths.warm_flag(WF.studies.hash(_name), _name)),
        log:
            paths.log(_name, "warm_numba"),
        localrule: True
        conda:
            "../envs/nsos.yaml"
        params:
            study=_name,
            code=WF.studies.hash(_name),
        script:
            "../scripts/warm_numba.py"

    for _job in WF.studies.jobs(_name):

        rule:
            name:
                f"{_name}_{_job.name}"
            input:
                WF.studies.job_inputs(_name, _job),
            output:
                WF.studies.job_outputs(_name, _job),
            log:
                paths.log(_name, _job.log_name),
            priority: _job.priority
            localrule: not _job.simulates
            conda:
                "../envs/nsos.yaml"
            params:
                study=_name,
                job=_job.name,
                config=_job.config,
                code=WF.studies.hash(_name),
            script:
                "../scripts/study_job.py"

    rule:
        name:
            f"{_name}_report"
        input:
            **WF.studies.report_inputs(_name),
        output:
            list(WF.studies.reports(_name).values()),
        log:
            paths.log(_name, "report"),
        localrule: True
        conda:
            "../envs/nsos.yaml"
        params:
            study=_name,
            config=_study.report_config(config),
            code=WF.studies.hash(_name, "report"),
        script:
            "../scripts/study_report.py"

    for _figure in _study.figures:

        rule:
            name:
                f"{_name}_figure_{_figure}"
            input:
                tables=WF.studies.figure_tables(_name, _figure),
                reports=list(WF.studies.reports(_name).values()),
                provenance=WF.studies.report_inputs(_name)["provenance"],
            output:
                pdf=paths.study_figure(_name, _figure, "pdf"),
                png=paths.study_figure(_name, _figure, "png"),
            log:
                paths.log(_name, f"figure_{_figure}"),
            localrule: True
            conda:
                "../envs/nsos.yaml"
            params:
                study=_name,
                figure=_figure,
                config=_study.report_config(config),
                code=WF.studies.hash(_name, "plot"),
            script:
                "../scripts/study_figure.py"

    rule:
        name:
            _name
        input:
            WF.studies.targets(_name),
        localrule: True
