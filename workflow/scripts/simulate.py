"""One simulation job: every density of one curve for one block of seeds -> one tidy CSV.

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
from nsos.simulate import curve_frame

sm = snakemake  # noqa: F821 (snakemake injects it)
pt, seeds = sm.params.point, list(sm.params.seeds)
with open(sm.log[0], "w") as log:
    if os.environ.get("NSOS_FAIL_CURVE") == sm.wildcards.curve:
        print(f"NSOS_FAIL_CURVE={sm.wildcards.curve!r}: failing on purpose (test-only)", file=log)
        sys.exit(3)
    t0 = time.perf_counter()

    def progress(i, rho, seconds):
        print(f"[{i + 1}/{len(pt['rhos'])}] rho={rho:g}: {len(seeds)} seeds in {seconds:.1f} s", file=log, flush=True)

    df = curve_frame(pt["L"], pt["rhos"], seeds, pt["vmax"], pt["p"], pt["q"], pt["steps"], pt["discard"],
                     rmax=pt["rmax"], g_every=pt["g_every"], threads=sm.threads, progress=progress, rule=pt["rule"])
    write_csv(df, sm.output[0])
    print(f"done in {time.perf_counter() - t0:.1f} s", file=log)
