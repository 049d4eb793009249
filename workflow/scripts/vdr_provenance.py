"""results/vdr/provenance.json: the commit, versions and effective config of the slow-to-start study's
run (nsos.provenance).  Only the study's config and source hash are params, so the record is made
again when its simulations change, not when a report or plot key does."""

from nsos import provenance

sm = snakemake  # noqa: F821 (snakemake injects it)
record = provenance.collect(dict(sm.config))
provenance.write(record, sm.output[0])
with open(sm.log[0], "w") as log:
    print(provenance.stamp(record), file=log)
