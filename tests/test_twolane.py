"""The two-lane road (docs/model.md, "The two-lane road"): the kernel against the independent
reference step by step, its invariants, and the cases with known answers."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import reference_twolane
from nsos import Params, record
from nsos import cli
from nsos.kernels import twolane
from nsos.point.params import ParameterError, kernel_point, stream_state, threshold
from nsos.runs.simulation import simulate, simulate_batch

points = st.tuples(
    st.integers(2, 40),  # L
    st.floats(0.0, 1.0),  # share of the 2L - 1 cells the vehicles fill
    st.integers(1, 6),  # vmax
    st.sampled_from([0.0, 0.1, 0.25, 0.5, 1.0]),  # p
    st.sampled_from([0.0, 0.25, 0.5, 0.9, 1.0]),  # q
    st.integers(0, 10**6),  # seed
)


def _N(L, frac):
    return max(1, min(2 * L - 1, int(round(frac * (2 * L - 1)))))


@settings(max_examples=150, deadline=None)
@given(points)
def test_kernel_matches_reference_step_by_step(pt):
    L, frac, vmax, p, q, seed = pt
    N = _N(L, frac)
    steps = 25
    rec = record(Params(L, N / L, vmax, p, q, steps, 0, model="twolane"), seed)
    assert rec.params.N == N
    s0, s1 = stream_state(L, N, vmax, p, q, seed)
    ref = reference_twolane.run(L, N, vmax, int(threshold(p)), int(threshold(q)), steps, int(s0), int(s1))
    for t, (x, v, lane, passes) in enumerate(ref):
        assert rec.x[t].tolist() == x, (t, "x")
        assert rec.v[t].tolist() == v, (t, "v")
        assert rec.lane[t].tolist() == lane, (t, "lane")
        assert rec.passes[t] == passes, (t, "passes")


@settings(max_examples=80, deadline=None)
@given(points, st.sampled_from([0.0, 0.3, 0.75, 1.0]))
def test_slow_to_start_matches_reference_step_by_step(pt, p0):
    """Slow-to-start on the two-lane road (a vehicle standing at t brakes with p0): the kernel and
    the reference step by step; p = q = 0 with p0 > 0 draws, p = q = p0 = 0 draws nothing."""
    L, frac, vmax, p, q, seed = pt
    N = _N(L, frac)
    steps = 25
    rec = record(Params(L, N / L, vmax, p, q, steps, 0, p0=p0, model="twolane"), seed)
    s0, s1 = stream_state(L, N, vmax, p, q, seed)
    ref = reference_twolane.run(L, N, vmax, int(threshold(p)), int(threshold(q)), steps, int(s0), int(s1),
                                int(threshold(p0)))
    for t, (x, v, lane, passes) in enumerate(ref):
        assert rec.x[t].tolist() == x, (t, "x")
        assert rec.v[t].tolist() == v, (t, "v")
        assert rec.lane[t].tolist() == lane, (t, "lane")
        assert rec.passes[t] == passes, (t, "passes")


@settings(max_examples=60, deadline=None)
@given(points)
def test_invariants(pt):
    """No two vehicles in a cell, none lost, speeds in [0, vmax], x(t+1) = x(t) + v(t+1), and the
    vehicles that stay in a lane keep their cyclic order there."""
    L, frac, vmax, p, q, seed = pt
    N = _N(L, frac)
    rec = record(Params(L, N / L, vmax, p, q, 30, 0, model="twolane"), seed)
    for t in range(rec.x.shape[0]):
        cells = set(zip(rec.lane[t].tolist(), rec.x[t].tolist()))
        assert len(cells) == N
        assert ((0 <= rec.v[t]) & (rec.v[t] <= vmax)).all()
        if t == 0:
            continue
        assert ((rec.x[t - 1] + rec.v[t]) % L == rec.x[t]).all()
        for ln in (0, 1):
            stay = np.flatnonzero((rec.lane[t] == ln) & (rec.lane[t - 1] == ln))
            if len(stay) > 2:
                before = stay[np.argsort(rec.x[t - 1][stay], kind="stable")].tolist()
                after = stay[np.argsort(rec.x[t][stay], kind="stable")].tolist()
                k = after.index(before[0])
                assert after[k:] + after[:k] == before


@pytest.mark.parametrize("rho,p", [(0.1, 0.25), (0.3, 0.5), (0.7, 0.1), (0.2, 0.0)])
def test_q0_is_the_ns_model_bit_for_bit(rho, p):
    """With q = 0 nobody leaves the driving lane and every vehicle draws the NS model's numbers."""
    for seed in (0, 1, 2):
        a = simulate(Params(400, rho, 5, p, 0.0, 3000, 1000, model="twolane"), seed)
        b = simulate(Params(400, rho, 5, p, 0.0, 3000, 1000), seed)
        assert (a.flow, a.order_parameter, a.transient_velocity_sum) == (b.flow, b.order_parameter,
                                                                         b.transient_velocity_sum)
        assert a.lanes["passing_share"] == 0 and a.draws == 0


def test_free_flow_is_exact():
    """p = 0 at low density: after the transient every vehicle runs at vmax in the driving lane,
    so f = rho * vmax exactly, whatever q."""
    for q in (0.0, 0.5, 1.0):
        r = simulate(Params(1000, 0.05, 5, 0.0, q, 3000, 2000, model="twolane"), 3)
        assert r.flow == pytest.approx(0.05 * 5, abs=1e-15)
        assert r.mean_velocity == 5


def test_batching_does_not_change_results():
    rhos, seeds = [0.15, 0.6, 1.3], [4, 5, 6, 7, 8]
    one = {(r, s): simulate(Params(300, r, 5, 0.25, 0.5, 600, 200, model="twolane"),
                            s).row() for r in rhos for s in seeds}
    for threads in (1, 2):
        for res in simulate_batch(Params(300, rhos[0], 5, 0.25, 0.5, 600, 200, model="twolane"),
                                  seeds, rhos=rhos, threads=threads):
            assert res.row() == one[(res.params.rho, res.seed)]


def test_passing_lane_is_used_and_bounded():
    """q > 0 at a hindered density: vehicles change lane, complete passes, and the observables obey
    their bounds (the share in [0, 1], the per-lane flows add up to the road's)."""
    r = simulate(Params(1000, 0.3, 5, 0.25, 0.5, 3000, 1000, model="twolane"), 0)
    x = r.lanes
    assert r.draws > 0 and 0 < r.successes <= r.draws + 1
    assert 0 < x["passing_share"] < 1
    assert x["flow_driving"] + x["flow_passing"] == pytest.approx(r.flow, rel=1e-12)
    assert x["order_driving"] + x["order_passing"] == pytest.approx(r.order_parameter, rel=1e-12)
    assert abs(x["change_rate"] - x["return_rate"]) < 1e-2


@pytest.mark.parametrize("kw,name", [({"rho": 2.0}, "rho=2.0"), ({"rho": 2.5}, "rho=2.5"),
                                     ({"q": 1.5}, "q=1.5"), ({"q": -0.1}, "q=-0.1"), ({"rmax": 4}, "rmax=4"),
                                     ({"rule": "gap"}, "rule='gap'")])
def test_bad_input_names_the_value(kw, name):
    args = {"L": 100, "rho": 0.5, "vmax": 5, "p": 0.25, "q": 0.5, "steps": 10, "discard": 2, "model": "twolane", **kw}
    with pytest.raises(ParameterError, match=name.replace("(", r"\(").replace(".", r"\.")):
        simulate(Params(**args), 0)


@pytest.mark.parametrize("argv,needle", [
    (["--rho", "2.0"], "rho=2.0"), (["--rho", "0.5,2.2"], "rho=2.2"), (["--q", "1.5"], "q=1.5"),
    (["--rule", "gap"], "--rule gap does not apply to --model twolane")])
def test_cli_bad_input_exit_2_nothing_written(tmp_path, capsys, argv, needle):
    out = tmp_path / "o.csv"
    rc = cli.main(["simulate", "--model", "twolane", "--steps", "20", "--out", str(out), *argv])
    assert rc == 2 and not out.exists()
    assert needle in capsys.readouterr().err


def test_cli_writes_the_two_lane_columns(tmp_path):
    out = tmp_path / "o.csv"
    assert cli.main(["simulate", "--model", "twolane", "--rho", "0.2,1.2", "--q", "0.5", "--steps", "100",
                     "--seeds", "0-1", "--out", str(out)]) == 0
    import pandas as pd

    df = pd.read_csv(out)
    assert len(df) == 4 and {"flow_driving", "flow_passing", "passing_share", "change_rate"} <= set(df.columns)
    assert df["N"].tolist() == [200, 200, 1200, 1200]


# --- the pass: a lap-corrected distance along the ring (docs/model.md, "The two-lane road") ---------

def _kernel_state(L, cars):
    """The kernel's arrays of one replica from ``cars`` = [(x, v)] in the driving lane, ascending x;
    unwrapped positions start at the cells, as twolane.initial_state sets them."""
    N = len(cars)
    pos, vid = np.zeros((2, N), np.int64), np.zeros((2, N), np.int64)
    for k, (x, _) in enumerate(cars):
        pos[0, k], vid[0, k] = x, k
    cnt = np.array([N, 0], np.int64)
    v = np.array([c[1] for c in cars], np.int64)
    X = np.array([c[0] for c in cars], np.int64)
    scratch = [np.zeros((2, N), np.int64), np.zeros((2, N), np.int64), np.zeros(2, np.int64)]
    return pos, vid, cnt, scratch, v, X, np.arange(N, dtype=np.int64), np.zeros(N, np.int64)


def _kernel_passes(L, vmax, cars, steps):
    """Completed passes per step of the kernel from a constructed state at p = 0, q = 1 (every
    vehicle flagged, none braking: the dynamics are deterministic), and the lanes at the end."""
    pos, vid, cnt, (npos, nvid, ncnt), v, X, target, lap = _kernel_state(L, cars)
    N = len(cars)
    brake, flag, move, out = (np.zeros(N, np.uint8), np.zeros(N, np.uint8), np.zeros(N, np.uint8),
                              np.zeros(8, np.int64))
    s0, s1 = np.uint64(1), np.uint64(2)
    passes = []
    for _ in range(steps):
        s0, s1 = twolane.step(L, N, kernel_point(vmax, 0.0, 1.0),
                              (pos, vid, cnt, npos, nvid, ncnt, v, X, target, lap, brake, flag, move, out), s0, s1)
        s0, s1 = np.uint64(s0), np.uint64(s1)  # numba returns Python ints, which it would type as int64
        passes.append(int(out[5]))
    return passes, cnt.tolist()


def _reference_passes(L, vmax, cars, steps):
    """The same with the independent reference (its own distance bookkeeping)."""
    N = len(cars)
    s = {"x": [c[0] for c in cars], "lane": [0] * N, "v": [c[1] for c in cars], "target": list(range(N)),
         "ahead": [0] * N}

    class NoDraws:  # p = 0, q = 1: every flag set, no brake, whatever the numbers
        def next(self):
            return 0

    passes = [reference_twolane.step(L, vmax, int(threshold(0.0)), int(threshold(1.0)), s, NoDraws())
              for _ in range(steps)]
    return passes, [s["lane"].count(0), s["lane"].count(1)]


@pytest.mark.parametrize("impl", [_kernel_passes, _reference_passes])
@pytest.mark.parametrize("xa,xb", [(10, 11), (49, 0), (48, 49)])
def test_a_constructed_pass_counts_once(impl, xa, xb):
    """A at vmax = 5 right behind B standing (x_B = x_A + 1, across the ring's seam in two of the
    cases): A moves up at t = 1, drives 5, 10 cells past B's start while B accelerates 1, 2, and
    returns at t = 3 with B 6 cells behind it: exactly one pass, then both drive freely in the
    driving lane (L = 50 leaves both gaps >= vmax)."""
    passes, lanes = impl(50, 5, sorted([(xa, 5), (xb, 0)]), 200)
    assert sum(passes) == 1 and passes[2] == 1
    assert lanes == [2, 0]


@pytest.mark.parametrize("impl", [_kernel_passes, _reference_passes])
def test_no_pass_when_the_ring_is_full(impl):
    """L = 3 at rho = 1, vmax = 1: nobody can move; every vehicle moves up and back for ever without
    gaining a cell on the one ahead of it, so no pass is ever complete."""
    passes, _ = impl(3, 1, [(0, 0), (1, 0), (2, 0)], 100)
    assert sum(passes) == 0


def test_no_pass_when_the_ring_is_full_cli(tmp_path):
    out = tmp_path / "o.csv"
    assert cli.main(["simulate", "--model", "twolane", "--L", "3", "--rho", "1", "--vmax", "1", "--p", "0",
                     "--q", "1", "--steps", "100", "--discard", "10", "--seeds", "0", "--out", str(out)]) == 0
    import pandas as pd

    row = pd.read_csv(out).iloc[0]
    assert row["flow"] == 0 and row["success_rate"] == 0 and row["change_rate"] == 0.5


def test_success_rate_is_stationary():
    """rho = 0.3, vmax = 5, p = 0.25, q = 0.5, L = 300: the rate over steps 500-1500 and over
    29000-30000 (disjoint windows, disjoint seeds) agree within 4 sigma of their seed-to-seed errors.
    Judged on unwrapped positions without laps, the rate fell from 0.57 to 0.52 between them."""
    def rates(steps, discard, seeds):
        return np.array([simulate(Params(300, 0.3, 5, 0.25, 0.5, steps, discard, model="twolane"), s).success_rate
                         for s in seeds])

    early, late = rates(1500, 500, range(0, 32)), rates(30000, 29000, range(32, 64))
    se = np.hypot(early.std(ddof=1) / np.sqrt(early.size), late.std(ddof=1) / np.sqrt(late.size))
    assert abs(early.mean() - late.mean()) < 4 * se, (early.mean(), late.mean(), se)
