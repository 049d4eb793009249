"""What a study declares (docs/extending.md, "A study"): its jobs, each a function from its config to
tidy tables; its report from those tables; its figures.  One generic set of workflow rules
(workflow/rules/studies.smk) and one script per kind of job serve every study: its provenance
record, the warm-up of its kernels, each job, the report, each figure and the target named after
the study.

Where a study writes: its tables ``results/<name>/<stem>.csv``, its report's files
``results/<name>/<file>``, its figures ``paper_figures/<name>/<figure>.{pdf,png}``, its published
copy ``docs/<name>/`` (nsos.point.paths.study_*).  Its config section is ``<name>`` (validated by the
config schema, then by its ``check``); its source hashes follow the imports of its ``modules``
(nsos.point.sources, nsos.pipeline.study_workflow.StudyWorkflow.hashes).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

#: the kinds of a study's code whose imports are hashed as its jobs' rerun triggers
KINDS = ("sim", "report", "plot")


@dataclass(frozen=True)
class Job:
    """One job of a study: ``name`` (unique in the study; the rule is ``<study>_<name>``), the
    ``tables`` it writes (stems under results/<study>/), its ``config`` (the part of the config it
    reads: its param, so it reruns when, and only when, that changes), the study's tables it
    ``reads`` (stems) and the files of the main run it ``inputs`` (paths; read keyed by their stem).
    ``final``: its tables are the study's (the report reads them); a job whose tables another job
    combines is not.  ``simulates``: it runs kernels (after the warm-up, not on the head node)."""

    name: str
    tables: tuple[str, ...]
    config: dict = field(default_factory=dict)
    reads: tuple[str, ...] = ()
    inputs: tuple[str, ...] = ()
    log: str | None = None
    priority: int = 0
    final: bool = True
    simulates: bool = True

    @property
    def log_name(self) -> str:
        return self.log or self.name


@dataclass(frozen=True)
class Study:
    """A study: its ``name`` (config section, target, folder), what it asks (``doc``), the entry
    modules of its simulations, report and figures (``modules``: their imports are its source
    hashes), and the functions the generic rules call:

    - ``check(section)``: ParameterError naming the first bad setting of its config section (beyond
      the schema's checks);
    - ``jobs(config)``: its jobs for the whole (validated) workflow config;
    - ``run(job, tables, threads)``: the job's tables {stem: DataFrame}, from its config and the
      tables it reads {stem: DataFrame};
    - ``warm()``: compile the kernels its jobs run, once, before they fan out;
    - ``report(tables, config, provenance, outputs)``: write ``report_files`` (outputs {file: path})
      from its final tables, the ``report_config(config)`` and the provenance record; returns a line
      for the log;
    - ``figure(name, tables, config, provenance, outputs, pdf, png)``: draw one of ``figures``
      (``figure_tables(config, name)``: the stems it reads) beside the report's files.

    ``own_provenance``: the study records its own run (results/<name>/provenance.json); otherwise its
    report reads the main run's (it reads the main run's tables)."""

    name: str
    doc: str
    modules: dict[str, str]
    check: Callable[[dict], None]
    jobs: Callable[[dict], list[Job]]
    run: Callable[[Job, dict, int | None], dict]
    warm: Callable[[], None]
    report_files: tuple[str, ...]
    report: Callable[[dict, dict, dict | None, dict], str]
    report_config: Callable[[dict], dict]
    figures: tuple[str, ...]
    figure_tables: Callable[[dict, str], tuple[str, ...]]
    figure: Callable[..., None]
    own_provenance: bool = True

    def job(self, config: dict, name: str) -> Job:
        """The job ``name`` of this study under ``config``; ValueError naming it when there is none."""
        for j in self.jobs(config):
            if j.name == name:
                return j
        raise ValueError(f"job={name!r} is invalid: not a job of the {self.name} study")

    def final_tables(self, config: dict) -> list[str]:
        """The stems of its final tables (what its report reads), job after job."""
        return [t for j in self.jobs(config) if j.final for t in j.tables]


def json_report(write_report: Callable, write_figure: Callable, md: str, js: str, *,
                gather: Callable[[dict], dict] = lambda tables: tables) -> tuple[Callable, Callable]:
    """The ``report`` and ``figure`` of a study whose report module writes its ``md`` and ``js`` files,
    ``write_report(tables, section, provenance, md_path, json_path) -> doc`` with the verdicts under
    ``doc["sections"]`` (lists of rows, by section), and whose figures read that JSON:
    ``write_figure(name, tables, doc, section, provenance, pdf, png)``; ``gather`` turns the tables
    by stem into what the figures read."""

    def report(tables: dict, section: dict, provenance: dict | None, outputs: dict) -> str:
        doc = write_report(tables, dict(section), provenance, outputs[md], outputs[js])
        rows = [v for v in doc["sections"].values() if isinstance(v, list)]
        return f"{sum(len(v) for v in rows)} verdicts"

    def figure(name: str, tables: dict, section: dict, provenance: dict | None, outputs: dict, pdf, png) -> None:
        doc = json.loads(Path(outputs[js]).read_text())
        write_figure(name, gather(tables), doc, dict(section), provenance, pdf, png)

    return report, figure
