"""One figure of the registry (nsos.figures) from its tables; stderr goes to the rule's log."""

import contextlib

from nsos import figures, render

sm = snakemake  # noqa: F821 (snakemake injects it)
with open(sm.log[0], "w") as log, contextlib.redirect_stderr(log):
    fig = figures.figure(sm.params.figure)
    render.draw(fig, dict(sm.input.items()), sm.params.spec, sm.output.pdf, sm.output.png)
    print(f"{fig.name}: {sm.output.pdf}, {sm.output.png}", file=log)
