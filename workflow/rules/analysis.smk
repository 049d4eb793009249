# Stage 3: the figures with fits (tau peaks and scaling exponents, correlation lengths) and the
# reproduction report with its claims as data, per reading ({variant}, nsos.point.paths).


use rule table as analyse with:
    output:
        table=paths.table("{fig}", "{variant}"),
        fit=paths.fit("{fig}", "{variant}"),
    log:
        paths.log("analyse", "{variant}{fig}"),
    benchmark:
        paths.benchmark("analyse", "{variant}{fig}")
    wildcard_constraints:
        fig=names(f for f in SIM_TABLES if f.fit),


rule reproduction:
    input:
        unpack(report_inputs),
    output:
        report=report(
            paths.report("{variant}"),
            caption="../report/reproduction.rst",
            category="Reproduction report",
        ),
        claims=paths.claims("{variant}"),
    log:
        paths.log("reproduction", "{variant}report"),
    benchmark:
        paths.benchmark("reproduction", "{variant}report")
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        code=WF.report_hash,
        config=WF.report_params(),
        reading=reading,
        claims=report_claims,
    script:
        "../scripts/reproduction.py"
