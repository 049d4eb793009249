# Stage 1: the simulation fan-out, one job per (curve, seed block), and the provenance record of
# the run (rerun when the simulations change, nsos.provenance).


rule provenance:
    output:
        report(
            PROVENANCE,
            caption="../report/provenance.rst",
            category="Provenance",
        ),
    log:
        "logs/provenance.log",
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        simulations=SIM_SIGNATURE,
    script:
        "../scripts/provenance.py"


rule warm_numba:
    output:
        touch(f"results/numba_cache/warm-{CORE_HASH}.flag"),
    log:
        "logs/warm_numba.log",
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        code=CORE_HASH,
    script:
        "../scripts/warm_numba.py"


rule simulate:
    input:
        warm=f"results/numba_cache/warm-{CORE_HASH}.flag",
    output:
        "results/sim/{curve}/seeds{block}.csv",
    log:
        "logs/simulate/{curve}/seeds{block}.log",
    benchmark:
        "results/benchmarks/simulate/{curve}/seeds{block}.tsv"
    priority: sim_priority
    conda:
        "../envs/nsos.yaml"
    threads: config["threads"]
    resources:
        runtime=sim_runtime,
        mem_mb=1000,
    params:
        point=curve_params,
        seeds=block_seeds,
        code=CORE_HASH,
    script:
        "../scripts/simulate.py"
