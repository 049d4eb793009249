"""The figure registry (nsos.drawing.figures) and what derives from it: plan, tables, plots, the config
schema, the report's claims and the paper's numbers written once."""

import re
import subprocess
from pathlib import Path

import matplotlib.pyplot as plt
import pytest
import yaml

from nsos import Params
from nsos.point import config as nsconfig
from nsos.drawing import figures
from nsos.point import paper
from nsos.planning import plan
from nsos.pipeline import render, workflow
from nsos import report
from nsos.analysis import tables
from nsos.point.io import write_csv
from nsos.runs.simulation import curve_frame

REPO = Path(__file__).resolve().parents[1]
CONFIGS = [REPO / "config.yaml", REPO / "config" / "ci.yaml"]


def _config(path=REPO / "config" / "ci.yaml"):
    return nsconfig.load(str(path), base="")


def _toy_plot(data, spec):
    fig, ax = plt.subplots()
    d = data["table"].sort_values("rho")
    ax.plot(d["rho"], d["flow_mean"], label=spec["label"])
    ax.legend()
    return fig


TOY = figures.Figure(
    99, "toy_flow", caption="A toy: f(rho) of one NS curve.", plot=_toy_plot,
    curves=lambda spec, make: [make.stationary(spec["grid"], spec["p"], 0.0)],
    table=tables.stationary_tables, plot_keys=("label",))


def test_a_toy_figure_end_to_end(tmp_path):
    """One registry entry, one plot function, one config block: planned, simulated, tabled, drawn."""
    cfg = _config()
    cfg.update(steps=300, discard=100, seeds=3)
    cfg["grids"]["toy"] = ["0.1:0.3:0.1"]
    cfg["figures"][TOY.key] = {"p": 0.25, "grid": "toy", "label": "toy NS"}
    workflow.check_config(cfg, [TOY])
    pl = plan.build(cfg, [TOY])
    assert list(pl.figure_curves) == [99] and len(pl.curves) == 1
    c = next(iter(pl.curves.values()))
    assert (c.L, c.p, c.q, c.rhos) == (cfg["L"], 0.25, 0.0, (0.1, 0.2, 0.3))
    runs = curve_frame(Params(c.L, c.rhos[0], c.vmax, c.p, c.q, c.steps, c.discard), range(c.seeds), rhos=c.rhos)
    out = TOY.table(runs, figures.table_config(TOY, cfg))
    assert list(out) == ["table"] and (out["table"]["n_seeds"] == 3).all()
    table = tmp_path / TOY.table_path
    write_csv(out["table"], table)
    pdf, png = tmp_path / TOY.outputs()["pdf"], tmp_path / TOY.outputs()["png"]
    render.draw(TOY, {"table": table}, figures.plot_config(TOY, cfg), pdf, png)
    assert pdf.stat().st_size > 1000 and png.stat().st_size > 1000
    assert plan.summary(pl)[0]["figure"] == "fig99_toy_flow"


def test_the_toy_entry_is_checked_like_the_others():
    cfg = _config()
    cfg["figures"][TOY.key] = {"p": 0.25, "grid": "nosuchgrid", "label": "x"}
    with pytest.raises(nsconfig.ConfigError, match="figures.fig99.grid"):
        workflow.check_config(cfg, [TOY])


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_every_entry_has_its_config_block_and_keys(path):
    cfg = _config(path)
    for f in figures.FIGURES:
        if f.source == "none":
            assert f.key not in cfg["figures"]
            continue
        spec = cfg["figures"][f.key]
        assert set(f.plot_keys) <= set(spec), f.key
        figures.table_config(f, cfg)  # every declared key resolves
    assert sorted(cfg["figures"]) == sorted(f.key for f in figures.FIGURES if f.source != "none")


def test_the_schema_requires_exactly_the_registry_blocks():
    schema = yaml.safe_load((REPO / "src/nsos/point/config.schema.yaml").read_text())
    blocks = schema["properties"]["figures"]
    assert sorted(blocks["required"]) == sorted(f.key for f in figures.FIGURES if f.source != "none")
    assert sorted(blocks["properties"]) == sorted(blocks["required"])


def test_entries_are_consistent():
    assert [f.number for f in figures.FIGURES] == list(range(1, 15))
    for f in figures.FIGURES:
        assert re.fullmatch(r"[a-z_]+", f.slug) and f.caption.startswith(f"Fig. {f.number} ")
        assert (f.table is None) == (f.source == "none")
        assert (f.curves is not None) == (f.source == "sim")
        assert all(hasattr(paper, name) for name in f.paper)
        assert figures.figure(f.number) is figures.figure(f.key) is figures.figure(f.name) is f


def _tracked_files():
    out = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True, check=True).stdout.split()
    return [REPO / p for p in out if (REPO / p).is_file()]


def test_a_slug_stands_only_in_the_registry_its_plot_and_docs():
    """Everything else derives file names from the registry."""
    allowed = ("src/nsos/drawing/figures.py", "src/nsos/drawing/plots/", "docs/", "README.md")
    for path in _tracked_files():
        rel = str(path.relative_to(REPO))
        measured = rel.startswith("benchmarks/") and path.suffix == ".log"  # recorded program output
        if rel.startswith(allowed) or measured or path.suffix in (".png", ".pdf"):
            continue
        text = path.read_text(errors="ignore")
        for f in figures.FIGURES:
            assert f.name not in text, (rel, f.name)
            if "_" in f.slug:  # a distinctive slug must not be spelled out either
                assert not re.search(rf"\b{f.slug}\b", text), (rel, f.slug)


def test_the_papers_numbers_are_written_once():
    """The claims and plots read nsos.point.paper; none of its numbers is typed again in the package."""
    numbers = [paper.Z, paper.MU, paper.XI[0.0], paper.XI[0.1]]  # the distinctive ones (3.5 is also a figure size)
    for path in (REPO / "src/nsos").rglob("*.py"):
        if path.name == "paper.py":
            continue
        text = path.read_text()
        for v in numbers:
            assert not re.search(rf"(?<![\d.]){re.escape(str(v))}(?![\d])", text), (path.name, v)


def test_claims_are_data_and_cite_figures():
    assert [c.number for c in report.CLAIMS] == list(range(1, 13))
    numbers = {str(f.number) for f in figures.FIGURES}
    for c in report.CLAIMS:
        assert c.criterion and callable(c.check)
        assert {re.sub(r"[a-z]", "", x.strip()) for x in c.figure.split(",")} <= numbers


def test_report_reads_only_its_keys():
    cfg = _config()
    sub = report.report_config(cfg)
    assert sub["onset_sigmas"] == cfg["onset_sigmas"] and "correlation" not in sub and "grids" not in sub


def test_a_claim_that_cannot_be_evaluated_is_reported(tmp_path):
    rows = report.build(tmp_path, tmp_path, report.report_config(_config()))
    assert len(rows) == 12 and all(r.verdict == report.NOT and "could not be evaluated" in r.note for r in rows)


def test_select_nests_dotted_keys():
    cfg = {"a": 1, "b": {"c": 2, "d": 3}, "e": 4}
    assert figures.select(cfg, ("a", "b.c")) == {"a": 1, "b": {"c": 2}}


def test_analysis_config_reaches_only_the_figures_that_read_it():
    readers = {f.number for f in figures.FIGURES if any(k.startswith("correlation.") for k in f.table_keys)}
    assert readers == {12, 13, 14}


def test_readme_verdicts_are_those_of_the_committed_claims():
    table = report.verdict_table(report.load_claims(REPO / "docs/claims.json"))
    assert table.count("\n| ") == 13  # header rule + 12 claims
    assert table in (REPO / "README.md").read_text()
