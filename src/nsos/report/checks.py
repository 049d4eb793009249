"""The twelve checks of the paper's claims: each reads the tables of one reading through its
:class:`Context` and returns an :class:`Outcome` (the reproduced value, the parts of the claim
met, contradicted or undecided, and the computed reason where it is not reproduced).  The shared
measures are ``nsos.analysis.fits``'s; the claims' texts and criteria are ``nsos.report.claims``."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..analysis import fits as analysis
from ..point import paper
from .context import ZERO_SHARE, ZERO_STEPS, Context, Outcome
from .verdicts import decide, directional, pm

#: the onset rules of the sensitivity table (fractions of the maximum of S; None = the first rho
#: with S above onset_sigmas standard errors, the rule before)
ONSET_RULES = (0.05, 0.1, 0.2, 0.5, None)


def _fmax(e: pd.DataFrame, B: int):
    e = e.sort_values("rho")
    return analysis.flow_max_density_se(e["rho"], e["flow_mean"], e["flow_se"], B)


def exact_flow(ctx: Context) -> Outcome:
    d = ctx.table(4)
    d = d[(d["p"] == 0) & (d["q"] == 0)]
    exact = np.minimum(d["N"] * d["vmax"], d["L"] - d["N"]) / d["L"]
    dev = (d["flow_mean"] - exact).abs()
    ok = dev <= 3 * d["flow_se"] + 1e-12
    rc = []
    for vm, e in d.groupby("vmax"):
        x0, s, step = _fmax(e, ctx.B)
        rc.append((vm, x0, abs(x0 - paper.rho_c(vm)) <= max(step, 3 * s)))
    value = (f"{ok.sum()}/{len(ok)} points exact within 3σ (max |Δf| = {dev.max():.2g}); rho(f_max) = "
             + ", ".join(f"{x:.3f} (vmax={vm})" for vm, x, _ in rc))
    why = []
    if not ok.all():
        i = dev.idxmax()
        why.append(f"contradiction: {int((~ok).sum())} points deviate from the exact flow by more than 3σ (the "
                   f"largest at rho = {d.at[i, 'rho']:.3g}, vmax = {int(d.at[i, 'vmax'])}: {dev[i]:.2g})")
    missed = [f"{vm} ({x:.3f})" for vm, x, hit in rc if not hit]
    if missed:
        why.append("contradiction: rho(f_max) is not 1/(vmax+1) for vmax = " + ", ".join(missed))
    return Outcome(value, [ok.mean() == 1.0] + [r[2] for r in rc], reason="; ".join(why))


def exact_g(ctx: Context) -> Outcome:
    d = ctx.table(11)
    d = d[(d["p"] == 0) & (d["q"] == 0)]
    vmax = int(d["vmax"].iloc[0])
    L = int(d["L"].iloc[0])
    e = d[d["N"] * (vmax + 1) == L]
    if e.empty:
        return Outcome("n/a", [], note=f"no density with N(vmax+1) = L on the L = {L} ring",
                       reason=f"not evaluated: no density of the grid has N(vmax+1) = L on the L = {L} ring")
    rc = paper.rho_c(vmax)
    exact = np.where(e["r"] % (vmax + 1) == 0, rc - rc**2, -(rc**2))
    dev = np.abs(e["g_mean"] - exact)
    ok = dev <= 3 * e["g_se"] + 1e-12
    reason = "" if ok.all() else (f"contradiction: g(r) deviates from the exact value by more than 3σ at "
                                  f"{int((~ok).sum())} of {len(ok)} r")
    return Outcome(f"{int(ok.sum())}/{len(ok)} r within 3σ, max |Δg| = {dev.max():.2g} (L = {L})", [ok.all()],
                   reason=reason)


def fmax_density(ctx: Context) -> Outcome:
    d = ctx.table(4)
    est = {key: _fmax(e, ctx.B) for key, e in d.groupby(["p", "q", "vmax"])}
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
    value = "; ".join(f"(p={p:g},q={q:g}) vmax={vm5}: {pm(*est[(p, q, vm5)][:2])}" for p, q in pqs)
    moved = [(q, vm) for vm in vms for q in qs[1:] if (ps[0], q, vm) in est
             and abs(est[(ps[0], q, vm)][0] - est[(ps[0], qs[0], vm)][0]) > est[(ps[0], q, vm)][2] + 1e-12]
    step = analysis.grid_step_at(d["rho"].unique(), 0.2)
    reason = (f"estimator: rho(f_max) is a parabola vertex on a grid of step {step:g}; "
              "its shifts with p are below 2σ or a step" if not moved else
              f"rule reading: at p = {ps[0]:g} overtaking moves rho(f_max) by more than a grid step at "
              f"{len(moved)} (q, vmax) (docs/model.md, \"Readings of rule II\")")
    return Outcome(value, [falls_v, all(falls_p) and falls_p != [], all(still_q) and still_q != []], reason=reason,
                   detail=
                   {"falls_v": falls_v, "falls_p": sum(falls_p), "n_p": len(falls_p), "still_q": sum(still_q),
                    "n_q": len(still_q)})


def _plateau_width(e: pd.DataFrame) -> float:
    """Width of the density interval where f stays within 5% of its maximum."""
    e = e.sort_values("rho")
    top = e["flow_mean"] >= 0.95 * e["flow_mean"].max()
    return float(e["rho"][top].max() - e["rho"][top].min())


def flow_vs_q(ctx: Context) -> Outcome:
    d = ctx.table(3)
    parts, notes, higher = [], [], []
    for p, dp in d.groupby("p"):
        qs = sorted(dp["q"].unique())
        fmax = {q: dp[dp["q"] == q].sort_values("flow_mean").iloc[-1] for q in qs}
        lower = [fmax[q]["flow_mean"] < fmax[qs[0]]["flow_mean"] - 3 * np.hypot(fmax[q]["flow_se"], fmax[qs[0]]["flow_se"])
                 for q in qs[1:]]
        grows = analysis.monotone_in(dp[dp["rho"] >= 0.5], "q", "flow", sigmas=2, net=True)
        w0, w1 = _plateau_width(dp[dp["q"] == qs[0]]), _plateau_width(dp[dp["q"] == qs[-1]])
        parts += [all(lower), all(grows), w1 > w0]
        higher += [q for q in qs[1:] if fmax[q]["flow_mean"] > fmax[qs[0]]["flow_mean"]]
        notes.append(f"p={p:g}: f_max(q=0)={fmax[qs[0]]['flow_mean']:.4f}, f_max(q={qs[-1]:g})="
                     f"{fmax[qs[-1]]['flow_mean']:.4f}; lower for {sum(lower)}/{len(lower)} q>0; "
                     f"f grows with q at {sum(grows)}/{len(grows)} rho≥0.5; width of f≥0.95 f_max: "
                     f"{w0:.2f} (q=0) vs {w1:.2f} (q={qs[-1]:g})")
    reason = ("rule reading: f_max rises above the NS value for q = " + ", ".join(f"{q:g}" for q in sorted(set(higher)))
              + " (under the headway reading: rigid platoons; docs/model.md, \"Readings of rule II\")" if higher else
              "contradiction: the flow does not behave as stated in the jammed regime")
    return Outcome("; ".join(notes), parts, reason=reason, data={"largest_q_flows": largest_q_flows(d)})


def largest_q_flows(fig3: pd.DataFrame) -> list[dict]:
    """Per p of Fig. 3: f_max at q = 0, f_max at the largest q, the rho there, and f at rho = 0.5
    for the largest q (the variants table quotes them)."""
    out = []
    for p, d in fig3.groupby("p"):
        q0, q1 = d[d["q"] == d["q"].min()], d[d["q"] == d["q"].max()]
        i = q1["flow_mean"].idxmax()
        half = q1.iloc[(q1["rho"] - 0.5).abs().argsort()[:1]]
        out.append({"p": float(p), "fmax_q0": float(q0["flow_mean"].max()), "fmax": float(q1.at[i, "flow_mean"]),
                    "rho_fmax": float(q1.at[i, "rho"]), "f_half": float(half["flow_mean"].iloc[0]),
                    "q": float(d["q"].max())})
    return out


def _S_above(d: pd.DataFrame, onsets: dict) -> pd.DataFrame:
    finite = [v for v in onsets.values() if np.isfinite(v)]
    return d[d["rho"] > max(finite)] if finite else d


def onsets(ctx: Context, d: pd.DataFrame, by: str, fraction) -> dict:
    """{value of by: (onset, se)} under one onset rule (a fraction of max S, or None: > sigmas SE)."""
    return analysis.onsets_by(d, by, fraction, B=ctx.B, sigmas=ctx.sigmas)


def rule_name(fraction) -> str:
    return f"{fraction:.0%} of max S" if fraction is not None else "first S > {sig:g}σ"


def success_vs_q(ctx: Context) -> Outcome:
    d = ctx.table(5)
    on = onsets(ctx, d, "q", ctx.fraction)
    parts, notes = [], []
    for q, e in d.groupby("q"):
        e = e.sort_values("rho")
        S = e["success_rate_mean"].fillna(0).to_numpy()
        k = int(np.nanargmax(S))
        step = analysis.grid_step_at(e["rho"], on[q][0])
        below = e[e["rho"] < on[q][0] - ZERO_STEPS * step]["success_rate_mean"].fillna(0)
        tail = float(below.max() / S[k]) if len(below) else 0.0
        # without an onset (S never below the fraction) "S = 0 below it" cannot hold
        parts += [bool(np.isfinite(on[q][0])) and tail <= ZERO_SHARE, 0 < k < len(e) - 1]
        notes.append(f"q={q:g}: onset {pm(*on[q])} (below it: S ≤ {tail:.2%} of max), max S = {S[k]:.3g} at "
                     f"rho = {e['rho'].iloc[k]:.3g}")
    order = analysis.monotone_in(_S_above(d, {q: v[0] for q, v in on.items()}), "q", "success_rate")
    parts.append(bool(order) and np.mean(order) >= 0.9)
    reason = "" if all(parts) else "contradiction: the low-density S, the maximum or the order in q is not as stated"
    return Outcome("; ".join(notes) + f"; S increasing in q at {sum(order)}/{len(order)} rho above the onsets",
                   parts, reason=reason)


def success_vs_p(ctx: Context) -> Outcome:
    d = ctx.table(6)
    on = onsets(ctx, d, "p", ctx.fraction)
    ps = sorted(on)
    steps = [directional(on[a][0] - on[b][0], np.hypot(on[a][1], on[b][1])) for a, b in zip(ps, ps[1:])]
    # falls: the onset at the smallest p lies above that at the largest, and no step rises
    falls = directional(on[ps[0]][0] - on[ps[-1]][0], np.hypot(on[ps[0]][1], on[ps[-1]][1]))
    if falls and any(x is False for x in steps):
        falls = False
    finite = [v[0] for v in on.values() if np.isfinite(v[0])]
    order = analysis.monotone_in(d[d["rho"] > (max(finite) if finite else 0)], "p", "success_rate", sign=-1)
    v = ", ".join(f"p={p:g}: {pm(*on[p])}" for p in ps)
    parts = [falls, bool(order) and np.mean(order) >= 0.9]
    loose = analysis.monotone_in(d[d["rho"] > (max(finite) if finite else 0)], "p", "success_rate", sign=-1, sigmas=2)
    reason = ""
    if not parts[1]:
        reason = (f"statistics: S decreases in p at {sum(loose)}/{len(loose)} densities within 2σ"
                  if loose and np.mean(loose) >= 0.9 else
                  f"contradiction: S rises with p beyond 2σ at {len(loose) - sum(loose)} densities") + "; "
    if parts[0] is False:
        reason += "contradiction: the onset does not fall with p (see the onset sensitivity table)"
    elif parts[0] is None:
        reason += "statistics: the onsets at the smallest and largest p differ by less than 3σ"
    reason = reason.rstrip("; ")
    return Outcome(f"onsets ({ctx.fraction:.0%} of max S) {v}; S decreasing in p at {sum(order)}/{len(order)} rho "
                   "above all onsets", parts, reason=reason, seeds=int(d["n_seeds"].min()))


def _m_markers(d7: pd.DataFrame) -> dict:
    """The rho where m first exceeds 10% of its maximum: a q-comparable marker of the transition."""
    out = {}
    for q, e in d7.groupby("q"):
        e = e.sort_values("rho")
        out[q] = float(e["rho"][e["order_parameter_mean"] > 0.1 * e["order_parameter_mean"].max()].iloc[0])
    return out


def agree_within_step(ctx: Context, d, on: dict) -> bool:
    vals = np.array([v[0] for v in on.values()], float)
    if not np.isfinite(vals).all():
        return False
    step = max(analysis.grid_step_at(e.sort_values("rho")["rho"], on[q][0]) for q, e in d.groupby("q"))
    return bool(np.ptp(vals) <= step + 1e-12)


def critical_density_q(ctx: Context) -> Outcome:
    d = ctx.table(5)
    on = onsets(ctx, d, "q", ctx.fraction)
    s_ok = agree_within_step(ctx, d, on)
    d7 = ctx.table(7)
    m_on = _m_markers(d7)
    mvals = np.array(list(m_on.values()))
    m_ok = bool(np.ptp(mvals) <= analysis.grid_step_at(d7["rho"].unique(), float(np.median(mvals))))
    fmax = {q: _fmax(e, ctx.B)[0] for q, e in d7.groupby("q")}
    others = [r for r in ONSET_RULES if r != ctx.fraction]
    holds = [rule_name(r).format(sig=ctx.sigmas) for r in others
             if agree_within_step(ctx, d, onsets(ctx, d, "q", r))]
    why = []
    if not s_ok:
        why.append(("estimator: the S onsets agree under " + ", ".join(holds)) if holds else
                   "contradiction: no onset rule of the sensitivity table makes the S onsets agree")
    if not m_ok:
        lo, hi = min(m_on, key=m_on.get), max(m_on, key=m_on.get)
        why.append(f"contradiction for the m marker: from {m_on[lo]:.3g} (q = {lo:g}) to {m_on[hi]:.3g} (q = {hi:g}), "
                   "beyond one grid step, while the S onsets " + ("agree" if s_ok else "differ"))
    reason = "; ".join(why)
    return Outcome("S onset (" + f"{ctx.fraction:.0%}" + " of max): " + ", ".join(f"q={q:g}: {pm(*v)}" for q, v in on.items())
                   + "; m > 10% of max from: " + ", ".join(f"q={q:g}: {v:.3g}" for q, v in m_on.items())
                   + "; rho(f_max), Fig. 7: " + ", ".join(f"q={q:g}: {v:.3g}" for q, v in fmax.items()),
                   [s_ok, m_ok], reason=reason)


def order_parameter(ctx: Context) -> Outcome:
    d = ctx.table(7)
    grows = []
    for rho, e in d[d["rho"] >= 0.5].groupby("rho"):
        e = e.sort_values("q")
        a, b = e.iloc[0], e.iloc[-1]
        grows.append(b["order_parameter_mean"] - a["order_parameter_mean"]
                     > 2 * np.hypot(a["order_parameter_se"], b["order_parameter_se"]))
    d8 = ctx.table(8).sort_values("rho")
    on = analysis.onset_fraction(d8["rho"], d8["success_rate_mean"], ctx.fraction)
    near = d8[(d8["rho"] >= on - 0.03) & (d8["rho"] <= on + 0.01)] if np.isfinite(on) else d8.iloc[:0]
    diff = (near["order_parameter_mean"] - near["success_rate_mean"]).abs()
    comb = np.hypot(near["order_parameter_se"], near["success_rate_se"])
    coincide = bool(len(near)) and bool((diff <= 3 * comb + 0.01).all())
    why = []
    if not coincide and len(near):
        i = diff.idxmax()
        why.append(f"contradiction: near the onset S and m differ by up to {diff[i]:.3g} (rho = {near.at[i, 'rho']:.3g}: "
                   f"S = {near.at[i, 'success_rate_mean']:.3g}, m = {near.at[i, 'order_parameter_mean']:.3g})")
    if not (bool(grows) and all(grows)):
        why.append("contradiction: m does not grow with q at every rho ≥ 0.5")
    return Outcome(f"m(q_max) − m(q=0) > 2σ at {sum(grows)}/{len(grows)} rho ≥ 0.5; near the S onset ({on:.3g}) "
                   f"max |m − S| = {diff.max() if len(diff) else float('nan'):.3g}",
                   [bool(grows) and all(grows), coincide], reason="; ".join(why))


def relaxation_deterministic(ctx: Context) -> Outcome:
    f = ctx.fit(9)
    new = f[f["protocol"] == "rho_c"].sort_values("L")
    old = f[f["protocol"] == "paper_grid"].sort_values("L")
    r = new.iloc[0]
    rc = paper.rho_c(int(r["vmax"]))
    at_rc = [abs(x - rc) <= st + 1e-12 for x, st in zip(new["rho_peak"], new["grid_step"])]
    z_ok = decide(r["z"] - float(paper.Z), r["z_se"])
    mu_ok = decide(r["mu"] - float(paper.MU), r["mu_se"])
    half = (r["z"] - 0.5) / r["z_se"], (1 / r["mu"] - 0.5) / (r["sigma_exponent_se"])
    value = (f"grid maximum at rho_c for {sum(at_rc)}/{len(at_rc)} L; at rho_c: z = {pm(r['z'], r['z_se'])} "
             f"(χ²/dof {r['z_chi2_red']:.2g}), mu = {pm(r['mu'], r['mu_se'])} (χ²/dof {r['sigma_chi2_red']:.2g}); "
             f"z − 1/2 = {half[0]:+.1f}σ, 1/mu − 1/2 = {half[1]:+.1f}σ")
    if "width_steps" in new:
        value += f"; the FWHM spans ≥ {new['width_steps'].min():.1f} grid steps at every L"
    if not old.empty:
        o = old.iloc[0]
        value += f"; paper's grid: z = {pm(o['z'], o['z_se'])}, mu = {pm(o['mu'], o['mu_se'])}"
    parts = [all(at_rc), z_ok, mu_ok]
    why = []
    if not all(at_rc):
        why.append("contradiction: the grid maximum of tau is not at rho_c for every L")
    for n, ok in (("z", z_ok), ("mu", mu_ok)):
        if ok is True:
            continue
        want = float(getattr(paper, n.upper()))
        dev = (r[n] - want) / r[f"{n}_se"]
        if not old.empty and decide(old.iloc[0][n] - want, old.iloc[0][f"{n}_se"]) is True:
            why.append(f"estimator: {n} = {r[n]:.3g} is {dev:+.1f}σ from the paper's {want:g}; the paper's apparent "
                       "protocol gives it (Fig. 9 protocols)")
        elif ok is None:
            why.append(f"statistics: {n} = {r[n]:.3g} is {dev:+.1f}σ from the paper's {want:g}, undecided")
        else:
            why.append(f"contradiction: {n} = {r[n]:.3g} is {dev:+.1f}σ from the paper's {want:g}, and the paper's "
                       "apparent protocol does not give it either (Fig. 9 protocols)")
    reason = "; ".join(why)
    return Outcome(value, parts, reason=reason, seeds=int(new["n_seeds"].min()))


def relaxation_with_overtaking(ctx: Context) -> Outcome:
    d = ctx.table(10)
    res = {}
    for q, e in d.groupby("q"):
        e = e.sort_values("rho").reset_index(drop=True)
        k = int(e["tau"].idxmax())
        j = int(e.iloc[k:]["tau"].idxmin())
        res[q] = (e.at[k, "tau"], e.at[k, "tau_se"], e.at[k, "rho"], e.at[j, "tau"], e.at[j, "tau_se"])
    qs = sorted(res)
    a, b = res[qs[0]], res[qs[-1]]
    sig = float(np.hypot(a[1], b[1]))
    larger = directional(b[0] - a[0], sig)
    negative = all(v[3] + 3 * v[4] < 0 for v in res.values())
    n = int(d["n_seeds"].min())
    reason = ""
    if larger is None:
        reason = f"statistics: the peak heights differ by {b[0] - a[0]:+.3g} ± {sig:.2g} (< 3σ) at {n} seeds"
    elif larger is False:
        reason = f"contradiction: the peak is lower with overtaking by {(a[0] - b[0]) / sig:.1f}σ"
    elif not negative:
        reason = "contradiction: tau does not turn negative above the peak by 3σ"
    return Outcome("; ".join(f"q={q:g}: tau_peak = {pm(v[0], v[1])} at rho = {v[2]:.3g}, "
                             f"min tau above = {pm(v[3], v[4])}" for q, v in res.items())
                   + f"; difference {b[0] - a[0]:+.3g} ± {sig:.2g} ({n} seeds)", [larger, negative], reason=reason,
                   seeds=n)


def _xi_rules(f12: pd.DataFrame, q: float) -> pd.DataFrame:
    return f12[np.isclose(f12["q"], q)]


def correlation_lengths(ctx: Context) -> Outcome:
    f = ctx.fit(12)
    parts, vals, est_qs, contra_qs = [], [], [], []
    for q, want in paper.XI.items():
        e = _xi_rules(f, q)
        if e.empty:
            continue
        lead = e[e["rule"] == "leading"].iloc[0]
        x, s = float(lead["xi"]), float(lead["xi_se"])
        ok = decide(x - float(want), s)
        parts.append(ok)
        tail = f", tail {lead['xi_tail']:.0f}" if lead["model"] in ("two", "first2") else ""
        fit = "first 2 windows" if lead["model"] == "first2" else f"χ²/dof {lead['chi2_red']:.2g}"
        vals.append(f"q={q:g}: {pm(x, s)}{tail} ({fit})")
        if ok is not True:
            # the fit ranges of the sensitivity table span the paper's value: the estimator decides
            lo, hi = (e["xi"] - 2 * e["xi_se"]).min(), (e["xi"] + 2 * e["xi_se"]).max()
            (est_qs if lo <= float(want) <= hi else contra_qs).append(f"{q:g} ({lo:.3g}–{hi:.3g})")
    reason = []
    if est_qs:
        reason.append("estimator: the fit ranges of the sensitivity table span the paper's xi for q = "
                      + ", ".join(est_qs))
    if contra_qs:
        reason.append("contradiction: every fit range of the sensitivity table misses the paper's xi for q = "
                      + ", ".join(contra_qs))
    return Outcome("; ".join(vals), parts, {"met": sum(p is True for p in parts), "n": len(parts)},
                   reason="; ".join(reason))


def correlation_length_max(ctx: Context) -> Outcome:
    f13 = ctx.fit(13)
    r13 = f13.iloc[0]
    step = analysis.grid_step_at(ctx.table(13)["rho"].unique(), ctx.rho_corr)
    parts = [bool(np.isfinite(r13["rho_at_max"]) and abs(r13["rho_at_max"] - ctx.rho_corr) <= step + 1e-9)]
    f14 = ctx.fit(14).sort_values("q")
    part = f14[f14["q"] > 0]
    if not part["xi_max"].notna().any():
        return Outcome(f"xi(rho) max at rho = {r13['rho_at_max']:.4g}; xi_max(q) not measurable", parts + [False, False],
                       reason="estimator: no correlation length could be fitted for q > 0")
    i = part["xi_max"].idxmin()
    qmin, xmin, smin = f14.at[i, "q"], f14.at[i, "xi_max"], f14.at[i, "xi_max_se"]
    qstep = float(np.median(np.diff(f14["q"].to_numpy()))) if len(f14) > 1 else 0.1
    parts += [bool(abs(qmin - float(paper.Q_C)) <= qstep + 1e-9 and qmin < f14["q"].max()),
              decide(xmin - float(paper.XI_MAX_MIN), smin)]
    reason = ""
    if not all(p is True for p in parts):
        reason = ("estimator: xi_max comes from the leading-regime fit at every rho (its sensitivity to the fit "
                  "range is in the correlation-length table)" if parts[0] else
                  "contradiction: xi(rho) does not peak at rho_c")
    return Outcome(f"xi(rho) max at rho = {r13['rho_at_max']:.4g} (xi = {pm(r13['xi_max'], r13['xi_max_se'])}); "
                   f"min of xi_max(q) = {pm(xmin, smin)} at q = {qmin:g}", parts, reason=reason)
