"""The reproduction report: each claim of the paper, the reproduced value with its uncertainty,
and a verdict computed from the tables by the stated criterion (never written by hand).

A claim is data (:class:`Claim`: number, text, figure, paper value, criterion, check function);
the checks are short and use the shared measures of ``nsos.analysis``.  Verdicts: "reproduced"
(every part of the claim meets its criterion), "partly" (some parts do), "not reproduced" (none
does).  Differences are judged in units of the combined standard error sigma.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from . import analysis, paper, provenance
from .figures import fig_name, select

OK, PARTLY, NOT = "reproduced", "partly", "not reproduced"

#: the config keys the report reads (its rule's params: nothing else reruns it)
REPORT_KEYS = ("L", "vmax", "steps", "discard", "seeds", "figures.fig09.L", "figures.fig12.rho", "onset_sigmas",
               "bootstrap")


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
        return {"sig": self.sigmas, "rho_corr": format(self.rho_corr, "g")}


@dataclass
class Outcome:
    """A check's result: the reproduced value (text), the parts of the claim (True = met), the
    numbers its criterion text names, and a note that replaces the criterion where given."""

    value: str
    parts: list
    detail: dict = field(default_factory=dict)
    note: str | None = None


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


def verdict(parts: list) -> str:
    parts = [bool(p) for p in parts]
    if parts and all(parts):
        return OK
    return PARTLY if any(parts) else NOT


def _pm(x, s, nd=3) -> str:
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
    return Outcome(value, [falls_v, all(falls_p) and falls_p != [], all(still_q) and still_q != []],
                   {"falls_v": falls_v, "falls_p": sum(falls_p), "n_p": len(falls_p), "still_q": sum(still_q),
                    "n_q": len(still_q)})


def _plateau_width(e: pd.DataFrame) -> float:
    """Width of the density interval where f stays within 5% of its maximum."""
    e = e.sort_values("rho")
    top = e["flow_mean"] >= 0.95 * e["flow_mean"].max()
    return float(e["rho"][top].max() - e["rho"][top].min())


def flow_vs_q(ctx: Context) -> Outcome:
    d = ctx.table(3)
    parts, notes = [], []
    for p, dp in d.groupby("p"):
        qs = sorted(dp["q"].unique())
        fmax = {q: dp[dp["q"] == q].sort_values("flow_mean").iloc[-1] for q in qs}
        lower = [fmax[q]["flow_mean"] < fmax[qs[0]]["flow_mean"] - 3 * np.hypot(fmax[q]["flow_se"], fmax[qs[0]]["flow_se"])
                 for q in qs[1:]]
        grows = analysis.monotone_in(dp[dp["rho"] >= 0.5], "q", "flow", sigmas=2, net=True)
        w0, w1 = _plateau_width(dp[dp["q"] == qs[0]]), _plateau_width(dp[dp["q"] == qs[-1]])
        parts += [all(lower), all(grows), w1 > w0]
        notes.append(f"p={p:g}: f_max(q=0)={fmax[qs[0]]['flow_mean']:.4f}, f_max(q={qs[-1]:g})="
                     f"{fmax[qs[-1]]['flow_mean']:.4f}; lower for {sum(lower)}/{len(lower)} q>0; "
                     f"f grows with q at {sum(grows)}/{len(grows)} rho≥0.5; width of f≥0.95 f_max: "
                     f"{w0:.2f} (q=0) vs {w1:.2f} (q={qs[-1]:g})")
    return Outcome("; ".join(notes), parts)


def _S_above(d: pd.DataFrame, onsets: dict) -> pd.DataFrame:
    finite = [v for v in onsets.values() if np.isfinite(v)]
    return d[d["rho"] > max(finite)] if finite else d


def success_vs_q(ctx: Context) -> Outcome:
    d = ctx.table(5)
    onsets = analysis.onsets_by(d, "q", ctx.sigmas)
    parts, notes = [], []
    for q, e in d.groupby("q"):
        e = e.sort_values("rho")
        on = onsets[q]
        zero_below = bool((e[e["rho"] < on]["success_rate_mean"] == 0).all()) if np.isfinite(on) else False
        k = int(np.nanargmax(e["success_rate_mean"].to_numpy()))
        parts += [zero_below, 0 < k < len(e) - 1]
        notes.append(f"q={q:g}: onset {on:.3g}, max S={e['success_rate_mean'].iloc[k]:.3g} at rho={e['rho'].iloc[k]:.3g}")
    order = analysis.monotone_in(_S_above(d, onsets), "q", "success_rate")
    parts.append(bool(order) and np.mean(order) >= 0.9)
    return Outcome("; ".join(notes) + f"; S increasing in q at {sum(order)}/{len(order)} rho above onset", parts)


def success_vs_p(ctx: Context) -> Outcome:
    d = ctx.table(6)
    on = analysis.onsets_by(d, "p", ctx.sigmas)
    ps = sorted(on)
    falls = all(on[a] >= on[b] for a, b in zip(ps, ps[1:])) and on[ps[0]] > on[ps[-1]]
    finite = [v for v in on.values() if np.isfinite(v)]
    order = analysis.monotone_in(d[d["rho"] > (max(finite) if finite else 0)], "p", "success_rate", sign=-1)
    v = ", ".join(f"p={p:g}: {on[p]:.3g}" for p in ps)
    return Outcome(f"onsets {v}; S decreasing in p at {sum(order)}/{len(order)} rho above all onsets",
                   [falls, bool(order) and np.mean(order) >= 0.9])


def critical_density_q(ctx: Context) -> Outcome:
    d = ctx.table(5)
    on = analysis.onsets_by(d, "q", ctx.sigmas)
    steps = [analysis.grid_step_at(e.sort_values("rho")["rho"], on[q]) for q, e in d.groupby("q")]
    vals = np.array(list(on.values()), float)
    spread = np.nanmax(vals) - np.nanmin(vals) if np.isfinite(vals).any() else np.nan
    step = np.nanmax(steps) if steps else np.nan
    d7 = ctx.table(7)
    m_on = {}
    for q, e in d7.groupby("q"):
        e = e.sort_values("rho")
        # the rho where m first exceeds 10% of its maximum: a q-comparable marker of the transition
        m_on[q] = float(e["rho"][e["order_parameter_mean"] > 0.1 * e["order_parameter_mean"].max()].iloc[0])
    mvals = np.array(list(m_on.values()))
    mstep = analysis.grid_step_at(d7["rho"].unique(), float(np.median(mvals)))
    return Outcome("S onset: " + ", ".join(f"q={q:g}: {v:.3g}" for q, v in on.items())
                   + "; m > 10% of max from: " + ", ".join(f"q={q:g}: {v:.3g}" for q, v in m_on.items()),
                   [np.isfinite(spread) and spread <= step, np.ptp(mvals) <= mstep])


def order_parameter(ctx: Context) -> Outcome:
    d = ctx.table(7)
    grows = []
    for rho, e in d[d["rho"] >= 0.5].groupby("rho"):
        e = e.sort_values("q")
        a, b = e.iloc[0], e.iloc[-1]
        grows.append(b["order_parameter_mean"] - a["order_parameter_mean"]
                     > 2 * np.hypot(a["order_parameter_se"], b["order_parameter_se"]))
    d8 = ctx.table(8).sort_values("rho")
    on = analysis.onset_density(d8["rho"], d8["success_rate_mean"], d8["success_rate_se"], ctx.sigmas)
    near = d8[(d8["rho"] >= on - 0.03) & (d8["rho"] <= on + 0.01)] if np.isfinite(on) else d8.iloc[:0]
    diff = (near["order_parameter_mean"] - near["success_rate_mean"]).abs()
    comb = np.hypot(near["order_parameter_se"], near["success_rate_se"])
    coincide = bool(len(near)) and bool((diff <= 3 * comb + 0.01).all())
    return Outcome(f"m(q_max) − m(q=0) > 2σ at {sum(grows)}/{len(grows)} rho ≥ 0.5; near the S onset ({on:.3g}) "
                   f"max |m − S| = {diff.max() if len(diff) else float('nan'):.3g}",
                   [bool(grows) and all(grows), coincide])


def relaxation_deterministic(ctx: Context) -> Outcome:
    f = ctx.fit(9).sort_values("L")
    r = f.iloc[0]
    d = ctx.table(9)
    rc = paper.rho_c(int(d["vmax"].iloc[0]))
    step = analysis.grid_step_at(d["rho"].unique(), rc)
    at_rc = [abs(x - rc) <= max(step, 2 * s) for x, s in zip(f["rho_peak"], f["rho_peak_se"])]
    z_ok = abs(r["z"] - float(paper.Z)) <= 2 * r["z_se"]
    mu_ok = abs(r["mu"] - float(paper.MU)) <= 2 * r["mu_se"]
    return Outcome("peak at " + ", ".join(f"{x:.4f}" for x in f["rho_peak"])
                   + f" (L = {', '.join(str(int(x)) for x in f['L'])}); "
                   f"z = {_pm(r['z'], r['z_se'])}, mu = {_pm(r['mu'], r['mu_se'])}", [all(at_rc), z_ok, mu_ok])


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
    larger = b[0] - a[0] > 2 * np.hypot(a[1], b[1])
    negative = all(v[3] + 3 * v[4] < 0 for v in res.values())
    return Outcome("; ".join(f"q={q:g}: tau_peak = {_pm(v[0], v[1])} at rho = {v[2]:.3g}, "
                             f"min tau above = {_pm(v[3], v[4])}" for q, v in res.items()), [larger, negative])


def correlation_lengths(ctx: Context) -> Outcome:
    f = ctx.fit(12)
    parts, vals = [], []
    for q, want in paper.XI.items():
        e = f[np.isclose(f["q"], q)]
        if e.empty:
            continue
        x, s = float(e["xi"].iloc[0]), float(e["xi_se"].iloc[0])
        parts.append(np.isfinite(x) and abs(x - float(want)) <= 2 * s)
        vals.append(f"q={q:g}: {_pm(x, s)}")
    return Outcome("; ".join(vals), parts, {"met": sum(parts), "n": len(parts)})


def correlation_length_max(ctx: Context) -> Outcome:
    f13 = ctx.fit(13)
    r13 = f13.iloc[0]
    step = analysis.grid_step_at(ctx.table(13)["rho"].unique(), ctx.rho_corr)
    parts = [np.isfinite(r13["rho_at_max"]) and abs(r13["rho_at_max"] - ctx.rho_corr) <= step + 1e-9]
    f14 = ctx.fit(14).sort_values("q")
    part = f14[f14["q"] > 0]
    if not part["xi_max"].notna().any():
        return Outcome(f"xi(rho) max at rho = {r13['rho_at_max']:.4g}; xi_max(q) not measurable", parts + [False, False])
    i = part["xi_max"].idxmin()
    qmin, xmin, smin = f14.at[i, "q"], f14.at[i, "xi_max"], f14.at[i, "xi_max_se"]
    qstep = float(np.median(np.diff(f14["q"].to_numpy()))) if len(f14) > 1 else 0.1
    parts += [abs(qmin - float(paper.Q_C)) <= qstep + 1e-9 and qmin < f14["q"].max(),
              abs(xmin - float(paper.XI_MAX_MIN)) <= 2 * smin]
    return Outcome(f"xi(rho) max at rho = {r13['rho_at_max']:.4g} (xi = {_pm(r13['xi_max'], r13['xi_max_se'])}); "
                   f"min of xi_max(q) = {_pm(xmin, smin)} at q = {qmin:g}", parts)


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
          "qualitative", "S exactly 0 at every rho below the onset (first rho with S > {sig:g}σ); maximum inside the "
          "grid; S increasing in q at ≥ 90% of the densities above the onsets", success_vs_q),
    Claim(6, "The onset density of S falls as p grows; above it S grows as p falls", "6", "qualitative",
          "onset = first rho with S > {sig:g}σ (resolution: the grid step); falls: non-increasing in p and lower at "
          "the largest p; order: S decreasing in p at ≥ 90% of the densities above all onsets", success_vs_p),
    Claim(7, "The critical density does not depend on q", "5, 7", "qualitative",
          "the S onsets (Fig. 5) agree within one grid step, and so do the densities where m first exceeds 10% of "
          "its maximum (Fig. 7)", critical_density_q),
    Claim(8, "m grows slightly with q in the jammed phase; m and S coincide near rho_c", "7, 8", "qualitative",
          "grows: at every rho ≥ 0.5; coincide: |m − S| ≤ 3σ + 0.01 for rho in [onset − 0.03, onset + 0.01]",
          order_parameter),
    Claim(9, f"Deterministic case: tau peaks at rho_c; z = {paper.Z}, mu = {paper.MU}", "9",
          f"rho_c = 1/6, z = {paper.Z}, mu = {paper.MU}",
          "peak within one grid step (or 2σ) of 1/6 for every L; z and mu within 2σ of the paper; sigma is the FWHM "
          "of tau(rho), tau_m the parabola vertex at the maximum (docs/figures.md)", relaxation_deterministic),
    Claim(10, "p = 0.05: tau at rho_c is larger for q = 0.1 than for q = 0; tau turns negative above rho_c", "10",
          "qualitative", "peak heights differ by >2σ in the stated direction; the smallest tau above the peak is "
          "below 0 by >3σ", relaxation_with_overtaking),
    Claim(11, f"p = {paper.XI_P}, rho = {{rho_corr}}: xi = {_XI_LIST} for q = {_XI_QS}", "12", _XI_LIST,
          "each xi within 2σ (bootstrap over seeds) of the paper's; {met}/{n} are. xi depends on the window (vmax+1 "
          "consecutive r) and the fit range (windows above 3σ), which the paper does not state", correlation_lengths),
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
    return Row(claim.number, text, claim.figure, paper_value, out.value, verdict(out.parts), note)


def build(tables_dir, analysis_dir, config: dict, claims=CLAIMS) -> list[Row]:
    ctx = Context(Path(tables_dir), Path(analysis_dir), config)
    return [evaluate(c, ctx) for c in claims]


def markdown(rows: list[Row], config: dict, record: dict | None = None) -> str:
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
        "| # | claim | figure | paper | reproduced | verdict | criterion / note |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    body = [f"| {k.number} | {k.claim} | {k.figure} | {k.paper} | {k.value} | **{k.verdict}** | {k.note} |" for k in rows]
    counts = {v: sum(k.verdict == v for k in rows) for v in (OK, PARTLY, NOT)}
    tail = ["", f"Summary: {counts[OK]} reproduced, {counts[PARTLY]} partly, {counts[NOT]} not reproduced "
                f"of {len(rows)} claims.", ""]
    return "\n".join(head + body + tail)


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
