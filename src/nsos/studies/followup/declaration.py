"""The follow-up study as one declaration (nsos.studies.base): its parts, the ring's cases run side
by side and combined, its report (followup.md, followup.json) and its figures."""

from __future__ import annotations

from ...point.config import canonical
from ..base import Job, Study, json_report
from . import plots, render, study

REPORT, JSON = "followup.md", "followup.json"


def _case_tables(case: str) -> tuple[str, ...]:
    return tuple(f"ring/{case}/{t}" for t in study.PARTS["ring"])


def jobs(config: dict) -> list[Job]:
    """A job per part, in the parts' order; the ring as one job per case (its tables under ring/<case>/),
    then one that combines them into the ring's tables."""
    fc = config["followup"]
    cases = study.ring_cases(fc)
    out = []
    for part, tables in study.PARTS.items():
        param = canonical(study.part_config(fc, part))
        if part != "ring":
            out.append(Job(part, tuple(tables), param))
            continue
        out += [Job(f"ring_{c.replace('.', '')}", _case_tables(c), param, log=f"ring_{c}", final=False) for c in cases]
        out.append(Job("ring", tuple(tables), {"cases": cases}, reads=tuple(t for c in cases for t in _case_tables(c)),
                       simulates=False))
    return out


def run(job: Job, tables: dict, threads: int | None) -> dict:
    if job.name == "ring":
        names = study.PARTS["ring"]
        return study.combine_ring([{n: tables[f"ring/{c}/{n}"] for n in names} for c in job.config["cases"]])
    if job.name.startswith("ring_"):
        case = job.log_name.removeprefix("ring_")
        out = study.run_ring_case(job.config, case, threads=threads)
        return {f"ring/{case}/{n}": t for n, t in out.items()}
    return study.run(job.config, job.name)


report, figure = json_report(render.write_report, render.write_figure, REPORT, JSON)

STUDY = Study(
    name="followup", doc="synchronized flow by loop detectors on the ring and the open road (docs/model.md)",
    modules={"sim": "nsos.studies.followup.study", "report": "nsos.studies.followup.render",
             "plot": "nsos.studies.followup.plots"},
    check=study.check, jobs=jobs, run=run, warm=study.warm, report_files=(REPORT, JSON), report=report,
    report_config=lambda config: canonical(config["followup"]), figures=plots.NAMES,
    figure_tables=lambda config, name: tuple(plots.figure(name).tables), figure=figure)
