# Stage 3: the figures with fits (tau peaks and scaling exponents, correlation lengths) and the
# reproduction report.


use rule table as analyse with:
    output:
        table="results/tables/{fig}.csv",
        fit="results/analysis/{fig}_fit.csv",
    log:
        "logs/analyse/{fig}.log",
    wildcard_constraints:
        fig=names(f for f in SIM_TABLES if f.fit),


rule reproduction:
    input:
        tables=[f.table_path for f in SIM_TABLES],
        fits=[f.fit_path for f in SIM_TABLES if f.fit],
        provenance=PROVENANCE,
    output:
        report(
            "results/reproduction.md",
            caption="../report/reproduction.rst",
            category="Reproduction report",
        ),
    log:
        "logs/reproduction.log",
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        code=REPORT_HASH,
        config=nsreport.report_config(config),
    script:
        "../scripts/reproduction.py"
