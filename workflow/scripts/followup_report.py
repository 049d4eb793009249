"""The follow-up study's report (followup.md, followup.json) and figures from its tables."""

from pathlib import Path

import pandas as pd

from nsos import provenance
from nsos.followup import render
from nsos.paths import FOLLOWUP

sm = snakemake  # noqa: F821 (snakemake injects it)
tables = {Path(p).stem: pd.read_csv(p) for p in sm.input.tables}
assert all(Path(p).parent == Path(FOLLOWUP) for p in sm.input.tables)
record = provenance.load(sm.input.provenance)
written = render.write(tables, dict(sm.params.study), record, sm.output.report, sm.output.json, sm.output.figures)
with open(sm.log[0], "w") as log:
    print("\n".join(f"wrote {p}" for p in written), file=log)
