"""The open road calibrated on exact results: at vmax = 1 it is the parallel-update TASEP, whose
stationary current is exact in its three phases (nsos.runs.openroad.tasep_current), for q = 0 and for
NSOS under the ns-failure reading; and its invariants."""

import re

import numpy as np
import pytest

from nsos import open_point
from nsos import cli
from nsos.kernels import openroad as kernel
from nsos.runs.openroad import extrapolate_current, simulate_open, tasep_current
from nsos.point.params import ParameterError, kernel_point, open_stream_key, state_of

P = 0.25  # hop probability 1 - p = 0.75: alpha_c = 0.5
SEEDS = range(8)


def _runs(L, q, alpha, beta, rule="headway", steps=20000, discard=5000, vmax=1):
    return [simulate_open(open_point(L, vmax, P, q, alpha, beta, steps, discard, rule), s) for s in SEEDS]


def _mean_se(runs, col="flow"):
    x = np.array([getattr(r, col) for r in runs])
    return x.mean(), x.std(ddof=1) / np.sqrt(len(x))


@pytest.mark.parametrize("alpha,beta", [(0.1, 0.6), (0.3, 0.4), (0.6, 0.1), (0.45, 0.2)])
@pytest.mark.parametrize("q,rule", [(0.0, "headway"), (0.5, "ns-failure")])
def test_low_and_high_density_phases_are_exact(alpha, beta, q, rule):
    """Below alpha_c the boundary layers are exponentially short: L = 200 is the infinite road
    within σ; the entry and exit rates equal the bond current."""
    runs = _runs(200, q, alpha, beta, rule)
    J, se = _mean_se(runs)
    assert abs(J - tasep_current(alpha, beta, 1 - P)) < 4 * se
    assert abs(_mean_se(runs, "inflow")[0] - J) < 4 * se + 1 / 15000
    assert abs(_mean_se(runs, "outflow")[0] - J) < 4 * se + 1 / 15000


@pytest.mark.parametrize("q,rule", [(0.0, "headway"), (0.5, "ns-failure")])
def test_maximal_current_phase_extrapolated_in_L(q, rule):
    """Above alpha_c the current approaches (1 - sqrt(p))/2 as 1/L: the weighted fit J(L) = J_inf + c/L
    over L = 100, 200, 400 gives J_inf within 4σ of the exact value (σ from the fit)."""
    Ls = np.array([100, 200, 400])
    means, ses = zip(*(_mean_se(_runs(L, q, 0.8, 0.9, rule)) for L in Ls))
    J_inf, se_inf, _ = extrapolate_current(Ls, means, ses)
    exact = tasep_current(0.8, 0.9, 1 - P)
    assert abs(J_inf - exact) < 4 * se_inf
    assert means[0] - exact > 4 * ses[0]  # at L = 100 the 1/L term itself is resolved


def test_the_headway_reading_is_not_the_tasep():
    """At vmax = 1 no overtake succeeds, but the headway reading's failed overtaker follows its leader
    into the cell it leaves: in the high-density phase the current exceeds the TASEP's (the premise
    "vmax = 1 NSOS is the TASEP for any q" holds only under ns-failure; docs/model.md)."""
    J, se = _mean_se(_runs(200, 0.5, 0.6, 0.1, "headway"))
    assert J - tasep_current(0.6, 0.1, 1 - P) > 4 * se
    assert all(r.success_rate == 0 for r in _runs(100, 0.5, 0.8, 0.9, "headway", steps=2000, discard=500))


def empty_road(L, vmax):
    """The state and scratch arrays of ``openroad.step`` on an empty road without detectors:
    (x, v, (vnew, brk, ov, succ, idx), out, (lut, acc), lo, hi)."""
    cap = 2 * L + 4
    x, v, vnew, idx = (np.zeros(cap, np.int64) for _ in range(4))
    brk, ov, succ = (np.zeros(cap, np.uint8) for _ in range(3))
    lut, acc = np.full(L, -1, np.int64), np.zeros((0, 0, 2 + vmax), np.int64)
    return x, v, (vnew, brk, ov, succ, idx), np.zeros(6, np.int64), (lut, acc), cap // 2, cap // 2


@pytest.mark.parametrize("vmax,q,rule", [(1, 0.0, 0), (5, 0.0, 0), (5, 0.5, 0), (5, 1.0, 1), (3, 0.5, 2)])
def test_invariants_step_by_step(vmax, q, rule):
    """Every step: positions inside the road, strictly ascending (no two vehicles in a cell, order
    kept), speeds in [0, vmax], and vehicles conserved up to the entries and exits."""
    L = 40
    x, v, (vnew, brk, ov, succ, idx), out, (lut, acc), lo, hi = empty_road(L, vmax)
    s0, s1 = open_point(L, vmax, 0.3, q, 0.7, 0.6, 1, 0).stream(3)
    successes = 0
    for _ in range(400):
        n = hi - lo
        s0, s1, lo, hi = kernel.step(L, kernel_point(vmax, 0.3, q, 0.7, 0.6), rule, x, v, lo, hi,
                                     (vnew, brk, ov, succ, idx), out, s0, s1, (lut, acc, -1))
        s0, s1 = np.uint64(s0), np.uint64(s1)
        xs, vs = x[lo:hi], v[lo:hi]
        assert (np.diff(xs) > 0).all() and (xs >= 0).all() and (xs < L).all()
        assert ((vs >= 0) & (vs <= vmax)).all()
        assert hi - lo == n + out[1] - out[2]
        successes += out[5]
    assert (successes > 0) == (q > 0 and vmax > 1)


@pytest.mark.parametrize("argv,needle", [
    (["--alpha", "1.5", "--beta", "0.5"], "alpha=1.5"), (["--alpha", "0.5"], "--beta is missing"),
    (["--alpha", "0.5", "--beta", "0.5", "--rho", "0.3"], "--rho 0.3 does not apply"),
    (["--alpha", "0.5", "--beta", "0.5", "--model", "twolane"], "--model twolane does not apply"),
    (["--alpha", "0.5", "--beta", "0.5", "--L", "4"], "L=4")])
def test_cli_bad_input_exit_2_nothing_written(tmp_path, capsys, argv, needle):
    out = tmp_path / "o.csv"
    assert cli.main(["simulate", "--boundary", "open", "--steps", "20", "--out", str(out), *argv]) == 2
    assert not out.exists() and needle in capsys.readouterr().err


def test_cli_writes_flow_and_density(tmp_path):
    import pandas as pd

    out = tmp_path / "o.csv"
    assert cli.main(["simulate", "--boundary", "open", "--alpha", "0.3", "--beta", "0.9", "--vmax", "1",
                     "--L", "100", "--steps", "4000", "--seeds", "0-1", "--out", str(out)]) == 0
    df = pd.read_csv(out)
    assert len(df) == 2 and {"flow", "density"} <= set(df.columns)
    assert (df["density"] > 0).all() and (df["density"] < 0.5).all()  # the low-density phase
    assert cli.main(["simulate", "--alpha", "0.3", "--out", str(out)]) == 2  # --alpha without --boundary open


def test_an_open_road_point_is_one_params_value():
    """The open road is a Params with boundary="open": its stream, kernel point and columns come from
    the value, simulate_open runs it and takes nothing else, and a ring point takes no boundary rates."""
    from nsos.runs.openroad import OPEN_COLUMNS
    from nsos.point.params import Params

    P = open_point(100, 5, 0.25, 0.5, 0.6, 0.7, 400, 100, "gap", p0=0.5)
    assert P == Params(100, None, 5, 0.25, 0.5, 400, 100, rule="gap", boundary="open", alpha=0.6, beta=0.7, p0=0.5)
    assert P.start is None and P.extensions() == {"p0": 0.5}
    assert P.stream(3) == state_of(open_stream_key(100, 5, 0.25, 0.5, 0.6, 0.7, 3)) != P.stream(4)
    assert P.kernel_point() == kernel_point(5, 0.25, 0.5, 0.6, 0.7, p0=0.5)
    assert list(P.columns()) == OPEN_COLUMNS[:8] + ["p0"]
    a = simulate_open(P, 3)
    assert a.row() == simulate_open(Params(**{**P.__dict__}), 3).row() and a.row()["p0"] == 0.5
    with pytest.raises(ParameterError, match=r"alpha=0.6 applies only to boundary='open'"):
        Params(100, 0.3, 5, 0.25, 0.5, 400, 100, alpha=0.6)
    with pytest.raises(ParameterError, match="boundary='ring': simulate_open runs open-road points"):
        simulate_open(Params(100, 0.3, 5, 0.25, 0.5, 400, 100), 0)
    with pytest.raises(ParameterError, match="the point must be an nsos.Params"):
        simulate_open({"L": 100}, 0)


@pytest.mark.parametrize("kw,needle", [
    ({"boundary": "closed"}, "boundary='closed' is invalid"), ({"rho": 0.3}, "rho=0.3 does not apply to the open road"),
    ({"model": "twolane"}, "model='twolane' does not apply to the open road"), ({"start": "jam"}, "start='jam'"),
    ({"beta": None}, "beta=None is invalid"), ({"alpha": -0.1}, "alpha=-0.1 is invalid"), ({"L": 6}, "L=6"),
    ({"rmax": 3}, "rmax=3 does not apply"), ({"rule": "bogus"}, "rule='bogus' is invalid on the open road"),
    ({"discard": 400}, "discard=400"), ({"p0": 1.5}, "p0=1.5")])
def test_a_bad_open_road_point_is_named(kw, needle):
    from nsos.point.params import Params

    base = dict(L=100, rho=None, vmax=5, p=0.25, q=0.5, steps=400, discard=100, boundary="open", alpha=0.6, beta=0.7)
    with pytest.raises(ParameterError, match=re.escape(needle)):
        Params(**{**base, **kw})
