# Stage 2: one table per figure (mean, standard error, seeds per point) from the simulations,
# and Fig. 2's space-time record.  Which figure goes where comes from the registry.


rule table:
    input:
        sim_files,
    output:
        table="results/tables/{fig}.csv",
    log:
        "logs/table/{fig}.log",
    wildcard_constraints:
        fig=names(f for f in SIM_TABLES if not f.fit),
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        figure=lambda w: w.fig,
        cfg=table_params,
        code=TABLE_HASH,
    script:
        "../scripts/table.py"


for fig in FIGURES:
    if fig.source == "spacetime":

        rule:
            name:
                f"{fig.key}_table"
            output:
                table=fig.table_path,
            log:
                f"logs/table/{fig.name}.log",
            localrule: True
            conda:
                "../envs/nsos.yaml"
            params:
                figure=fig.name,
                spec=dict(sorted(config["figures"][fig.key].items())),  # key order of the file is no change
                code=CORE_HASH,
            script:
                "../scripts/table.py"
