"""The paper's twelve claims as data: number, text, figure, the paper's value, the criterion
(with {placeholders} the check's ``detail`` and the context's ``words`` fill in) and the check."""

from __future__ import annotations

import re

from ..point import paper
from .checks import (correlation_length_max, correlation_lengths, critical_density_q, exact_flow, exact_g,
                     flow_vs_q, fmax_density, order_parameter, relaxation_deterministic, relaxation_with_overtaking,
                     success_vs_p, success_vs_q)
from .context import Claim

_XI_LIST = ", ".join(str(v) for v in paper.XI.values())
_XI_QS = ", ".join(format(q, "g") for q in paper.XI)

CLAIMS: tuple[Claim, ...] = (
    Claim(1, "Deterministic NS: f = min(rho·vmax, 1−rho), rho_c = 1/(vmax+1)", "4a", "exact; rho_c = 1/(vmax+1)",
          "each point within 3σ of the exact flow at rho = N/L; rho(f_max) within one grid step (or 3σ) of "
          "1/(vmax+1). Points near rho_c can miss when the transient outlasts discard.", exact_flow),
    Claim(2, "At rho_c (deterministic): g(r) = rho_c − rho_c² at r ≡ 0 mod (vmax+1), else −rho_c²", "11a", "exact",
          "every r = 0..rmax within 3σ (+1e-12) of the exact value", exact_g),
    Claim(3, "rho(f_max) falls with vmax and with p, and does not move with q", "4", "qualitative",
          "falls with vmax: {falls_v}; falls with p by >2σ: {falls_p}/{n_p}; unchanged with q (|Δ| ≤ 2σ or one grid "
          "step): {still_q}/{n_q}. rho(f_max): vertex of a parabola through the largest flow and its neighbours",
          fmax_density),
    Claim(4, "f_max is lower for q > 0; in the jammed regime f grows with q; a plateau appears at large q", "3",
          "qualitative", "lower: f_max(q) < f_max(0) by >3σ; grows: f non-decreasing in q (within 2σ) and "
          "f(q_max) > f(0) at every rho ≥ 0.5; plateau: the density interval with f ≥ 0.95 f_max is wider at the "
          "largest q than at q = 0", flow_vs_q),
    Claim(5, "S = 0 below the critical density, then rises to a maximum and falls; larger q gives larger S", "5",
          "qualitative", "onset = where S first reaches {frac} of its maximum (interpolated); zero below it: more than two grid "
          "steps below the onset S stays under {zero} of its maximum (the tiny S of random braking at low density); maximum inside the grid; S "
          "increasing in q at ≥ 90% of the densities above the onsets", success_vs_q),
    Claim(6, "The onset density of S falls as p grows; above it S grows as p falls", "6", "qualitative",
          "onset = where S first reaches {frac} of its maximum (SE: S redrawn within its SEs); falls: lower at the "
          "largest p than at the smallest by >3σ, no step up by >3σ; order: S decreasing in p at ≥ 90% of the "
          "densities above all onsets", success_vs_p),
    Claim(7, "The critical density does not depend on q", "5, 7", "qualitative",
          "the S onsets ({frac} of max S, Fig. 5) agree within one grid step, and so do the densities where m first "
          "exceeds 10% of its maximum (Fig. 7); rho(f_max) shown beside them", critical_density_q),
    Claim(8, "m grows slightly with q in the jammed phase; m and S coincide near rho_c", "7, 8", "qualitative",
          "grows: at every rho ≥ 0.5; coincide: |m − S| ≤ 3σ + 0.01 for rho in [onset − 0.03, onset + 0.01]",
          order_parameter),
    Claim(9, f"Deterministic case: tau peaks at rho_c; z = {paper.Z}, mu = {paper.MU}", "9",
          f"rho_c = 1/6, z = {paper.Z}, mu = {paper.MU}",
          "the grid maximum of tau within one grid step of rho_c for every L; z and mu within 2σ of the paper "
          "(beyond 3σ: contradicted; between: undecided); tau_m = tau(rho_c) on grids through rho_c scaled with L, "
          "sigma its FWHM, bootstrap σ (docs/figures.md)", relaxation_deterministic),
    Claim(10, "p = 0.05: tau at rho_c is larger for q = 0.1 than for q = 0; tau turns negative above rho_c", "10",
          "qualitative", "peak heights differ by >3σ in the stated direction (the opposite: contradicted; less: "
          "undecided); the smallest tau above the peak is below 0 by >3σ", relaxation_with_overtaking),
    Claim(11, f"p = {paper.XI_P}, rho = {{rho_corr}}: xi = {_XI_LIST} for q = {_XI_QS}", "12", _XI_LIST,
          "each xi (leading regime of the window maxima, docs/figures.md) within 2σ (bootstrap over seeds) of the "
          "paper's, beyond 3σ contradicted; {met}/{n} are. The fit range is not stated in the paper: see the "
          "correlation-length sensitivity table", correlation_lengths),
    Claim(12, f"xi is largest at rho_c; xi_max(q) has its minimum ≈ {paper.XI_MAX_MIN} near q_c ≈ {paper.Q_C}",
          "13, 14", f"rho_c = {{rho_corr}}; min {paper.XI_MAX_MIN} at q_c ≈ {paper.Q_C}",
          "argmax of xi(rho) within one grid step of {rho_corr}; minimum of xi_max over q > 0 inside the q range and "
          "within one q step of " f"{paper.Q_C}; its value within 2σ of {paper.XI_MAX_MIN}", correlation_length_max),
)


def figures_of(claim: Claim) -> set[int]:
    """The figure numbers a claim's check reads ("5, 7" -> {5, 7}; "4a" -> {4})."""
    return {int(n) for n in re.findall(r"\d+", claim.figure)}


def claims_within(figures: set[int]) -> list[int]:
    """The claims whose figures all lie in ``figures`` (a variant that simulates only those)."""
    return [c.number for c in CLAIMS if figures_of(c) <= set(figures)]
