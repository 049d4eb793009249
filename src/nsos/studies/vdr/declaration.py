"""The slow-to-start study as one declaration (nsos.studies.base): one job per part (the rings'
branches, the outflow, the lifetimes), its report (vdr.md, vdr.json) and its figures."""

from __future__ import annotations

from ...point.config import canonical
from ..base import Job, Study, json_report
from . import plots, report as vdr_report, study

REPORT, JSON = "vdr.md", "vdr.json"


def jobs(config: dict) -> list[Job]:
    vc = config["vdr"]
    return [Job(part, tuple(tables), canonical(vc), priority=study.part_priority(vc, part))
            for part, tables in study.parts(vc).items()]


def figure_tables(config: dict, name: str) -> tuple[str, ...]:
    """The tables a figure reads; ``branches`` stands for every ring's branches table."""
    rings = list(study.branch_parts(config["vdr"]))
    return tuple(t for table in plots.figure(name).tables for t in (rings if table == study.BRANCHES else [table]))


report, figure = json_report(vdr_report.write_report, plots.write_figure, REPORT, JSON, gather=study.gather)

STUDY = Study(
    name="vdr", doc="slow-to-start: hysteresis, metastability and the jam's outflow under overtaking (docs/vdr.md)",
    modules={"sim": "nsos.studies.vdr.study", "report": "nsos.studies.vdr.report", "plot": "nsos.studies.vdr.plots"},
    check=study.check, jobs=jobs, run=lambda job, tables, threads: study.run_part(job.config, job.name),
    warm=study.warm, report_files=(REPORT, JSON), report=report, report_config=lambda config: canonical(config["vdr"]),
    figures=plots.NAMES, figure_tables=figure_tables, figure=figure)
