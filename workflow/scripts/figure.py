"""One figure of the registry (nsos.drawing.figures) from its tables; stderr goes to the rule's log."""

import contextlib

from nsos.drawing import figures
from nsos.point import provenance
from nsos.pipeline import render

sm = snakemake  # noqa: F821 (snakemake injects it)
with open(sm.log[0], "w") as log, contextlib.redirect_stderr(log):
    fig = figures.figure(sm.params.figure)
    tables = {k: v for k, v in sm.input.items() if k != "provenance"}
    render.draw(fig, tables, sm.params.spec, sm.output.pdf, sm.output.png, provenance.load(sm.input.provenance))
    print(f"{fig.name}: {sm.output.pdf}, {sm.output.png}", file=log)
