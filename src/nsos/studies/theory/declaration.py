"""The theory beside the simulations as one declaration (nsos.studies.base): one job per curve of
Figs. 3 and 4 (reading the main run's tables), the comparison (theory.md, theory.csv) and its
figures.  It records no provenance of its own: it reads the main run's."""

from __future__ import annotations

import sys

import pandas as pd

from ...point import paths, provenance
from ...point.config import canonical
from ...point.io import atomic_path, write_csv
from ..base import Job, Study
from . import plots, study

REPORT, TABLE = "theory.md", "theory.csv"


def _curve(vmax: int, p: float, q: float) -> str:
    return f"curves/v{vmax}_p{float(p):g}_q{float(q):g}"


def jobs(config: dict) -> list[Job]:
    tc = canonical(config["theory"])
    inputs = tuple(paths.table(name) for name in study.FIGURES.values())
    return [Job(f"curve_v{v}_p{p:g}_q{q:g}".replace(".", "_"), (_curve(v, p, q),),
                {"vmax": v, "p": p, "q": q, "rule": config["rule"], "theory": tc}, inputs=inputs,
                log=f"curve_v{v}_p{p:g}_q{q:g}")
            for v, p, q in study.curves(config)]


def run(job: Job, tables: dict, threads: int | None) -> dict:
    c = job.config
    df = study.run_curve(tables, int(c["vmax"]), float(c["p"]), float(c["q"]), dict(c["theory"]), c["rule"],
                         log=lambda m: print(m, file=sys.stderr, flush=True))
    return {job.tables[0]: df}


def report(tables: dict, rc: dict, record: dict | None, outputs: dict) -> str:
    cur = pd.concat(list(tables.values()), ignore_index=True)
    cmp = study.compare(cur)
    write_csv(cmp, outputs[TABLE])
    claims = [study.rise_verdict(cur, int(rc["vmax"]), rc["rule"]), study.transition_verdict(cur, int(rc["vmax"]))]
    with atomic_path(outputs[REPORT]) as tmp:
        tmp.write_text(study.markdown(cmp, dict(rc["theory"]), record, provenance.collect(dict(rc["theory"])))
                       + study.claims_markdown(claims))
    return f"{len(cmp)} rows"


def figure(name: str, tables: dict, rc: dict, record: dict | None, outputs: dict, pdf, png) -> None:
    plots.write_figure(name, pd.concat(list(tables.values()), ignore_index=True), record, pdf, png)


STUDY = Study(
    name="theory", doc="the n-cluster approximation of NS and NSOS against all's fundamental diagrams (docs/theory.md)",
    modules={"sim": "nsos.studies.theory.study", "report": "nsos.studies.theory.study",
             "plot": "nsos.studies.theory.plots"},
    check=study.check, jobs=jobs, run=run, warm=study.warm, report_files=(REPORT, TABLE), report=report,
    report_config=lambda config: {"theory": canonical(config["theory"]), "vmax": config["vmax"], "rule": config["rule"]},
    figures=tuple(plots.NAMES),
    figure_tables=lambda config, name: tuple(_curve(v, p, q) for v, p, q in study.curves(config)),
    figure=figure, own_provenance=False)
