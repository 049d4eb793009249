"""The workflow's logic for the studies beyond the paper (nsos.studies), testable without Snakemake:
for a validated config, each study's jobs with their files and params, its report's and figures'
files, its source hashes and its target.  workflow/rules/studies.smk only delegates to it (as
``WF.studies``: nsos.pipeline.workflow.Workflow holds one)."""

from __future__ import annotations

from ..point import config as nsconfig
from ..point import paths, sources
from ..point.config import ConfigError
from ..point.params import ParameterError
from ..studies import STUDIES, Job, Study


def study_sources(study: Study, kind: str) -> tuple[str, ...]:
    """The package files a study's ``kind`` of job (simulations, report, figures) runs: what its entry
    module imports, transitively (nsos.point.sources), and the study's declaration, which calls it."""
    return (*sources.files([study.modules[kind]]), f"studies/{study.name}/declaration.py")


class StudyWorkflow:
    """The studies' jobs and targets for ``config`` (validated: each study's ``check`` of its section,
    ConfigError naming the study and the setting)."""

    def __init__(self, config: dict):
        self.config = config
        for S in STUDIES.values():
            try:
                S.check(config[S.name])
            except ParameterError as e:
                raise ConfigError(f"{S.name}: {e}") from None
        #: each study's source hashes, by kind (nsos.studies.base.KINDS): what its entry modules
        #: import, transitively, and its declaration
        self.hashes = {S.name: {kind: sources.source_hash(study_sources(S, kind)) for kind in S.modules}
                       for S in STUDIES.values()}

    @staticmethod
    def all() -> list[Study]:
        return list(STUDIES.values())

    def section(self, name: str) -> dict:
        """A study's config section as its jobs' param (key order removed: nsos.point.config.canonical)."""
        return nsconfig.canonical(self.config[name])

    def hash(self, name: str, kind: str = "sim") -> str:
        """The source hash of a study's simulations, report or figures (their rerun trigger)."""
        return self.hashes[name][kind]

    def jobs(self, name: str) -> list[Job]:
        return STUDIES[name].jobs(self.config)

    def job_inputs(self, name: str, job: Job) -> list[str]:
        """The warm-up flag of a simulating job, the study's tables it reads and the main run's files."""
        warm = [paths.warm_flag(self.hash(name), name)] if job.simulates else []
        return [*warm, *(paths.study_table(name, t) for t in job.reads), *job.inputs]

    def job_outputs(self, name: str, job: Job) -> list[str]:
        return [paths.study_table(name, t) for t in job.tables]

    def report_inputs(self, name: str) -> dict:
        """The report's final tables and the provenance record it reads: the study's own, or the main
        run's (nsos.studies.base.Study.own_provenance)."""
        S = STUDIES[name]
        return {"tables": [paths.study_table(name, t) for t in S.final_tables(self.config)],
                "provenance": paths.study_provenance(name) if S.own_provenance else paths.PROVENANCE}

    def reports(self, name: str) -> dict[str, str]:
        """{file: path} of a study's report."""
        return {f: paths.study_file(name, f) for f in STUDIES[name].report_files}

    def figure_tables(self, name: str, figure: str) -> list[str]:
        return [paths.study_table(name, t) for t in STUDIES[name].figure_tables(self.config, figure)]

    def targets(self, name: str) -> list[str]:
        """`<study>`: its report's files and its figures."""
        return [*self.reports(name).values(),
                *(paths.study_figure(name, n, ext) for n in STUDIES[name].figures for ext in ("pdf", "png"))]
