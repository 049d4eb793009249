"""The nsos command line."""

import csv
import subprocess
import sys

import pytest

from nsos import Params
from nsos import cli
from nsos.drawing import figures
from nsos.runs.simulation import CSV_COLUMNS


def nsos(*args, **kw):
    return subprocess.run([sys.executable, "-m", "nsos", *args], capture_output=True, text=True, **kw)


def test_simulate_csv_columns(tmp_path):
    out = tmp_path / "runs.csv"
    r = nsos("simulate", "--L", "200", "--rho", "0.1:0.3:0.1", "--vmax", "5", "--p", "0.25", "--q", "0.25",
             "--steps", "300", "--discard", "100", "--seeds", "0-2", "--out", str(out))
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(out.open()))
    assert list(rows[0].keys()) == CSV_COLUMNS
    assert len(rows) == 9
    assert sorted({float(x["rho"]) for x in rows}) == [0.1, 0.2, 0.3]
    assert [int(x["seed"]) for x in rows[:3]] == [0, 1, 2]
    assert all(0 <= float(x["flow"]) <= 1 for x in rows)


def test_simulate_to_stdout():
    r = nsos("simulate", "--L", "100", "--rho", "0.2", "--steps", "50", "--seeds", "3", "--out", "-")
    assert r.returncode == 0
    lines = r.stdout.strip().splitlines()
    assert lines[0] == ",".join(CSV_COLUMNS) and len(lines) == 2


BAD = [
    (["--rho", "1.5"], "rho"), (["--rho", "0"], "rho"), (["--rho", "abc"], "rho"), (["--p", "-0.1"], "p"),
    (["--q", "1.2"], "q"), (["--vmax", "0"], "vmax"), (["--steps", "100", "--discard", "100"], "discard"),
    (["--seeds", "5-2"], "seeds"), (["--seeds", "a-b"], "seeds"), (["--seeds", "1,1"], "seeds"),
    (["--L", "1"], "L"), (["--L", "x"], "--L"), (["--threads", "0"], "threads"),
    (["--rule", "lane"], "--rule"),
]


@pytest.mark.parametrize("args,name", BAD)
def test_bad_input_exits_2_and_writes_nothing(tmp_path, args, name):
    out = tmp_path / "runs.csv"
    base = ["simulate", "--L", "100", "--steps", "50"]
    r = nsos(*base, *args, "--out", str(out))
    assert r.returncode == 2
    err = r.stderr.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err and name in err
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_spacetime_prints_the_diagram():
    r = nsos("spacetime", "--L", "30", "--rho", "0.5", "--p", "0.3", "--q", "0.25", "--vmax", "5", "--steps", "30",
             "--seed", "1")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    rows = lines[1:-1]
    assert len(rows) == 31  # t = 0 .. 30
    for row in rows:
        body = row[3:]  # "tt " label
        cells = [body[i:i + 3] for i in range(0, 90, 3)]
        assert len(cells) == 30
        assert sum(c != " * " for c in cells) == 15  # N = 15 vehicles in every row
    assert any("[" in row for row in rows) and any("(" in row for row in rows)


def test_spacetime_bad_input():
    r = nsos("spacetime", "--rho", "0.5,0.6")
    assert r.returncode == 2 and "rho" in r.stderr
    r = nsos("spacetime", "--rule", "lane")
    assert r.returncode == 2 and "--rule" in r.stderr and "headway, gap, ns-failure" in r.stderr.replace("'", "")


@pytest.mark.parametrize("rule", ["headway", "gap", "ns-failure"])
def test_simulate_rule_agrees_with_the_api(tmp_path, rule):
    import nsos as api

    out = tmp_path / "runs.csv"
    r = nsos("simulate", "--L", "200", "--rho", "0.3", "--p", "0.25", "--q", "0.5", "--steps", "300",
             "--discard", "100", "--seeds", "0-2", "--rule", rule, "--out", str(out))
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(out.open()))
    want = [api.simulate(Params(200, 0.3, 5, 0.25, 0.5, 300, 100, rule=rule), s) for s in range(3)]
    assert [float(x["flow"]) for x in rows] == [w.flow for w in want]
    assert [float(x["success_rate"]) for x in rows] == [w.success_rate for w in want]


def test_spacetime_rule():
    args = ["spacetime", "--L", "30", "--rho", "0.5", "--p", "0.0", "--q", "1.0", "--steps", "20", "--seed", "1"]
    assert nsos(*args).stdout == nsos(*args, "--rule", "headway").stdout != nsos(*args, "--rule", "ns-failure").stdout


def test_bench_and_estimate_run():
    r = nsos("bench", "--quick")
    assert r.returncode == 0, r.stderr
    assert "median NS SoA" in r.stdout and "median NSOS SoA" in r.stdout and "reference" in r.stdout
    ci = str(__import__("pathlib").Path(__file__).resolve().parents[1] / "config" / "ci.yaml")
    e = nsos("estimate", "--configfile", ci, "--ns-per-update", "2")
    assert e.returncode == 0, e.stderr
    assert "predicted wall time" in e.stdout and figures.fig_name(14) in e.stdout
    assert "critical path" in e.stdout and "g(r)" in r.stdout
    wide = nsos("estimate", "--configfile", ci, "--ns-per-update", "2", "--cores", "64")
    assert wide.returncode == 0 and "layout for plan_cores=64" in wide.stdout and "on 64 cores" in wide.stdout
    bad = nsos("estimate", "--configfile", "no/such.yaml", "--ns-per-update", "2")
    assert bad.returncode == 2 and "configfile" in bad.stderr
    zero = nsos("estimate", "--configfile", ci, "--ns-per-update", "2", "--cores", "0")
    assert zero.returncode == 2 and "cores=0" in zero.stderr and zero.stdout == ""
    nocpu = nsos("bench", "--quick", "--cpu", "4096")
    assert nocpu.returncode == 2 and "cpu=4096" in nocpu.stderr and nocpu.stdout == ""


def test_out_to_a_device_writes_through_it():
    """--out /dev/null must not replace the device by a file (the atomic rename is for files)."""
    import os
    import stat

    r = nsos("simulate", "--L", "100", "--rho", "0.3", "--seeds", "0-1", "--steps", "20", "--out", os.devnull)
    assert r.returncode == 0, r.stderr
    assert stat.S_ISCHR(os.stat(os.devnull).st_mode)


def test_estimate_merges_the_configfile_into_config_yaml(tmp_path):
    # snakemake's --configfile X merges X into config.yaml; nsos estimate reads the same config
    root = __import__("pathlib").Path(__file__).resolve().parents[1]
    part = tmp_path / "part.yaml"
    part.write_text("seeds: 4\nfigures:\n  fig09: {seeds: 4}\n")
    e = subprocess.run([sys.executable, "-m", "nsos", "estimate", "--configfile", str(part), "--ns-per-update", "2"],
                       capture_output=True, text=True, cwd=root)
    assert e.returncode == 0, e.stderr
    assert f"config config.yaml + {part}" in e.stdout and "seeds=4 " in e.stdout
    alone = subprocess.run([sys.executable, "-m", "nsos", "estimate", "--configfile", str(part), "--base", "",
                            "--ns-per-update", "2"], capture_output=True, text=True, cwd=root)
    assert alone.returncode == 2 and "configfile" in alone.stderr and alone.stdout == ""
    (tmp_path / "list.yaml").write_text("- 1\n- 2\n")
    bad = subprocess.run([sys.executable, "-m", "nsos", "estimate", "--configfile", str(tmp_path / "list.yaml"),
                          "--ns-per-update", "2"], capture_output=True, text=True, cwd=root)
    assert bad.returncode == 2 and "list.yaml" in bad.stderr and "mapping" in bad.stderr


def test_outputs_are_as_readable_as_any_new_file(tmp_path):
    """atomic_path's temporary file (0600 from mkstemp) gets the mode a plain open() would give."""
    import os
    import stat

    import pandas as pd

    from nsos.point.io import UMASK, write_csv

    write_csv(pd.DataFrame({"a": [1]}), tmp_path / "t.csv")
    assert stat.S_IMODE(os.stat(tmp_path / "t.csv").st_mode) == 0o666 & ~UMASK


def test_every_point_field_has_its_flag_and_its_meaning():
    """nsos.point.params.FIELD_HELP says what each field of Params means, and nsos simulate takes each field
    as a flag of that name with that help (but the ones the workflow sets, NOT_FLAGS)."""
    from dataclasses import fields

    from nsos.point.params import FIELD_FLAGS, FIELD_HELP, NOT_FLAGS, Params

    names = [f.name for f in fields(Params)]
    assert set(FIELD_HELP) == set(names)
    sim = next(a for a in cli.build_parser()._subparsers._group_actions[0].choices.items() if a[0] == "simulate")[1]
    flags = {a.dest: a for a in sim._actions}
    assert set(FIELD_FLAGS) == set(names) - set(NOT_FLAGS)
    for n in names:
        if n in NOT_FLAGS:
            assert n not in flags
        else:
            typ, default, choices = FIELD_FLAGS[n]
            assert flags[n].help == FIELD_HELP[n] and flags[n].type is typ and flags[n].default == default, n
            assert (flags[n].choices or []) == list(choices), n
