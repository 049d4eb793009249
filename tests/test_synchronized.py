"""The synchronized-flow estimators (nsos.analysis.synchronized) calibrated on synthetic series with known
answers, and the follow-up report's verdict logic on synthetic tables (nsos.studies.followup.report)."""

import numpy as np
import pandas as pd
import pytest

from nsos.studies.followup import report
from nsos.analysis.synchronized import (FREE, JAM, SYNC, autocorrelation, classify, cross_correlation, decide_sync,
                               decoupled_width, density_jump, saturation)

CRIT = {"cc_max": 0.3, "stopped_max": 0.05, "sigmas": 4, "tau_max": 5}


def test_cross_correlation_known_cases():
    rng = np.random.default_rng(1)
    x = rng.normal(size=5000)
    assert cross_correlation(x, 2 * x + 1) == pytest.approx(1.0)
    assert cross_correlation(x, -x) == pytest.approx(-1.0)
    y = rng.normal(size=5000)
    assert abs(cross_correlation(x, y)) < 4 / np.sqrt(5000)  # independent: sigma = 1/sqrt(n)
    lagged = np.roll(x, 3)  # y(t) = x(t - 3): cc_xy(3) = 1
    assert cross_correlation(x, lagged, 3) == pytest.approx(1.0)
    assert np.isnan(cross_correlation(np.ones(10), x[:10]))  # a constant series has no correlation
    with_nan = x.copy()
    with_nan[::7] = np.nan
    assert cross_correlation(with_nan, with_nan) == pytest.approx(1.0)


def test_autocorrelation_of_an_ar1_process():
    """x_t = phi x_{t-1} + noise: ac(tau) = phi^tau; at lag 1 the estimate's sigma is
    sqrt((1 - phi^2)/n) (Bartlett)."""
    rng = np.random.default_rng(2)
    phi, n = 0.7, 40000
    e = rng.normal(size=n)
    x = np.empty(n)
    x[0] = e[0]
    for t in range(1, n):
        x[t] = phi * x[t - 1] + e[t]
    ac = autocorrelation(x, range(4))
    assert ac[0] == pytest.approx(1.0)
    assert abs(ac[1] - phi) < 4 * np.sqrt((1 - phi**2) / n)
    assert abs(ac[3] - phi**3) < 0.03


def test_classify_and_decide():
    assert classify(0.9, 0.0, 0.3, 0.05) == FREE and classify(-0.9, 0.2, 0.3, 0.05) == JAM
    assert classify(0.1, 0.01, 0.3, 0.05) == SYNC and classify(0.1, 0.2, 0.3, 0.05) == JAM
    assert classify(float("nan"), 0.0, 0.3, 0.05) == FREE  # constant flow, nothing stands
    assert decide_sync(0.05, 0.01, 0.01, 0.001, 0.3, 0.05, 4) is True
    assert decide_sync(0.8, 0.01, 0.0, 0.0, 0.3, 0.05, 4) is False
    assert decide_sync(0.28, 0.02, 0.0, 0.0, 0.3, 0.05, 4) is None


def test_decoupled_width_of_a_known_crossover():
    """cc(rho) = -tanh((rho - r0)/w): |cc| < c on |rho - r0| < w atanh(c), a window 2 w atanh(c)."""
    rho = np.linspace(0.0, 0.6, 601)
    for w in (0.005, 0.05):
        cc = -np.tanh((rho - 0.2) / w)
        assert decoupled_width(rho, cc, 0.3) == pytest.approx(2 * w * np.arctanh(0.3), abs=2e-3)


def test_saturation_and_density_jump():
    x = np.linspace(0.1, 1.0, 10)
    J = np.minimum(x, 0.55)  # the plateau starts between 0.5 and 0.6
    at, half = saturation(x, J, np.full(10, 1e-3))
    assert at == pytest.approx(0.55) and half == pytest.approx(0.05)
    assert np.isnan(saturation(x, x, np.full(10, 1e-3))[0])  # no plateau below the top
    b, bse = density_jump(x, np.where(x < 0.35, 0.9, 0.1))
    assert b == pytest.approx(0.35) and bse == pytest.approx(0.05)


def _ring(cc_ns, cc_nsos, rhos, seeds=4, noise=0.01, stopped=0.0):
    rng = np.random.default_rng(0)
    rows = []
    for case, rho, cc in (("control: deterministic free flow", 0.1, 1.0), ("control: deterministic jam", 0.5, -0.98)):
        rows += [{"case": case, "p": 0.0, "q": 0.0, "rho": rho, "seed": s, "flow": 0.5, "cc_occupancy": cc,
                  "stopped": 0.0 if cc > 0 else 0.15} for s in range(seeds)]
    for q, ccs in ((0.0, cc_ns), (0.5, cc_nsos)):
        for rho, cc in zip(rhos, ccs):
            rows += [{"case": "sweep", "p": 0.25, "q": q, "rho": rho, "seed": s, "flow": 0.4,
                      "cc_occupancy": cc + noise * rng.normal(), "stopped": stopped} for s in range(seeds)]
    return pd.DataFrame(rows)


def test_controls_pass_and_nsos_is_synchronized_where_ns_is_not():
    rhos = [0.1, 0.2, 0.3]
    ring = _ring([0.9, -0.8, -0.9], [0.9, 0.0, -0.9], rhos)
    ctl = report.control_verdicts(ring, CRIT)
    assert [c["verdict"] for c in ctl] == [report.OK] * 3
    (v,) = report.sync_verdicts(ring, pd.DataFrame(), CRIT)
    assert v["verdict"] == report.OK and "0.2" in v["value"]


def test_a_criterion_that_calls_ns_synchronized_is_the_finding():
    ring = _ring([0.9, 0.02, -0.9], [0.9, 0.0, -0.9], [0.1, 0.2, 0.3])
    ctl = report.control_verdicts(ring, CRIT)
    assert ctl[2]["verdict"] == report.NOT and "criterion is at fault" in ctl[2]["reason"]
    (v,) = report.sync_verdicts(ring, pd.DataFrame(), CRIT)
    assert v["verdict"] == report.UNRESOLVED and "fails its NS control" in v["reason"]


def test_window_verdict_compares_with_ns():
    rhos = np.round(np.arange(0.02, 0.6, 0.02), 2)
    ns = -np.tanh((rhos - 0.12) / 0.01)
    nsos = -np.tanh((rhos - 0.25) / 0.1)
    ring = _ring(ns, nsos, rhos, noise=0.005)
    (w,) = report.window_verdicts(ring, CRIT, B=50)
    assert w["verdict"] == report.OK and w["width"] > 3 * w["ns_width"]
