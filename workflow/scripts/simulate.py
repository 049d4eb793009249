"""One simulation job: every density of one curve for one block of seeds -> one tidy CSV (rule
simulate), or, with params.point["rules"], the curve under each of these readings of rule 2(II),
simulated together -> one CSV per reading, in that order (rule simulate_readings).

Columns: nsos.CSV_COLUMNS + transient_velocity_sum, draws, successes (+ g0..g<rmax> when the
curve accumulates g(r)).  Progress goes to the job's log.

Test-only: when the environment variable NSOS_FAIL_CURVE names this job's curve, the job fails on
purpose (tests/slurm/run.sh checks how a failure is reported and redone); it is no rule param, so
it never triggers a rerun.
"""

import os
import sys
import time

from nsos.io import write_csv
from nsos.simulate import curve_frames

sm = snakemake  # noqa: F821 (snakemake injects it)
pt, seeds = sm.params.point, list(sm.params.seeds)
with open(sm.log[0], "w") as log:
    if os.environ.get("NSOS_FAIL_CURVE") == sm.wildcards.curve:
        print(f"NSOS_FAIL_CURVE={sm.wildcards.curve!r}: failing on purpose (test-only)", file=log)
        sys.exit(3)
    t0 = time.perf_counter()

    def progress(i, rho, seconds):
        print(f"[{i + 1}/{len(pt['rhos'])}] rho={rho:g}: {len(seeds)} seeds in {seconds:.1f} s"
              + (f" under {', '.join(pt['rules'])}" if "rules" in pt else ""), file=log, flush=True)

    rules = pt.get("rules", [pt["rule"]])
    frames = curve_frames(pt["L"], pt["rhos"], seeds, pt["vmax"], pt["p"], pt["q"], pt["steps"], pt["discard"],
                          rmax=pt["rmax"], g_every=pt["g_every"], threads=sm.threads, progress=progress, rules=rules)
    for rule, path in zip(rules, sm.output, strict=True):
        write_csv(frames[rule], path)
    print(f"done in {time.perf_counter() - t0:.1f} s", file=log)
