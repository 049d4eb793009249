"""The estimators of the leading regime (Figs. 9, 12-14, claims 5-8) and the verdict kinds, on
synthetic data with known answers."""

import numpy as np
import pandas as pd
import pytest

from nsos.analysis import fits as analysis
from nsos.point import grids
from nsos.planning import plan
from nsos import report
from nsos.pipeline import workflow
from nsos.point import config as nsconfig
from nsos.drawing.figures import FIGURES

REFINED = 1e-3  # relative resolution of the refined rate grid of analysis._best_exponentials


# --- two-scale decay (Fig. 12) -----------------------------------------------------------------

def _windows(xi, xi_tail, A=0.1, B=0.003, n=24, w=6):
    r = np.arange(1, n + 1) * float(w)
    return r, A * np.exp(-r / xi) + B * np.exp(-r / xi_tail)


def test_two_scale_decay_recovers_both_lengths():
    r, amp = _windows(4.5, 60.0)
    res = analysis.leading_decay(r, amp, amp * 1e-3, 3, 3)
    assert res["model"] == "two"
    assert res["xi"] == pytest.approx(4.5, rel=REFINED) and res["xi_tail"] == pytest.approx(60.0, rel=REFINED)
    assert res["A"] == pytest.approx(0.1, rel=1e-2) and res["B"] == pytest.approx(0.003, rel=1e-2)
    # one exponential through all windows follows the tail instead: the artefact of the issue
    xi_all, _, _ = analysis.exp_fit(r, amp, amp * 1e-3, 3, 3)
    assert xi_all > 3 * 4.5


def test_a_one_window_leading_regime_falls_back_to_the_first_two_windows():
    """A fast part that carries only the first window: its length is not resolved by the fit, and xi
    is the decay over the first two windows (K = 2), as a reader would measure it."""
    r, amp = _windows(2.0, 20.0, A=1.0, B=0.01)
    res = analysis.leading_decay(r, amp, amp * 1e-3, 3, 3)
    assert res["model"] == "first2"
    assert res["xi"] == pytest.approx((r[1] - r[0]) / np.log(amp[0] / amp[1]), rel=1e-9)
    assert res["xi_tail"] == pytest.approx(20.0, rel=REFINED)


def test_a_single_exponential_stays_single():
    r = np.arange(1, 25) * 6.0
    amp = 0.12 * np.exp(-r / 25.5)
    res = analysis.leading_decay(r, amp, amp * 1e-3, 3, 3)
    assert res["model"] == "one" and res["xi"] == pytest.approx(25.5, rel=REFINED) and np.isnan(res["xi_tail"])


def test_two_scale_from_noisy_seeds_within_four_sigma():
    """Per-seed g(r) with the two-scale window maxima plus noise: xi within 4 bootstrap SEs."""
    rng = np.random.default_rng(11)
    r = np.arange(0, 151)
    xi, xi_tail = 5.0, 50.0
    envelope = 0.1 * np.exp(-r / xi) + 0.004 * np.exp(-r / xi_tail)
    clean = envelope * np.cos(2 * np.pi * r / 6)
    G = clean + rng.normal(0, 2e-4, (80, len(r)))
    res = analysis.correlation_length(G, 6, 3, 3, B=60, sensitivity=True)
    assert res["model"] == "two"
    assert abs(res["xi"] - xi) < 4 * res["xi_se"] and res["xi_se"] < 1
    assert abs(res["xi_tail"] - xi_tail) < 4 * res["xi_tail_se"]
    names = [x["rule"] for x in res["rules"]]
    assert names == ["all"] + [f"K{k}" for k in analysis.SENSITIVITY_K]
    # the first two windows see mostly the leading decay, all windows mostly the tail
    k2 = res["rules"][1]["xi"]
    assert abs(k2 - xi) < abs(res["rules"][0]["xi"] - xi)


def test_first_windows_fit_is_exact_on_an_exponential():
    r = np.arange(1, 10) * 6.0
    amp = 0.3 * np.exp(-r / 7.0)
    for K in analysis.SENSITIVITY_K:
        xi, A, _ = analysis.first_windows_fit(r, amp, amp * 0.01, K)
        assert xi == pytest.approx(7.0, rel=1e-9) and A == pytest.approx(0.3, rel=1e-9)
    assert np.isnan(analysis.first_windows_fit(r, -amp, amp, 3)[0])


# --- cusp peak (Fig. 9) ------------------------------------------------------------------------

def _cusp(rho, rho_c=1 / 6, h=150.0, a=0.004):
    """A cusp of height h at rho_c and FWHM exactly 2a."""
    return h / (1 + np.abs(rho - rho_c) / a)


def test_a_cusp_on_a_fine_grid_through_rho_c():
    rho = np.array(grids.critical_grid(19998, 5, 0.09, 10))
    assert any(abs(x - 1 / 6) < 1e-15 for x in rho)
    x0, h, w = analysis.peak_at(rho, _cusp(rho), 1 / 6)
    assert x0 == pytest.approx(1 / 6, abs=1e-15) and h == pytest.approx(150, rel=1e-12)
    # linear interpolation between points 0.00064 apart on a convex flank: a few per cent at most
    assert w == pytest.approx(0.008, rel=0.05)


def test_the_parabola_on_a_coarse_grid_underestimates_the_cusp():
    """The paper's apparent grid (step 0.005, rho_c not on it): the vertex misses the cusp's height."""
    rho = np.round(np.arange(0.13, 0.21 + 1e-9, 0.005), 6)
    x0, h, w = analysis.peak(rho, _cusp(rho))
    assert h < 0.8 * 150
    fine = np.array(grids.critical_grid(19998, 5, 0.09, 10))
    assert analysis.peak_at(fine, _cusp(fine), 1 / 6)[1] > 0.99 * 150


def test_critical_grid_scales_with_the_ring():
    for L in (1002, 4998, 19998):
        rho = np.array(grids.critical_grid(L, 5, 0.09, 10))
        N = rho * L
        assert np.allclose(N, np.round(N)) and L // 6 in np.round(N).astype(int)
        steps = np.diff(np.round(N).astype(int))
        assert len(rho) == 21 and (steps == max(1, round(0.09 * np.sqrt(L)))).all()  # uniform, whole vehicles
        assert steps[0] / np.sqrt(L) == pytest.approx(0.09, rel=0.5 / (0.09 * np.sqrt(L)))  # c/sqrt(L), rounded


def test_power_law_chi2_is_exact_on_a_power_law():
    L = np.array([1002.0, 1998, 4998, 9996, 19998])
    e, A, chi2 = analysis.power_law_chi2(L, 2 * L**0.5, 0.02 * L**0.5)
    assert e == pytest.approx(0.5, abs=1e-12) and A == pytest.approx(2, rel=1e-9) and chi2 == pytest.approx(0, abs=1e-18)


# --- onsets (claims 5-7) ---------------------------------------------------------------------------

def _S_curve(rho, onset=0.12, rise=0.04, top=0.06, tail=2e-4):
    """A small random-braking tail below the onset, then a linear rise to top over ``rise``."""
    return np.where(rho < onset, tail, top * np.clip((rho - onset) / rise, 0, 1) + tail)


def test_onset_fraction_ignores_the_low_density_tail():
    rho = np.round(np.arange(0.01, 0.31, 0.01), 6)
    S = _S_curve(rho)
    se = np.full_like(S, 2e-5)
    # the first-S>3σ rule picks the tail at the first density
    assert analysis.onset_density(rho, S, se, 3) == pytest.approx(0.01)
    # 10% of the maximum (0.0062) is reached on the linear rise: onset + (0.0062 - tail) / slope
    want = 0.12 + (0.1 * (0.06 + 2e-4) - 2e-4) / (0.06 / 0.04)
    assert analysis.onset_fraction(rho, S, 0.1) == pytest.approx(want, abs=1e-12)
    on, se_on = analysis.onset_fraction_se(rho, S, se, 0.1, B=50)
    assert on == pytest.approx(want, abs=1e-12) and 0 < se_on < 1e-3


def test_onsets_by_fraction():
    rhos = np.round(np.arange(0.05, 0.5, 0.05), 2)
    rows = [{"q": q, "rho": r, "x_mean": max(0.0, r - (0.3 - q / 2)), "x_se": 0.01} for q in (0.2, 0.5) for r in rhos]
    on = analysis.onsets_by(pd.DataFrame(rows), "q", 0.5, B=50, obs="x")
    # max is 0.45 - (0.3 - q/2); half of it is reached midway along the straight rise
    for q in (0.2, 0.5):
        start = 0.3 - q / 2
        assert on[q][0] == pytest.approx(start + (0.45 - start) / 2, abs=1e-9)
        assert 0 < on[q][1] < 0.05


# --- verdicts ------------------------------------------------------------------------------------

def test_verdict_kinds():
    assert report.verdict([True, True]) == report.OK
    assert report.verdict([True, False]) == report.PARTLY
    assert report.verdict([False, None]) == report.NOT
    assert report.verdict([True, None], seeds=2000) == "unresolved at 2000 seeds"
    assert report.kind_of("unresolved at 2000 seeds") == report.UNRESOLVED


def test_decide_and_directional():
    assert report.decide(1.0, 1.0) is True and report.decide(2.5, 1.0) is None and report.decide(3.5, 1.0) is False
    assert report.directional(4.0, 1.0) is True and report.directional(1.0, 1.0) is None
    assert report.directional(-4.0, 1.0) is False and report.directional(np.nan, 1.0) is False


def test_identical_deterministic_runs_are_reported_with_an_uncertainty_of_zero():
    # seven seeds with the same flows, as identical deterministic runs give them: the plain standard
    # deviation leaves ~1e-17 (the mean of equal numbers is not always that number, and its
    # rounding depends on the CPU), analysis.spread exactly 0, and so does the bootstrap built on it
    rho = np.round(np.arange(0.10, 0.26, 0.01), 2)
    per_seed = np.tile(np.minimum(5 * rho, 1 - rho), (7, 1))
    assert np.std(per_seed, axis=0, ddof=1).max() > 0
    f, f_se, _ = analysis.mean_se(per_seed)
    assert np.all(f_se == 0)
    x, s, _ = analysis.flow_max_density_se(rho, f, f_se, 20)
    assert s == 0 and report.verdicts.pm(x, s) == f"{x:.3g} ± 0"
    assert report.verdicts.pm(0.172, 1e-6) == "0.172 ± 1e-06" and report.verdicts.pm(0.172, np.nan) == "0.172"
    assert report.verdicts.pm(np.nan, 0.1) == "n/a"


# --- per-figure seeds ----------------------------------------------------------------------------

def _config():
    return nsconfig.load("config/ci.yaml", base="")


def test_a_figures_seeds_override_its_curves_and_blocks():
    cfg = _config()
    pl = plan.build(cfg, FIGURES)
    fig10 = [pl.curves[i] for i in pl.figure_curves[10]]
    assert all(c.seeds == cfg["figures"]["fig10"]["seeds"] for c in fig10)
    cid = pl.figure_curves[10][0]
    blocks = pl.seed_blocks(cid)
    assert blocks[0][0] == 0 and blocks[-1][1] == cfg["figures"]["fig10"]["seeds"] - 1
    assert all(b[1] - b[0] + 1 <= cfg["seeds_per_job"] for b in blocks)
    assert plan.parse_block(plan.Block(blocks[-1]).name).seeds == blocks[-1]
    other = pl.figure_curves[3][0]
    assert pl.curves[other].seeds == cfg["seeds"]


def test_a_shared_curve_runs_the_largest_seed_count():
    cfg = _config()
    cfg["figures"]["fig07"]["seeds"] = 20  # fig07 shares its curves with fig03
    pl = plan.build(cfg, FIGURES)
    shared = set(pl.figure_curves[3]) & set(pl.figure_curves[7])
    assert shared and all(pl.curves[i].seeds == 20 for i in shared)


def test_fig09_rings_must_hold_rho_c():
    cfg = _config()
    cfg["figures"]["fig09"]["L"] = [60, 100]
    with pytest.raises(nsconfig.ConfigError, match=r"figures\.fig09\.L.*\[100\].*multiples of vmax \+ 1 = 6"):
        workflow.check_config(cfg, FIGURES)
