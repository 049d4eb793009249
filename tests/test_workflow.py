"""The Snakemake workflow on the reduced config (config/ci.yaml), in throw-away copies of the repo.

Checks: the DAG builds, lint and formatting are clean, a bad config stops before any job, the
whole reduced workflow produces all 14 figures (PDF + PNG), tables with their columns and sane
values and a report with a verdict per claim; tables are bit-identical for -j1/-j2 and any
seeds_per_job; a kill -9 mid-run loses nothing; editing one figure reruns only that figure, and a
config key reruns exactly the rules whose registry entries declare it.
"""

import json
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

from nsos import cli, report
from nsos.drawing import figures
from nsos.point import config as nsconfig
from nsos.point import paths, provenance
from nsos.studies import STUDIES
from nsos.studies.followup import study
from nsos.pipeline.workflow import Workflow

pytestmark = pytest.mark.workflow

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
SNAKEMAKE = str(BIN / "snakemake")
COPY = ["Snakefile", "config.yaml", "config", "workflow", "profiles"]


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
    assert re.search(r"simulate\s+\d+", out)
    for f in figures.FIGURES:
        assert re.search(rf"^{f.key}\s+1$", out, re.M), f.key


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
    ({"followup": {"ring": {"L": 300, "sites": [0, 300]}}}, "detector site 300"),  # a detector off the ring
    ({"followup": {"open": {"points": [[1.5, 0.5]]}}}, "followup.open.points.0.0"),  # alpha outside [0, 1]
    ({"rule": "nosuch"}, "rule"),  # not a reading of rule 2(II) (nsos.point.readings)
    ({"variants": {"names": ["headway"], "figures": [3]}}, "variants.names"),  # the default is no variant
    ({"figures": {"fig05": {"p": 1.5, "q": [0.25], "grid": "fd"}}}, "p"),
    ({"grids": {"fd": ["0.02:0.30"]}}, "fd"),
    ({"figures": {"fig08": {"p": 0.25, "q": 0.25, "grid": "nosuchgrid"}}}, "fig08"),
    ({"figures": {"fig10": {"p": 0.05, "q": [0.0], "L": [120], "relax_factor": 10, "T": 300, "grid": "relax10",
                            "seeds": 1}}}, "seeds"),  # a per-figure seed count below 2
    ({"figures": {"fig09": {"p": 0.0, "q": [0.0], "L": [60, 100], "relax_factor": 10, "T": 300,
                            "scaled_grid": {"c": 0.09, "k": 6},
                            "paper_grid": {"L": [50, 200], "grid": "relax", "seeds": 4}}}},
     "fig09.L"),  # 100 is not a multiple of vmax + 1
    ({"jams": {"bogus": 1}}, "jams"),  # a key the study's schema entry does not have
    ({"jams": {"ring": {"grid": ["0.9:1.2:0.1"]}}}, "jams.ring: rho=1.1"),  # a grid outside (0, 1]
]


def patched_ci(patch: dict) -> dict:
    cfg = yaml.safe_load((REPO / "config/ci.yaml").read_text())
    for k, v in patch.items():
        if isinstance(v, dict) and isinstance(cfg.get(k), dict):
            cfg[k].update(v)
        else:
            cfg[k] = v
    return cfg


@pytest.mark.parametrize("patch,key", BAD_CONFIGS)
def test_bad_config_is_named_by_the_workflows_check(patch, key):
    """What the Snakefile runs on its config (workflow/rules/common.smk) rejects each bad config,
    naming the key; the test below shows the Snakefile turning that into an exit before any job."""
    with pytest.raises(ValueError, match=re.escape(key)):
        Workflow(nsconfig.validate(patched_ci(patch)))


# one case of each kind of check: the schema, a cross-key check of nsos.pipeline.workflow, the figure registry's,
# a study's
@pytest.mark.parametrize("patch,key,target", [(*BAD_CONFIGS[0], "all"), (*BAD_CONFIGS[5], "all"),
                                              (*BAD_CONFIGS[-3], "all"), (*BAD_CONFIGS[-1], "jams")])
def test_bad_config_is_rejected_before_any_job(tmp_path, patch, key, target):
    wd = make_copy(tmp_path / "wf")
    (wd / "config.yaml").write_text(yaml.safe_dump(patched_ci(patch)))  # the bad config is the only one read
    r = smk(wd, "-j1", target, check=False, timeout=300)
    assert r.returncode == 2
    assert key in r.stdout + r.stderr
    assert not (wd / "results").exists() and not (wd / "paper_figures").exists()


def test_every_figure_and_report(full_run):
    for f in figures.FIGURES:
        for path in f.outputs().values():
            assert (full_run / path).stat().st_size > 1000, path
    assert len(list((full_run / "paper_figures").iterdir())) == 2 * len(figures.FIGURES)
    text = (full_run / "results/reproduction.md").read_text()
    rows = [line for line in text.splitlines() if re.match(r"\| \d+ \|", line)]
    assert len(rows) == 12
    for line in rows:
        assert re.search(r"\*\*(reproduced|partly|not reproduced|unresolved at \d+ seeds)\*\*", line), line
    assert "## Sensitivity tables" in text and "could not be built" not in text


def test_tables_have_columns_and_sane_values(full_run):
    for n in (3, 4, 5, 6, 7, 8):
        d = pd.read_csv(full_run / figures.figure(n).table_path)
        for col in ("rho", "n_seeds", "flow_mean", "flow_se", "success_rate_mean", "order_parameter_mean"):
            assert col in d.columns
        assert (d["n_seeds"] == 8).all()
        assert ((d["flow_mean"] >= 0) & (d["flow_mean"] <= d["vmax"] * d["rho"] + 1e-12)).all()
        assert ((d["order_parameter_mean"] >= 0) & (d["order_parameter_mean"] <= d["rho"] + 1e-12)).all()
        S = d["success_rate_mean"].dropna()
        assert ((S >= 0) & (S <= 1)).all() and (d["flow_se"] >= 0).all()
    d9 = pd.read_csv(full_run / figures.figure(9).table_path)
    assert {"L", "rho", "tau", "tau_se", "vinf_mean", "n_seeds", "protocol"} <= set(d9.columns)
    cfg9 = yaml.safe_load((REPO / "config/ci.yaml").read_text())["figures"]["fig09"]
    for proto, rings in (("rho_c", cfg9["L"]), ("paper_grid", cfg9["paper_grid"]["L"])):
        e = d9[d9["protocol"] == proto]
        assert sorted(e["L"].unique()) == sorted(rings)
    at_rc = d9[(d9["protocol"] == "rho_c") & (d9["N"] * 6 == d9["L"])]
    assert len(at_rc) == len(cfg9["L"])  # every L-scaled grid holds rho_c = 1/6 itself
    d11 = pd.read_csv(full_run / figures.figure(11).table_path)
    assert {"r", "g_mean", "g_se"} <= set(d11.columns)
    g0 = d11[d11["r"] == 0]
    assert (g0["g_mean"] - (g0["N"] / g0["L"]) * (1 - g0["N"] / g0["L"])).abs().max() < 1e-12  # g(0) = rho - rho^2
    fit = pd.read_csv(full_run / figures.figure(9).fit_path)
    assert {"rho_peak", "tau_m", "sigma", "z", "z_se", "mu"} <= set(fit.columns)


def test_variants_on_the_reduced_config(full_run):
    """`variants` simulates only the q > 0 curves of the other readings, each (curve, block) under
    both readings in one job, and the two-lane road's and slow-to-start's curves alone (vdr's q = 0
    curves too: they are not the NS model), writes the claims table, the figures per variant and the
    two-lane comparison, and leaves `all` up to date."""
    dry = smk(full_run, "-n", *CI, "variants").stdout
    alone = re.findall(r"^rule simulate:\n(?:.*\n)*?\s+output: (.*)\n", dry, re.M)
    assert alone and all(re.fullmatch(r"results/sim/\S+_(twolane|p0\S+_vdr)/seeds\S+\.csv", o) for o in alone)
    assert any(re.fullmatch(r"results/sim/\S+_q0_\S+_vdr/seeds\S+\.csv", o) for o in alone)
    jobs = re.findall(r"^rule simulate_readings:\n.*\n\s+output: (.*)\n", dry, re.M)
    assert jobs and len(jobs) + len(alone) == len(re.findall(r"wildcards: curve=\S+, block", dry))
    for outs in jobs:
        gap, nsfailure = outs.split(", ")
        assert re.fullmatch(r"results/sim/(\S+)_gap/seeds(\S+)\.csv", gap)
        assert nsfailure == gap.replace("_gap/", "_nsfailure/")
    smk(full_run, "-j2", *CI, "variants")
    text = (full_run / "results/variants.md").read_text()
    rows = [line for line in text.splitlines() if re.match(r"\| \d+ \|", line)]
    cfg = yaml.safe_load((full_run / "config/ci.yaml").read_text())
    two = cfg["variants"]["twolane"]
    computed = report.claims_within(set(two["figures"]))
    # vdr's p0 comes from config.yaml, into which --configfile merges ci.yaml's figures
    vdr = report.claims_within(set(cfg["variants"]["vdr"]["figures"]))
    assert nsconfig.load(str(REPO / "config/ci.yaml"), base=str(REPO / "config.yaml"))["variants"]["vdr"]["p0"] > 0
    names = ["headway", *cfg["variants"]["names"]]
    assert names == ["headway", "gap", "ns-failure", "twolane", "vdr"]
    assert len(rows) == 12  # a verdict per variant where it simulates the claim's figures
    for line in rows:
        n = int(line.split("|")[1])
        missing = (n not in computed) + (n not in vdr)
        assert line.count("**") == 2 * (len(names) - missing) and line.count("not computed") == missing, line
    assert "| " + " | ".join(names) + " |" in text and "## The flow at the largest q" in text
    assert "- **vdr**: slow-to-start" in text
    assert "## The one-lane abstraction against the two-lane road" in text
    for n in cfg["variants"]["figures"]:
        for rule in cfg["variants"]["names"]:
            png = full_run / f"paper_figures/variants/{rule}/{figures.figure(n).name}.png"
            assert png.exists() == (rule != "twolane" or n in two["figures"])
            assert not png.exists() or png.stat().st_size > 1000
    assert (full_run / "paper_figures/variants/twolane/twolane_compare.png").stat().st_size > 1000
    assert "Nothing to be done" in (lambda r: r.stdout + r.stderr)(smk(full_run, "-n", *CI, "all"))


def test_followup_on_the_reduced_config(full_run):
    """`followup` runs the study's parts (one job each, the ring one job per case) and its report:
    every verdict of one of the four kinds, the JSON beside it, every figure; the ring's tables are
    those of `nsos followup --part ring` in one process, byte for byte (the job layout does not
    enter them); `all` stays up to date."""
    smk(full_run, "-j2", *CI, "followup")
    cfg = nsconfig.load(str(full_run / "config/ci.yaml"))
    for case in study.ring_cases(cfg["followup"]):
        assert (full_run / f"logs/followup/ring_{case}.log").read_text().strip().endswith("s")
    one = full_run / "one_process"
    assert cli.main(["followup", "--configfile", str(full_run / "config/ci.yaml"), "--part", "ring",
                     "--out", str(one)]) == 0
    for name in study.PARTS["ring"]:
        assert (one / f"{name}.csv").read_bytes() == (full_run / f"results/followup/{name}.csv").read_bytes()
    # more ring seeds rerun the ring's cases and what reads them, not the other parts
    changed = yaml.safe_load((full_run / "config/ci.yaml").read_text())
    changed["followup"]["seeds"] += 1
    jobs = planned_jobs(full_run, changed, "followup")
    assert not {"followup_calibration", "followup_open", "followup_phase", "warm_numba_followup"} & set(jobs)
    assert len([j for j in jobs if j.startswith("followup_ring_")]) == len(study.ring_cases(cfg["followup"]))
    assert "followup_report" in jobs
    text = (full_run / "results/followup/followup.md").read_text()
    rows = [line for line in text.splitlines() if line.startswith("| ") and "**" in line]
    assert len(rows) >= 8
    for line in rows:
        assert re.search(r"\*\*(reproduced|partly|not reproduced|unresolved( at \d+ seeds)?)\*\*", line), line
    for section in ("## Exact currents", "## Controls", "## Synchronized flow", "## Decoupled window",
                    "## Phase boundaries"):
        assert section in text
    doc = json.loads((full_run / "results/followup/followup.json").read_text())
    assert {"exact currents", "controls", "synchronized flow", "phase boundaries"} <= set(doc["sections"])
    for png in (full_run / "paper_figures/followup").glob("*.png"):
        assert png.stat().st_size > 1000
    assert len(list((full_run / "paper_figures/followup").glob("*.png"))) == 6
    assert "Nothing to be done" in (lambda r: r.stdout + r.stderr)(smk(full_run, "-n", *CI, "all"))


def test_vdr_on_the_reduced_config(full_run):
    """`vdr` runs the slow-to-start study's parts (one job each) and its report: every verdict of one
    of the four kinds, the JSON beside it, every figure; `all` stays up to date."""
    smk(full_run, "-j2", *CI, "vdr")
    text = (full_run / "results/vdr/vdr.md").read_text()
    rows = [line for line in text.splitlines() if line.startswith("| ") and "**" in line]
    assert len(rows) >= 9  # control, two of Barlovic et al.'s, the road, two lifetimes, two readings x 2 at q = 0.5
    for line in rows:
        assert re.search(r"\*\*(reproduced|partly|not reproduced|unresolved( at \d+ seeds)?)\*\*", line), line
    doc = json.loads((full_run / "results/vdr/vdr.json").read_text())
    assert set(doc["sections"]) == {"control", "barlovic", "road", "lifetimes", "overtaking", "outflow"}
    assert len(doc["sections"]["overtaking"]) == len(doc["sections"]["outflow"]) == 2
    assert {w["L"] for w in doc["windows"]} == {200, 400}  # config/ci.yaml's rings
    assert all({"j_out", "j_out_se", "rho_out", "p0", "q"} <= set(o) for o in doc["outflow"])
    pngs = list((full_run / "paper_figures/vdr").glob("*.png"))
    assert len(pngs) == 5 and all(p.stat().st_size > 1000 for p in pngs)
    assert "Nothing to be done" in (lambda r: r.stdout + r.stderr)(smk(full_run, "-n", *CI, "all"))


def test_theory_on_the_reduced_config(full_run):
    """`theory` reads all's tables of Figs. 3 and 4: one curve job per curve, the comparison and
    the two figures; at vmax = 1 the 2-cluster flow is the simulation's within 0.005 (exact up to
    the ring's finite size) and the mean field's is not; `all` stays up to date."""
    import pandas as pd

    dry = smk(full_run, "-n", *CI, "theory").stdout
    # Fig. 3: vmax 5 x p (0, 0.25) x q (0, 0.5, 1); Fig. 4: vmax (1, 3, 5) x 4 (p, q) pairs; 16 in all
    assert len(re.findall(r"^rule theory_curve_v\d+_p\S+_q\S+:", dry, re.M)) == 16
    smk(full_run, "-j2", *CI, "theory")
    cmp = pd.read_csv(full_run / "results/theory/theory.csv")
    assert set(cmp[cmp["q"] > 0]["n"]) == {1} and set(cmp[cmp["q"] == 0]["n"]) == {1, 2, 3}
    one = cmp[(cmp["vmax"] == 1) & (cmp["p"] == 0.25) & (cmp["q"] == 0)].set_index("n")
    assert one.loc[2, "max_abs_dev"] < 0.005 < one.loc[1, "max_abs_dev"] and one.loc[2, "unconverged"] == 0
    text = (full_run / "results/theory/theory.md").read_text()
    table = text.split("## The authors' theory claims")[0]
    assert table.count("\n| ") == 2 + len(cmp) and "commit" in table
    verdicts = re.findall(r"^\| [^|]+ \| \*\*([a-z ]+)\*\* \|", text, re.M)
    assert len(verdicts) == 2 and set(verdicts) <= {"reproduced", "partly", "not reproduced", "unresolved"}
    pngs = list((full_run / "paper_figures/theory").glob("*.png"))
    assert len(pngs) == 2 and all(p.stat().st_size > 1000 for p in pngs)
    assert "Nothing to be done" in (lambda r: r.stdout + r.stderr)(smk(full_run, "-n", *CI, "all"))


def test_a_plot_key_reruns_only_its_figure(full_run):
    r = smk(full_run, "-n", *CI, "all")
    assert "Nothing to be done" in r.stdout + r.stderr
    cfg = yaml.safe_load((full_run / "config/ci.yaml").read_text())
    assert "rho" in figures.figure(11).plot_keys
    cfg["figures"]["fig11"]["rho"] = 0.16  # the density of panels (b), (c): read by the plot alone
    assert planned_jobs(full_run, cfg) == ["fig11"]


@pytest.mark.parametrize("name", sorted(STUDIES))
def test_every_study_runs_on_the_reduced_config(full_run, name):
    """Every study of the registry (nsos.studies), a new one included, runs from its target on
    config/ci.yaml: its report's files and every figure, verdicts of the four kinds in its report, and
    a second run has nothing to do (each study's own test checks its verdicts in full)."""
    smk(full_run, "-j2", *CI, name)
    S = STUDIES[name]
    for f in S.report_files:
        assert (full_run / paths.study_file(name, f)).stat().st_size > 0, f
    for fig in S.figures:
        assert (full_run / paths.study_figure(name, fig, "png")).stat().st_size > 1000, fig
    for f in (f for f in S.report_files if f.endswith(".md")):
        text = (full_run / paths.study_file(name, f)).read_text()
        marked = re.findall(r"\*\*([a-z][a-z0-9 ]*)\*\*", text)
        kinds = [m for m in marked if re.fullmatch(r"reproduced|partly|not reproduced|unresolved( at \d+ seeds)?", m)]
        assert kinds, f"{f} has no verdict"
        # its provenance on a REPORT_PREFIX line, which the one helper strips (nsos compare --published)
        assert any(line.startswith(provenance.REPORT_PREFIX) for line in text.splitlines()), f
    out = smk(full_run, "-n", *CI, name)
    assert "Nothing to be done" in out.stdout + out.stderr


def planned_jobs(wd: Path, cfg: dict, target: str = "all") -> list[str]:
    """The rules a dry run of ``target`` would run with the config ``cfg`` (sorted)."""
    (wd / "config/changed.yaml").write_text(yaml.safe_dump(cfg))
    out = smk(wd, "-n", "--configfile=config/changed.yaml", target).stdout
    return sorted(j for j in re.findall(r"^rule (\w+):", out, re.M) if j != target)


def test_an_analysis_key_reruns_only_the_figures_that_read_it(full_run):
    cfg = yaml.safe_load((full_run / "config/ci.yaml").read_text())
    cfg["correlation"]["noise_sigmas"] = 2.5
    readers = [f for f in figures.FIGURES if "correlation.noise_sigmas" in f.table_keys]
    assert [f.number for f in readers] == [12, 13, 14]
    assert planned_jobs(full_run, cfg) == sorted(["analyse"] * 3 + [f.key for f in readers] + ["reproduction"])


def _run_subset(wd, jobs, seeds_per_job, plan_cores=2):
    targets = [figures.figure(n).table_path for n in (8, 10, 12)]
    # min_job_s=0: the reduced config's curves are far shorter than the floor, and this test needs splits
    smk(wd, f"-j{jobs}", *targets, *CI, "--config", f"seeds_per_job={seeds_per_job}", f"plan_cores={plan_cores}",
        "min_job_s=0")
    return {p: (wd / p).read_bytes() for p in targets}


def test_tables_bit_identical_for_any_job_layout(tmp_path):
    a = _run_subset(make_copy(tmp_path / "a"), 1, 8)
    b = _run_subset(make_copy(tmp_path / "b"), 2, 3)
    c = _run_subset(make_copy(tmp_path / "c"), 2, 100, plan_cores=64)  # curves split into density runs
    assert list((tmp_path / "c/results/sim").glob("*/seeds*_r*.csv")), "plan_cores=64 split no curve"
    assert not list((tmp_path / "a/results/sim").glob("*/seeds*_r*.csv"))
    assert a == b == c


def test_kill_9_then_rerun_loses_nothing(tmp_path):
    wd = make_copy(tmp_path / "wf")
    # the table of Fig. 3: twelve simulation jobs (6 curves x 2 seed blocks), no figure to draw; the
    # kill comes after six of them
    targets = [figures.figure(3).table_path]
    cmd = [SNAKEMAKE, "-j2", *CI, *targets]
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
    plan = smk(wd, "-n", *CI, *targets).stdout
    todo = set(re.findall(r"output: (results/sim/\S+\.csv)", plan))
    done = {f: f.stat().st_mtime_ns for f in existing if str(f.relative_to(wd)) not in todo}
    assert done, "nothing finished before the kill"
    assert todo, "the kill came after the last simulation"
    smk(wd, "-j2", *CI, *targets)
    assert all(f.stat().st_mtime_ns == t for f, t in done.items()), "finished jobs were redone"
    for t in targets:
        assert len(pd.read_csv(wd / t)) > 0, t
