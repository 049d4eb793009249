"""One figure of the slow-to-start study (nsos.vdr.plots.FIGURES) from its tables and vdr.json."""

import json
from pathlib import Path

import pandas as pd

from nsos import provenance
from nsos.vdr import plots, study

sm = snakemake  # noqa: F821 (snakemake injects it)
tables = study.gather({Path(p).stem: pd.read_csv(p) for p in sm.input.tables})
doc = json.loads(Path(sm.input.json).read_text())
plots.write_figure(sm.params.name, tables, doc, dict(sm.params.study), provenance.load(sm.input.provenance),
                   sm.output.pdf, sm.output.png)
with open(sm.log[0], "w") as log:
    print(f"drew {sm.output.png}", file=log)
