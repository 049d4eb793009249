"""Each of the twelve checks of the report (nsos.report.checks) on small synthetic tables whose
verdict is known by construction, one case per verdict kind the claim can take.

The tables have only the columns a check reads; σ are set by hand, so every case is decided far
from its thresholds (a part meant to be undecided sits between 2σ and 3σ, or below 3σ)."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from nsos.point import paper
from nsos import report
from nsos.drawing.figures import fig_name
from nsos.report import checks

CONFIG = {"L": 1000, "vmax": 5, "steps": 2000, "discard": 1000, "seeds": 50, "figures": {"fig09": {"L": [600]},
          "fig12": {"rho": 0.1666}}, "onset_sigmas": 3, "onset_fraction": 0.1, "bootstrap": 40}
RHOS = np.round(np.arange(0.02, 0.99, 0.02), 2)


def verdict_of(check, tables=(), fits=()):
    """The verdict of ``check`` on the DataFrames ``tables`` / ``fits`` ({figure number: df})."""
    ctx = report.Context(Path("t"), Path("a"), CONFIG)
    for n, df in dict(tables).items():
        ctx._read[ctx.tables / f"{fig_name(n)}.csv"] = df
    for n, df in dict(fits).items():
        ctx._read[ctx.analysis / f"{fig_name(n)}_fit.csv"] = df
    out = check(ctx)
    v = report.verdict(out.parts, out.seeds)
    assert v == report.OK or out.reason, "a claim not reproduced states why"
    return report.kind_of(v)


OK, PARTLY, NOT, UNRESOLVED = report.OK, report.PARTLY, report.NOT, report.UNRESOLVED


# --- claims 1 and 3: the flow maximum (Fig. 4) ---------------------------------------------------

def _fig4(flow, vmaxes=(1, 2), pqs=((0.0, 0.0),), se=1e-3, L=1000):
    rows = []
    for p, q in pqs:
        for vmax in vmaxes:
            for rho in RHOS:
                N = int(round(rho * L))
                rows.append({"p": p, "q": q, "vmax": vmax, "L": L, "N": N, "rho": N / L,
                             "flow_mean": flow(N / L, vmax, p, q), "flow_se": se})
    return pd.DataFrame(rows)


def _exact(rho, vmax, p=0, q=0):
    return min(rho * vmax, 1 - rho)


@pytest.mark.parametrize("flow, want", [
    (_exact, OK),
    (lambda r, v, p, q: _exact(r, v) + (0.1 if r > 0.85 else 0), PARTLY),  # off in the jam, peak still at rho_c
    (lambda r, v, p, q: min(r * v / 2, 1 - r), NOT),  # a slower free branch: the peak moves away from rho_c
])
def test_claim_1_exact_deterministic_flow(flow, want):
    assert verdict_of(checks.exact_flow, {4: _fig4(flow)}) == want


def _peaked(centre):
    """A smooth flow curve whose maximum lies at centre(vmax, p, q)."""
    return lambda r, v, p, q: 0.5 - 3 * (r - centre(v, p, q)) ** 2


PQS = ((0.0, 0.0), (0.25, 0.0), (0.0, 0.25), (0.25, 0.25))


@pytest.mark.parametrize("centre, want", [
    (lambda v, p, q: 1 / (v + 1 + 4 * p), OK),  # falls with vmax and p, not with q
    (lambda v, p, q: 1 / (v + 1 + 4 * p) + 0.2 * q, PARTLY),  # moves with q
    (lambda v, p, q: 0.2 + 0.1 * v + 0.2 * p + 0.2 * q, NOT),  # rises with vmax and p, moves with q
])
def test_claim_3_density_of_the_flow_maximum(centre, want):
    assert verdict_of(checks.fmax_density, {4: _fig4(_peaked(centre), pqs=PQS, se=1e-4)}) == want


# --- claim 2: g(r) at rho_c, deterministic (Fig. 11a) ---------------------------------------------

def _fig11(shift_at=None, L=600, vmax=5):
    rc = 1 / (vmax + 1)
    rows = []
    for r in range(31):
        g = rc - rc**2 if r % (vmax + 1) == 0 else -(rc**2)
        rows.append({"p": 0.0, "q": 0.0, "vmax": vmax, "L": L, "N": L // (vmax + 1), "r": r,
                     "g_mean": g + (0.05 if r == shift_at else 0.0), "g_se": 1e-3})
    return pd.DataFrame(rows)


@pytest.mark.parametrize("shift_at, want", [(None, OK), (7, NOT)])
def test_claim_2_exact_correlation_at_rho_c(shift_at, want):
    assert verdict_of(checks.exact_g, {11: _fig11(shift_at)}) == want


def test_claim_2_without_rho_c_on_the_ring_is_not_reproduced():
    d = _fig11()
    d["N"] += 1
    assert verdict_of(checks.exact_g, {11: d}) == NOT


# --- claim 4: the flow against q (Fig. 3) ---------------------------------------------------------

def _f_ns(r):
    return min(2 * r, 0.5 * (1 - r))


def _f_plateau(r):
    return min(2 * r, 0.35, 0.7 * (1 - r))


def _fig3(f_by_q):
    return pd.DataFrame([{"p": 0.0, "q": q, "rho": r, "flow_mean": f(r), "flow_se": 1e-3}
                         for q, f in f_by_q.items() for r in RHOS])


@pytest.mark.parametrize("f_by_q, want", [
    ({0.0: _f_ns, 1.0: _f_plateau}, OK),  # lower maximum, higher jammed branch, a plateau
    ({0.0: _f_ns, 1.0: lambda r: _f_plateau(r) if r < 0.5 else 0.45 * (1 - r)}, PARTLY),  # lower jammed branch
    ({0.0: _f_plateau, 1.0: _f_ns}, NOT),
])
def test_claim_4_flow_against_q(f_by_q, want):
    d = _fig3(f_by_q)
    assert verdict_of(checks.flow_vs_q, {3: d}) == want


def test_claim_4_records_the_flows_at_the_largest_q():
    ctx = report.Context(Path("t"), Path("a"), CONFIG)
    ctx._read[ctx.tables / f"{fig_name(3)}.csv"] = _fig3({0.0: _f_ns, 1.0: _f_plateau})
    (x,) = checks.flow_vs_q(ctx).data["largest_q_flows"]
    assert (x["p"], x["q"], x["fmax_q0"], x["fmax"]) == (0.0, 1.0, pytest.approx(0.4), pytest.approx(0.35))
    assert x["f_half"] == pytest.approx(0.35)


# --- claims 5-8: the success rate S and the order parameter m (Figs. 5-8) -------------------------

def _bump(r, onset=0.2):
    """0 below the onset, a linear rise to a maximum at 0.5, then a fall (the shape of S)."""
    if r < onset:
        return 0.0
    return (r - onset) / (0.5 - onset) if r <= 0.5 else 1 - 0.9 * (r - 0.5) / 0.5


def _S_table(by, S, se=1e-3, **cols):
    """A table of S(rho) per value of ``by`` (S(value, rho)), n_seeds 50."""
    return pd.DataFrame([{by: v, "rho": r, "success_rate_mean": S(v, r), "success_rate_se": se, "n_seeds": 50, **cols}
                         for v in (0.25, 0.75) for r in RHOS])


@pytest.mark.parametrize("S, want", [
    (lambda q, r: q * _bump(r), OK),
    (lambda q, r: (1 - q) * _bump(r), PARTLY),  # larger q gives smaller S
    (lambda q, r: (1 - q) * (0.5 + r), NOT),  # non-zero at low density, no maximum inside, wrong order
])
def test_claim_5_success_rate_against_q(S, want):
    assert verdict_of(checks.success_vs_q, {5: _S_table("q", S)}) == want


def _ramp(r, onset, top):
    return top * min(1.0, max(0.0, 10 * (r - onset)))


@pytest.mark.parametrize("S, se, want", [
    (lambda p, r: _ramp(r, 0.3 - 0.2 * p, 1.3 - 1.2 * p), 1e-3, OK),  # earlier onset, lower S at larger p
    (lambda p, r: _ramp(r, 0.3 - 0.2 * p, 0.4 + 1.2 * p), 1e-3, PARTLY),  # the onset falls, S grows with p
    (lambda p, r: _ramp(r, 0.2 + 0.2 * p, 0.4 + 1.2 * p), 1e-3, NOT),
    (lambda p, r: _ramp(r, 0.3 - 0.01 * p, 1.3 - 0.2 * p), 0.03, UNRESOLVED),  # onsets within their σ
])
def test_claim_6_success_rate_against_p(S, se, want):
    assert verdict_of(checks.success_vs_p, {6: _S_table("p", S, se)}) == want


def _order_table(m, fmax_at=0.17):
    """Fig. 7: m(q, rho) and a flow peaked at fmax_at for q = 0, 0.5, 1."""
    return pd.DataFrame([{"q": q, "rho": r, "order_parameter_mean": m(q, r), "order_parameter_se": 1e-3,
                          "flow_mean": 0.5 - 3 * (r - fmax_at) ** 2, "flow_se": 1e-4} for q in (0.0, 0.5, 1.0)
                         for r in RHOS])


@pytest.mark.parametrize("S_onset, m_onset, want", [
    (lambda q: 0.2, lambda q: 0.2, OK),
    (lambda q: 0.2, lambda q: 0.2 + 0.2 * q, PARTLY),  # the m marker moves with q
    (lambda q: 0.2 + 0.2 * q, lambda q: 0.2 + 0.2 * q, NOT),
])
def test_claim_7_critical_density_against_q(S_onset, m_onset, want):
    d5 = _S_table("q", lambda q, r: q * _bump(r, S_onset(q)))
    d7 = _order_table(lambda q, r: _bump(r, m_onset(q)))
    assert verdict_of(checks.critical_density_q, {5: d5, 7: d7}) == want


def _fig8(m_minus_S):
    return pd.DataFrame([{"rho": r, "success_rate_mean": _bump(r), "success_rate_se": 1e-3,
                          "order_parameter_mean": _bump(r) + m_minus_S, "order_parameter_se": 1e-3} for r in RHOS])


@pytest.mark.parametrize("growth, m_minus_S, want", [
    (0.05, 0.0, OK),  # m grows with q in the jam, coincides with S near the onset
    (0.05, 0.2, PARTLY),
    (-0.05, 0.2, NOT),
])
def test_claim_8_order_parameter(growth, m_minus_S, want):
    d7 = _order_table(lambda q, r: 0.5 + growth * q)
    assert verdict_of(checks.order_parameter, {7: d7, 8: _fig8(m_minus_S)}) == want


# --- claims 9 and 10: relaxation times (Figs. 9, 10) ----------------------------------------------

def _fig9(z=paper.Z, mu=paper.MU, se=0.02, peak_off=0.0):
    rc = 1 / 6
    rows = [{"protocol": "rho_c", "L": L, "vmax": 5, "rho_peak": rc + peak_off, "grid_step": 0.005, "n_seeds": 100,
             "z": float(z), "z_se": se, "mu": float(mu), "mu_se": 10 * se, "z_chi2_red": 1.0, "sigma_chi2_red": 1.0,
             "sigma_exponent_se": se / 10, "width_steps": 3.0} for L in (600, 1200)]
    return pd.DataFrame(rows)


@pytest.mark.parametrize("kw, want", [
    ({}, OK),
    ({"z": float(paper.Z) + 2.5 * 0.02}, UNRESOLVED),  # z between 2σ and 3σ from the paper
    ({"z": float(paper.Z) + 10 * 0.02}, PARTLY),
    ({"z": 1.0, "mu": 2.0, "peak_off": 0.05}, NOT),
])
def test_claim_9_deterministic_relaxation(kw, want):
    assert verdict_of(checks.relaxation_deterministic, fits={9: _fig9(**kw)}) == want


def _fig10(peak_gain, tail):
    rows = []
    for q in (0.0, 0.1):
        for r in np.round(np.arange(0.08, 0.31, 0.01), 2):
            tau = 100 * np.exp(-((r - 0.17) / 0.02) ** 2) * (1 + (peak_gain if q else 0)) + (tail if r > 0.2 else 0)
            rows.append({"q": q, "rho": r, "tau": tau, "tau_se": 1.0, "n_seeds": 2000})
    return pd.DataFrame(rows)


@pytest.mark.parametrize("peak_gain, tail, want", [
    (0.1, -10.0, OK),  # higher peak with overtaking, tau negative above it
    (0.02, -10.0, UNRESOLVED),  # peaks 2 ± 1.4: undecided at 2000 seeds
    (0.1, 10.0, PARTLY),
    (-0.1, 10.0, NOT),
])
def test_claim_10_relaxation_with_overtaking(peak_gain, tail, want):
    assert verdict_of(checks.relaxation_with_overtaking, {10: _fig10(peak_gain, tail)}) == want


# --- claims 11 and 12: correlation lengths (Figs. 12-14) ------------------------------------------

def _fig12(xi_of, se=0.5):
    rows = []
    for q, want in paper.XI.items():
        for rule, x in (("leading", xi_of(q, float(want))), ("all", xi_of(q, float(want)))):
            rows.append({"q": q, "rule": rule, "xi": x, "xi_se": se, "model": "one", "xi_tail": np.nan,
                         "chi2_red": 1.0})
    return pd.DataFrame(rows)


@pytest.mark.parametrize("xi_of, want", [
    (lambda q, w: w, OK),
    (lambda q, w: w if q < 0.2 else w + 5, PARTLY),
    (lambda q, w: w + 5, NOT),
    (lambda q, w: w + 2.5 * 0.5, UNRESOLVED),
])
def test_claim_11_correlation_lengths(xi_of, want):
    assert verdict_of(checks.correlation_lengths, fits={12: _fig12(xi_of)}) == want


def _fig13_14(rho_at_max, qmin, xmin, se=0.1):
    f13 = pd.DataFrame([{"rho_at_max": rho_at_max, "xi_max": 20.0, "xi_max_se": 1.0}])
    t13 = pd.DataFrame({"rho": np.round(np.arange(0.14, 0.201, 0.005), 4)})
    qs = np.round(np.arange(0.0, 1.01, 0.1), 1)
    f14 = pd.DataFrame({"q": qs, "xi_max": [25.0 if q == 0 else xmin + 3 * abs(q - qmin) for q in qs],
                        "xi_max_se": se})
    return {13: t13}, {13: f13, 14: f14}


@pytest.mark.parametrize("rho_at_max, qmin, xmin, want", [
    (0.1666, 0.5, float(paper.XI_MAX_MIN), OK),
    (0.1666, 0.5, float(paper.XI_MAX_MIN) + 0.25, UNRESOLVED),  # the minimum 2.5σ above the paper's
    (0.1666, 0.2, float(paper.XI_MAX_MIN), PARTLY),  # the minimum at another q
    (0.19, 1.0, 10.0, NOT),
])
def test_claim_12_maximum_correlation_length(rho_at_max, qmin, xmin, want):
    tables, fits = _fig13_14(rho_at_max, qmin, xmin)
    assert verdict_of(checks.correlation_length_max, tables, fits) == want
