"""The emergent-jams study (nsos.studies.jams): the perturbation experiment on cases counted by hand
(one vehicle alone, a deterministic stream at and above the critical gap, across the ring's seam),
its stationarity, the estimators of the report on synthetic data with known answers, and its bad
settings named."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from nsos import Params
from nsos.point.params import ParameterError
from nsos.studies.jams import report, study
from nsos.studies.jams.emergent import CENSORED, DIED, MERGED, layout, perturb


def _ring(L, N, vmax, p, q=0.0, start="homogeneous"):
    return Params(L, N / L, vmax, p, q, 10, 0, start=start, cruise=True)


def test_a_vehicle_alone_returns_to_vmax_in_vmax_steps_at_p0():
    """Stopped, it accelerates by one a step: after vmax steps it cruises again (its gap is L - 1)."""
    for vmax in (1, 2, 5):
        st, t, t0, size = perturb(_ring(50, 1, vmax, 0.0), 0, m=0, D=0, tmax=100, wait=10)
        assert (st, t, t0, size) == (DIED, vmax, 1, 1)


def test_a_vehicle_alone_under_cruise_control_takes_vmax_over_1_minus_p_steps_on_average():
    """Below vmax it gains one a step with probability 1 - p (its random braking undoes the gain):
    the steps to vmax are a negative binomial, mean vmax / (1 - p), variance vmax p / (1 - p)^2."""
    vmax, p, n = 5, 0.5, 4000
    P = _ring(50, 1, vmax, p)
    t = np.array([perturb(P, s, m=0, D=0, tmax=1000, wait=10)[1] for s in range(n)])
    mean, var = vmax / (1 - p), vmax * p / (1 - p) ** 2
    assert t.min() == vmax
    assert abs(t.mean() - mean) < 4 * math.sqrt(var / n)


@pytest.mark.parametrize("m", [0, 1, 100, 199])
def test_a_deterministic_stream_at_gap_vmax_keeps_its_jam_whichever_vehicle_is_stopped(m):
    """At p = 0 a jam's outflow is vmax / (vmax + 1), the flow of a stream with gaps vmax: counted by
    hand, the stop sends a wave back through the stream (each vehicle: vmax, 1, 2, ..., vmax), one
    vehicle a step, that neither grows nor dies while it has vehicles ahead of it (on this ring it
    would die after passing all N, on the slack the stop left).  Censored at tmax < N, a few
    vehicles active, from every slot: m = 0 is slot N - 1 (the front, whose leader is slot 0),
    m = N - 1 is slot 0, whose wave crosses the seam."""
    vmax, N = 3, 200
    P = _ring(N * (vmax + 1), N, vmax, 0.0)
    st, t, _, size = perturb(P, 0, m=m, D=0, tmax=150, wait=10)
    assert (st, t) == (CENSORED, 150)
    assert size <= vmax + 1


def test_a_deterministic_stream_above_the_critical_gap_dissolves_the_same_way_from_every_slot():
    """Gaps vmax + 1: the jam dies; the ring is homogeneous, so the lifetime and the largest run do
    not depend on which vehicle was stopped, the slots at the seam included."""
    vmax, N = 3, 40
    P = _ring(N * (vmax + 2), N, vmax, 0.0)
    out = {perturb(P, 0, m=m, D=0, tmax=300, wait=10)[:2] + perturb(P, 0, m=m, D=0, tmax=300, wait=10)[3:]
           for m in range(N)}
    assert len(out) == 1
    st, t, size = out.pop()
    assert st == DIED and vmax < t < 300 and size >= 2


def test_the_jam_start_is_perturbed_once_its_vehicle_cruises_far_downstream():
    vmax, m, D, tmax = 5, 10, 60, 200
    L, N, wait = layout(vmax, m, D, tmax, "jam")
    P = Params(L, N / L, vmax, 0.5, 0.0, 10, 0, start="jam", cruise=True)
    st, t, t0, size = perturb(P, 3, m=m, D=D, tmax=tmax, wait=wait)
    assert st in (DIED, CENSORED, MERGED)
    # it has to travel D cells beyond the front (at most vmax a step) after the m vehicles ahead left
    assert t0 >= D // vmax + m
    # the record: row k is the state at t0 - 10 + k, row 10 the stopped vehicle's (v = 0), which
    # then moves at most one cell
    *_, xs, vs = perturb(P, 3, m=m, D=D, tmax=tmax, wait=wait, keep=30)
    j = N - 1 - m
    assert xs[10, j] >= N - 1 + D and vs[10, j] == 0 and xs[11, j] - xs[10, j] <= 1
    assert np.all(xs[1:10, j] - xs[:9, j] == vs[1:10, j]) and xs[10, j] - xs[9, j] == vmax


def test_the_lifetimes_are_stationary_in_where_the_outflow_is_perturbed():
    """Two distances from the jam's front: the share of jams living at least 20 steps agrees within
    4σ (binomial), as it must if the outflow is one stationary state downstream."""
    vmax, m, tmax, n = 5, 20, 200, 600
    share = []
    for D in (150, 300):
        L, N, wait = layout(vmax, m, D, tmax, "jam")
        P = Params(L, N / L, vmax, 0.5, 0.0, 10, 0, start="jam", cruise=True)
        r = np.array([perturb(P, s, m=m, D=D, tmax=tmax, wait=wait)[:2] for s in range(n)])
        share.append(np.mean(r[:, 1] >= 20))
    se = math.sqrt(sum(s * (1 - s) / n for s in share))
    assert abs(share[0] - share[1]) < 4 * se


# --- the report's estimators on known answers ----------------------------------------------------

def _ring_frame(rows):
    return pd.DataFrame(rows, columns=study.RING_COLUMNS)


def test_ring_states_and_the_critical_point_of_an_exact_cusp():
    """A diagram counted by hand: free branch u rho up to 0.06 (exact, every seed), a jammed line
    0.4 - 0.9 rho above, noisy per seed: J_c where the line meets u rho, rho_c = 0.4 / (5 + 0.9)."""
    u, rng = 5.0, np.random.default_rng(1)
    rows = []
    for rho in (0.03, 0.04, 0.05, 0.06):
        rows += [("NS", True, 0.0, "headway", 100, rho, s, u * rho, u * rho) for s in range(4)]
    for rho in (0.08, 0.1, 0.12, 0.14):
        rows += [("NS", True, 0.0, "headway", 100, rho, s, 0.4 - 0.9 * rho + rng.normal(0, 1e-3), u * rho)
                 for s in range(4)]
    st = report.ring_states(_ring_frame(rows))
    assert list(st["state"]) == [study.LAMELLAR] * 4 + [study.JAMMED] * 4
    cp = report.critical_point(st, u)
    assert cp["fit_rho"] == [0.08, 0.14] and cp["points"] == 4
    assert abs(cp["rho_c"] - 0.4 / 5.9) < 4 * cp["j_c_se"] / u
    assert abs(cp["j_c"] - u * 0.4 / 5.9) < 4 * cp["j_c_se"]


def test_a_density_where_some_seeds_cruise_is_mixed_and_is_left_out_of_the_branch():
    u = 5.0
    rows = [("NS", True, 0.0, "headway", 100, 0.07, s, u * 0.07 if s else 0.3, u * 0.07) for s in range(4)]
    st = report.ring_states(_ring_frame(rows))
    assert list(st["state"]) == ["mixed"] and st["free_seeds"].iloc[0] == 3


def test_the_lifetime_fit_recovers_a_known_exponent_and_scans_tmin():
    rng = np.random.default_rng(3)
    # a discrete t^(-3/2) on 1..inf by inversion of the continuous law, rounded down
    t = np.floor((1 - rng.random(40000)) ** (-1 / 0.5)).astype(int)
    df = pd.DataFrame({"case": "x", "status": "died", "t": t})
    f = report.lifetime_fit(df, {"tmin": 20, "tmax": 2000, "tmins": [20, 50]})
    assert abs(f["exponent"] - 1.5) < 4 * f["exponent_se"]
    assert [s["tmin"] for s in f["scan"]] == [20, 50]


def test_the_calibration_walks_give_three_halves():
    cal = report.calibration({"tmin": 20, "tmax": 400}, 1500)
    assert abs(cal["exponent"] - 1.5) < 4 * cal["exponent_se"] and cal["tmin"] == 20


def test_the_noise_calibration_tells_1_over_f_from_white_noise():
    one, white = report.noise_calibration(4096, 0.005, 0.2, 8)
    assert abs(one["beta"] - 1) < 4 * one["beta_se"] and abs(white["beta"]) < 4 * white["beta_se"]
    assert one["one_over_f"] == "reproduced" and white["one_over_f"] == "not reproduced"


# --- bad settings ---------------------------------------------------------------------------------

@pytest.fixture()
def jc():
    from nsos.point.config import load

    return load("config/ci.yaml")["jams"]


@pytest.mark.parametrize("change, match", [
    (lambda c: c.update(readings=["bogus"]), r"jams.readings=\['bogus'\]"),
    (lambda c: c["ring"].update(discard=10**6), r"jams.ring.discard=1000000"),
    (lambda c: c["ring"].update(grid=["0.1:0.05:0.01"]), r"jams.ring.grid="),
    (lambda c: c["ring"].update(grid=["0.9:1.2:0.1"]), r"jams.ring: rho=1.1 is invalid"),
    (lambda c: c["noise"].update(rho=0.0001), r"jams.noise: "),
    (lambda c: c.update(vmax=0), r"jams.ring: vmax=0"),
    (lambda c: c["noise"].update(band=[0.3, 0.4]), r"jams.noise.band="),
    (lambda c: c["noise"].update(sites=[5000]), r"jams.noise.sites=\[5000\]"),
    (lambda c: c["lifetimes"].update(tmin=10**6), r"jams.lifetimes.tmin=1000000"),
    (lambda c: c["spacetime"].update(steps=10**6), r"jams.spacetime.steps=1000000"),
])
def test_a_bad_setting_is_named(jc, change, match):
    import copy

    c = copy.deepcopy(jc)
    change(c)
    with pytest.raises(ParameterError, match=match):
        study.check(c)


def test_the_parts_are_the_declared_jobs(jc):
    from nsos.studies import STUDIES

    S = STUDIES["jams"]
    cfg = {"jams": jc}
    assert [j.name for j in S.jobs(cfg)] == list(study.parts(jc))
    assert set(S.final_tables(cfg)) == {t for ts in study.parts(jc).values() for t in ts}
    with pytest.raises(ValueError, match="part='bogus'"):
        study.run_part(jc, "bogus")
