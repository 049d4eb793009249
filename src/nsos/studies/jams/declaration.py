"""The emergent-jams study as one declaration (nsos.studies.base): one job per part (the outflow,
the closed ring, the lifetimes per case, the noise, the space-time diagram), its report (jams.md,
jams.json) and its figures."""

from __future__ import annotations

from ...point.config import canonical
from ..base import Job, Study, json_report
from . import plots, report as jams_report, study

REPORT, JSON = "jams.md", "jams.json"


def jobs(config: dict) -> list[Job]:
    jc = canonical(config["jams"])
    return [Job(part, tables, jc, priority=1 if part.startswith("lifetimes") else 0)
            for part, tables in study.parts(jc).items()]


report, figure = json_report(jams_report.write_report, plots.write_figure, REPORT, JSON)

STUDY = Study(
    name="jams", doc="emergent jams at the cruise-control limit (Nagel & Paczuski 1995) and under overtaking (docs/jams.md)",
    modules={"sim": "nsos.studies.jams.study", "report": "nsos.studies.jams.report", "plot": "nsos.studies.jams.plots"},
    check=study.check, jobs=jobs, run=lambda job, tables, threads: study.run_part(job.config, job.name),
    warm=study.warm, report_files=(REPORT, JSON), report=report, report_config=lambda config: canonical(config["jams"]),
    figures=plots.NAMES, figure_tables=lambda config, name: plots.tables_of(config["jams"], name), figure=figure)
