"""Cruise control (Nagel & Paczuski 1995; docs/model.md, "Cruise control"): a vehicle moving at vmax
at the start of the step does not brake at random.  Known answers on every model and boundary, the
default bit for bit, and the switch as a parameter of the point (API, CLI, variant)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import reference_twolane
from nsos import ParameterError, Params, record
from nsos.kernels import decisions
from nsos.point.params import kernel_point, stream_state, threshold
from nsos.point.readings import READINGS
from nsos.runs.simulation import simulate, simulate_batch


def _same(a: dict, b: dict) -> bool:
    """Two table rows equal bit for bit (NaN, e.g. S without overtakers, equal to NaN)."""
    return a.keys() == b.keys() and all(x == y or (x != x and y != y) for x, y in zip(a.values(), b.values()))


@pytest.mark.parametrize("q", [0.0, 0.25, 0.5, 1.0])
@pytest.mark.parametrize("rule", READINGS)
def test_homogeneous_free_flow_is_exact(q, rule):
    """From the homogeneous start at rho = 0.1, vmax = 5, p = 0.5 every vehicle moves at vmax with
    9 empty cells ahead: under cruise control none brakes, so every step moves all N by vmax and the
    flow is exactly rho * vmax, at every q and reading (an overtaker fails: its leader's new cell
    is 10 + 5 cells ahead, and its failure branch keeps vmax).  Without cruise control the same
    start brakes (the control)."""
    L, rho, vmax, p, steps, discard = 1000, 0.1, 5, 0.5, 400, 100
    on = simulate_batch(Params(L, rho, vmax, p, q, steps, discard, rule=rule, start="homogeneous", cruise=True),
                        range(8))
    assert all(r.flow == rho * vmax for r in on)
    scalar = simulate(Params(L, rho, vmax, p, q, steps, discard, rule=rule, start="homogeneous", cruise=True), 3)
    assert scalar.flow == rho * vmax
    off = simulate_batch(Params(L, rho, vmax, p, q, steps, discard, rule=rule, start="homogeneous"), range(8))
    assert all(r.flow < rho * vmax for r in off)


def test_the_open_road_keeps_a_cruising_vehicle_at_vmax():
    """On the open road (q = 0) a vehicle at vmax with at least vmax empty cells ahead (the front
    vehicle: an empty road) keeps vmax under cruise control, step by step; without it some brake."""
    from test_openroad import empty_road

    from nsos.kernels import openroad as kernel
    from nsos.runs.openroad import open_point

    L, vmax, p = 60, 5, 0.5
    for cruise, must_keep in ((True, True), (False, False)):
        x, v, scratch, out, (lut, acc), lo, hi = empty_road(L, vmax)
        s0, s1 = open_point(L, vmax, p, 0.0, 0.3, 1.0, 1, 0).stream(5)
        kp = kernel_point(vmax, p, 0.0, 0.3, 1.0, cruise=cruise)
        kept = braked = 0
        for _ in range(2000):
            before = {int(x[j]): (int(v[j]), int(x[j + 1] - x[j] - 1) if j < hi - 1 else vmax) for j in range(lo, hi)}
            s0, s1, lo, hi = kernel.step(L, kp, 0, x, v, lo, hi, scratch, out, s0, s1,
                                         (lut, acc, -1))
            s0, s1 = np.uint64(s0), np.uint64(s1)  # numba hands uint64 back as Python ints
            after = {int(x[j] - v[j]): int(v[j]) for j in range(lo, hi)}
            for x0, (v0, gap) in before.items():
                if v0 == vmax and gap >= vmax and x0 + vmax < L and x0 in after:
                    kept += after[x0] == vmax
                    braked += after[x0] < vmax
        assert kept > 100
        assert (braked == 0) == must_keep


points = st.tuples(st.integers(3, 40), st.floats(0.05, 0.95), st.integers(1, 5),
                   st.sampled_from([0.1, 0.5, 1.0]), st.sampled_from([0.0, 0.5, 1.0]), st.integers(0, 10**6),
                   st.sampled_from([None, 0.0, 0.75]))


@settings(max_examples=80, deadline=None)
@given(points)
def test_two_lane_road_matches_reference_step_by_step(pt):
    """The two-lane road with cruise control against tests/reference_twolane.py, step by step."""
    L, frac, vmax, p, q, seed, p0 = pt
    N = max(1, min(2 * L - 1, int(round(frac * (2 * L - 1)))))
    rec = record(Params(L, N / L, vmax, p, q, 25, 0, p0=p0, cruise=True, model="twolane"), seed)
    s0, s1 = stream_state(L, N, vmax, p, q, seed)
    ref = reference_twolane.run(L, N, vmax, int(threshold(p)), int(threshold(q)), 25, int(s0), int(s1),
                                int(threshold(p if p0 is None else p0)), cruise=True)
    for t, (x, v, lane, passes) in enumerate(ref):
        assert rec.x[t].tolist() == x and rec.v[t].tolist() == v and rec.lane[t].tolist() == lane, t


@pytest.mark.parametrize("q,p0", [(0.0, None), (0.5, None), (0.5, 0.75), (0.0, 0.75)])
def test_lanes_match_the_scalar_kernel(q, p0):
    """The structure-of-arrays lanes (every reading in one group) give each replica the scalar
    kernel's counters bit for bit under cruise control, with and without slow-to-start."""
    from nsos.runs.simulation import simulate_readings

    ext = {"cruise": True, **({"p0": p0} if p0 is not None else {})}
    batch = simulate_readings(Params(200, 0.08, 5, 0.25, q, 300, 100, **ext),
                              range(5), rules=READINGS, rhos=[0.08, 0.3])
    for rule, results in batch.items():
        for r in results:
            one = simulate(Params(200, r.params.rho, 5, 0.25, q, 300, 100, 0, rule, **ext), r.seed)
            assert _same(r.row(), one.row()), (rule, r.seed)


def test_off_is_the_paper_model_bit_for_bit():
    """cruise=False is the default: the same runs, the same point, no table column."""
    a = simulate_batch(Params(300, 0.1, 5, 0.25, 0.5, 300, 100, cruise=False), range(4), rhos=[0.1, 0.4])
    b = simulate_batch(Params(300, 0.1, 5, 0.25, 0.5, 300, 100), range(4), rhos=[0.1, 0.4])
    assert all(_same(x.row(), y.row()) for x, y in zip(a, b))
    assert Params(300, 0.1, 5, 0.25, 0.5, 300, 100, cruise=False) == Params(300, 0.1, 5, 0.25, 0.5, 300, 100)
    assert "cruise" not in a[0].row()
    assert simulate_batch(Params(300, 0.1, 5, 0.25, 0.5, 300, 100, cruise=True), [0])[0].row()["cruise"] is True


@pytest.mark.parametrize("q,rule", [(0.0, "headway"), (0.5, "headway"), (0.5, "ns-failure")])
def test_jammed_ring_is_within_half_a_percent_of_ns(q, rule):
    """At rho = 0.5 few vehicles reach vmax: the flow moves by less than 0.5 % of NS's (paired on
    the same streams; the bound holds with 4 standard errors of the paired difference)."""
    a = simulate_batch(Params(1000, 0.5, 5, 0.5, q, 2000, 1000, rule=rule), range(16))
    b = simulate_batch(Params(1000, 0.5, 5, 0.5, q, 2000, 1000, rule=rule, cruise=True), range(16))
    fa = np.array([r.flow for r in a])
    d = np.array([r.flow for r in b]) - fa
    se = d.std(ddof=1) / np.sqrt(len(d))
    assert abs(d.mean()) + 4 * se < 0.005 * fa.mean()


def test_the_decisions_agree():
    """decisions.brake_by_velocity (one draw, lanes of different velocities) is brake_threshold's
    decision for every velocity, with cruise control on and off and p0 != p."""
    rng = np.random.default_rng(1)
    for cruise in (False, True):
        for p0 in (0.25, 0.75):
            kp = kernel_point(4, 0.25, 0.5, p0=p0, cruise=cruise)
            for r in rng.integers(0, 2**63, 200, dtype=np.uint64):
                r = np.uint64(r)
                for v in range(5):
                    want = decisions.brakes.py_func(r, decisions.brake_threshold.py_func(v, kp))
                    got = decisions.brake_by_velocity.py_func(v, kp, int(decisions.brakes.py_func(r, kp.p)),
                                                              int(decisions.brakes.py_func(r, kp.p0)))
                    assert bool(got) == bool(want)
            assert decisions.velocity_dependent.py_func(kp) == (cruise or p0 != 0.25)


@pytest.mark.parametrize("value", ["yes", "on", 1, 0.0])
def test_a_bad_switch_is_named(value):
    with pytest.raises(ParameterError, match="cruise="):
        Params(100, 0.2, 5, 0.25, 0.0, 100, 50, cruise=value)


def test_cli_takes_the_switch(tmp_path, capsys):
    from nsos.cli import main

    out = tmp_path / "c.csv"
    assert main(["simulate", "--L", "200", "--rho", "0.1", "--p", "0.5", "--steps", "200", "--seeds", "2",
                 "--start", "homogeneous", "--cruise", "on", "--out", str(out)]) == 0
    import pandas as pd

    df = pd.read_csv(out)
    assert (df["flow"] == 0.5).all() and df["cruise"].all()
    with pytest.raises(SystemExit) as e:
        main(["simulate", "--cruise", "maybe", "--out", str(tmp_path / "d.csv")])
    assert e.value.code == 2 and "maybe" in capsys.readouterr().err
    assert not (tmp_path / "d.csv").exists()


def test_the_variant_runs_it():
    """The registered variant "cruise" sets the switch in every point: its curves carry it in their
    ids and their points, and its q = 0 curves are its own (cruise control changes NS too)."""
    from nsos.planning.plan import Curve
    from nsos.point.variants import VARIANTS

    v = VARIANTS["cruise"]
    assert v.extensions({}) == (("cruise", True),) and not v.ns_at_q0
    c = Curve(Params(1000, 0.1, 5, 0.25, 0.0, 2000, 1000), "g", (0.1,)).under("cruise", {})
    assert c.id.endswith("_cc1_cruise") and c.job_point()["cruise"] is True
