"""One simulation job: every density of one curve for one block of seeds -> one tidy CSV (rule
simulate), or, with params.point["rules"], the curve under each of these readings of rule 2(II),
simulated together -> one CSV per reading, in that order (rule simulate_readings).

Columns: nsos.CSV_COLUMNS + transient_velocity_sum, draws, successes (+ g0..g<rmax> when the
curve accumulates g(r)).  Progress goes to the job's log.
"""

import time

from nsos import Params
from nsos.runs import simulation
from nsos.point.io import write_csv

sm = snakemake  # noqa: F821 (snakemake injects it)
pt, seeds = dict(sm.params.point), list(sm.params.seeds)
rhos, g_every, rules = pt.pop("rhos"), pt.pop("g_every"), pt.pop("rules", None)
P = Params(rho=rhos[0], **pt)  # the curve's point (nsos.planning.plan.Curve.job_point)
fused, rules = rules is not None, rules or [P.rule]
with open(sm.log[0], "w") as log:
    t0 = time.perf_counter()

    def progress(i, rho, seconds):
        print(f"[{i + 1}/{len(rhos)}] rho={rho:g}: {len(seeds)} seeds in {seconds:.1f} s"
              + (f" under {', '.join(rules)}" if fused else ""), file=log, flush=True)

    frames = simulation.curve_frames(P, seeds, rules=rules, rhos=rhos, g_every=g_every, threads=sm.threads,
                                     progress=progress)
    for rule, path in zip(rules, sm.output, strict=True):
        write_csv(frames[rule], path)
    print(f"done in {time.perf_counter() - t0:.1f} s", file=log)
