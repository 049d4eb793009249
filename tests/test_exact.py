"""Exact results of the NS model (q = 0)."""

import numpy as np
import pytest

from nsos import Params
from nsos import simulate, simulate_batch


@pytest.mark.parametrize("vmax", [1, 2, 3, 5])
@pytest.mark.parametrize("rho", [0.05, 0.1, 0.2, 0.3, 0.5, 0.8])
def test_deterministic_flow_is_exact(vmax, rho):
    """p = q = 0: after the transient f = min(rho*vmax, 1-rho) (Nagel & Herrmann), with rho = N/L."""
    L = 500
    for r in simulate_batch(Params(L, rho, vmax, 0.0, 0.0, 3000, 2000), range(3)):
        N = r.N
        assert r.flow == pytest.approx(min(N * vmax, L - N) / L, rel=1e-12, abs=0)
        # free flow: nobody stands bumper to bumper; jammed: mean velocity = (L-N)/N exactly
        if N * (vmax + 1) <= L:
            assert r.order_parameter == 0.0


def test_deterministic_correlation_at_rho_c():
    """p = q = 0 at rho_c = 1/(vmax+1): g(r) = rho_c - rho_c^2 for r = 0 mod (vmax+1), else -rho_c^2."""
    vmax, L = 5, 600
    rho_c = 1 / (vmax + 1)
    rr = np.arange(41)
    expect = np.where(rr % (vmax + 1) == 0, rho_c - rho_c**2, -(rho_c**2))
    for g_every in (1, 7):
        r = simulate(Params(L, rho_c, vmax, 0.0, 0.0, 4000, 3000, rmax=40), 4, g_every=g_every)
        np.testing.assert_allclose(r.g, expect, atol=1e-12)


@pytest.mark.parametrize("p,rho", [(0.25, 0.2), (0.25, 0.5), (0.5, 0.3), (0.5, 0.7), (0.1, 0.6)])
def test_vmax1_flow_and_order_parameter(p, rho):
    """vmax = 1 (stochastic rule 184): f = (1 - sqrt(1 - 4(1-p) rho (1-rho)))/2 and m = rho - f/(1-p),
    within 4 standard errors of the mean over seeds."""
    L, seeds = 1000, 20
    rs = simulate_batch(Params(L, rho, 1, p, 0.0, 6000, 1000), range(seeds))
    f = np.array([r.flow for r in rs])
    m = np.array([r.order_parameter for r in rs])
    rho_ = rs[0].N / L
    f_exact = (1 - np.sqrt(1 - 4 * (1 - p) * rho_ * (1 - rho_))) / 2
    se_f = f.std(ddof=1) / np.sqrt(seeds)
    se_m = m.std(ddof=1) / np.sqrt(seeds)
    assert abs(f.mean() - f_exact) < 4 * se_f
    assert abs(m.mean() - (rho_ - f_exact / (1 - p))) < 4 * se_m


def test_order_parameter_counts_neighbours_exactly():
    """rho = 1: every cell occupied, nobody moves: f = 0, m = 1, and S = 0 although overtakers are drawn."""
    r = simulate(Params(50, 1.0, 5, 0.3, 0.5, 100, 50), 0)
    assert r.flow == 0 and r.order_parameter == 1.0 and r.draws > 0 and r.success_rate == 0.0


def test_success_rate_nan_without_overtakers():
    r = simulate(Params(100, 0.3, 5, 0.25, 0.0, 200, 100), 0)
    assert np.isnan(r.success_rate) and r.draws == 0


def test_relaxation_scalars():
    """The per-seed sums behind eq. (2): v̄(t) series and transient sum agree; v̄_inf = mean velocity."""
    r = simulate(Params(300, 0.1, 5, 0.0, 0.0, 400, 300), 1, series_every=1)
    vbar = r.vbar
    assert vbar[0] == 0.0
    assert r.transient_velocity_sum == pytest.approx(vbar[:300].sum(), rel=1e-12)
    assert r.mean_velocity == pytest.approx(vbar[301:].mean(), rel=1e-12)


@pytest.mark.parametrize("start", ["random", "homogeneous", "jam"])
@pytest.mark.parametrize("p,p0", [(0.0, None), (0.25, 0.75)])
def test_transient_velocity_sum_every_start(start, p, p0):
    """sum_{t<discard} v̄(t) equals the recorded series for every start configuration: v̄(0) is 0
    for the random start and the jam, the moving homogeneous start's own speeds otherwise."""
    r = simulate(Params(97, 0.13, 5, p, 0.0, 60, 20, start=start, p0=p0), 3, series_every=1)
    vbar = r.vbar
    assert (vbar[0] == 0.0) == (start != "homogeneous")
    assert r.transient_velocity_sum == pytest.approx(vbar[:20].sum(), rel=1e-12)
    assert simulate(Params(97, 0.13, 5, p, 0.0, 60, 0, start=start, p0=p0), 3).transient_velocity_sum == 0.0


def test_start_speed_sum_by_hand():
    """L = 10, N = 4: cells 0, 2, 5, 7 with gaps 1, 2, 1, 2 -> speeds min(vmax, gap) sum to 6 (vmax = 5)
    and to 4 at vmax = 1; the random start and the jam stand."""
    from nsos.runs.observables import start_speed_sum

    assert start_speed_sum(10, 4, 5, "homogeneous") == 6
    assert start_speed_sum(10, 4, 1, "homogeneous") == 4
    assert start_speed_sum(10, 4, 5, "jam") == start_speed_sum(10, 4, 5, "random") == 0


@pytest.mark.parametrize("rho", [0.3, 0.7])
def test_vmax1_overtakers_under_each_reading(rho):
    """vmax = 1: no overtake can succeed (v1 = 1 never exceeds the distance to the leader's new cell).
    The ns-failure reading then has the NS model's rules (its stream differs: q is part of the key),
    so its flow is NS's exact one; the headway reading lets a failed overtaker follow its leader into the cell the leader leaves (a
    flow above NS's exact one in the jammed branch), the gap reading keeps it one cell further back
    (below).  docs/model.md, "Readings of rule II"."""
    p, L = 0.25, 1000
    exact = (1 - np.sqrt(1 - 4 * (1 - p) * rho * (1 - rho))) / 2  # the ring's exact vmax = 1 NS flow
    by = {rule: simulate_batch(Params(L, rho, 1, p, 0.5, 3000, 1000, rule=rule), range(4))
          for rule in ("headway", "gap", "ns-failure")}
    assert all(r.successes == 0 for rs in by.values() for r in rs)
    mean_se = {k: (np.mean([r.flow for r in v]), np.std([r.flow for r in v], ddof=1) / 2) for k, v in by.items()}
    f, se = mean_se["ns-failure"]
    assert abs(f - exact) < 4 * se + 1 / L  # 4σ, and the ring's 1/L finite-size correction
    if rho > 0.5:  # the jammed branch, where followers stand bumper to bumper
        assert mean_se["headway"][0] - exact > 10 * mean_se["headway"][1] + 0.01
        assert exact - mean_se["gap"][0] > 10 * mean_se["gap"][1] + 0.01
