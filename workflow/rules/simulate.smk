# Stage 1: the simulation fan-out, one job per (curve, seed block), and the provenance record of
# the run (rerun when the simulations change, nsos.point.provenance).


rule provenance:
    output:
        report(
            paths.PROVENANCE,
            caption="../report/provenance.rst",
            category="Provenance",
        ),
    log:
        paths.log("provenance"),
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        simulations=WF.simulations_signature(),
    script:
        "../scripts/provenance.py"


rule warm_numba:
    output:
        touch(paths.warm_flag(WF.core_hash)),
    log:
        paths.log("warm_numba"),
    benchmark:
        paths.benchmark("warm_numba", "kernels")
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        code=WF.core_hash,
    script:
        "../scripts/warm_numba.py"


# Another model's kernels (the variant twolane's) compile apart, keyed by their own source hash.
for model in WF.other_models():

    rule:
        name:
            f"warm_numba_{model}"
        input:
            paths.warm_flag(WF.core_hash),
        output:
            touch(WF.model_warm_flag(model)),
        log:
            paths.log(f"warm_numba_{model}"),
        localrule: True
        conda:
            "../envs/nsos.yaml"
        params:
            code=WF.model_hashes[model],
            model=model,
        script:
            "../scripts/warm_numba.py"


rule simulate:
    input:
        warm=sim_warm,
    output:
        paths.sim("{curve}", "{block}"),
    log:
        paths.log("simulate", "{curve}", "seeds{block}"),
    benchmark:
        paths.sim_benchmark("{curve}", "{block}")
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
        code=sim_code,
    script:
        "../scripts/simulate.py"


# A q > 0 curve's block under every other reading in one job: the readings share their random
# numbers and advance in one group as many times as wide (nsos.runs.simulation.curve_frames),
# bit-identical to one job per reading (tests/test_determinism.py) and faster than those jobs
# (docs/performance.md).  Their kernels compile apart from the main run's, once, after those.
if WF.fused:

    rule warm_numba_readings:
        input:
            paths.warm_flag(WF.core_hash),
        output:
            touch(paths.warm_flag(WF.core_hash, "readings")),
        log:
            paths.log("warm_numba_readings"),
        localrule: True
        conda:
            "../envs/nsos.yaml"
        params:
            code=WF.core_hash,
            readings=True,
        script:
            "../scripts/warm_numba.py"

    rule simulate_readings:
        input:
            warm=paths.warm_flag(WF.core_hash, "readings"),
        output:
            WF.fused_outputs(),
        log:
            paths.log("simulate", "{curve}_readings", "seeds{block}"),
        benchmark:
            paths.sim_benchmark("{curve}_readings", "{block}")
        priority: fused_priority
        conda:
            "../envs/nsos.yaml"
        threads: config["threads"]
        resources:
            runtime=fused_runtime,
            mem_mb=1000,
        params:
            point=fused_params,
            seeds=block_seeds,
            code=WF.core_hash,
        script:
            "../scripts/simulate.py"

    ruleorder: simulate_readings > simulate
