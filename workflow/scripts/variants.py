"""The variants target's own outputs: results/variants.md, the paper's claims under each variant
(readings of rule 2(II), the two-lane road) from their claims.json with the regimes of NSOS against
the two-lane road (rule variants_table), and the figure of NSOS against the two-lane road at
matched (vmax, p, q), nsos.drawing.plots.twolane on one figure's tables (rule twolane_compare)."""

import pandas as pd

from nsos.point import provenance
from nsos import report
from nsos.point.io import atomic_path

sm = snakemake  # noqa: F821 (snakemake injects it)
if sm.rule == "twolane_compare":
    from nsos.drawing.plots import twolane
    from nsos.drawing.plotting import save, setup

    setup()
    fig = twolane.plot(pd.read_csv(sm.input.one), pd.read_csv(sm.input.two))
    save(fig, sm.output.pdf, sm.output.png, provenance.load(sm.input.provenance))
    line = f"drew {sm.output.png}"
else:
    from nsos.report import twolane

    claims = {r: report.load_claims(path) for r, path in zip(sm.params.readings, sm.input.claims, strict=True)}
    text = report.variants_markdown(claims)
    if sm.input.compared:
        one, two = (pd.read_csv(p) for p in sm.input.compared)
        text += "\n" + twolane.markdown(one, two, sm.params.figure)
    with atomic_path(sm.output[0]) as tmp:
        tmp.write_text(text)
    line = f"{len(claims)} variants: {', '.join(claims)}"
with open(sm.log[0], "w") as log:
    print(line, file=log)
