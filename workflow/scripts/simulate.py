"""One simulation job: every density of one curve for one block of seeds -> one tidy CSV.

Columns: nsos.CSV_COLUMNS + transient_velocity_sum, draws, successes (+ g0..g<rmax> when the
curve accumulates g(r)).  Progress goes to the job's log.
"""

import sys
import time

import pandas as pd

from nsos.io import write_csv
from nsos.simulate import CSV_COLUMNS, EXTRA_COLUMNS, simulate_batch

sm = snakemake  # noqa: F821 (snakemake injects it)
pt, seeds = sm.params.point, list(sm.params.seeds)
with open(sm.log[0], "w") as log:
    if sm.params.fail:
        print(f"fail_curve={sm.wildcards.curve!r}: failing on purpose (test-only config flag)", file=log)
        sys.exit(3)
    t0 = time.perf_counter()
    frames = []
    for i, rho in enumerate(pt["rhos"]):
        t = time.perf_counter()
        res = simulate_batch(pt["L"], [rho], seeds, pt["vmax"], pt["p"], pt["q"], pt["steps"], pt["discard"],
                             rmax=pt["rmax"], g_every=pt["g_every"], threads=sm.threads)
        df = pd.DataFrame([r.row() for r in res])[CSV_COLUMNS + EXTRA_COLUMNS]
        if pt["rmax"]:
            g = pd.DataFrame([r.g for r in res], columns=[f"g{k}" for k in range(pt["rmax"] + 1)])
            df = pd.concat([df, g], axis=1)
        frames.append(df)
        print(f"[{i + 1}/{len(pt['rhos'])}] rho={rho:g}: {len(seeds)} seeds in {time.perf_counter() - t:.1f} s",
              file=log, flush=True)
    write_csv(pd.concat(frames, ignore_index=True), sm.output[0])
    print(f"done in {time.perf_counter() - t0:.1f} s", file=log)
