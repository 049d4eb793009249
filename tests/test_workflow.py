"""The Snakemake workflow on the reduced config (config/ci.yaml), in throw-away copies of the repo.

Checks: the DAG builds, lint and formatting are clean, a bad config stops before any job, the
whole reduced workflow produces all 14 figures (PDF + PNG), tables with their columns and sane
values and a report with a verdict per claim; tables are bit-identical for -j1/-j2 and any
seeds_per_job; a kill -9 mid-run loses nothing; editing one figure reruns only that figure.
"""

import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml

pytestmark = pytest.mark.workflow

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
SNAKEMAKE = str(BIN / "snakemake")
COPY = ["Snakefile", "config.yaml", "config", "workflow", "profiles"]
FIGS = [f"fig{n:02d}" for n in range(1, 15)]


def env():
    e = dict(os.environ)
    e["NUMBA_CACHE_DIR"] = str(REPO / ".numba_cache")  # shared, so copies do not recompile
    e["PATH"] = f"{BIN}:{e['PATH']}"
    return e


def make_copy(dst: Path) -> Path:
    dst.mkdir(parents=True, exist_ok=True)
    for name in COPY:
        src = REPO / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, dst / name)
    return dst


def smk(wd: Path, *args, timeout=900, check=True):
    r = subprocess.run([SNAKEMAKE, *args], cwd=wd, env=env(), capture_output=True, text=True, timeout=timeout)
    if check and r.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed ({r.returncode}):\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    return r


CI = ["--configfile=config/ci.yaml"]  # "=": --configfile takes several values


@pytest.fixture(scope="module")
def full_run(tmp_path_factory):
    """The whole reduced workflow, once, with -j2."""
    wd = make_copy(tmp_path_factory.mktemp("full"))
    t = time.time()
    smk(wd, "-j2", *CI, "all")
    print(f"reduced workflow: {time.time() - t:.0f} s")
    return wd


def test_dry_run_builds_the_dag(tmp_path):
    wd = make_copy(tmp_path / "wf")
    r = smk(wd, "-n", *CI, "all")
    out = r.stdout + r.stderr
    assert re.search(r"simulate\s+\d+", out) and re.search(r"fig14\s+1", out)


def test_lint_and_format_are_clean():
    r = subprocess.run([SNAKEMAKE, "--lint"], cwd=REPO, env=env(), capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and "Lints for" not in r.stdout + r.stderr, r.stdout + r.stderr
    f = subprocess.run([str(BIN / "snakefmt"), "--check", "Snakefile", "workflow/rules"], cwd=REPO,
                       capture_output=True, text=True)
    assert f.returncode == 0, f.stdout + f.stderr


BAD_CONFIGS = [
    ({"seeds_perjob": 3}, "seeds_perjob"),  # unknown key
    ({"L": "big"}, "L"),  # wrong type
    ({"vmax": 0}, "vmax"),  # out of range
    ({"discard": 5000}, "discard"),  # not below steps
    ({"seeds": 1}, "seeds"),
    ({"figures": {"fig05": {"p": 1.5, "q": [0.25], "grid": "fd"}}}, "p"),
    ({"grids": {"fd": ["0.02:0.30"]}}, "fd"),
    ({"figures": {"fig08": {"p": 0.25, "q": 0.25, "grid": "nosuchgrid"}}}, "fig08"),
]


@pytest.mark.parametrize("patch,key", BAD_CONFIGS)
def test_bad_config_is_rejected_before_any_job(tmp_path, patch, key):
    wd = make_copy(tmp_path / "wf")
    cfg = yaml.safe_load((wd / "config/ci.yaml").read_text())
    for k, v in patch.items():
        if isinstance(v, dict) and isinstance(cfg.get(k), dict):
            cfg[k].update(v)
        else:
            cfg[k] = v
    (wd / "config.yaml").write_text(yaml.safe_dump(cfg))  # the bad config is the only one read
    r = smk(wd, "-j1", "all", check=False, timeout=300)
    assert r.returncode != 0
    assert key in r.stdout + r.stderr
    assert not (wd / "results").exists() and not (wd / "paper_figures").exists()


def test_every_figure_and_report(full_run):
    for n in range(1, 15):
        for ext in ("pdf", "png"):
            files = list((full_run / "paper_figures").glob(f"fig{n:02d}_*.{ext}"))
            assert len(files) == 1 and files[0].stat().st_size > 1000, (n, ext)
    text = (full_run / "results/reproduction.md").read_text()
    rows = [line for line in text.splitlines() if re.match(r"\| \d+ \|", line)]
    assert len(rows) == 12
    for line in rows:
        assert re.search(r"\*\*(reproduced|partly|not reproduced)\*\*", line), line


def test_tables_have_columns_and_sane_values(full_run):
    t = full_run / "results/tables"
    for n in (3, 4, 5, 6, 7, 8):
        d = pd.read_csv(next(t.glob(f"fig{n:02d}_*.csv")))
        for col in ("rho", "n_seeds", "flow_mean", "flow_se", "success_rate_mean", "order_parameter_mean"):
            assert col in d.columns
        assert (d["n_seeds"] == 8).all()
        assert ((d["flow_mean"] >= 0) & (d["flow_mean"] <= d["vmax"] * d["rho"] + 1e-12)).all()
        assert ((d["order_parameter_mean"] >= 0) & (d["order_parameter_mean"] <= d["rho"] + 1e-12)).all()
        S = d["success_rate_mean"].dropna()
        assert ((S >= 0) & (S <= 1)).all() and (d["flow_se"] >= 0).all()
    d9 = pd.read_csv(t / "fig09_relaxation_det.csv")
    assert {"L", "rho", "tau", "tau_se", "vinf_mean", "n_seeds"} <= set(d9.columns) and d9["L"].nunique() == 3
    d11 = pd.read_csv(t / "fig11_correlation.csv")
    assert {"r", "g_mean", "g_se"} <= set(d11.columns)
    g0 = d11[d11["r"] == 0]
    assert (g0["g_mean"] - (g0["N"] / g0["L"]) * (1 - g0["N"] / g0["L"])).abs().max() < 1e-12  # g(0) = rho - rho^2
    fit = pd.read_csv(full_run / "results/analysis/fig09_relaxation_det_fit.csv")
    assert {"rho_peak", "tau_m", "sigma", "z", "z_se", "mu"} <= set(fit.columns)


def test_editing_one_figure_reruns_only_that_figure(full_run):
    r = smk(full_run, "-n", *CI, "all")
    assert "Nothing to be done" in r.stdout + r.stderr
    script = full_run / "workflow/scripts/fig08.py"
    script.write_text(script.read_text() + "\n# an edit\n")
    r = smk(full_run, "-n", *CI, "paper_figures/fig08_order_success.pdf")
    out = r.stdout + r.stderr
    jobs = re.findall(r"^rule (\w+):", out, re.M)
    assert jobs == ["fig08"], out[-2000:]


def _run_subset(wd, jobs, seeds_per_job):
    targets = ["results/tables/fig08_order_success.csv", "results/tables/fig10_relaxation_nsos.csv",
               "results/tables/fig12_corr_length_q.csv"]
    smk(wd, f"-j{jobs}", *targets, *CI, f"--config=seeds_per_job={seeds_per_job}")
    return {p: (wd / p).read_bytes() for p in targets}


def test_tables_bit_identical_for_any_job_layout(tmp_path):
    a = _run_subset(make_copy(tmp_path / "a"), 1, 8)
    b = _run_subset(make_copy(tmp_path / "b"), 2, 3)
    assert a == b


def test_kill_9_then_rerun_loses_nothing(tmp_path):
    wd = make_copy(tmp_path / "wf")
    cmd = [SNAKEMAKE, "-j2", *CI, "all"]
    p = subprocess.Popen(cmd, cwd=wd, env=env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                         start_new_session=True)
    sim = wd / "results/sim"
    deadline = time.time() + 300
    while time.time() < deadline and len(list(sim.glob("*/*.csv"))) < 6:
        time.sleep(0.2)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    existing = list(sim.glob("*/*.csv"))
    for f in existing:  # atomic writes: whatever exists is complete
        d = pd.read_csv(f)
        assert len(d) > 0 and d["seed"].notna().all()
    # a job whose output appeared just before the kill, but whose end snakemake had not yet
    # recorded, is unfinished for snakemake (rerun-incomplete redoes it); every other one is done
    plan = smk(wd, "-n", *CI, "all").stdout
    todo = set(re.findall(r"output: (results/sim/\S+\.csv)", plan))
    done = {f: f.stat().st_mtime_ns for f in existing if str(f.relative_to(wd)) not in todo}
    assert done, "nothing finished before the kill"
    smk(wd, "-j2", *CI, "all")
    assert all(f.stat().st_mtime_ns == t for f, t in done.items()), "finished jobs were redone"
    assert len(list((wd / "paper_figures").glob("*.png"))) == 14
