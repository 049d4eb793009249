"""results/variants.md: the paper's claims under each reading of rule 2(II), and the q = 1 flows."""

import pandas as pd

from nsos import report
from nsos.io import atomic_path

sm = snakemake  # noqa: F821 (snakemake injects it)
rules = list(sm.params.rules)
reports = dict(zip(rules, [sm.input.main, *sm.input.reports]))
flows = dict(zip(rules, [pd.read_csv(f) for f in sm.input.flows]))
with atomic_path(sm.output[0]) as tmp:
    tmp.write_text(report.variants_markdown(reports, flows))
with open(sm.log[0], "w") as log:
    print(f"{len(rules)} readings: {', '.join(rules)}", file=log)
