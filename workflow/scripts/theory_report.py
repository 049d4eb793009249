"""The theory's comparison (theory.md, theory.csv) from its curves."""

import pandas as pd

from nsos import provenance
from nsos.io import atomic_path, write_csv
from nsos.theory import study

sm = snakemake  # noqa: F821 (snakemake injects it)
cur = pd.concat([pd.read_csv(p) for p in sm.input.curves], ignore_index=True)
cmp = study.compare(cur)
write_csv(cmp, sm.output.table)
claims = [study.rise_verdict(cur, int(sm.params.vmax), sm.params.rule), study.transition_verdict(cur, int(sm.params.vmax))]
with atomic_path(sm.output.report) as tmp:
    tmp.write_text(study.markdown(cmp, dict(sm.params.theory), provenance.load(sm.input.provenance),
                                  provenance.collect(dict(sm.params.theory)))
                   + study.claims_markdown(claims))
with open(sm.log[0], "w") as log:
    print(f"wrote {sm.output.report}, {sm.output.table}: {len(cmp)} rows", file=log)
