"""One part of the slow-to-start study (nsos.vdr.study): its simulations -> its table.  Progress goes
to the job's log."""

import contextlib
import time

from nsos.io import write_csv
from nsos.vdr import study

sm = snakemake  # noqa: F821 (snakemake injects it)
with open(sm.log[0], "w") as log, contextlib.redirect_stderr(log):
    t0 = time.perf_counter()
    tables = study.run_part(sm.params.study, sm.params.part)
    for name, path in zip(study.parts(sm.params.study)[sm.params.part], sm.output, strict=True):
        write_csv(tables[name], path)
    print(f"done in {time.perf_counter() - t0:.1f} s", file=log)
