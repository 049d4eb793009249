# Stage 3: fits (tau peaks and scaling exponents, correlation lengths), critical densities and the
# reproduction report.


rule analyse:
    input:
        sim_files,
    output:
        table="results/tables/{fig}.csv",
        fit="results/analysis/{fig}_fit.csv",
    log:
        "logs/analyse/{fig}.log",
    wildcard_constraints:
        fig="fig(09|12|13|14)_[a-z_]+",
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


rule reproduction:
    input:
        tables=[f"results/tables/{nsplan.fig_name(n)}.csv" for n in range(3, 15)],
        fits=[f"results/analysis/{nsplan.fig_name(n)}_fit.csv" for n in (9, 12, 13, 14)],
    output:
        report(
            "results/reproduction.md",
            caption="../report/reproduction.rst",
            category="Reproduction report",
        ),
    log:
        "logs/reproduction.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=REPORT_HASH,
        config=config,
    script:
        "../scripts/reproduction.py"
