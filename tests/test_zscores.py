"""nsos.analysis.zscores, the new-against-old check of the performance issue, calibrated on cases with known
answers: synthetic values with known standard errors (z ~ N(0, 1) exactly), a known shift, exact
points, and two disjoint seed sets of the same NSOS sweep (the real case of two streams)."""

import math

import numpy as np
import pandas as pd
import pytest

from nsos import Params
from nsos.analysis import tables, zscores
from nsos.runs.simulation import curve_frame


def synthetic(n, shift=0.0, seed=1):
    """Two tables of n points whose values scatter around the same truth by their standard errors."""
    rng = np.random.default_rng(seed)
    rho = np.arange(n) / n
    truth = np.sin(7 * rho)
    s_old = rng.uniform(0.01, 0.1, n)
    s_new = rng.uniform(0.01, 0.1, n)
    old = pd.DataFrame({"rho": rho, "flow_mean": truth + s_old * rng.standard_normal(n), "flow_se": s_old})
    new = pd.DataFrame({"rho": rho, "flow_mean": truth + s_new * rng.standard_normal(n), "flow_se": s_new})
    new["flow_mean"] += shift * np.hypot(s_old, s_new)
    return old, new


def test_known_standard_errors_give_standard_normal_z():
    n = 4000
    s = zscores.summarize(zscores.table_zscores(*synthetic(n)))
    assert s.count == n and s.exact == 0 and s.differing == 0
    assert abs(s.mean) < 4 * s.mean_error
    assert abs(s.sd - 1) < 4 * s.sd_error
    p3 = math.erfc(3 / math.sqrt(2))  # 0.0027
    assert abs(s.beyond - p3) < 4 * math.sqrt(p3 * (1 - p3) / n)


def test_a_shift_by_k_sigma_moves_the_mean_by_k():
    n = 2000
    s = zscores.summarize(zscores.table_zscores(*synthetic(n, shift=5.0)))
    assert abs(s.mean - 5.0) < 4 * s.mean_error and abs(s.sd - 1) < 4 * s.sd_error
    assert s.beyond > 0.95


def test_nested_seed_sets_give_standard_normal_z():
    """The old run's 8 seeds are the first 8 of the new run's 64 (synthetic runs, known spread): the
    nested z is N(0, 1); the independent-runs formula would shrink its spread to sqrt(7/9)."""
    rng = np.random.default_rng(3)
    n, n_old, n_new = 3000, 8, 64
    runs = rng.standard_normal((n, n_new)) * rng.uniform(0.5, 2.0, (n, 1))
    def table(k):
        return pd.DataFrame({"rho": np.arange(n), "flow": runs[:, :k].mean(1),
                             "flow_se": runs[:, :k].std(1, ddof=1) / np.sqrt(k)})
    old, new = table(n_old), table(n_new)
    s = zscores.summarize(zscores.table_zscores(old, new, nested=(n_old, n_new)))
    assert abs(s.mean) < 4 * s.mean_error and abs(s.sd - 1) < 4 * s.sd_error
    with pytest.raises(ValueError, match="nested="):
        zscores.table_zscores(old, new, nested=(8, 8))


def test_exact_points_are_compared_exactly_and_nan_values_dropped():
    old = pd.DataFrame({"rho": [0.1, 0.2, 0.3, 0.4], "f_mean": [0.5, 0.6, 1.0, np.nan], "f_se": [0.0, 0.0, 0.1, 0.1]})
    new = pd.DataFrame({"rho": [0.1, 0.2, 0.3, 0.4], "f_mean": [0.5, 0.7, 1.2, 1.0], "f_se": [0.0, 0.0, 0.1, 0.1]})
    z = zscores.table_zscores(old, new)
    assert len(z) == 3  # the NaN point is dropped
    s = zscores.summarize(z)
    assert (s.count, s.exact, s.differing) == (1, 1, 1)
    assert s.mean == pytest.approx(0.2 / math.hypot(0.1, 0.1))


def test_values_and_keys():
    # tau is a value where it has an error (relaxation tables), a key where it is a lag
    relax = pd.DataFrame({"rho": [0.1], "tau": [3.0], "tau_se": [0.1], "vinf_mean": [4.9], "vinf_se": [0.01]})
    assert zscores.value_columns(relax) == [("tau", "tau_se"), ("vinf_mean", "vinf_se")]
    lags = pd.DataFrame({"rho": [0.1, 0.1], "tau": [0, 1], "ac": [1.0, 0.5], "ac_se": [0.0, 0.1]})
    z = zscores.table_zscores(lags, lags.assign(ac=[1.0, 0.6]))
    assert z["tau"].tolist() == [0, 1] and z["exact"].tolist() == [True, False]
    assert z["z"].iloc[1] == pytest.approx(0.1 / math.hypot(0.1, 0.1))
    assert zscores.table_zscores(pd.DataFrame({"t": [1]}), pd.DataFrame({"t": [1]})).empty


def test_verdict_changes():
    old = {"claims": [{"id": 1, "verdict": "reproduced"}, {"id": 2, "verdict": "partly"}]}
    new = {"claims": [{"id": 1, "verdict": "reproduced"}, {"id": 2, "verdict": "not reproduced"},
                      {"id": 3, "verdict": "partly"}]}
    assert zscores.verdict_changes(old, new) == [(2, "partly", "not reproduced"), (3, None, "partly")]
    assert zscores.verdict_changes(old, old) == []


def test_two_seed_sets_of_one_sweep_differ_within_their_errors():
    # the real case: the same NSOS sweep from two disjoint sets of seeds (independent streams, as
    # a new generator gives), aggregated as the workflow does; flow and velocity are one z per point
    # (f = rho v per seed), so flow, S and m are scored
    rhos = np.round(np.arange(0.04, 0.80, 0.02), 2)
    P = Params(200, rhos[0], 5, 0.25, 0.25, 2000, 1000)
    a = tables.stationary(curve_frame(P, list(range(0, 16)), rhos=rhos, threads=1))
    b = tables.stationary(curve_frame(P, list(range(16, 32)), rhos=rhos, threads=1))
    cols = ["L", "vmax", "p", "q", "steps", "discard", "rho", "N"]
    keep = cols + ["flow_mean", "flow_se", "success_rate_mean", "success_rate_se", "order_parameter_mean",
                   "order_parameter_se"]
    s = zscores.summarize(zscores.table_zscores(a[keep], b[keep]))
    n = len(rhos)
    assert s.count == 3 * n and s.differing == 0
    # the errors are estimated from 16 seeds each: z is Student-like with about 2 * 15 degrees of
    # freedom (Welch), sd sqrt(30 / 28); the three observables of a point share its runs, so the
    # scale of the scatter is that of n independent points, not of 3n
    nu = 2 * (16 - 1)
    assert abs(s.mean) < 4 / math.sqrt(n)
    assert abs(s.sd - math.sqrt(nu / (nu - 2))) < 4 / math.sqrt(2 * (n - 1))
    assert s.max_abs < 5
