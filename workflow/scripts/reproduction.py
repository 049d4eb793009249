"""A variant's reproduction report and its claims as data: every claim of the paper with the
reproduced value and a verdict (results/{variant}reproduction.md, results/{variant}claims.json)."""

from pathlib import Path

from nsos.point import paths, provenance
from nsos import report

sm = snakemake  # noqa: F821 (snakemake injects it)
# a variant that simulates no fitted figure (the two-lane road) has no fits: its folder by name
analysis = Path(sm.input.fits[0]).parent if sm.input.fits else Path(paths.analysis_dir(sm.wildcards.variant))
rows = report.write(Path(sm.input.tables[0]).parent, analysis, sm.params.config,
                    provenance.load(sm.input.provenance), sm.output.report, sm.output.claims, sm.params.reading,
                    sm.params.claims)
with open(sm.log[0], "w") as log:
    for k in rows:
        print(f"claim {k.number}: {k.verdict}", file=log)
