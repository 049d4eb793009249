"""The reproduction report: each claim of the paper, the reproduced value with its uncertainty,
and a verdict computed from the tables by the stated criterion (never written by hand).

Verdicts: "reproduced" (every part of the claim meets its criterion), "partly" (some parts do),
"not reproduced" (none does).  Differences are judged in units of the combined standard error
sigma; "k sigma" criteria are stated in each row's note.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from . import analysis
from .plan import fig_name

OK, PARTLY, NOT = "reproduced", "partly", "not reproduced"


@dataclass
class Claim:
    number: int
    claim: str
    figure: str
    paper: str
    value: str
    verdict: str
    note: str


def _verdict(parts: list[bool]) -> str:
    parts = [bool(p) for p in parts]
    if parts and all(parts):
        return OK
    return PARTLY if any(parts) else NOT


def _pm(x, s, nd=3) -> str:
    if not np.isfinite(x):
        return "n/a"
    return f"{x:.{nd}g} ± {s:.2g}" if np.isfinite(s) else f"{x:.{nd}g}"


def _fmax_density(e: pd.DataFrame, B: int = 200, seed: int = analysis.BOOTSTRAP_SEED):
    """rho(f_max) of a curve and its SE (parametric bootstrap of the mean flows within their SEs)."""
    e = e.sort_values("rho")
    rho, f, se = e["rho"].to_numpy(), e["flow_mean"].to_numpy(), e["flow_se"].to_numpy()
    x0 = analysis.flow_max_density(rho, f)
    rng = np.random.default_rng(seed)
    boots = [analysis.flow_max_density(rho, f + rng.normal(0, 1, len(f)) * se) for _ in range(B)]
    return x0, float(np.std(boots, ddof=1)), analysis.grid_step_at(rho, x0)


class Tables:
    def __init__(self, folder: str | Path, analysis_folder: str | Path):
        self.t = Path(folder)
        self.a = Path(analysis_folder)

    def table(self, n):
        return pd.read_csv(self.t / f"{fig_name(n)}.csv")

    def fit(self, n):
        return pd.read_csv(self.a / f"{fig_name(n)}_fit.csv")


def claim_exact_flow(T: Tables, sig: float) -> Claim:
    d = T.table(4)
    d = d[(d["p"] == 0) & (d["q"] == 0)]
    exact = np.minimum(d["N"] * d["vmax"], d["L"] - d["N"]) / d["L"]
    dev = (d["flow_mean"] - exact).abs()
    ok = dev <= 3 * d["flow_se"] + 1e-12
    frac = ok.mean()
    rc = []
    for vm, e in d.groupby("vmax"):
        x0, s, step = _fmax_density(e)
        rc.append((vm, x0, abs(x0 - 1 / (vm + 1)) <= max(step, 3 * s)))
    v = (f"{ok.sum()}/{len(ok)} points exact within 3σ (max |Δf| = {dev.max():.2g}); rho(f_max) = "
         + ", ".join(f"{x:.3f} (vmax={vm})" for vm, x, _ in rc))
    return Claim(1, "Deterministic NS: f = min(rho·vmax, 1−rho), rho_c = 1/(vmax+1)", "4a",
                 "exact; rho_c = 1/(vmax+1)", v, _verdict([frac == 1.0] + [r[2] for r in rc]),
                 "each point within 3σ of the exact flow at rho = N/L; rho(f_max) within one grid step "
                 "(or 3σ) of 1/(vmax+1). Points near rho_c can miss when the transient outlasts discard.")


def claim_exact_g(T: Tables, sig: float) -> Claim:
    d = T.table(11)
    d = d[(d["p"] == 0) & (d["q"] == 0)]
    vmax = int(d["vmax"].iloc[0])
    L = int(d["L"].iloc[0])
    e = d[d["N"] * (vmax + 1) == L]
    if e.empty:
        return Claim(2, "At rho_c (deterministic): g(r) = rho_c − rho_c² at r ≡ 0 mod (vmax+1), else −rho_c²",
                     "11a", "exact", "n/a", NOT, f"no density with N(vmax+1) = L on the L = {L} ring")
    rc = 1 / (vmax + 1)
    exact = np.where(e["r"] % (vmax + 1) == 0, rc - rc**2, -(rc**2))
    dev = np.abs(e["g_mean"] - exact)
    ok = dev <= 3 * e["g_se"] + 1e-12
    return Claim(2, "At rho_c (deterministic): g(r) = rho_c − rho_c² at r ≡ 0 mod (vmax+1), else −rho_c²", "11a",
                 "exact", f"{int(ok.sum())}/{len(ok)} r within 3σ, max |Δg| = {dev.max():.2g} (L = {L})",
                 _verdict([ok.all()]), "every r = 0..rmax within 3σ (+1e-12) of the exact value")


def claim_fmax_density(T: Tables, sig: float) -> Claim:
    d = T.table(4)
    est = {}
    for (p, q, vm), e in d.groupby(["p", "q", "vmax"]):
        est[(p, q, vm)] = _fmax_density(e)
    pqs = sorted({(p, q) for p, q, _ in est})
    vms = sorted({vm for _, _, vm in est})
    falls_v = all(est[(p, q, a)][0] > est[(p, q, b)][0] for p, q in pqs for a, b in zip(vms, vms[1:]))
    ps = sorted({p for p, _ in pqs})
    qs = sorted({q for _, q in pqs})
    falls_p, still_q = [], []
    for vm in vms:
        for q in qs:
            if (ps[0], q, vm) in est and (ps[-1], q, vm) in est and ps[0] != ps[-1]:
                a, b = est[(ps[0], q, vm)], est[(ps[-1], q, vm)]
                falls_p.append(a[0] - b[0] > 2 * np.hypot(a[1], b[1]))
        for p in ps:
            if (p, qs[0], vm) in est and (p, qs[-1], vm) in est and qs[0] != qs[-1]:
                a, b = est[(p, qs[0], vm)], est[(p, qs[-1], vm)]
                still_q.append(abs(a[0] - b[0]) <= max(2 * np.hypot(a[1], b[1]), max(a[2], b[2])))
    vm5 = vms[-1]
    v = "; ".join(f"(p={p:g},q={q:g}) vmax={vm5}: {_pm(*est[(p, q, vm5)][:2])}" for p, q in pqs)
    return Claim(3, "rho(f_max) falls with vmax and with p, and does not move with q", "4",
                 "qualitative", v, _verdict([falls_v, all(falls_p) and falls_p != [], all(still_q) and still_q != []]),
                 f"falls with vmax: {falls_v}; falls with p by >2σ: {sum(falls_p)}/{len(falls_p)}; unchanged with q "
                 f"(|Δ| ≤ 2σ or one grid step): {sum(still_q)}/{len(still_q)}. rho(f_max): vertex of a parabola "
                 "through the largest flow and its neighbours")


def claim_fundamental_q(T: Tables, sig: float) -> Claim:
    d = T.table(3)
    parts, notes = [], []
    for p, dp in d.groupby("p"):
        qs = sorted(dp["q"].unique())
        fmax = {q: dp[dp["q"] == q].sort_values("flow_mean").iloc[-1] for q in qs}
        lower = [fmax[q]["flow_mean"] < fmax[qs[0]]["flow_mean"] - 3 * np.hypot(fmax[q]["flow_se"], fmax[qs[0]]["flow_se"])
                 for q in qs[1:]]
        jam = dp[dp["rho"] >= 0.5]
        grows = []
        for rho, e in jam.groupby("rho"):
            e = e.sort_values("q")
            diffs = np.diff(e["flow_mean"].to_numpy())
            ses = np.hypot(e["flow_se"].to_numpy()[1:], e["flow_se"].to_numpy()[:-1])
            grows.append(bool(np.all(diffs > -2 * ses)) and e["flow_mean"].iloc[-1] > e["flow_mean"].iloc[0])

        def width(q):
            e = dp[dp["q"] == q].sort_values("rho")
            top = e["flow_mean"] >= 0.95 * e["flow_mean"].max()
            return float(e["rho"][top].max() - e["rho"][top].min())

        wide = width(qs[-1]) > width(qs[0])
        parts += [all(lower), all(grows), wide]
        notes.append(f"p={p:g}: f_max(q=0)={fmax[qs[0]]['flow_mean']:.4f}, f_max(q={qs[-1]:g})="
                     f"{fmax[qs[-1]]['flow_mean']:.4f}; lower for {sum(lower)}/{len(lower)} q>0; "
                     f"f grows with q at {sum(grows)}/{len(grows)} rho≥0.5; width of f≥0.95 f_max: "
                     f"{width(qs[0]):.2f} (q=0) vs {width(qs[-1]):.2f} (q={qs[-1]:g})")
    return Claim(4, "f_max is lower for q > 0; in the jammed regime f grows with q; a plateau appears at large q", "3",
                 "qualitative", "; ".join(notes), _verdict(parts),
                 "lower: f_max(q) < f_max(0) by >3σ; grows: f non-decreasing in q (within 2σ) and f(q_max) > f(0) at every "
                 "rho ≥ 0.5; plateau: the density interval with f ≥ 0.95 f_max is wider at the largest q than at q = 0")


def claim_success_q(T: Tables, sig: float) -> Claim:
    d = T.table(5)
    parts, notes = [], []
    onsets = {}
    for q, e in d.groupby("q"):
        e = e.sort_values("rho")
        on = analysis.onset_density(e["rho"], e["success_rate_mean"], e["success_rate_se"], sig)
        onsets[q] = on
        below = e[e["rho"] < on]["success_rate_mean"] if np.isfinite(on) else e["success_rate_mean"]
        zero_below = bool((below == 0).all()) if np.isfinite(on) else False
        k = int(np.nanargmax(e["success_rate_mean"].to_numpy()))
        interior = 0 < k < len(e) - 1
        parts += [zero_below, interior]
        notes.append(f"q={q:g}: onset {on:.3g}, max S={e['success_rate_mean'].iloc[k]:.3g} at rho={e['rho'].iloc[k]:.3g}")
    qs = sorted(onsets)
    above = d[d["rho"] > max(v for v in onsets.values() if np.isfinite(v))] if any(np.isfinite(list(onsets.values()))) else d
    order = []
    for rho, e in above.groupby("rho"):
        e = e.sort_values("q")
        order.append(bool(np.all(np.diff(e["success_rate_mean"].to_numpy()) > 0)))
    parts.append(bool(order) and np.mean(order) >= 0.9)
    return Claim(5, "S = 0 below the critical density, then rises to a maximum and falls; larger q gives larger S",
                 "5", "qualitative", "; ".join(notes) + f"; S increasing in q at {sum(order)}/{len(order)} rho above onset",
                 _verdict(parts), f"S exactly 0 at every rho below the onset (first rho with S > {sig:g}σ); maximum "
                 "inside the grid; S increasing in q at ≥ 90% of the densities above the onsets")


def claim_success_p(T: Tables, sig: float) -> Claim:
    d = T.table(6)
    on = {}
    for p, e in d.groupby("p"):
        e = e.sort_values("rho")
        on[p] = analysis.onset_density(e["rho"], e["success_rate_mean"], e["success_rate_se"], sig)
    ps = sorted(on)
    falls = all(on[a] >= on[b] for a, b in zip(ps, ps[1:])) and on[ps[0]] > on[ps[-1]]
    finite = [v for v in on.values() if np.isfinite(v)]
    top = max(finite) if finite else 0
    order = []
    for rho, e in d[d["rho"] > top].groupby("rho"):
        e = e.sort_values("p")
        order.append(bool(np.all(np.diff(e["success_rate_mean"].to_numpy()) < 0)))
    v = ", ".join(f"p={p:g}: {on[p]:.3g}" for p in ps)
    return Claim(6, "The onset density of S falls as p grows; above it S grows as p falls", "6", "qualitative",
                 f"onsets {v}; S decreasing in p at {sum(order)}/{len(order)} rho above all onsets",
                 _verdict([falls, bool(order) and np.mean(order) >= 0.9]),
                 f"onset = first rho with S > {sig:g}σ (resolution: the grid step); falls: non-increasing in p and "
                 "lower at the largest p; order: S decreasing in p at ≥ 90% of the densities above all onsets")


def claim_rho_c_q(T: Tables, sig: float) -> Claim:
    d = T.table(5)
    on, steps = {}, []
    for q, e in d.groupby("q"):
        e = e.sort_values("rho")
        on[q] = analysis.onset_density(e["rho"], e["success_rate_mean"], e["success_rate_se"], sig)
        steps.append(analysis.grid_step_at(e["rho"], on[q]))
    vals = np.array(list(on.values()), float)
    spread = np.nanmax(vals) - np.nanmin(vals) if np.isfinite(vals).any() else np.nan
    step = np.nanmax(steps) if steps else np.nan
    d7 = T.table(7)
    m_on = {}
    for q, e in d7.groupby("q"):
        e = e.sort_values("rho")
        # the rho where m first exceeds 10% of its maximum: a q-comparable marker of the transition
        thr = 0.1 * e["order_parameter_mean"].max()
        m_on[q] = float(e["rho"][e["order_parameter_mean"] > thr].iloc[0])
    mvals = np.array(list(m_on.values()))
    mstep = analysis.grid_step_at(d7["rho"].unique(), float(np.median(mvals)))
    return Claim(7, "The critical density does not depend on q", "5, 7", "qualitative",
                 "S onset: " + ", ".join(f"q={q:g}: {v:.3g}" for q, v in on.items())
                 + "; m > 10% of max from: " + ", ".join(f"q={q:g}: {v:.3g}" for q, v in m_on.items()),
                 _verdict([np.isfinite(spread) and spread <= step, np.ptp(mvals) <= mstep]),
                 "the S onsets (Fig. 5) agree within one grid step, and so do the densities where m first exceeds "
                 "10% of its maximum (Fig. 7)")


def claim_order(T: Tables, sig: float) -> Claim:
    d = T.table(7)
    grows = []
    for rho, e in d[d["rho"] >= 0.5].groupby("rho"):
        e = e.sort_values("q")
        a, b = e.iloc[0], e.iloc[-1]
        grows.append(b["order_parameter_mean"] - a["order_parameter_mean"]
                     > 2 * np.hypot(a["order_parameter_se"], b["order_parameter_se"]))
    d8 = T.table(8).sort_values("rho")
    on = analysis.onset_density(d8["rho"], d8["success_rate_mean"], d8["success_rate_se"], sig)
    near = d8[(d8["rho"] >= on - 0.03) & (d8["rho"] <= on + 0.01)] if np.isfinite(on) else d8.iloc[:0]
    diff = (near["order_parameter_mean"] - near["success_rate_mean"]).abs()
    comb = np.hypot(near["order_parameter_se"], near["success_rate_se"])
    coincide = bool(len(near)) and bool((diff <= 3 * comb + 0.01).all())
    return Claim(8, "m grows slightly with q in the jammed phase; m and S coincide near rho_c", "7, 8", "qualitative",
                 f"m(q_max) − m(q=0) > 2σ at {sum(grows)}/{len(grows)} rho ≥ 0.5; near the S onset ({on:.3g}) "
                 f"max |m − S| = {diff.max() if len(diff) else float('nan'):.3g}",
                 _verdict([bool(grows) and all(grows), coincide]),
                 "grows: at every rho ≥ 0.5; coincide: |m − S| ≤ 3σ + 0.01 for rho in [onset − 0.03, onset + 0.01]")


def claim_tau_det(T: Tables, sig: float) -> Claim:
    f = T.fit(9).sort_values("L")
    r = f.iloc[0]
    rc = 1 / 6
    d = T.table(9)
    step = analysis.grid_step_at(d["rho"].unique(), rc)
    at_rc = [abs(x - rc) <= max(step, 2 * s) for x, s in zip(f["rho_peak"], f["rho_peak_se"])]
    z_ok = abs(r["z"] - 0.53) <= 2 * r["z_se"]
    mu_ok = abs(r["mu"] - 6.7) <= 2 * r["mu_se"]
    return Claim(9, "Deterministic case: tau peaks at rho_c; z = 0.53, mu = 6.7", "9", "rho_c = 1/6, z = 0.53, mu = 6.7",
                 "peak at " + ", ".join(f"{x:.4f}" for x in f["rho_peak"]) + f" (L = {', '.join(str(int(x)) for x in f['L'])}); "
                 f"z = {_pm(r['z'], r['z_se'])}, mu = {_pm(r['mu'], r['mu_se'])}",
                 _verdict([all(at_rc), z_ok, mu_ok]),
                 "peak within one grid step (or 2σ) of 1/6 for every L; z and mu within 2σ of the paper; sigma is the "
                 "FWHM of tau(rho), tau_m the parabola vertex at the maximum (docs/figures.md)")


def claim_tau_nsos(T: Tables, sig: float) -> Claim:
    d = T.table(10)
    res = {}
    for q, e in d.groupby("q"):
        e = e.sort_values("rho").reset_index(drop=True)
        k = int(e["tau"].idxmax())
        after = e.iloc[k:]
        j = int(after["tau"].idxmin())
        res[q] = (e.at[k, "tau"], e.at[k, "tau_se"], e.at[k, "rho"], e.at[j, "tau"], e.at[j, "tau_se"])
    qs = sorted(res)
    a, b = res[qs[0]], res[qs[-1]]
    larger = b[0] - a[0] > 2 * np.hypot(a[1], b[1])
    negative = all(v[3] + 3 * v[4] < 0 for v in res.values())
    return Claim(10, "p = 0.05: tau at rho_c is larger for q = 0.1 than for q = 0; tau turns negative above rho_c", "10",
                 "qualitative", "; ".join(f"q={q:g}: tau_peak = {_pm(v[0], v[1])} at rho = {v[2]:.3g}, "
                                          f"min tau above = {_pm(v[3], v[4])}" for q, v in res.items()),
                 _verdict([larger, negative]),
                 "peak heights differ by >2σ in the stated direction; the smallest tau above the peak is below 0 by >3σ")


def claim_xi(T: Tables, sig: float) -> Claim:
    f = T.fit(12)
    paper = {0.0: 25.5, 0.1: 10.8, 0.3: 4.5, 0.5: 3.5}
    parts, vals = [], []
    for q, want in paper.items():
        e = f[np.isclose(f["q"], q)]
        if e.empty:
            continue
        x, s = float(e["xi"].iloc[0]), float(e["xi_se"].iloc[0])
        parts.append(np.isfinite(x) and abs(x - want) <= 2 * s)
        vals.append(f"q={q:g}: {_pm(x, s)}")
    return Claim(11, "p = 0.008, rho = 0.1666: xi = 25.5, 10.8, 4.5, 3.5 for q = 0, 0.1, 0.3, 0.5", "12",
                 "25.5, 10.8, 4.5, 3.5", "; ".join(vals), _verdict(parts),
                 f"each xi within 2σ (bootstrap over seeds) of the paper's; {sum(parts)}/{len(parts)} are. xi depends on "
                 "the window (vmax+1 consecutive r) and the fit range (windows above 3σ), which the paper does not state")


def claim_xi_max(T: Tables, sig: float) -> Claim:
    f13 = T.fit(13)
    d13 = T.table(13)
    r13 = f13.iloc[0]
    step = analysis.grid_step_at(d13["rho"].unique(), 0.1666)
    at_rc = np.isfinite(r13["rho_at_max"]) and abs(r13["rho_at_max"] - 0.1666) <= step + 1e-9
    f14 = T.fit(14).sort_values("q")
    part = f14[f14["q"] > 0]
    parts = [at_rc]
    if part["xi_max"].notna().any():
        i = part["xi_max"].idxmin()
        qmin, xmin, smin = f14.at[i, "q"], f14.at[i, "xi_max"], f14.at[i, "xi_max_se"]
        qstep = float(np.median(np.diff(f14["q"].to_numpy()))) if len(f14) > 1 else 0.1
        interior = qmin < f14["q"].max()
        parts += [abs(qmin - 0.5) <= qstep + 1e-9 and interior, abs(xmin - 3.5) <= 2 * smin]
        v = (f"xi(rho) max at rho = {r13['rho_at_max']:.4g} (xi = {_pm(r13['xi_max'], r13['xi_max_se'])}); "
             f"min of xi_max(q) = {_pm(xmin, smin)} at q = {qmin:g}")
    else:
        parts += [False, False]
        v = f"xi(rho) max at rho = {r13['rho_at_max']:.4g}; xi_max(q) not measurable"
    return Claim(12, "xi is largest at rho_c; xi_max(q) has its minimum ≈ 3.5 near q_c ≈ 0.5", "13, 14",
                 "rho_c = 0.1666; min 3.5 at q_c ≈ 0.5", v, _verdict(parts),
                 "argmax of xi(rho) within one grid step of 0.1666; minimum of xi_max over q > 0 inside the q range and "
                 "within one q step of 0.5; its value within 2σ of 3.5")


CLAIMS = [claim_exact_flow, claim_exact_g, claim_fmax_density, claim_fundamental_q, claim_success_q,
          claim_success_p, claim_rho_c_q, claim_order, claim_tau_det, claim_tau_nsos, claim_xi, claim_xi_max]


def build(tables_dir, analysis_dir, config: dict) -> list[Claim]:
    T = Tables(tables_dir, analysis_dir)
    sig = float(config["onset_sigmas"])
    out = []
    for fn in CLAIMS:
        try:
            out.append(fn(T, sig))
        except Exception as e:  # a claim that cannot be evaluated is reported, not hidden
            n = CLAIMS.index(fn) + 1
            out.append(Claim(n, fn.__name__, "?", "?", "n/a", NOT, f"could not be evaluated: {type(e).__name__}: {e}"))
    return out


def markdown(claims: list[Claim], config: dict) -> str:
    c = config
    head = [
        "# Reproduction report: Su et al., EPJ B 89 (2016), arXiv:1506.04990",
        "",
        f"Configuration: L = {c['L']}, vmax = {c['vmax']}, {c['steps']} steps ({c['steps'] - c['discard']} sampled), "
        f"{c['seeds']} seeds per point; Fig. 9 ring lengths {c['figures']['fig09']['L']}. Generated by the workflow "
        "from `results/tables/` — every verdict below is computed by the criterion in its note "
        "(src/nsos/report.py). σ is the standard error over seeds (bootstrap for fitted quantities).",
        "",
        "The rules follow docs/model.md (rule II read with the headway); choices the paper leaves open are listed "
        "in docs/figures.md.",
        "",
        "| # | claim | figure | paper | reproduced | verdict | criterion / note |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    rows = [f"| {k.number} | {k.claim} | {k.figure} | {k.paper} | {k.value} | **{k.verdict}** | {k.note} |" for k in claims]
    counts = {v: sum(k.verdict == v for k in claims) for v in (OK, PARTLY, NOT)}
    tail = ["", f"Summary: {counts[OK]} reproduced, {counts[PARTLY]} partly, {counts[NOT]} not reproduced "
                f"of {len(claims)} claims.", ""]
    return "\n".join(head + rows + tail)
