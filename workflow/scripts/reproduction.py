"""results/reproduction.md: every claim of the paper with the reproduced value and a verdict."""

from pathlib import Path

from nsos import provenance, report
from nsos.io import atomic_path

sm = snakemake  # noqa: F821 (snakemake injects it)
tables_dir = Path(sm.input.tables[0]).parent
analysis_dir = Path(sm.input.fits[0]).parent
rows, text = report.document(tables_dir, analysis_dir, sm.params.config, provenance.load(sm.input.provenance))
with atomic_path(sm.output[0]) as tmp:
    tmp.write_text(text)
with open(sm.log[0], "w") as log:
    for k in rows:
        print(f"claim {k.number}: {k.verdict}", file=log)
