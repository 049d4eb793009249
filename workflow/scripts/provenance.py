"""results/tables/provenance.json: the commit, versions and effective config of the simulation run.

It reads the whole config through ``snakemake.config`` on purpose: only the simulations' signature
is a param, so the record is made again when the simulations change, not when an analysis or
plot key does (those rerun their own rules, nsos.drawing.figures)."""

from nsos.point import provenance

sm = snakemake  # noqa: F821 (snakemake injects it)
record = provenance.collect(dict(sm.config))
provenance.write(record, sm.output[0])
with open(sm.log[0], "w") as log:
    print(provenance.stamp(record), file=log)
