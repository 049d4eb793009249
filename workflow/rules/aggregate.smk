# Stage 2: one table per figure (mean, standard error, seeds per point) from the simulations.


rule table:
    input:
        sim_files,
    output:
        table="results/tables/{fig}.csv",
    log:
        "logs/table/{fig}.log",
    wildcard_constraints:
        fig="fig(0[3-8]|10|11)_[a-z_]+",
    conda:
        "../envs/nsos.yaml"
    params:
        fig=lambda w: fig_number(w.fig),
        code=TABLE_HASH,
        bootstrap=config["bootstrap"],
        correlation=config["correlation"],
        figures=config["figures"],
    script:
        "../scripts/table.py"


rule spacetime_table:
    output:
        table="results/tables/fig02_spacetime.csv",
    log:
        "logs/table/fig02_spacetime.log",
    conda:
        "../envs/nsos.yaml"
    params:
        spec=config["figures"]["fig02"],
        code=CORE_HASH,
    script:
        "../scripts/spacetime_table.py"
