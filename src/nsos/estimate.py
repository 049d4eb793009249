"""``nsos estimate``: for a workflow config, the simulation jobs and vehicle-updates per figure and
the predicted wall time at the kernel speed measured now (or given).  The numbers come from the
plan (``nsos.plan.summary`` and its cost model); this module only measures and prints."""

from __future__ import annotations

import sys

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


def main(configfile: str, ns_per_update: float | None = None, cores: int = 2, progress=None) -> int:
    try:
        with open(configfile) as fh:
            cfg = yaml.safe_load(fh)
        plan = nsplan.build(cfg)
    except OSError as e:
        raise ParameterError(f"configfile={configfile!r} is invalid: {e.strerror}") from None
    except (KeyError, TypeError, ValueError) as e:
        raise ParameterError(f"configfile={configfile!r} is invalid: missing or malformed key {e}") from None
    if cores < 1:
        raise ParameterError(f"cores={cores!r} is invalid: cores must be >= 1")
    lanes = max(1, min(int(cfg["seeds_per_job"]), int(cfg["seeds"]), LANES_MAX))
    speed = {k: ns_per_update for k in KINDS} if ns_per_update else measure(lanes, progress)
    print(f"config {configfile}: L={cfg['L']} steps={cfg['steps']} seeds={cfg['seeds']} "
          f"seeds_per_job={cfg['seeds_per_job']}; {len(plan.curves)} curves")
    print("kernel ns per vehicle-update" + ("" if ns_per_update else f" (measured now, one core, {lanes} lanes)") + ": "
          + ", ".join(f"{k} {v:.2f}" for k, v in speed.items()))
    print(f"{'figure':<24} {'curves':>6} {'jobs':>5} {'veh-updates':>12} {'core-s':>8}")
    rows = nsplan.summary(plan, speed)
    for r in rows:
        print(f"{r['figure']:<24} {r['curves']:>6} {r['jobs']:>5} {r['updates']:>12.3e} {r['core_s']:>8.0f}")
    jobs = sum(r["jobs"] for r in rows)
    work = sum(r["core_s"] for r in rows)
    over = jobs * nsplan.JOB_OVERHEAD_S
    wall = (work + over) / cores
    print(f"{'total':<24} {len(plan.curves):>6} {jobs:>5} {sum(r['updates'] for r in rows):>12.3e} {work:>8.0f}")
    print(f"job start-up: {jobs} jobs x {nsplan.JOB_OVERHEAD_S} s = {over:.0f} core-s "
          f"({100 * over / (work + over):.1f}% of the work)")
    print(f"predicted wall time on {cores} cores: {wall / 60:.1f} min (simulations only, perfect packing; "
          "tables, fits and plots add about a minute)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "config.yaml"))
