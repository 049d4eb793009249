"""The outflow of a jam by a detector downstream (nsos.runs.outflow; docs/model.md, "The outflow of a jam"):
exact at p = 0, counted by hand in the deterministic case, stationary over the jam's vehicles, and
bad input named with exit 2."""

import math
import subprocess
import sys

import pytest

from nsos.runs.outflow import exact_outflow, jam_outflow, jam_passage_times, outflow_of, passage_times
from nsos.point.params import ParameterError, Params

SEEDS = range(32)


@pytest.mark.parametrize("vmax,p0", [(5, 0.5), (3, 0.3), (1, 0.75), (5, 0.75)])
def test_exact_outflow_at_p0(vmax, p0):
    """p = 0: J_out = vmax (1 - p0) / (vmax + 1 - p0) within 4σ of the seeds' spread."""
    (row,) = jam_outflow(200, vmax, 0.0, 0.0, SEEDS, p0=p0)
    assert abs(row["j_out"] - exact_outflow(vmax, p0)) < 4 * row["j_out_se"], row
    assert row["rho_out"] == pytest.approx(row["j_out"] / vmax)


@pytest.mark.parametrize("vmax", [1, 2, 5])
def test_deterministic_outflow_by_hand(vmax):
    """p = p0 = 0: each vehicle starts the step after its leader moved (τ = 1), so the time headway
    at the detector is 1 + 1/vmax: n headways span n (1 + 1/vmax) steps up to the rounding of the
    integer passage times (at most one step)."""
    times, _ = passage_times(60, vmax, 0.0, 0.0, [0, 1], detector=3 * vmax)
    first, last = 11, 50  # vehicles 11 .. 50 (1-based): 39 headways
    n = last - first
    span = times[:, last - 1] - times[:, first - 1]
    assert (abs(span - n * (1 + 1 / vmax)) <= 1).all()
    assert (times[0] == times[1]).all()  # nothing is drawn
    (row,) = jam_outflow(60, vmax, 0.0, 0.0, [0, 1], detector=3 * vmax)
    assert abs(1 / row["j_out"] - (1 + 1 / vmax)) <= 1 / row["vehicles"]


def test_p0_equal_p_is_the_ns_model():
    """p0 = p is the NS model bit for bit (p0 unset); a larger p0 lowers the outflow (common numbers)."""
    ns = jam_outflow(100, 5, 0.25, 0.0, SEEDS)
    assert jam_outflow(100, 5, 0.25, 0.0, SEEDS, p0=0.25) == ns
    vdr = jam_outflow(100, 5, 0.25, 0.0, SEEDS, p0=0.6)
    assert vdr[0]["j_out"] < ns[0]["j_out"] - 4 * math.hypot(vdr[0]["j_out_se"], ns[0]["j_out_se"])


def test_passage_times_of_a_point_carry_its_rules():
    """jam_passage_times runs the point as given.  At vmax = 1, p0 = 0, p = 1 with cruise control a
    moving vehicle always moves at vmax, so it never brakes at random, and a standing one starts
    (p0 = 0): the deterministic p = p0 = 0 outflow step for step.  Without cruise control every moving
    vehicle brakes to rest, and starts again the step after: each vehicle passes later."""
    N, det = 40, 5
    ref, run = passage_times(N, 1, 0.0, 0.0, [0, 1], detector=det)
    L, steps = run["L"], run["steps"]
    cc = Params(L, N / L, 1, 1.0, 0.0, steps, 0, p0=0.0, start="jam", cruise=True)
    assert (jam_passage_times(cc, [0, 1], det) == ref).all()
    slow = jam_passage_times(Params(L, N / L, 1, 1.0, 0.0, steps, 0, p0=0.0, start="jam"), [0], det)
    assert (slow[0] > ref[0]).all()
    with pytest.raises(ParameterError, match="too short"):
        jam_passage_times(Params(N + 20, N / (N + 20), 1, 0.0, 0.0, 10, 0, start="jam"), [0], det)
    with pytest.raises(ParameterError, match="start='random'"):
        jam_passage_times(Params(L, N / L, 1, 0.0, 0.0, steps, 0), [0], det)


@pytest.mark.parametrize("q,rule", [(0.0, "headway"), (0.5, "headway"), (0.5, "gap")])
def test_outflow_is_stationary_over_the_jam(q, rule):
    """The first and the second half of the jam's vehicles leave at the same rate (within 4σ): the
    outflow does not drift while the jam dissolves."""
    N = 300
    times, _ = passage_times(N, 5, 1 / 64, q, range(48), p0=0.5, rule=rule)
    a, sa = outflow_of(times, 11, N // 2)
    b, sb = outflow_of(times, N // 2, N - 10)
    assert abs(a - b) < 4 * math.hypot(sa, sb), (a, sa, b, sb)


def test_outflow_does_not_depend_on_the_detector_distance():
    near = jam_outflow(200, 5, 1 / 64, 0.0, SEEDS, p0=0.75, detector=20)[0]
    far = jam_outflow(200, 5, 1 / 64, 0.0, SEEDS, p0=0.75, detector=300)[0]
    assert abs(near["j_out"] - far["j_out"]) < 4 * math.hypot(near["j_out_se"], far["j_out_se"])
    assert far["L"] > 200 + 5 * 600  # the released vehicles never reach the jam's tail


def test_one_row_per_reading_with_overtaking():
    rows = jam_outflow(50, 5, 0.25, 0.5, range(4), p0=0.5, rules=["headway", "gap", "ns-failure"])
    assert [r["rule"] for r in rows] == ["headway", "gap", "ns-failure"]
    assert len(jam_outflow(50, 5, 0.25, 0.0, range(4), rules=["headway", "gap"])) == 1  # NS: one


@pytest.mark.parametrize("kw,name", [({"N": 1}, "N=1"), ({"detector": 0}, "detector=0"),
                                     ({"p0": 1.5}, "p0=1.5"), ({"p0": -0.1}, "p0=-0.1"), ({"skip": 30}, "skip=30"),
                                     ({"steps": 20}, "steps=20"), ({"p0": 1.0}, "p0=1")])
def test_bad_input_is_named(kw, name):
    args = {"N": 50, "vmax": 5, "p": 0.25, "q": 0.0, "seeds": range(3), **kw}
    with pytest.raises(ParameterError, match=name.replace(".", r"\.")):
        jam_outflow(args.pop("N"), args.pop("vmax"), args.pop("p"), args.pop("q"), args.pop("seeds"), **args)


def nsos(*args):
    return subprocess.run([sys.executable, "-m", "nsos", *args], capture_output=True, text=True)


def test_cli_writes_the_table(tmp_path):
    out = tmp_path / "out.csv"
    r = nsos("outflow", "--N", "60", "--p", "0", "--p0", "0.5,0.75", "--q", "0,0.5", "--rule", "headway,gap",
             "--seeds", "0-3", "--out", str(out))
    assert r.returncode == 0, r.stderr
    import pandas as pd

    df = pd.read_csv(out)
    assert len(df) == 2 * (1 + 2) and {"j_out", "j_out_se", "rho_out", "p0", "q", "rule", "N", "L"} <= set(df)
    assert "J_out" in r.stderr


@pytest.mark.parametrize("args,name", [(["--N", "1"], "N=1"), (["--detector", "0"], "detector=0"),
                                       (["--p0", "1.5"], "p0=1.5"), (["--q", "x"], "q='x'"),
                                       (["--rule", "nope"], "rule='nope'")])
def test_cli_bad_input_exits_2_and_writes_nothing(tmp_path, args, name):
    out = tmp_path / "out.csv"
    r = nsos("outflow", "--N", "40", "--seeds", "0-1", *args, "--out", str(out))
    assert r.returncode == 2 and name in r.stderr, r.stderr
    assert not out.exists()
