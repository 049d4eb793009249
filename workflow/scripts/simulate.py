"""One simulation job: every density of one curve for one block of seeds -> one tidy CSV (rule
simulate), or, with params.point["rules"], the curve under each of these readings of rule 2(II),
simulated together -> one CSV per reading, in that order (rule simulate_readings).

Columns: nsos.CSV_COLUMNS + transient_velocity_sum, draws, successes (+ g0..g<rmax> when the
curve accumulates g(r)).  Progress goes to the job's log.
"""

import time

from nsos.io import write_csv
from nsos.params import EXTENSIONS
from nsos.simulate import curve_frames

sm = snakemake  # noqa: F821 (snakemake injects it)
pt, seeds = sm.params.point, list(sm.params.seeds)
with open(sm.log[0], "w") as log:
    t0 = time.perf_counter()

    def progress(i, rho, seconds):
        print(f"[{i + 1}/{len(pt['rhos'])}] rho={rho:g}: {len(seeds)} seeds in {seconds:.1f} s"
              + (f" under {', '.join(pt['rules'])}" if "rules" in pt else ""), file=log, flush=True)

    rules = pt.get("rules", [pt["rule"]])
    frames = curve_frames(pt["L"], pt["rhos"], seeds, pt["vmax"], pt["p"], pt["q"], pt["steps"], pt["discard"],
                          rmax=pt["rmax"], g_every=pt["g_every"], threads=sm.threads, progress=progress, rules=rules,
                          model=pt["model"], **{k: pt[k] for k in EXTENSIONS if k in pt})
    for rule, path in zip(rules, sm.output, strict=True):
        write_csv(frames[rule], path)
    print(f"done in {time.perf_counter() - t0:.1f} s", file=log)
