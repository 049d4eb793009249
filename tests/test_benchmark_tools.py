"""The measurement tools of benchmarks/ that docs/performance.md's conclusions rest on: ztable.py's
exit codes and output (its statistics are tested in test_zscores.py)."""

import os
import subprocess
import sys

import pandas as pd

BENCH = os.path.join(os.path.dirname(__file__), "..", "benchmarks")


def _tree(root, flow, se=0.01, claims="partly"):
    os.makedirs(os.path.join(root, "tables"))
    pd.DataFrame({"L": [100, 100], "rho": [0.1, 0.2], "flow_mean": flow, "flow_se": [se, se]}).to_csv(
        os.path.join(root, "tables", "t_flows.csv"), index=False)
    pd.DataFrame({"t": [1], "x": [3]}).to_csv(os.path.join(root, "tables", "t_events.csv"), index=False)
    with open(os.path.join(root, "claims.json"), "w") as fh:
        fh.write('{"summary": "s", "claims": [{"id": 3, "verdict": "%s"}]}' % claims)


def _ztable(*args):
    return subprocess.run([sys.executable, os.path.join(BENCH, "ztable.py"), *args], capture_output=True, text=True)


def test_ztable_reports_z_and_verdicts(tmp_path):
    _tree(tmp_path / "old", [0.10, 0.20])
    _tree(tmp_path / "new", [0.11, 0.20], claims="reproduced")
    r = _ztable(str(tmp_path / "old"), str(tmp_path / "new"))
    assert r.returncode == 0, r.stderr
    row = next(line for line in r.stdout.splitlines() if line.startswith("| t_flows"))
    assert row.split("|")[2].strip() == "2" and "0.71" in row  # max |z| = 0.01 / (0.01 sqrt 2)
    assert "t_events" not in r.stdout and "claim 3: partly -> reproduced" in r.stdout


def test_ztable_fails_on_a_differing_exact_point_or_a_missing_table(tmp_path):
    _tree(tmp_path / "old", [0.10, 0.20], se=0.0)
    _tree(tmp_path / "new", [0.10, 0.25], se=0.0)
    r = _ztable(str(tmp_path / "old"), str(tmp_path / "new"))
    assert r.returncode == 1 and "| 0 | 1 | 1 |" in r.stdout
    os.remove(tmp_path / "new" / "tables" / "t_flows.csv")
    r = _ztable(str(tmp_path / "old"), str(tmp_path / "new"))
    assert r.returncode == 1 and "missing from" in r.stdout


def test_ztable_bad_arguments(tmp_path):
    assert _ztable(str(tmp_path)).returncode == 2
    r = _ztable(str(tmp_path), str(tmp_path))
    assert r.returncode == 2 and repr(str(tmp_path)) in r.stderr and "no tables/" in r.stderr
