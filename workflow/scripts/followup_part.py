"""One part of the follow-up study (nsos.followup.study): its simulations -> its tables.  Progress
goes to the job's log."""

import contextlib
import time

from nsos.followup import study
from nsos.io import write_csv

sm = snakemake  # noqa: F821 (snakemake injects it)
with open(sm.log[0], "w") as log, contextlib.redirect_stderr(log):
    t0 = time.perf_counter()
    tables = study.run(sm.params.study, sm.params.part)
    for name, path in zip(study.PARTS[sm.params.part], sm.output, strict=True):
        write_csv(tables[name], path)
    print(f"done in {time.perf_counter() - t0:.1f} s", file=log)
