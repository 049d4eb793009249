"""One job of a study beyond the paper (nsos.studies): the tables it reads -> the tables it writes,
in the order of its outputs.  Progress goes to the job's log."""

import contextlib
import time
from pathlib import Path

import pandas as pd

from nsos.point import paths
from nsos.point.io import write_csv
from nsos.studies import STUDIES

sm = snakemake  # noqa: F821 (snakemake injects it)
study = STUDIES[sm.params.study]
job = study.job(sm.config, sm.params.job)
with open(sm.log[0], "w") as log, contextlib.redirect_stderr(log):
    t0 = time.perf_counter()
    tables = {t: pd.read_csv(paths.study_table(study.name, t)) for t in job.reads}
    tables.update({Path(p).stem: pd.read_csv(p) for p in job.inputs})
    out = study.run(job, tables, sm.threads)
    for stem, path in zip(job.tables, sm.output, strict=True):
        write_csv(out[stem], path)
    print(f"done in {time.perf_counter() - t0:.1f} s", file=log)
