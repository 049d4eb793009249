"""The n-cluster flows at the densities of one simulated curve (nsos.theory.study.run_curve)."""

from pathlib import Path

import pandas as pd

from nsos.io import write_csv
from nsos.theory import study

sm = snakemake  # noqa: F821 (snakemake injects it)
tables = {Path(p).stem: pd.read_csv(p) for p in sm.input.tables}
with open(sm.log[0], "w") as log:
    df = study.run_curve(tables, int(sm.params.vmax), float(sm.params.p), float(sm.params.q), dict(sm.params.theory),
                         sm.params.rule, log=lambda m: print(m, file=log, flush=True))
    write_csv(df, sm.output[0])
    print(f"wrote {sm.output[0]}: {len(df)} rows, {int((~df['converged']).sum())} unconverged", file=log)
