# Stage 2: one table per figure (mean, standard error, seeds per point) from the simulations, under
# the reading of the output prefix {variant} (nsos.point.paths), and Fig. 2's space-time record.  Which
# figure goes where comes from the registry.


rule table:
    input:
        sim_files,
    output:
        table=paths.table("{fig}", "{variant}"),
    log:
        paths.log("table", "{variant}{fig}"),
    benchmark:
        paths.benchmark("table", "{variant}{fig}")
    wildcard_constraints:
        fig=names(f for f in SIM_TABLES if not f.fit),
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        figure=lambda w: w.fig,
        cfg=table_params,
        code=WF.table_hash,
    script:
        "../scripts/table.py"


for fig in FIGURES:
    if fig.source == "spacetime":

        rule:
            name:
                f"{fig.key}_table"
            output:
                table=fig.table_file(),
            log:
                paths.log("table", fig.name),
            localrule: True
            conda:
                "../envs/nsos.yaml"
            params:
                figure=fig.name,
                spec=dict(sorted(config["figures"][fig.key].items())),  # key order of the file is no change
                code=WF.core_hash,
            script:
                "../scripts/table.py"
