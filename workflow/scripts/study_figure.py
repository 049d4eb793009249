"""One figure of a study beyond the paper (nsos.studies) from its tables, its report's files and the
provenance record."""

from nsos.point import provenance
from nsos.studies import STUDIES

import pandas as pd

sm = snakemake  # noqa: F821 (snakemake injects it)
study = STUDIES[sm.params.study]
stems = study.figure_tables(sm.config, sm.params.figure)
tables = {stem: pd.read_csv(path) for stem, path in zip(stems, sm.input.tables, strict=True)}
outputs = dict(zip(study.report_files, sm.input.reports, strict=True))
study.figure(sm.params.figure, tables, dict(sm.params.config), provenance.load(sm.input.provenance), outputs,
             sm.output.pdf, sm.output.png)
with open(sm.log[0], "w") as log:
    print(f"drew {sm.output.png}", file=log)
