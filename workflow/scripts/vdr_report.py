"""The slow-to-start study's report (vdr.md, vdr.json) from its tables."""

from pathlib import Path

import pandas as pd

from nsos import provenance
from nsos.vdr import report

sm = snakemake  # noqa: F821 (snakemake injects it)
tables = {Path(p).stem: pd.read_csv(p) for p in sm.input.tables}
doc = report.write_report(tables, dict(sm.params.study), provenance.load(sm.input.provenance), sm.output.report,
                          sm.output.json)
with open(sm.log[0], "w") as log:
    print(f"wrote {sm.output.report}, {sm.output.json}: {sum(len(v) for v in doc['sections'].values())} verdicts",
          file=log)
