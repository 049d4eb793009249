"""A figure's table (and fit table) from its simulation outputs, or Fig. 2's space-time record."""

import contextlib

import pandas as pd

from nsos.drawing import figures
from nsos.point.io import write_csv

sm = snakemake  # noqa: F821 (snakemake injects it)
with open(sm.log[0], "w") as log, contextlib.redirect_stderr(log):
    fig = figures.figure(sm.params.figure)
    if fig.source == "spacetime":
        out = fig.table(sm.params.spec)
        print(f"{len(out['table'])} rows of the space-time record", file=log)
    else:
        runs = pd.concat([pd.read_csv(f) for f in sm.input], ignore_index=True)
        out = fig.table(runs, sm.params.cfg)
        print(f"{len(runs)} runs -> {len(out['table'])} table rows", file=log)
    write_csv(out["table"], sm.output.table)
    if "fit" in sm.output.keys():
        write_csv(out["fit"], sm.output.fit)
