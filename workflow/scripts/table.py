"""A figure's table (and, for Figs. 9, 12-14, its fit table) from its simulation outputs."""

import pandas as pd

from nsos import tables
from nsos.io import write_csv

sm = snakemake  # noqa: F821 (snakemake injects it)
with open(sm.log[0], "w") as log:
    runs = pd.concat([pd.read_csv(f) for f in sm.input], ignore_index=True)
    cfg = {"bootstrap": sm.params.bootstrap, "correlation": sm.params.correlation, "figures": sm.params.figures}
    out = tables.build(sm.params.fig, runs, cfg)
    write_csv(out["table"], sm.output.table)
    if "fit" in sm.output.keys():
        write_csv(out["fit"], sm.output.fit)
    print(f"{len(runs)} runs -> {len(out['table'])} table rows", file=log)
