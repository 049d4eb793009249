"""``nsos estimate``: for a workflow config, the simulation jobs and vehicle-updates per figure and
the predicted wall time at the kernel speed measured now (or given); ``nsos calibrate``: the cost
model's constants fitted to the benchmark records of a run.  The numbers come from the plan
(``nsos.planning.plan.summary``) and ``nsos.planning.costmodel``; this module only measures and prints."""

from __future__ import annotations

from pathlib import Path

from ..point import config as nsconfig
from ..planning import costmodel
from ..point import paths
from ..planning import plan as nsplan
from ..planning.bench import time_group
from ..point.params import ParameterError
from ..runs.simulation import LANES_MAX
from .workflow import Workflow

KINDS = ("det", "ns", "nsos")


#: (q, p) of the point timed for each kernel kind
_TIMED = {"det": (0.0, 0.0), "ns": (0.0, 0.25), "nsos": (0.25, 0.25)}


def measure(lanes: int = 100, progress=None) -> dict:
    """ns per vehicle-update of the three kernel paths at L = 1000, rho = 0.17 with ``lanes`` replicas
    advanced together (a simulation job runs its seeds as one group, so lanes = seeds per job);
    ``progress(iterable, desc)`` may wrap the loop in a progress bar."""
    import numba

    numba.set_num_threads(1)
    kinds = KINDS if progress is None else progress(KINDS, "nsos estimate: timing kernels")
    return {k: time_group(0.17, _TIMED[k][0], 4000, lanes=lanes, repeats=3, p=_TIMED[k][1]) for k in kinds}


def prediction(costs, cores: int) -> dict:
    """Wall time of the simulation jobs ``costs`` (s, start-up included) on ``cores`` cores, longest
    first (``plan.schedule``), then the post-processing: its longest chain, or its work spread over
    the cores where that is longer.  The critical path bounds it from below on any number of cores."""
    sim = costmodel.schedule(costs, cores)
    post = max(costmodel.POST_CHAIN_S, costmodel.POST_WORK_S / cores)
    return {"work_s": sum(costs) + costmodel.POST_WORK_S, "critical_s": max(costs, default=0) + costmodel.POST_CHAIN_S,
            "sim_wall_s": sim, "post_s": post, "wall_s": sim + post}


def main(configfile: str, ns_per_update: float | None = None, cores: int = 2, progress=None,
         plan_cores: int | None = None, base: str | None = None) -> int:
    """Print the plan's cost on ``cores`` cores, with the job layout planned for ``plan_cores``
    (default: the same cores, as `--config plan_cores=K` gives the workflow), for ``configfile``
    merged into ``base`` and validated as the workflow reads it (``nsos.point.config``)."""
    if cores < 1:
        raise ParameterError(f"cores={cores!r} is invalid: cores must be >= 1")
    if plan_cores is not None and plan_cores < 1:
        raise ParameterError(f"plan_cores={plan_cores!r} is invalid: plan_cores must be >= 1")
    files = nsconfig.config_files(configfile, base)
    plan = _workflow(configfile, base, {"plan_cores": int(plan_cores or cores)}).plans[""]
    cfg = plan.config
    lanes = max(1, min(int(cfg["seeds_per_job"]), int(cfg["seeds"]), LANES_MAX))
    speed = {k: ns_per_update for k in KINDS} if ns_per_update else measure(lanes, progress)
    print(f"config {' + '.join(files)}: L={cfg['L']} steps={cfg['steps']} seeds={cfg['seeds']} "
          f"seeds_per_job={cfg['seeds_per_job']}; {len(plan.curves)} curves")
    print("kernel ns per vehicle-update" + ("" if ns_per_update else f" (measured now, one core, {lanes} lanes)") + ": "
          + ", ".join(f"{k} {v:.2f}" for k, v in speed.items()))
    print(f"{'figure':<24} {'curves':>6} {'jobs':>5} {'veh-updates':>12} {'core-s':>8}")
    rows = nsplan.summary(plan, speed)
    for r in rows:
        print(f"{r['figure']:<24} {r['curves']:>6} {r['jobs']:>5} {r['updates']:>12.3e} {r['core_s']:>8.0f}")
    jobs = [(plan.curves[i], b) for i, b in plan.job_list()]
    costs = [costmodel.job_cost_s(c, b, speed) + costmodel.JOB_OVERHEAD_S for c, b in jobs]
    work = sum(r["core_s"] for r in rows)
    over = len(jobs) * costmodel.JOB_OVERHEAD_S
    print(f"{'total':<24} {len(plan.curves):>6} {len(jobs):>5} {sum(r['updates'] for r in rows):>12.3e} {work:>8.0f}")
    print(f"job start-up: {len(jobs)} jobs x {costmodel.JOB_OVERHEAD_S} s = {over:.0f} core-s "
          f"({100 * over / (work + over):.1f}% of the work)")
    cap = plan.job_cap_s()
    split = sum(len(plan.blocks(i)) > len(plan.seed_blocks(i)) for i in plan.curves)
    print(f"layout for plan_cores={plan.config.get('plan_cores', 2)}: longest job allowed "
          + (f"{cap:.0f} s at the loaded speeds" if cap != float("inf") else "unbounded")
          + f", {split} curves split into density/seed blocks")
    p = prediction(costs, cores)
    print(f"total work {p['work_s']:.0f} core-s (simulations {work + over:.0f} + tables, fits, figures and report "
          f"{costmodel.POST_WORK_S:.0f}); critical path {p['critical_s']:.0f} s (longest job {max(costs):.0f} s + "
          f"the longest chain after it, {costmodel.POST_CHAIN_S:.0f} s)")
    print(f"predicted wall time on {cores} cores: {p['wall_s'] / 60:.1f} min (longest job first onto the first free "
          f"core: {p['sim_wall_s']:.0f} s of simulations, then {p['post_s']:.0f} s); from an empty numba cache "
          f"add {costmodel.COMPILE_S:.0f} s of compilation: {(p['wall_s'] + costmodel.COMPILE_S) / 60:.1f} min")
    return 0


def _workflow(configfile: str, base: str | None, overrides: dict | None = None) -> Workflow:
    """The Workflow of ``configfile`` as ``snakemake --configfile`` reads it; ParameterError (exit 2)
    names the file and the offending key."""
    try:
        return Workflow(nsconfig.load(configfile, base, overrides))
    except nsconfig.ConfigError as e:
        msg = str(e)
        raise ParameterError(msg if msg.startswith("configfile=") else f"configfile={configfile!r} is invalid: {msg}") \
            from None


def post_seconds(bench_dir) -> dict:
    """The jobs after the simulations in a run's benchmark records: their total ("work_s") and the
    longest chain, the longest table or fit, then the longest figure, then the longest report
    ("chain_s")."""
    root = Path(bench_dir)
    longest = {}
    total = 0.0
    for kind in ("table", "analyse", "figure", "reproduction"):
        secs = [costmodel.benchmark_seconds(f) for f in (root / kind).rglob("*.tsv")]
        total += sum(secs)
        longest[kind] = max(secs, default=0.0)
    return {"work_s": total, "chain_s": max(longest["table"], longest["analyse"]) + longest["figure"]
            + longest["reproduction"]}


def calibrate(configfile: str, bench_dir: str = f"{paths.RESULTS}/benchmarks", base: str | None = None,
              write: bool = True, source: str = "") -> dict:
    """Fit the cost model (``nsos.planning.costmodel.calibrate``) to the benchmark records a run of
    ``configfile`` left under ``bench_dir`` and write them to ``costmodel.json`` (``write``)."""
    wf = _workflow(configfile, base)
    root = Path(bench_dir)
    jobs = []
    for tsv in sorted((root / "simulate").glob("*/seeds*.tsv")):
        cid, block = tsv.parent.name, tsv.stem.removeprefix("seeds")
        if cid not in wf.curves.curves:
            continue  # a several-readings job, or a curve of another config
        c = wf.curves.curves[cid]
        jobs.append((costmodel.kind(c), bool(c.rmax), costmodel.block_updates(c, nsplan.parse_block(block)),
                     costmodel.benchmark_seconds(tsv)))
    if not jobs:
        raise ParameterError(f"bench_dir={bench_dir!r} is invalid: no simulate benchmark records of this config")
    warm = root / "warm_numba" / "kernels.tsv"
    constants = costmodel.calibrate(jobs, post_seconds(root), costmodel.benchmark_seconds(warm) if warm.is_file()
                                    else None, (source + "; " if source else "") + f"fitted by nsos calibrate to {bench_dir} ({configfile})")
    if write:
        costmodel.write(constants)
    return constants
