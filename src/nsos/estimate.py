"""``nsos estimate``: for a workflow config, the simulation jobs and vehicle-updates per figure and
the predicted wall time at the kernel speed measured now (or given).  The numbers come from the
plan (``nsos.plan.summary`` and its cost model); this module only measures and prints."""

from __future__ import annotations

import sys
from pathlib import Path

import yaml

from . import plan as nsplan
from .params import ParameterError
from .simulate import LANES_MAX

KINDS = ("det", "ns", "nsos")


#: (q, p) of the point timed for each kernel kind
_TIMED = {"det": (0.0, 0.0), "ns": (0.0, 0.25), "nsos": (0.25, 0.25)}


def measure(lanes: int = 100, progress=None) -> dict:
    """ns per vehicle-update of the three kernel paths at L = 1000, rho = 0.17 with ``lanes`` replicas
    advanced together (a simulation job runs its seeds as one group, so lanes = seeds per job);
    ``progress(iterable, desc)`` may wrap the loop in a progress bar."""
    import numba

    from .bench import time_group

    numba.set_num_threads(1)
    kinds = KINDS if progress is None else progress(KINDS, "nsos estimate: timing kernels")
    return {k: time_group(0.17, _TIMED[k][0], 4000, lanes=lanes, repeats=3, p=_TIMED[k][1]) for k in kinds}


def prediction(costs, cores: int) -> dict:
    """Wall time of the simulation jobs ``costs`` (s, start-up included) on ``cores`` cores, longest
    first (``plan.schedule``), then the post-processing: its longest chain, or its work spread over
    the cores where that is longer.  The critical path bounds it from below on any number of cores."""
    sim = nsplan.schedule(costs, cores)
    post = max(nsplan.POST_CHAIN_S, nsplan.POST_WORK_S / cores)
    return {"work_s": sum(costs) + nsplan.POST_WORK_S, "critical_s": max(costs, default=0) + nsplan.POST_CHAIN_S,
            "sim_wall_s": sim, "post_s": post, "wall_s": sim + post}


#: the Snakefile's own ``configfile:``, which the workflow's ``--configfile`` merges into
BASE_CONFIG = "config.yaml"


def config_files(configfile: str, base: str | None = None) -> list[str]:
    """The files the workflow reads with ``--configfile configfile``, in merge order: the
    Snakefile's own config.yaml (``base``; None: BASE_CONFIG where it exists, "": none), then it."""
    if base is None:
        base = BASE_CONFIG if Path(BASE_CONFIG).is_file() else ""
    if base and Path(base).resolve() != Path(configfile).resolve():
        return [base, configfile]
    return [configfile]


def merged_config(files: list[str]) -> dict:
    """``files`` merged in order as snakemake merges ``--configfile`` into its config, dict into
    dict, so a key a later file leaves out keeps the earlier file's value."""
    cfg = {}
    for name in files:
        try:
            with open(name) as fh:
                new = yaml.safe_load(fh) or {}
        except OSError as e:
            raise ParameterError(f"configfile={name!r} is invalid: {e.strerror}") from None
        except yaml.YAMLError as e:
            raise ParameterError(f"configfile={name!r} is invalid: not YAML ({e})") from None
        if not isinstance(new, dict):
            raise ParameterError(f"configfile={name!r} is invalid: a mapping of keys is needed, got "
                                 f"{type(new).__name__}")
        _merge(cfg, new)
    return cfg


def _merge(into: dict, new: dict) -> None:
    """snakemake's update_config: nested dicts merge key by key, anything else is replaced."""
    for k, v in new.items():
        if isinstance(v, dict) and isinstance(into.get(k), dict):
            _merge(into[k], v)
        else:
            into[k] = v


def main(configfile: str, ns_per_update: float | None = None, cores: int = 2, progress=None,
         plan_cores: int | None = None, base: str | None = None) -> int:
    """Print the plan's cost on ``cores`` cores, with the job layout planned for ``plan_cores``
    (default: the same cores, as `--config plan_cores=K` gives the workflow), for ``configfile``
    merged into ``base`` as the workflow's ``--configfile`` merges it (``config_files``)."""
    if cores < 1:
        raise ParameterError(f"cores={cores!r} is invalid: cores must be >= 1")
    if plan_cores is not None and plan_cores < 1:
        raise ParameterError(f"plan_cores={plan_cores!r} is invalid: plan_cores must be >= 1")
    files = config_files(configfile, base)
    cfg = merged_config(files)
    try:
        cfg["plan_cores"] = int(plan_cores or cores)
        plan = nsplan.build(cfg)
    except (KeyError, TypeError, ValueError) as e:
        raise ParameterError(f"configfile={configfile!r} is invalid: missing or malformed key {e}") from None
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
    costs = [nsplan.job_cost_s(c, b, speed) + nsplan.JOB_OVERHEAD_S for c, b in jobs]
    work = sum(r["core_s"] for r in rows)
    over = len(jobs) * nsplan.JOB_OVERHEAD_S
    print(f"{'total':<24} {len(plan.curves):>6} {len(jobs):>5} {sum(r['updates'] for r in rows):>12.3e} {work:>8.0f}")
    print(f"job start-up: {len(jobs)} jobs x {nsplan.JOB_OVERHEAD_S} s = {over:.0f} core-s "
          f"({100 * over / (work + over):.1f}% of the work)")
    cap = plan.job_cap_s()
    split = sum(len(plan.blocks(i)) > len(plan.seed_blocks(i)) for i in plan.curves)
    print(f"layout for plan_cores={plan.config.get('plan_cores', 2)}: longest job allowed "
          + (f"{cap:.0f} s at the loaded speeds" if cap != float("inf") else "unbounded")
          + f", {split} curves split into density/seed blocks")
    p = prediction(costs, cores)
    print(f"total work {p['work_s']:.0f} core-s (simulations {work + over:.0f} + tables, fits, figures and report "
          f"{nsplan.POST_WORK_S:.0f}); critical path {p['critical_s']:.0f} s (longest job {max(costs):.0f} s + "
          f"the longest chain after it, {nsplan.POST_CHAIN_S:.0f} s)")
    print(f"predicted wall time on {cores} cores: {p['wall_s'] / 60:.1f} min (longest job first onto the first free "
          f"core: {p['sim_wall_s']:.0f} s of simulations, then {p['post_s']:.0f} s); from an empty numba cache "
          f"add {nsplan.COMPILE_S:.0f} s of compilation: {(p['wall_s'] + nsplan.COMPILE_S) / 60:.1f} min")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "config.yaml"))
