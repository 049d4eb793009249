"""The report of a study beyond the paper (nsos.studies) from its final tables and the provenance
record: its report's files, in the order of its outputs."""

from nsos.point import provenance
from nsos.studies import STUDIES

import pandas as pd

sm = snakemake  # noqa: F821 (snakemake injects it)
study = STUDIES[sm.params.study]
stems = study.final_tables(sm.config)
tables = {stem: pd.read_csv(path) for stem, path in zip(stems, sm.input.tables, strict=True)}
outputs = dict(zip(study.report_files, sm.output, strict=True))
line = study.report(tables, dict(sm.params.config), provenance.load(sm.input.provenance), outputs)
with open(sm.log[0], "w") as log:
    print(f"wrote {', '.join(sm.output)}: {line}", file=log)
