"""``nsos estimate``: for a workflow config, the simulation jobs and vehicle-updates per figure and
the predicted wall time at the kernel speed measured now (or given)."""

from __future__ import annotations

import sys

import yaml

from . import plan as nsplan
from .params import ParameterError

#: seconds of interpreter start, imports and numba cache load per simulation job (1.0-1.4 s measured on the
#: 2-core reference machine, docs/performance.md)
JOB_OVERHEAD_S = 1.2


def measure(lanes: int = 100) -> dict:
    """ns per vehicle-update of the three kernel paths at L = 1000, rho = 0.17 with ``lanes`` replicas
    advanced together (a simulation job runs its seeds as one group, so lanes = seeds per job)."""
    import numba

    from .bench import time_group

    numba.set_num_threads(1)
    return {"det": time_group(0.17, 0.0, 4000, lanes=lanes, repeats=3, p=0.0),
            "ns": time_group(0.17, 0.0, 4000, lanes=lanes, repeats=3, p=0.25),
            "nsos": time_group(0.17, 0.25, 4000, lanes=lanes, repeats=3, p=0.25)}


#: ns per vehicle-update inside the jobs of the full run under the two-job load (median per kind,
#: docs/performance.md); the workflow orders its simulation jobs by the time these predict
LOADED_NS_PER_UPDATE = {"det": 0.38, "ns": 0.76, "nsos": 1.8}


def kind(c) -> str:
    return "nsos" if c.q > 0 else ("det" if c.p == 0 else "ns")


def main(configfile: str, ns_per_update: float | None = None, cores: int = 2) -> int:
    try:
        with open(configfile) as fh:
            cfg = yaml.safe_load(fh)
        P = nsplan.build(cfg)
    except OSError as e:
        raise ParameterError(f"configfile={configfile!r} is invalid: {e.strerror}") from None
    except (KeyError, TypeError, ValueError) as e:
        raise ParameterError(f"configfile={configfile!r} is invalid: missing or malformed key {e}") from None
    if cores < 1:
        raise ParameterError(f"cores={cores!r} is invalid: cores must be >= 1")
    lanes = max(1, min(int(cfg["seeds_per_job"]), int(cfg["seeds"]), 128))  # simulate_batch's default lanes cap
    speed = {k: ns_per_update for k in ("det", "ns", "nsos")} if ns_per_update else measure(lanes)
    print(f"config {configfile}: L={cfg['L']} steps={cfg['steps']} seeds={cfg['seeds']} "
          f"seeds_per_job={cfg['seeds_per_job']}; {len(P.curves)} curves")
    print("kernel ns per vehicle-update" + ("" if ns_per_update else f" (measured now, one core, {lanes} lanes)") + ": "
          + ", ".join(f"{k} {v:.2f}" for k, v in speed.items()))
    print(f"{'figure':<24} {'curves':>6} {'jobs':>5} {'veh-updates':>12} {'core-s':>8}")
    seen: set = set()
    tot_jobs = tot_upd = tot_s = 0.0
    nblocks = len(P.seed_blocks())
    for fig in sorted(P.figure_curves):
        new = [i for i in P.figure_curves[fig] if i not in seen]
        seen.update(new)
        upd = sum(P.curves[i].updates_per_seed() * P.seeds for i in new)
        sec = sum(P.curves[i].updates_per_seed() * P.seeds * speed[kind(P.curves[i])] * 1e-9 for i in new)
        jobs = len(new) * nblocks
        tot_jobs += jobs
        tot_upd += upd
        tot_s += sec
        print(f"{nsplan.fig_name(fig):<24} {len(P.figure_curves[fig]):>6} {jobs:>5} {upd:>12.3e} {sec:>8.0f}")
    over = tot_jobs * JOB_OVERHEAD_S
    wall = (tot_s + over) / cores
    print(f"{'total':<24} {len(P.curves):>6} {int(tot_jobs):>5} {tot_upd:>12.3e} {tot_s:>8.0f}")
    print(f"job start-up: {int(tot_jobs)} jobs x {JOB_OVERHEAD_S} s = {over:.0f} core-s "
          f"({100 * over / (tot_s + over):.1f}% of the work)")
    print(f"predicted wall time on {cores} cores: {wall / 60:.1f} min (simulations only, perfect packing; "
          "tables, fits and plots add about a minute)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "config.yaml"))
