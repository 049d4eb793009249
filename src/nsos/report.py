"""The reproduction report: each claim of the paper, the reproduced value with its uncertainty,
and a verdict computed from the tables by the stated criterion (never written by hand).

A claim is data (:class:`Claim`: number, text, figure, paper value, criterion, check function);
the checks are short and use the shared measures of ``nsos.analysis``.  Verdicts: "reproduced"
(every part of the claim meets its criterion), "partly" (some parts do, some are contradicted),
"not reproduced" (none does), "unresolved at n seeds" (no part is contradicted, but some cannot be
decided at the sigma reached with n seeds: a part is then None).  Differences are judged in units
of the combined standard error sigma.  Every claim not reproduced carries a computed reason: the
estimator (with its sensitivity table below the claims), the reading of the rules, statistics, or
a contradiction with the paper.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from . import analysis, paper, provenance
from .figures import fig_name, select

OK, PARTLY, NOT, UNRESOLVED = "reproduced", "partly", "not reproduced", "unresolved"
KINDS = (OK, PARTLY, NOT, UNRESOLVED)

#: the config keys the report reads (its rule's params: nothing else reruns it)
REPORT_KEYS = ("L", "vmax", "steps", "discard", "seeds", "figures.fig09.L", "figures.fig12.rho", "onset_sigmas",
               "onset_fraction", "bootstrap")

#: the onset rules of the sensitivity table (fractions of the maximum of S; None = the first rho
#: with S above onset_sigmas standard errors, the rule before)
ONSET_RULES = (0.05, 0.1, 0.2, 0.5, None)
#: "S = 0 below the onset" as a reader of the figure sees it: more than ZERO_STEPS grid steps below
#: the onset (below the rise itself) S stays under ZERO_SHARE of its maximum (invisible on the
#: figure's linear scale)
ZERO_SHARE, ZERO_STEPS = 0.01, 2


def decide(diff: float, se: float, agree: float = 2.0, contradict: float = 3.0):
    """A quantitative part: True when |diff| <= agree sigma, False beyond contradict sigma, None
    (undecided at this sigma) in between; False when diff is not finite."""
    if not np.isfinite(diff):
        return False
    if not np.isfinite(se) or se <= 0:
        return bool(abs(diff) <= 1e-12)
    z = abs(diff) / se
    return True if z <= agree else (False if z > contradict else None)


def directional(delta: float, se: float, k: float = 3.0):
    """A directional part ("A exceeds B"): True when delta > k sigma, False when delta < -k sigma,
    None (undecided) in between."""
    if not np.isfinite(delta):
        return False
    if delta > k * se:
        return True
    return False if delta < -k * se else None


def report_config(config: dict) -> dict:
    return select(config, REPORT_KEYS)


@dataclass
class Context:
    """What a check sees: the figure tables, the report's config keys, the onset σ multiplier and
    the bootstrap size."""

    tables: Path
    analysis: Path
    config: dict
    _read: dict = field(default_factory=dict, repr=False)  # each file read once; checks get copies

    @property
    def sigmas(self) -> float:
        return float(self.config["onset_sigmas"])

    @property
    def B(self) -> int:
        return int(self.config["bootstrap"])

    @property
    def fraction(self) -> float:
        return float(self.config["onset_fraction"])

    @property
    def rho_corr(self) -> float:
        """The density of the correlation study (the paper's rho_c = 0.1666), from the config."""
        return float(self.config["figures"]["fig12"]["rho"])

    def _csv(self, path: Path) -> pd.DataFrame:
        if path not in self._read:
            self._read[path] = pd.read_csv(path)
        return self._read[path].copy()

    def table(self, n: int) -> pd.DataFrame:
        return self._csv(self.tables / f"{fig_name(n)}.csv")

    def fit(self, n: int) -> pd.DataFrame:
        return self._csv(self.analysis / f"{fig_name(n)}_fit.csv")

    def words(self) -> dict:
        """Values the claim and criterion texts may name as {placeholders}."""
        return {"sig": self.sigmas, "rho_corr": format(self.rho_corr, "g"), "frac": f"{self.fraction:.0%}",
                "zero": f"{ZERO_SHARE:.0%}"}


@dataclass
class Outcome:
    """A check's result: the reproduced value (text), the parts of the claim (True = met), the
    numbers its criterion text names, and a note that replaces the criterion where given."""

    value: str
    parts: list
    detail: dict = field(default_factory=dict)
    note: str | None = None
    reason: str = ""  # why, where the claim is not reproduced (computed by the check)
    seeds: int = 0  # seeds behind the undecided parts (for "unresolved at n seeds")


@dataclass(frozen=True)
class Claim:
    number: int
    text: str
    figure: str
    paper: str
    criterion: str
    check: Callable[[Context], Outcome]


@dataclass
class Row:
    """One evaluated claim, as printed."""

    number: int
    claim: str
    figure: str
    paper: str
    value: str
    verdict: str
    note: str
    reason: str = ""


def verdict(parts: list, seeds: int = 0) -> str:
    """OK / PARTLY / NOT from the parts met (True) and contradicted (False); "unresolved at n seeds"
    when none is contradicted and some are undecided (None)."""
    parts = [None if p is None else bool(p) for p in parts]
    if parts and all(p is True for p in parts):
        return OK
    if any(p is False for p in parts):
        return PARTLY if any(p is True for p in parts) else NOT
    if not parts:
        return NOT
    return f"{UNRESOLVED} at {seeds} seeds" if seeds else UNRESOLVED


def kind_of(v: str) -> str:
    return UNRESOLVED if v.startswith(UNRESOLVED) else v


def _pm(x, s, nd=3) -> str:
    """"x ± s" (the spread of identical deterministic runs is exactly 0: ``analysis.spread``)."""
    if not np.isfinite(x):
        return "n/a"
    return f"{x:.{nd}g} ± {s:.2g}" if np.isfinite(s) else f"{x:.{nd}g}"


def _fmax(e: pd.DataFrame, B: int):
    e = e.sort_values("rho")
    return analysis.flow_max_density_se(e["rho"], e["flow_mean"], e["flow_se"], B)


# --- the checks --------------------------------------------------------------------------------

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
    return Outcome(value, [ok.mean() == 1.0] + [r[2] for r in rc])


def exact_g(ctx: Context) -> Outcome:
    d = ctx.table(11)
    d = d[(d["p"] == 0) & (d["q"] == 0)]
    vmax = int(d["vmax"].iloc[0])
    L = int(d["L"].iloc[0])
    e = d[d["N"] * (vmax + 1) == L]
    if e.empty:
        return Outcome("n/a", [], note=f"no density with N(vmax+1) = L on the L = {L} ring")
    rc = paper.rho_c(vmax)
    exact = np.where(e["r"] % (vmax + 1) == 0, rc - rc**2, -(rc**2))
    dev = np.abs(e["g_mean"] - exact)
    ok = dev <= 3 * e["g_se"] + 1e-12
    return Outcome(f"{int(ok.sum())}/{len(ok)} r within 3σ, max |Δg| = {dev.max():.2g} (L = {L})", [ok.all()])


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
    value = "; ".join(f"(p={p:g},q={q:g}) vmax={vm5}: {_pm(*est[(p, q, vm5)][:2])}" for p, q in pqs)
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
    return Outcome("; ".join(notes), parts, reason=reason)


def _S_above(d: pd.DataFrame, onsets: dict) -> pd.DataFrame:
    finite = [v for v in onsets.values() if np.isfinite(v)]
    return d[d["rho"] > max(finite)] if finite else d


def _onsets(ctx: Context, d: pd.DataFrame, by: str, fraction) -> dict:
    """{value of by: (onset, se)} under one onset rule (a fraction of max S, or None: > sigmas SE)."""
    out = {}
    for v, e in d.groupby(by):
        e = e.sort_values("rho")
        if fraction is None:
            out[v] = (analysis.onset_density(e["rho"], e["success_rate_mean"], e["success_rate_se"], ctx.sigmas),
                      np.nan)
        else:
            out[v] = analysis.onset_fraction_se(e["rho"], e["success_rate_mean"], e["success_rate_se"], fraction,
                                                ctx.B)
    return out


def _rule_name(fraction) -> str:
    return f"{fraction:.0%} of max S" if fraction is not None else "first S > {sig:g}σ"


def success_vs_q(ctx: Context) -> Outcome:
    d = ctx.table(5)
    on = _onsets(ctx, d, "q", ctx.fraction)
    parts, notes = [], []
    for q, e in d.groupby("q"):
        e = e.sort_values("rho")
        S = e["success_rate_mean"].fillna(0).to_numpy()
        k = int(np.nanargmax(S))
        step = analysis.grid_step_at(e["rho"], on[q][0])
        below = e[e["rho"] < on[q][0] - ZERO_STEPS * step]["success_rate_mean"].fillna(0)
        tail = float(below.max() / S[k]) if len(below) else 0.0
        parts += [tail <= ZERO_SHARE, 0 < k < len(e) - 1]
        notes.append(f"q={q:g}: onset {_pm(*on[q])} (below it: S ≤ {tail:.2%} of max), max S = {S[k]:.3g} at "
                     f"rho = {e['rho'].iloc[k]:.3g}")
    order = analysis.monotone_in(_S_above(d, {q: v[0] for q, v in on.items()}), "q", "success_rate")
    parts.append(bool(order) and np.mean(order) >= 0.9)
    reason = "" if all(parts) else "contradiction: the low-density S, the maximum or the order in q is not as stated"
    return Outcome("; ".join(notes) + f"; S increasing in q at {sum(order)}/{len(order)} rho above the onsets",
                   parts, reason=reason)


def success_vs_p(ctx: Context) -> Outcome:
    d = ctx.table(6)
    on = _onsets(ctx, d, "p", ctx.fraction)
    ps = sorted(on)
    steps = [directional(on[a][0] - on[b][0], np.hypot(on[a][1], on[b][1])) for a, b in zip(ps, ps[1:])]
    # falls: the onset at the smallest p lies above that at the largest, and no step rises
    falls = directional(on[ps[0]][0] - on[ps[-1]][0], np.hypot(on[ps[0]][1], on[ps[-1]][1]))
    if falls and any(x is False for x in steps):
        falls = False
    finite = [v[0] for v in on.values() if np.isfinite(v[0])]
    order = analysis.monotone_in(d[d["rho"] > (max(finite) if finite else 0)], "p", "success_rate", sign=-1)
    v = ", ".join(f"p={p:g}: {_pm(*on[p])}" for p in ps)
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


def _agree_within_step(ctx: Context, d, on: dict) -> bool:
    vals = np.array([v[0] for v in on.values()], float)
    if not np.isfinite(vals).all():
        return False
    step = max(analysis.grid_step_at(e.sort_values("rho")["rho"], on[q][0]) for q, e in d.groupby("q"))
    return bool(np.ptp(vals) <= step + 1e-12)


def critical_density_q(ctx: Context) -> Outcome:
    d = ctx.table(5)
    on = _onsets(ctx, d, "q", ctx.fraction)
    s_ok = _agree_within_step(ctx, d, on)
    d7 = ctx.table(7)
    m_on = _m_markers(d7)
    mvals = np.array(list(m_on.values()))
    m_ok = bool(np.ptp(mvals) <= analysis.grid_step_at(d7["rho"].unique(), float(np.median(mvals))))
    fmax = {q: _fmax(e, ctx.B)[0] for q, e in d7.groupby("q")}
    others = [r for r in ONSET_RULES if r != ctx.fraction]
    holds = [_rule_name(r).format(sig=ctx.sigmas) for r in others
             if _agree_within_step(ctx, d, _onsets(ctx, d, "q", r))]
    why = []
    if not s_ok:
        why.append(("estimator: the S onsets agree under " + ", ".join(holds)) if holds else
                   "contradiction: no onset rule of the sensitivity table makes the S onsets agree")
    if not m_ok:
        lo, hi = min(m_on, key=m_on.get), max(m_on, key=m_on.get)
        why.append(f"contradiction for the m marker: from {m_on[lo]:.3g} (q = {lo:g}) to {m_on[hi]:.3g} (q = {hi:g}), "
                   "beyond one grid step, while the S onsets " + ("agree" if s_ok else "differ"))
    reason = "; ".join(why)
    return Outcome("S onset (" + f"{ctx.fraction:.0%}" + " of max): " + ", ".join(f"q={q:g}: {_pm(*v)}" for q, v in on.items())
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
    value = (f"grid maximum at rho_c for {sum(at_rc)}/{len(at_rc)} L; at rho_c: z = {_pm(r['z'], r['z_se'])} "
             f"(χ²/dof {r['z_chi2_red']:.2g}), mu = {_pm(r['mu'], r['mu_se'])} (χ²/dof {r['sigma_chi2_red']:.2g}); "
             f"z − 1/2 = {half[0]:+.1f}σ, 1/mu − 1/2 = {half[1]:+.1f}σ")
    if "width_steps" in new:
        value += f"; the FWHM spans ≥ {new['width_steps'].min():.1f} grid steps at every L"
    if not old.empty:
        o = old.iloc[0]
        value += f"; paper's grid: z = {_pm(o['z'], o['z_se'])}, mu = {_pm(o['mu'], o['mu_se'])}"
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
    return Outcome("; ".join(f"q={q:g}: tau_peak = {_pm(v[0], v[1])} at rho = {v[2]:.3g}, "
                             f"min tau above = {_pm(v[3], v[4])}" for q, v in res.items())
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
        vals.append(f"q={q:g}: {_pm(x, s)}{tail} ({fit})")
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
    return Outcome(f"xi(rho) max at rho = {r13['rho_at_max']:.4g} (xi = {_pm(r13['xi_max'], r13['xi_max_se'])}); "
                   f"min of xi_max(q) = {_pm(xmin, smin)} at q = {qmin:g}", parts, reason=reason)


# --- sensitivity tables (printed below the claims; the reasons point at them) ---------------------

def onset_sensitivity(ctx: Context) -> list[str]:
    d5, d6 = ctx.table(5), ctx.table(6)
    qs, ps = sorted(d5["q"].unique()), sorted(d6["p"].unique())
    head = ("| onset rule | " + " | ".join(f"Fig. 5 q={q:g}" for q in qs) + " | "
            + " | ".join(f"Fig. 6 p={p:g}" for p in ps) + " | claim 7: S onsets within a grid step |")
    out = ["### Onsets of S (claims 5–8)", "", head, "|" + " --- |" * (len(qs) + len(ps) + 2)]
    for r in ONSET_RULES:
        o5, o6 = _onsets(ctx, d5, "q", r), _onsets(ctx, d6, "p", r)
        mark = " (used)" if r == ctx.fraction else ""
        out.append(f"| {_rule_name(r).format(sig=ctx.sigmas)}{mark} | " + " | ".join(_pm(*o5[q]) for q in qs) + " | "
                   + " | ".join(_pm(*o6[p]) for p in ps) + f" | {'yes' if _agree_within_step(ctx, d5, o5) else 'no'} |")
    return out + [""]


def xi_sensitivity(ctx: Context) -> list[str]:
    f = ctx.fit(12)
    rules = ["leading", "all"] + [f"K{k}" for k in analysis.SENSITIVITY_K]
    names = {"leading": "leading regime (used)", "all": "one exponential, all windows > noise (before)"}
    qs = sorted(f["q"].unique())
    out = [f"### Correlation length at rho = {ctx.rho_corr:g} by fit range (claims 11, 12)", "",
           "| fit | " + " | ".join(f"q={q:g}" for q in qs) + " |", "|" + " --- |" * (len(qs) + 1)]
    for rule in rules:
        cells = []
        for q in qs:
            e = f[np.isclose(f["q"], q) & (f["rule"] == rule)]
            if e.empty:
                cells.append("n/a")
                continue
            x = e.iloc[0]
            chi = f" (χ²/dof {x['chi2_red']:.2g})" if np.isfinite(x["chi2_red"]) else ""
            cells.append(_pm(x["xi"], x["xi_se"]) + chi)
        out.append(f"| {names.get(rule, 'first ' + rule[1:] + ' windows')} | " + " | ".join(cells) + " |")
    out.append("| paper | " + " | ".join(str(paper.XI.get(q, "—")) for q in qs) + " |")
    return out + [""]


def relaxation_sensitivity(ctx: Context) -> list[str]:
    f = ctx.fit(9)
    out = ["### Fig. 9 protocols (claim 9)", "",
           "| protocol | rings L | seeds | tau_m | FWHM sigma | z | mu |", "| --- | --- | --- | --- | --- | --- | --- |"]
    names = {"rho_c": "tau(rho_c) on L-scaled grids (used)", "paper_grid": "parabola vertex on the paper's grid"}
    for proto, e in f.groupby("protocol", sort=False):
        e = e.sort_values("L")
        r = e.iloc[0]
        out.append(f"| {names.get(proto, proto)} | {', '.join(str(int(x)) for x in e['L'])} | {int(r['n_seeds'])} | "
                   + ", ".join(f"{x:.1f}" for x in e["tau_m"]) + " | " + ", ".join(f"{x:.4f}" for x in e["sigma"])
                   + f" | {_pm(r['z'], r['z_se'])} (χ²/dof {r['z_chi2_red']:.2g}) | {_pm(r['mu'], r['mu_se'])} "
                   f"(χ²/dof {r['sigma_chi2_red']:.2g}) |")
    out.append(f"| paper | | | | | {paper.Z} | {paper.MU} |")
    return out + [""]


SENSITIVITY = (onset_sensitivity, xi_sensitivity, relaxation_sensitivity)


# --- the claims ---------------------------------------------------------------------------------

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


def evaluate(claim: Claim, ctx: Context) -> Row:
    words = ctx.words()
    text, paper_value = claim.text.format(**words), claim.paper.format(**words)
    try:
        out = claim.check(ctx)
    except Exception as e:  # a claim that cannot be evaluated is reported, not hidden
        return Row(claim.number, text, claim.figure, paper_value, "n/a", NOT,
                   f"could not be evaluated: {type(e).__name__}: {e}")
    note = out.note if out.note is not None else claim.criterion.format(**words, **out.detail)
    v = verdict(out.parts, out.seeds)
    reason = out.reason.format(**words) if v != OK else ""
    if v != OK and not reason:
        reason = "not stated by the check"
    return Row(claim.number, text, claim.figure, paper_value, out.value, v, note, reason)


def build(tables_dir, analysis_dir, config: dict, claims=CLAIMS) -> list[Row]:
    ctx = Context(Path(tables_dir), Path(analysis_dir), config)
    return [evaluate(c, ctx) for c in claims]


def document(tables_dir, analysis_dir, config: dict, record: dict | None = None) -> tuple[list[Row], str]:
    """The evaluated claims and the whole report (claims, summary, sensitivity tables)."""
    rows = build(tables_dir, analysis_dir, config)
    return rows, markdown(rows, config, record, sensitivity(tables_dir, analysis_dir, config))


def sensitivity(tables_dir, analysis_dir, config: dict) -> list[str]:
    """The sensitivity tables the reasons point at (markdown lines); a table that cannot be built
    (a reduced config without its inputs) says so instead."""
    ctx = Context(Path(tables_dir), Path(analysis_dir), config)
    out = ["## Sensitivity tables", ""]
    for fn in SENSITIVITY:
        try:
            out += fn(ctx)
        except Exception as e:  # reported, not hidden
            out += [f"({fn.__name__} could not be built: {type(e).__name__}: {e})", ""]
    return out


def markdown(rows: list[Row], config: dict, record: dict | None = None, extra: list[str] | None = None) -> str:
    """The report; ``record`` (nsos.provenance) of the simulation run is stated in its first lines."""
    c = config
    head = ["# Reproduction report: Su et al., EPJ B 89 (2016), arXiv:1506.04990", ""]
    if record is not None:
        head += [f"{provenance.REPORT_PREFIX}{provenance.stamp(record)} (the simulation run behind the tables: "
                 "`results/tables/provenance.json`).", ""]
    head += [
        f"Configuration: L = {c['L']}, vmax = {c['vmax']}, {c['steps']} steps ({c['steps'] - c['discard']} sampled), "
        f"{c['seeds']} seeds per point; Fig. 9 ring lengths {c['figures']['fig09']['L']}. Generated by the workflow "
        "from `results/tables/` — every verdict below is computed by the criterion in its note "
        "(src/nsos/report.py). σ is the standard error over seeds (bootstrap for fitted quantities).",
        "",
        "The rules follow docs/model.md (rule II read with the headway); choices the paper leaves open are listed "
        "in docs/figures.md.",
        "",
        "Where a claim is not reproduced, **why** says whether the estimator (see its sensitivity table below), "
        "the reading of the rules, the statistics or a contradiction with the paper decides it.",
        "",
        "| # | claim | figure | paper | reproduced | verdict | criterion / note |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    body = [f"| {k.number} | {k.claim} | {k.figure} | {k.paper} | {k.value} | **{k.verdict}** | "
            + (f"**why:** {k.reason}. " if k.reason else "") + f"{k.note} |" for k in rows]
    counts = {v: sum(kind_of(k.verdict) == v for k in rows) for v in KINDS}
    tail = ["", f"Summary: {counts[OK]} reproduced, {counts[PARTLY]} partly, {counts[NOT]} not reproduced, "
                f"{counts[UNRESOLVED]} unresolved of {len(rows)} claims.", ""]
    return "\n".join(head + body + tail + (extra or []))


# --- the README's verdict table (kept in step with docs/reproduction.md by `make docs-figures`) ----

README_START, README_END = "<!-- verdicts: generated from docs/reproduction.md -->", "<!-- /verdicts -->"


def verdict_table(report_md: str) -> str:
    """The claims of a report as a short table: number, claim, figure, verdict."""
    rows = ["| # | claim of the paper | figure | verdict |", "| --- | --- | --- | --- |"]
    for line in report_md.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split(" | ")]
        if len(cells) == 7 and cells[0].isdigit():
            rows.append(f"| {cells[0]} | {cells[1]} | {cells[2]} | {cells[5]} |")
    summary = next((line for line in report_md.splitlines() if line.startswith("Summary: ")), "")
    return "\n".join(rows + ["", summary])


def update_readme(readme_path, report_path) -> bool:
    """Replace the README's verdict block by the table of the report; True if it changed."""
    readme = Path(readme_path).read_text()
    a, b = readme.index(README_START) + len(README_START), readme.index(README_END)
    new = readme[:a] + "\n" + verdict_table(Path(report_path).read_text()) + "\n" + readme[b:]
    Path(readme_path).write_text(new)
    return new != readme


# --- the claims under each reading of rule 2(II) (the `variants` target) ---------------------------

def claim_rows(report_md: str) -> dict:
    """{claim number: (claim, value, verdict)} from a report's table."""
    out = {}
    for line in report_md.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split(" | ")]
        if len(cells) == 7 and cells[0].isdigit():
            out[int(cells[0])] = (cells[1], cells[4], cells[5].strip("*"))
    return out


def _key_number(value: str, k: int = 0, width: int = 90) -> str:
    """The k-th '; '-separated part of a reproduced value, shortened."""
    parts = value.split("; ")
    first = parts[min(k, len(parts) - 1)]
    return first if len(first) <= width else first[: width - 1] + "…"


def _differing_part(values: list[str]) -> int:
    """The first '; '-part in which the readings' values differ (0 if they never do)."""
    split = [v.split("; ") for v in values]
    for k in range(min(len(x) for x in split)):
        if len({x[k] for x in split}) > 1:
            return k
    return 0


def q1_flows(fig3: pd.DataFrame) -> dict:
    """Per p of Fig. 3: (f_max at q = 0, f_max at the largest q, rho there, f at rho = 0.5 for the largest q)."""
    out = {}
    for p, d in fig3.groupby("p"):
        q0, q1 = d[d["q"] == d["q"].min()], d[d["q"] == d["q"].max()]
        i = q1["flow_mean"].idxmax()
        half = q1.iloc[(q1["rho"] - 0.5).abs().argsort()[:1]]
        out[float(p)] = (float(q0["flow_mean"].max()), float(q1.at[i, "flow_mean"]), float(q1.at[i, "rho"]),
                         float(half["flow_mean"].iloc[0]), float(d["q"].max()))
    return out


def variants_markdown(reports: dict, flows: dict) -> str:
    """results/variants.md: the 12 claims x the readings of rule 2(II) (``reports``: reading -> path
    of its report), each cell the computed verdict and the key number, then the q = 1 flows of Fig. 3
    (``flows``: reading -> Fig. 3 table)."""
    rows = {r: claim_rows(Path(p).read_text()) for r, p in reports.items()}
    rules = list(reports)
    first = rows[rules[0]]
    out = ["# The paper's claims under each reading of rule 2(II)", "",
           "Generated by `snakemake -j2 variants` from the reports of each reading (`results/reproduction.md` for "
           f"the default, `results/variants/<rule>/reproduction.md` for the others); readings: {', '.join(rules)} "
           "(docs/model.md, \"Readings of rule II\").  Each cell: the computed verdict, then the first part of the "
           "reproduced value in which the readings differ.", "",
           "| # | claim | " + " | ".join(rules) + " |", "|" + " --- |" * (len(rules) + 2)]
    for n in sorted(first):
        got = [rows[r].get(n, ("", "n/a", "n/a")) for r in rules]
        k = _differing_part([value for _, value, _ in got])
        cells = [f"**{v}** — {_key_number(value, k)}" for _, value, v in got]
        out.append(f"| {n} | {first[n][0]} | " + " | ".join(cells) + " |")
    counts = []
    for r in rules:
        kinds = [kind_of(rows[r][n][2]) for n in rows[r]]
        counts.append(f"{r}: " + ", ".join(f"{sum(k == v for k in kinds)} {v}" for v in KINDS))
    out += ["", "Summary: " + "; ".join(counts) + ".", "", "## The flow at the largest q (Fig. 3)", "",
            "| reading | p | f_max at q = 0 | f_max at the largest q | at rho | f(rho = 0.5) at the largest q |",
            "| --- | --- | --- | --- | --- | --- |"]
    for r in rules:
        for p, (f0, f1, rho1, fh, qmax) in sorted(q1_flows(flows[r]).items()):
            out.append(f"| {r} | {p:g} | {f0:.4f} | {f1:.4f} (q = {qmax:g}) | {rho1:.3g} | {fh:.4f} |")
    return "\n".join(out + [""])
