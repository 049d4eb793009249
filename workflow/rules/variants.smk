# Stage 5, not part of `all`: the claims under the other readings of rule 2(II) (config
# variants.rules; docs/model.md "Readings of rule II").  Per reading: every table and fit, the
# report, and the figures variants.figures; then results/variants.md, the claims x the readings.


# A q > 0 curve's block under every reading of FUSED_RULES in one job: the readings share their
# random numbers and advance in one group twice as wide (nsos.simulate.curve_frames), bit-identical
# to one job per reading (tests/test_determinism.py), in about 0.84 of the time of those jobs
# (docs/performance.md).  Their kernels compile apart from the main run's, once, after those.
if FUSED_RULES:

    rule warm_numba_readings:
        input:
            f"results/numba_cache/warm-{CORE_HASH}.flag",
        output:
            touch(f"results/numba_cache/warm-readings-{CORE_HASH}.flag"),
        log:
            "logs/warm_numba_readings.log",
        localrule: True
        conda:
            "../envs/nsos.yaml"
        params:
            code=CORE_HASH,
            readings=True,
        script:
            "../scripts/warm_numba.py"

    rule simulate_readings:
        input:
            warm=f"results/numba_cache/warm-readings-{CORE_HASH}.flag",
        output:
            [
                f"results/sim/{{curve}}{nsplan.rule_suffix(r)}/seeds{{block}}.csv"
                for r in FUSED_RULES
            ],
        log:
            "logs/simulate/{curve}_readings/seeds{block}.log",
        benchmark:
            "results/benchmarks/simulate/{curve}_readings/seeds{block}.tsv"
        priority: readings_priority
        conda:
            "../envs/nsos.yaml"
        threads: config["threads"]
        resources:
            runtime=readings_runtime,
            mem_mb=1000,
        params:
            point=readings_params,
            seeds=block_seeds,
            code=CORE_HASH,
        script:
            "../scripts/simulate.py"

    ruleorder: simulate_readings > simulate


use rule table as variant_table with:
    output:
        table="results/variants/{rule}/tables/{fig}.csv",
    log:
        "logs/variants/{rule}/table/{fig}.log",
    wildcard_constraints:
        fig=names(f for f in SIM_TABLES if not f.fit),
        rule="|".join(VARIANT_RULES),


use rule table as variant_analyse with:
    output:
        table="results/variants/{rule}/tables/{fig}.csv",
        fit="results/variants/{rule}/analysis/{fig}_fit.csv",
    log:
        "logs/variants/{rule}/analyse/{fig}.log",
    wildcard_constraints:
        fig=names(f for f in SIM_TABLES if f.fit),
        rule="|".join(VARIANT_RULES),


use rule reproduction as variant_reproduction with:
    input:
        tables=[f"results/variants/{{rule}}/tables/{f.name}.csv" for f in SIM_TABLES],
        fits=[
            f"results/variants/{{rule}}/analysis/{f.name}_fit.csv"
            for f in SIM_TABLES
            if f.fit
        ],
        provenance=PROVENANCE,
    output:
        "results/variants/{rule}/reproduction.md",
    log:
        "logs/variants/{rule}/reproduction.log",
    wildcard_constraints:
        rule="|".join(VARIANT_RULES),


for fig in [nsfigures.figure(n) for n in config["variants"]["figures"]]:

    rule:
        name:
            f"{fig.key}_variant"
        input:
            **{
                k: v.replace("results/", "results/variants/{rule}/")
                for k, v in fig.inputs().items()
            },
            provenance=PROVENANCE,
        output:
            pdf=f"paper_figures/variants/{fig.name}_{{rule}}.pdf",
            png=f"paper_figures/variants/{fig.name}_{{rule}}.png",
        log:
            f"logs/variants/{{rule}}/figures/{fig.name}.log",
        wildcard_constraints:
            rule="|".join(VARIANT_RULES),
        localrule: True
        conda:
            "../envs/nsos.yaml"
        params:
            figure=fig.name,
            spec=nsfigures.plot_config(fig, config),
            code=plot_hash(fig),
        script:
            "../scripts/figure.py"


rule variants_table:
    input:
        main="results/reproduction.md",
        reports=[f"results/variants/{r}/reproduction.md" for r in VARIANT_RULES],
        flows=[nsfigures.BY_NUMBER[3].table_path]
        + [
            f"results/variants/{r}/tables/{nsfigures.BY_NUMBER[3].name}.csv"
            for r in VARIANT_RULES
        ],
    output:
        "results/variants.md",
    log:
        "logs/variants/variants_table.log",
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        rules=["headway"] + VARIANT_RULES,
        code=REPORT_HASH,
    script:
        "../scripts/variants.py"


rule variants:
    input:
        table="results/variants.md",
        figures=[
            f"paper_figures/variants/{nsfigures.figure(n).name}_{r}.{ext}"
            for n in config["variants"]["figures"]
            for r in VARIANT_RULES
            for ext in ("pdf", "png")
        ],
    localrule: True
