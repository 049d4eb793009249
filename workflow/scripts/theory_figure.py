"""One theory figure (nsos.theory.plots.NAMES) from the theory's curves."""

import pandas as pd

from nsos import provenance
from nsos.theory import plots

sm = snakemake  # noqa: F821 (snakemake injects it)
cur = pd.concat([pd.read_csv(p) for p in sm.input.curves], ignore_index=True)
plots.write_figure(sm.params.name, cur, provenance.load(sm.input.provenance), sm.output.pdf, sm.output.png)
with open(sm.log[0], "w") as log:
    print(f"drew {sm.output.png}", file=log)
