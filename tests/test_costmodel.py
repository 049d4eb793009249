"""The cost model's calibration (nsos.planning.costmodel.fit_speeds, nsos calibrate) on synthetic benchmark
records whose constants are known, and `nsos compare` on two small trees."""

import subprocess
import sys
from pathlib import Path

import pytest

from nsos.point import config as nsconfig
from nsos import Params
from nsos.planning import costmodel, plan
from nsos.pipeline import estimate
from nsos.point import paths
from nsos.pipeline.workflow import Workflow

REPO = Path(__file__).resolve().parents[1]
TRUE = {"det": 0.4, "ns": 0.9, "nsos": 2.1}
OVERHEAD, G = 1.1, 1.35


def _seconds(kind, g, updates):
    return OVERHEAD + updates * TRUE[kind] * (G if g else 1) * 1e-9


def test_fit_speeds_recovers_known_constants():
    jobs = [(k, g, u, _seconds(k, g, u)) for k in TRUE for g in (False, True)
            for u in (1e9, 4e9, 2e10, 5e10)]
    fit = costmodel.fit_speeds(jobs)
    assert fit["ns_per_update"] == pytest.approx(TRUE, rel=1e-9)
    assert fit["job_overhead_s"] == pytest.approx(OVERHEAD, rel=1e-9)
    assert fit["g_cost_factor"] == pytest.approx(G, rel=1e-9) and fit["rms_s"] < 1e-9


def test_fit_speeds_without_records_is_refused():
    with pytest.raises(ValueError, match="no simulation benchmark records"):
        costmodel.fit_speeds([])


def _write_records(root, wf):
    """A benchmark record per simulation job of the main plan, with the known constants."""
    main = wf.plans[""]
    for cid, b in main.job_list():
        c = main.curves[cid]
        tsv = root / Path(paths.sim_benchmark(cid, b.name)).relative_to("results/benchmarks")
        tsv.parent.mkdir(parents=True, exist_ok=True)
        s = _seconds(costmodel.kind(c), bool(c.rmax), costmodel.block_updates(c, b))
        tsv.write_text(f"s\th:m:s\tmax_rss\n{s:.9f}\t0:00:01\t100\n")
    for kind, secs in (("table", [1.0, 2.0]), ("analyse", [5.0]), ("figure", [3.0, 0.5]), ("reproduction", [4.0])):
        for i, s in enumerate(secs):
            f = root / kind / f"x{i}.tsv"
            f.parent.mkdir(parents=True, exist_ok=True)
            f.write_text(f"s\th:m:s\n{s}\t0:00:01\n")
    (root / "warm_numba").mkdir()
    (root / "warm_numba" / "kernels.tsv").write_text("s\th:m:s\n31.5\t0:00:31\n")


def test_calibrate_fits_a_runs_records(tmp_path):
    ci = str(REPO / "config" / "ci.yaml")
    wf = Workflow(nsconfig.load(ci, base=""))
    _write_records(tmp_path, wf)
    c = estimate.calibrate(ci, str(tmp_path), base="", write=False)
    kinds = {costmodel.kind(x) for x in wf.plans[""].curves.values()}
    assert {k: c["ns_per_update"][k] for k in kinds} == pytest.approx({k: TRUE[k] for k in kinds}, abs=2e-3)
    assert c["job_overhead_s"] == pytest.approx(OVERHEAD, abs=0.01) and c["g_cost_factor"] == pytest.approx(G, abs=2e-3)
    assert c["post_work_s"] == pytest.approx(15.5) and c["post_chain_s"] == pytest.approx(5 + 3 + 4)
    assert c["compile_s"] == 31.5 and "simulation jobs" in c["source"]


def test_calibrate_without_records_exits_2(tmp_path):
    r = subprocess.run([sys.executable, "-m", "nsos", "calibrate", "--configfile", str(REPO / "config/ci.yaml"),
                        "--base", "", "--benchmarks", str(tmp_path), "--dry-run"], capture_output=True, text=True)
    assert r.returncode == 2 and "bench_dir" in r.stderr and r.stdout == ""


def test_the_constants_file_holds_every_constant():
    c = costmodel.load()
    assert set(c) == {"ns_per_update", "g_cost_factor", "job_overhead_s", "post_work_s", "post_chain_s", "compile_s",
                      "source"}
    assert set(c["ns_per_update"]) == set(costmodel.KINDS)


def test_compare_tells_identical_and_different_runs(tmp_path):
    for run in ("a", "b"):
        d = tmp_path / run / "results" / "tables"
        d.mkdir(parents=True)
        (d / "x.csv").write_text("rho,flow\n0.1,0.5\n")
        (d / "provenance.json").write_text(f'{{"run": "{run}"}}')  # differs, and is left out
    same = subprocess.run([sys.executable, "-m", "nsos", "compare", str(tmp_path / "a"), str(tmp_path / "b")],
                          capture_output=True, text=True)
    assert same.returncode == 0 and "1 files identical" in same.stdout
    (tmp_path / "b/results/tables/x.csv").write_text("rho,flow\n0.1,0.6\n")
    diff = subprocess.run([sys.executable, "-m", "nsos", "compare", str(tmp_path / "a"), str(tmp_path / "b")],
                          capture_output=True, text=True)
    assert diff.returncode == 1 and "differ: results/tables/x.csv" in diff.stdout
    # a fit's last digits (docs/model.md, "Across machines"): equal to CLOSE_RTOL, told apart
    (tmp_path / "b/results/tables/x.csv").write_text("rho,flow\n0.1,0.5000000000001\n")
    close = subprocess.run([sys.executable, "-m", "nsos", "compare", str(tmp_path / "a"), str(tmp_path / "b")],
                           capture_output=True, text=True)
    assert close.returncode == 0 and "close: results/tables/x.csv (numbers within 2.0e-13 relative)" in close.stdout


def test_close_tables_needs_the_same_rows_columns_and_text(tmp_path):
    from nsos.point.provenance import close_tables

    def t(name, text):
        (tmp_path / f"{name}.csv").write_text(text)
        return tmp_path / f"{name}.csv"

    base = t("base", "rho,fit,kind\n0.1,1.0,one\n0.2,,two\n")
    assert close_tables(base, t("same", "rho,fit,kind\n0.1,1.0000000001,one\n0.2,,two\n")) == pytest.approx(1e-10)
    assert close_tables(base, t("far", "rho,fit,kind\n0.1,1.001,one\n0.2,,two\n")) is None
    assert close_tables(base, t("nan", "rho,fit,kind\n0.1,1.0,one\n0.2,3.0,two\n")) is None
    assert close_tables(base, t("text", "rho,fit,kind\n0.1,1.0,one\n0.2,,three\n")) is None
    assert close_tables(base, t("rows", "rho,fit,kind\n0.1,1.0,one\n")) is None
    assert close_tables(base, t("cols", "rho,fit\n0.1,1.0\n0.2,\n")) is None


def test_a_plan_costs_what_the_model_says():
    c = plan.Curve(Params(1000, 0.1, 5, 0.25, 0.25, 2000, 1000), "x", (0.1, 0.2), seeds=10)
    b = plan.Block((0, 9))
    assert costmodel.block_updates(c, b) == (100 + 200) * 2000 * 10
    assert costmodel.job_cost_s(c, b) == pytest.approx(6e6 * costmodel.LOADED_NS_PER_UPDATE["nsos"] * 1e-9)
