"""nsos.analysis.powerlaw: each estimator on cases with known answers — exact discrete power-law samples,
the first-return times of an unbiased random walk (exponent 3/2), synthetic 1/f^β noise — with the
tolerance its σ gives (4σ), the σ itself against the spread of replicas, and the bias of fitting
from too small a lower end, which is the calibration's point."""

import numpy as np
import pytest

from nsos.analysis import powerlaw


def _discrete_samples(alpha, tmax, n, seed):
    t = np.arange(1, tmax + 1)
    p = t ** -float(alpha)
    return np.random.default_rng(seed).choice(t, size=n, p=p / p.sum())


@pytest.mark.parametrize("alpha", [1.5, 2.5])
def test_exact_power_law_samples_give_their_exponent_within_4_sigma(alpha):
    t = _discrete_samples(alpha, 10**5, 20000, seed=3)
    fit = powerlaw.fit_exponent(t, tmin=1, tmax=10**5)
    assert abs(fit.exponent - alpha) < 4 * fit.exponent_se, fit
    assert fit.n == 20000 and fit.ks < 1.63 / np.sqrt(fit.n)  # the KS test's 1 % level


def test_the_sigma_is_the_spread_of_replicas():
    fits = [powerlaw.fit_exponent(_discrete_samples(2.0, 10**4, 3000, seed=s), 1, 10**4) for s in range(40)]
    a = np.array([f.exponent for f in fits])
    se = np.mean([f.exponent_se for f in fits])
    # the sample standard deviation of 40 replicas is within ±35 % of the true σ at 4σ of its own spread
    assert 0.65 < a.std(ddof=1) / se < 1.35
    assert abs(a.mean() - 2.0) < 4 * se / np.sqrt(len(a))


def test_first_return_times_follow_the_exact_law():
    T = powerlaw.first_return_times(20000, 2000, seed=1)
    assert (T % 2 == 0).all()
    n = T // 2
    for k in (1, 2, 3, 5):  # P(n = 1) = 1/2, P(2) = 1/8, P(3) = 1/16, P(5) = 7/256
        p = powerlaw.first_return_probability(np.array([k]))[0]
        m = len(n) / (1 - _survival(1000))  # the walks that returned within 2000 steps
        assert abs((n == k).sum() - m * p) < 4 * np.sqrt(m * p * (1 - p)), k
    assert powerlaw.first_return_probability(np.array([1, 2, 3]))[:3] == pytest.approx([0.5, 0.125, 0.0625])


def _survival(nmax):
    return 1 - powerlaw.first_return_probability(np.arange(1, nmax + 1)).sum()


def test_the_random_walk_exponent_is_three_halves_from_a_lower_end_on_and_biased_below_it():
    """The calibration: P(n) = n^(−3/2) (1 − 3/(8n) + ...) / (2 sqrt(pi)), so a fit from n = 1 is
    pulled off 3/2 by many σ, one from n >= 20 is not (the lower end the jams study takes is chosen
    the same way, by this scan)."""
    n = powerlaw.first_return_times(40000, 20000, seed=7) // 2
    low, high = powerlaw.exponent_scan(n, [1, 20], tmax=5000)
    assert abs(low.exponent - 1.5) > 4 * low.exponent_se
    assert abs(high.exponent - 1.5) < 4 * high.exponent_se, high


@pytest.mark.parametrize("beta", [0.0, 1.0, 2.0])
def test_power_law_noise_gives_its_spectral_slope_within_4_sigma(beta):
    x = powerlaw.power_law_noise(2**16, beta, seed=5)
    fit = powerlaw.spectrum_slope(x, 1e-3, 0.2)
    assert abs(fit.beta - beta) < 4 * fit.beta_se, fit
    assert fit.beta_se < 0.02


def test_a_random_walk_has_the_slope_two_and_white_noise_zero():
    rng = np.random.default_rng(2)
    steps = rng.standard_normal(2**15)
    walk = powerlaw.spectrum_slope(np.cumsum(steps), 1e-3, 0.05)
    white = powerlaw.spectrum_slope(steps, 1e-3, 0.45)
    assert abs(walk.beta - 2) < 4 * walk.beta_se and abs(white.beta) < 4 * white.beta_se


def test_bad_settings_are_named():
    with pytest.raises(ValueError, match="need 1 <= tmin <= tmax"):
        powerlaw.fit_exponent(np.arange(1, 100), tmin=0)
    with pytest.raises(ValueError, match="too few for a fit"):
        powerlaw.fit_exponent(np.arange(1, 5))
    with pytest.raises(ValueError, match="are integers"):
        powerlaw.fit_exponent(np.array([1.5, 2.0]))
    with pytest.raises(ValueError, match="too few"):
        powerlaw.spectrum_slope(np.ones(64), 0.4, 0.41)
