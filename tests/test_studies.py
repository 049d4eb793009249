"""The studies beyond the paper as declarations (nsos.studies): each is found in its folder, its jobs
form a DAG of tables, the generic rules serve it, and a bad study name is named."""

import pytest

from nsos.point import config as nsconfig
from nsos.point import paths
from nsos.studies import STUDIES, Study
from nsos.pipeline.workflow import Workflow


@pytest.fixture(scope="module")
def cfg():
    return nsconfig.load("config.yaml")


def test_every_study_folder_is_one_declared_study():
    from pathlib import Path

    import nsos.studies

    folders = {p.name for p in Path(nsos.studies.__file__).parent.iterdir() if (p / "declaration.py").is_file()}
    assert set(STUDIES) == folders == {"followup", "jams", "vdr", "theory"}
    assert all(isinstance(S, Study) and S.name == name for name, S in STUDIES.items())


@pytest.mark.parametrize("name", sorted(STUDIES))
def test_a_studys_jobs_form_a_dag_of_its_tables(cfg, name):
    """Job names and tables are unique, every table a job reads is written by an earlier job, the
    report reads the final tables, each figure reads tables the study writes or the main run's."""
    S = STUDIES[name]
    jobs = S.jobs(cfg)
    assert len({j.name for j in jobs}) == len(jobs)
    written: list[str] = []
    for j in jobs:
        assert set(j.reads) <= set(written), j.name
        written += j.tables
    assert len(set(written)) == len(written)
    final = S.final_tables(cfg)
    assert set(final) <= set(written) and final
    for fig in S.figures:
        assert set(S.figure_tables(cfg, fig)) <= set(written), fig
    assert S.job(cfg, jobs[0].name) == jobs[0]
    with pytest.raises(ValueError, match=f"job='nothing' is invalid: not a job of the {name} study"):
        S.job(cfg, "nothing")


def test_the_workflow_serves_each_study_from_its_declaration(cfg):
    wf = Workflow(cfg).studies
    for S in STUDIES.values():
        targets = wf.targets(S.name)
        assert targets[:len(S.report_files)] == [paths.study_file(S.name, f) for f in S.report_files]
        assert len(targets) == len(S.report_files) + 2 * len(S.figures)
        assert set(wf.hashes[S.name]) == set(S.modules)
        for job in S.jobs(cfg):
            ins = wf.job_inputs(S.name, job)
            assert (paths.warm_flag(wf.hash(S.name), S.name) in ins) == job.simulates
            assert wf.job_outputs(S.name, job) == [paths.study_table(S.name, t) for t in job.tables]
    # the theory reads the main run's tables and its provenance; the others record their own
    assert wf.report_inputs("theory")["provenance"] == paths.PROVENANCE
    assert wf.report_inputs("vdr")["provenance"] == paths.study_provenance("vdr")


def test_a_bad_study_setting_is_named_with_its_section(cfg):
    from nsos.point.config import ConfigError

    bad = {**cfg, "vdr": {**cfg["vdr"], "seeds": [2]}}
    with pytest.raises(ConfigError, match=r"vdr: vdr.seeds=\[2\]"):
        Workflow(bad)


def test_publish_names_an_unknown_study_and_an_incomplete_run(tmp_path, monkeypatch, capsys):
    from nsos import cli

    assert cli.main(["publish", "bogus"]) == 2
    assert f"study='bogus' is invalid: one of {', '.join(sorted(STUDIES))}" in capsys.readouterr().err
    monkeypatch.chdir(tmp_path)
    assert cli.main(["publish", "theory"]) == 2
    assert "missing results/theory/theory.md" in capsys.readouterr().err and not (tmp_path / "docs").exists()
