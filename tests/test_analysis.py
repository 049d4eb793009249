"""The fits and estimates of nsos.analysis.fits on synthetic data with known answers."""

import numpy as np
import pytest

from nsos.analysis import fits as analysis


def test_mean_se():
    m, se, n = analysis.mean_se(np.array([[1.0, 2.0], [3.0, np.nan], [5.0, 4.0]]))
    assert m[0] == 3 and se[0] == pytest.approx(2 / np.sqrt(3)) and n.tolist() == [3, 2]


def test_spread_of_equal_values_is_exactly_zero():
    # three copies of 0.1: their mean is not 0.1, so the plain formula leaves ~1.7e-17
    x = np.full(3, 0.1)
    assert np.std(x, ddof=1) > 0
    assert analysis.spread(x) == 0.0
    # identical deterministic seeds: every SE of mean_se is exactly 0
    _, se, n = analysis.mean_se(np.tile([0.1, 0.172, 0.7], (7, 1)))
    assert list(n) == [7, 7, 7] and np.all(se == 0.0)


def test_spread_is_the_sample_standard_deviation():
    rng = np.random.default_rng(3)
    x = rng.normal(5.0, 2.0, size=(40, 3))
    x[0, 1] = np.nan  # the first finite value of that column is the second row's
    x[1:, 2] = np.nan  # one finite value: no spread
    want = [np.std(x[:, 0], ddof=1), np.std(x[1:, 1], ddof=1)]
    got = analysis.spread(x)
    assert np.allclose(got[:2], want, rtol=1e-13, atol=0) and np.isnan(got[2])
    assert np.isnan(analysis.spread(np.array([]))) and np.isnan(analysis.spread(np.array([1.0])))
    assert analysis.spread([1.0, 3.0]) == pytest.approx(np.sqrt(2.0), rel=1e-15)


def test_exact_exponential_window_fit():
    r = np.arange(0, 121)
    xi, A = 12.5, 0.2
    g = A * np.exp(-r / xi) * np.cos(2 * np.pi * r / 6)  # peaks at multiples of 6
    rs, amp = analysis.window_maxima(g, 6)
    assert list(rs[:4]) == [6, 12, 18, 24]
    fit_xi, fit_A, n = analysis.exp_fit(rs, amp, np.full_like(amp, 1e-9), 3, 3)
    assert fit_xi == pytest.approx(xi, rel=1e-9) and fit_A == pytest.approx(A, rel=1e-9) and n == len(rs)


def test_exp_fit_stops_at_the_noise():
    r = np.arange(1, 21) * 6.0
    amp = 0.1 * np.exp(-r / 10)
    se = np.full_like(amp, 1e-3)
    xi, _, n = analysis.exp_fit(r, amp, se, 3, 3)
    assert n == int(np.sum(amp > 3e-3)) and xi == pytest.approx(10, rel=1e-9)
    assert np.isnan(analysis.exp_fit(r, amp, np.full_like(amp, 1.0), 3, 3)[0])


def test_correlation_length_from_noisy_seeds():
    rng = np.random.default_rng(1)
    r = np.arange(0, 91)
    xi = 8.0
    clean = 0.15 * np.exp(-r / xi) * np.cos(2 * np.pi * r / 6)
    noise = 0.004
    G = clean + rng.normal(0, noise, (60, len(r)))
    res = analysis.correlation_length(G, 6, 3, 3, B=100)
    assert abs(res["xi"] - xi) < 4 * res["xi_se"] + 1e-9
    assert 0 < res["xi_se"] < 2


def test_power_law_with_noise():
    rng = np.random.default_rng(2)
    L = np.array([1000, 2000, 5000, 10000, 20000], float)
    z, rel = 0.53, 0.02
    fits = [analysis.power_law_chi2(L, 3.0 * L**z * (1 + rng.normal(0, rel, len(L))), rel * 3.0 * L**z)
            for _ in range(200)]
    e = np.array([f[0] for f in fits])
    # the spread of the exponent is that of a weighted line fit with these errors in log y
    X = np.log(L)
    se = rel / np.sqrt(((X - X.mean()) ** 2).sum())
    assert abs(e.mean() - z) < 4 * se / np.sqrt(len(e)) and abs(e.std() / se - 1) < 0.2
    assert abs(np.mean([f[2] for f in fits]) - 1) < 0.2  # reduced chi^2 of correct errors


def test_known_peak():
    rho = np.linspace(0.1, 0.25, 31)
    y = 100 * np.exp(-((rho - 0.1703) ** 2) / (2 * 0.01**2))
    x0, h, w = analysis.peak(rho, y)
    assert abs(x0 - 0.1703) < 0.001 and abs(h - 100) < 2
    assert w == pytest.approx(2 * np.sqrt(2 * np.log(2)) * 0.01, rel=0.03)  # FWHM of a Gaussian


def test_parabola_peak_is_exact_for_a_parabola():
    rho = np.linspace(0, 1, 11)
    x0, h, _ = analysis.peak(rho, 5 - (rho - 0.43) ** 2)
    assert x0 == pytest.approx(0.43, abs=1e-12) and h == pytest.approx(5, abs=1e-12)


def test_tau_of_an_exactly_linear_run():
    # a run that follows v*(t) = (1-p) t exactly up to v_inf has tau = 0; one lagging by 1 has tau = t_relax - k
    p, t_relax, vinf = 0.0, 50, 5.0
    t = np.arange(t_relax)
    vbar = np.minimum((1 - p) * t, vinf)
    assert analysis.tau_from_means(vbar.sum(), vinf, p, t_relax) == pytest.approx(0)
    lag = np.minimum(np.maximum(t - 1, 0), vinf)
    assert analysis.tau_from_means(lag.sum(), vinf, p, t_relax) == pytest.approx(5)


def test_onset_density_and_fmax():
    rho = np.array([0.1, 0.12, 0.14, 0.16, 0.18])
    S = np.array([0, 0, 1e-5, 0.01, 0.02])
    se = np.array([0, 0, 1e-5, 1e-3, 1e-3])
    assert analysis.onset_density(rho, S, se, 3) == 0.16
    f = 0.5 - (rho - 0.139) ** 2
    assert analysis.flow_max_density(rho, f) == pytest.approx(0.139, abs=1e-12)


def test_bootstrap_is_reproducible():
    x = np.random.default_rng(3).normal(size=40)
    a = analysis.bootstrap(lambda i: x[i].mean(), 40, 100)
    b = analysis.bootstrap(lambda i: x[i].mean(), 40, 100)
    assert a == b and abs(a - x.std(ddof=1) / np.sqrt(40)) < 0.05


def _table(by, values, rhos, mean, se):
    import pandas as pd

    rows = [{by: v, "rho": r, "x_mean": mean(v, r), "x_se": se} for v in values for r in rhos]
    return pd.DataFrame(rows)


def test_onsets_by_group():
    rhos = np.round(np.arange(0.05, 0.5, 0.05), 2)
    d = _table("q", [0.2, 0.5], rhos, lambda q, r: max(0.0, r - (0.3 - q / 2)), 0.01)
    on = analysis.onsets_by(d, "q", None, sigmas=3, obs="x")
    # S > 3 SE = 0.03 first where r - (0.3 - q/2) > 0.03
    assert {q: v[0] for q, v in on.items()} == {0.2: pytest.approx(0.25), 0.5: pytest.approx(0.1)}
    assert all(np.isnan(v[1]) for v in on.values())


def test_monotone_in_with_and_without_slack():
    rhos = [0.1, 0.2]
    up = _table("q", [0.0, 0.5, 1.0], rhos, lambda q, r: r + q, 0.01)
    assert analysis.monotone_in(up, "q", "x") == [True, True]
    assert analysis.monotone_in(up, "q", "x", sign=-1) == [False, False]
    dip = _table("q", [0.0, 0.5, 1.0], rhos, lambda q, r: r + {0.0: 0.1, 0.5: 0.09, 1.0: 0.5}[q], 0.01)
    # a step of -0.01 (then up again): not strictly monotone, monotone within 2 combined SE (0.028)
    assert analysis.monotone_in(dip, "q", "x") == [False, False]
    assert analysis.monotone_in(dip, "q", "x", sigmas=2) == [True, True]
    flat = _table("q", [0.0, 1.0], rhos, lambda q, r: r, 0.01)
    assert analysis.monotone_in(flat, "q", "x", sigmas=2) == [True, True]
    assert analysis.monotone_in(flat, "q", "x", sigmas=2, net=True) == [False, False]


def test_flow_max_density_se_on_an_exact_triangle():
    rho = np.linspace(0.05, 0.5, 46)
    f = np.minimum(5 * rho, 1 - rho)
    x0, se, step = analysis.flow_max_density_se(rho, f, np.zeros_like(f), B=20)
    assert abs(x0 - 1 / 6) <= step and se == 0 and step == pytest.approx(0.01)
