"""The emergent-jams study's verdicts (docs/jams.md): Nagel & Paczuski's four claims (Phys. Rev. E 51,
2909 (1995), its abstract) under cruise control, each with its estimator, the estimator's
calibration on a case with a known answer, and its control; and the new question — does
overtaking keep the critical state and its exponent?

  J1  the outflow of a jam self-organizes to the state of maximal throughput
  J2  small perturbations of the outflow create emergent jams with lifetimes P(t) ~ t^(-3/2)
  J3  in a closed ring the critical state separates a lamellar and a jammed regime
  J4  the density fluctuations show 1/f noise
  Q   overtaking (q > 0, each reading) keeps J1 and J2's exponent
"""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd

from ...analysis.powerlaw import exponent_scan, first_return_times, fit_exponent, power_law_noise, spectrum_slope
from ...point.provenance import REPORT_PREFIX
from ...report.verdicts import NOT, decide, directional, pm, verdict
from .study import CONTROL_NS, JAMMED, LAMELLAR, cases, controls

#: the exponent of the first-return times of an unbiased random walk (the law J2 is judged against)
ALPHA = 1.5
#: the spectral slope of 1/f noise
BETA = 1.0
#: a flow within this of the free flow u rho is the free flow itself (every vehicle cruising)
EXACT = 1e-12


# --- J1: the jam's outflow against the closed ring's maximal flow --------------------------------

def ring_states(ring: pd.DataFrame) -> pd.DataFrame:
    """Per (case, L, rho): the mean flow and its σ over seeds, the seeds in free flow (every vehicle
    at the free speed: flow = u rho exactly), and the state: lamellar where every seed is (or, where
    no seed can be, without cruise control, where the mean is within 3σ of u rho), jammed where
    none is, mixed otherwise."""
    g = ring.groupby(["case", "L", "rho"], sort=True)
    out = g.agg(flow=("flow", "mean"), sd=("flow", "std"), seeds=("flow", "size"), free_flow=("free_flow", "first"))
    out["flow_se"] = out["sd"] / np.sqrt(out["seeds"])
    out["free_seeds"] = g.apply(lambda d: int((np.abs(d["flow"] - d["free_flow"]) <= EXACT).sum()), include_groups=False)
    # without cruise control no seed cruises exactly: its free state is the mean within 3σ of u rho
    near = np.abs(out["flow"] - out["free_flow"]) <= 3 * out["flow_se"]
    out["state"] = np.where((out["free_seeds"] == out["seeds"]) | ((out["free_seeds"] == 0) & near & (out["flow_se"] > 0)),
                            LAMELLAR, np.where(out["free_seeds"] == 0, JAMMED, "mixed"))
    return out.drop(columns="sd").reset_index()


def critical_point(st: pd.DataFrame, u: float) -> dict:
    """The maximal throughput of the infinite ring from one ring's states: the jammed branch (the
    jammed densities above every lamellar or mixed one; where there is none, above the grid's
    largest flow) fitted by
    a weighted line f = a + b rho meets the free branch u rho at rho_c = a / (u - b), J_c = u rho_c;
    σ by the delta method from the fit's covariance; χ²/dof of the line."""
    st = st.sort_values("rho")
    free = st[st["state"] != JAMMED]
    above = float(free["rho"].max()) if len(free) else float(st.loc[st["flow"].idxmax(), "rho"])
    jam = st[(st["state"] == JAMMED) & (st["rho"] > above)]
    if len(jam) < 3:
        return {"rho_c": math.nan, "j_c": math.nan, "j_c_se": math.nan, "a": math.nan, "b": math.nan,
                "chi2_dof": math.nan, "fit_rho": [], "points": len(jam)}
    x, y = jam["rho"].to_numpy(), jam["flow"].to_numpy()
    s = np.maximum(jam["flow_se"].to_numpy(), 1e-6)
    A = np.vstack([np.ones_like(x), x]).T / s[:, None]
    cov = np.linalg.inv(A.T @ A)
    a, b = cov @ (A.T @ (y / s))
    chi2 = float((((y - a - b * x) / s) ** 2).sum())
    dof = len(x) - 2
    # a line that misses its points by more than their σ (χ²/dof > 1): its σ scaled by the Birge
    # ratio sqrt(χ²/dof), the spread the points show
    cov = cov * max(1.0, chi2 / dof) if dof > 0 else cov
    rho_c = a / (u - b)
    grad = np.array([1 / (u - b), a / (u - b) ** 2]) * u
    return {"rho_c": float(rho_c), "j_c": float(u * rho_c), "j_c_se": float(np.sqrt(grad @ cov @ grad)),
            "a": float(a), "b": float(b), "chi2_dof": chi2 / dof if dof > 0 else math.nan,
            "fit_rho": [float(x.min()), float(x.max())], "points": len(x)}


def near_branch(st: pd.DataFrame, u: float) -> dict:
    """:func:`critical_point` on the jammed densities nearer the transition only (the first half, at
    least three): how J_c moves with the line's range, the open choice of the jammed branch's model."""
    cp = critical_point(st, u)
    if not cp["points"] or cp["points"] < 6:
        return cp
    keep = st[(st["rho"] < cp["fit_rho"][0]) | (st["rho"] <= sorted(st[st["rho"] >= cp["fit_rho"][0]]["rho"])[cp["points"] // 2 - 1])]
    return critical_point(keep, u)


def outflow_verdicts(outflow: pd.DataFrame, ring: pd.DataFrame) -> list[dict]:
    """J1 per case (and the control without cruise control), on the largest ring: J_out against J_c
    (reproduced within 2σ, contradicted beyond 3σ: ``decide``)."""
    states = ring_states(ring)
    Lmax = int(states["L"].max())
    rows = []
    for o in outflow.itertuples():
        st = states[(states["case"] == o.case) & (states["L"] == Lmax)]
        cp = critical_point(st, float(o.free_speed))
        near = near_branch(st, float(o.free_speed))
        d, se = cp["j_c"] - o.j_out, math.hypot(cp["j_c_se"], o.j_out_se)
        part = decide(d, se)
        rows.append({"case": o.case, "L": Lmax, "j_out": o.j_out, "j_out_se": o.j_out_se, **cp, "z": d / se,
                     "j_c_near": near["j_c"], "j_c_near_se": near["j_c_se"], "fit_rho_near": near["fit_rho"],
                     "verdict": verdict([part]),
                     "reason": f"J_c = {pm(cp['j_c'], cp['j_c_se'], 4)} (jammed branch on L = {Lmax}, χ²/dof "
                               f"{cp['chi2_dof']:.2g}) against J_out = {pm(o.j_out, o.j_out_se, 4)}: z = {d / se:+.1f}"})
    return rows


# --- J3: the lamellar and the jammed regime ------------------------------------------------------

def regime_verdicts(outflow: pd.DataFrame, ring: pd.DataFrame, step: float) -> list[dict]:
    """J3 per case: on every ring the lamellar densities lie below the jammed ones (one boundary),
    and at the largest ring the boundary (between the last lamellar and the first jammed density)
    holds the outflow's density rho_out within a grid step; the boundary's move with L is shown."""
    states = ring_states(ring)
    rows = []
    for o in outflow.itertuples():
        s = states[states["case"] == o.case]
        edges, ordered = [], True
        for L, g in s.groupby("L", sort=True):
            lam = g[g["state"] == LAMELLAR]["rho"]
            jam = g[g["state"] == JAMMED]["rho"]
            lo = float(lam.max()) if len(lam) else math.nan
            hi = float(jam.min()) if len(jam) else math.nan
            ordered &= not (len(lam) and len(jam) and lam.max() > jam.min())
            edges.append({"L": int(L), "lamellar_to": lo, "jammed_from": hi,
                          "mixed": [float(r) for r in g[g["state"] == "mixed"]["rho"]]})
        last = edges[-1]
        has_lamellar = np.isfinite(last["lamellar_to"])
        holds = None
        if has_lamellar and np.isfinite(last["jammed_from"]):
            holds = bool(last["lamellar_to"] - step - 2 * o.rho_out_se <= o.rho_out <= last["jammed_from"] + 2 * o.rho_out_se)
        # no lamellar density (or no jammed one) on the largest ring: nothing separates (not reproduced)
        parts = [ordered, holds] if has_lamellar and np.isfinite(last["jammed_from"]) else [False]
        why = (f"lamellar up to rho = {last['lamellar_to']:g}, jammed from {last['jammed_from']:g} on L = {last['L']} "
               f"(rho_out = {pm(o.rho_out, o.rho_out_se, 4)}); " if has_lamellar else
               f"no lamellar density on L = {last['L']} (every seed's flow below u rho); ")
        why += "; ".join(f"L = {e['L']}: {e['lamellar_to']:g} | {e['jammed_from']:g}" for e in edges)
        rows.append({"case": o.case, "rho_out": o.rho_out, "rho_out_se": o.rho_out_se, "edges": edges,
                     "verdict": verdict(parts), "reason": why})
    return rows


# --- J2: the lifetimes of emergent jams ----------------------------------------------------------

def lifetime_fit(df: pd.DataFrame, lc: dict) -> dict:
    """The exponent of the lifetimes of the jams that died, fitted on [tmin, tmax] (``fit_exponent``),
    the scan over ``tmins``, and the outcomes' counts."""
    t = df.loc[df["status"] == "died", "t"].to_numpy()
    counts = {k: int(v) for k, v in df["status"].value_counts().items()}
    out = {"case": df["case"].iloc[0], "perturbations": len(df), "outcomes": counts, "tmin": int(lc["tmin"]),
           "tmax": int(lc["tmax"]), "median": float(np.median(df["t"])) if len(df) else math.nan}
    try:
        f = fit_exponent(t, int(lc["tmin"]), int(lc["tmax"]))
        out.update({"exponent": f.exponent, "exponent_se": f.exponent_se, "n": f.n, "ks": f.ks})
    except ValueError as e:
        out.update({"exponent": math.nan, "exponent_se": math.nan, "n": int(((t >= lc["tmin"]) & (t <= lc["tmax"])).sum()),
                    "ks": math.nan, "why": str(e)})
    scan = []
    for tm in lc["tmins"]:
        try:
            f = fit_exponent(t, int(tm), int(lc["tmax"]))
            scan.append({"tmin": int(tm), "exponent": f.exponent, "exponent_se": f.exponent_se, "n": f.n, "ks": f.ks})
        except ValueError:
            scan.append({"tmin": int(tm), "exponent": math.nan, "exponent_se": math.nan, "n": 0, "ks": math.nan})
    out["scan"] = scan
    return out


def calibration(lc: dict, n: int, seed: int = 0) -> dict:
    """The estimator on the known answer: the first returns of unbiased walks, k = T / 2 with P(k) ~
    k^(-3/2), fitted on the lifetimes' range [tmin, tmax] (in k) with about as many returns in it
    as the NS case has lifetimes (``n``)."""
    tmin, tmax = int(lc["tmin"]), int(lc["tmax"])
    # P(k >= tmin) ~ 1 / sqrt(pi tmin): the walkers that leave about n returns in the range
    walkers = max(int(1.3 * n * math.sqrt(math.pi * tmin)), 1000)
    k = first_return_times(walkers, 2 * tmax, seed) // 2
    f = fit_exponent(k, tmin, tmax)
    part = decide(f.exponent - ALPHA, f.exponent_se)
    return {"case": "random walk (known: 3/2)", "exponent": f.exponent, "exponent_se": f.exponent_se, "n": f.n,
            "tmin": tmin, "tmax": tmax, "walkers": walkers, "verdict": verdict([part])}


def exponent_verdict(fit: dict) -> dict:
    """J2 for one case: its exponent against 3/2 (``decide``)."""
    if not np.isfinite(fit["exponent"]):
        return {"verdict": NOT, "reason": f"no fit: {fit.get('why', 'too few lifetimes in the range')}"}
    part = decide(fit["exponent"] - ALPHA, fit["exponent_se"])
    return {"verdict": verdict([part]),
            "reason": f"alpha = {pm(fit['exponent'], fit['exponent_se'], 4)} on {fit['tmin']} <= t <= {fit['tmax']} "
                      f"({fit['n']} jams, KS {fit['ks']:.3f}): z = {(fit['exponent'] - ALPHA) / fit['exponent_se']:+.1f} "
                      "from 3/2"}


# --- J4: 1/f noise -------------------------------------------------------------------------------

def noise_summary(noise: pd.DataFrame) -> list[dict]:
    """Per case: β averaged over the detectors of each seed, then its mean and σ over the seeds; the
    same for the band's lower and upper halves."""
    rows = []
    for case, g in noise.groupby("case", sort=False):
        out = {"case": case, "rho": float(g["rho"].iloc[0]), "L": int(g["L"].iloc[0]), "detectors": int(g["site"].nunique()),
               "fmin": float(g["fmin"].iloc[0]), "fmax": float(g["fmax"].iloc[0]), "intervals": int(g["intervals"].iloc[0])}
        for col in ("beta", "beta_low", "beta_high"):
            per_seed = g.groupby("seed")[col].mean().dropna()
            out[col] = float(per_seed.mean())
            out[f"{col}_se"] = float(per_seed.std(ddof=1) / np.sqrt(len(per_seed))) if len(per_seed) > 1 else math.nan
            out["seeds"] = len(per_seed)
        rows.append(out)
    return rows


def noise_calibration(intervals: int, fmin: float, fmax: float, seeds: int) -> list[dict]:
    """The slope estimator on synthetic f^(-β) noise of the runs' length and band: β = 1 (the law J4
    asks for) and β = 0 (white), each averaged over ``seeds`` series as the cases are; its bias
    β_measured − β, which the verdicts count as a systematic σ (:func:`systematic`)."""
    out = []
    for beta in (1.0, 0.0):
        b = [spectrum_slope(power_law_noise(intervals, beta, s), fmin, fmax).beta for s in range(max(seeds, 2))]
        m, se = float(np.mean(b)), float(np.std(b, ddof=1) / np.sqrt(len(b)))
        out.append({"case": f"synthetic f^-{beta:g} noise", "known": beta, "beta": m, "beta_se": se, "bias": m - beta,
                    "one_over_f": verdict([decide(m - BETA, se)])})
    return out


def systematic(cal: list[dict]) -> float:
    """The estimator's systematic σ at the runs' length and band: its largest bias on the calibration."""
    return max(abs(c["bias"]) for c in cal)


def noise_verdict(row: dict, sys_se: float) -> dict:
    se = math.hypot(row["beta_se"], sys_se)
    part = decide(row["beta"] - BETA, se)
    return {"verdict": verdict([part]),
            "reason": f"beta = {pm(row['beta'], row['beta_se'], 3)} (± {sys_se:.2g} systematic) over {row['fmin']:g}.."
                      f"{row['fmax']:g} cycles per interval ({row['seeds']} seeds x {row['detectors']} detectors, rho = "
                      f"{row['rho']:g}, L = {row['L']}): z = {(row['beta'] - BETA) / se:+.1f} from 1; the band's halves "
                      f"{row['beta_low']:.3g} and {row['beta_high']:.3g}"}


# --- the report ----------------------------------------------------------------------------------

def verdicts(tables: dict, jc: dict) -> dict:
    """Every section's rows: J1, J2 (with calibration and controls), J3, J4 (with calibration), Q."""
    from ...point.grids import expand_grid
    from .study import lifetime_parts, noise_band

    outflow, ring, noise = tables["outflow"], tables["ring"], tables["noise"]
    rhos = expand_grid(jc["ring"]["grid"])
    step = float(np.min(np.diff(rhos)))
    J1 = outflow_verdicts(outflow, ring)
    J3 = regime_verdicts(outflow, ring, step)
    lc = jc["lifetimes"]
    fits = {c["case"]: lifetime_fit(tables[k], lc) for k, c in lifetime_parts(jc).items()}
    J2 = [{**fits[c["case"]], **exponent_verdict(fits[c["case"]])} for c in cases(jc)]
    J2_controls = [{**fits[c["case"]], "rho": c["rho"], **exponent_verdict(fits[c["case"]])} for c in controls(jc)]
    cal = calibration(lc, max(int(fits[cases(jc)[0]["case"]]["n"]), 10))
    nrows = noise_summary(noise)
    fmin, fmax = noise_band(jc["noise"])
    J4_cal = noise_calibration(int(nrows[0]["intervals"]), fmin, fmax, int(nrows[0]["seeds"]) * int(nrows[0]["detectors"]))
    J4 = [{**r, **noise_verdict(r, systematic(J4_cal))} for r in nrows]
    Q = []
    base1 = next(r for r in J1 if r["case"] == "NS")
    base2 = next(r for r in J2 if r["case"] == "NS")
    for c in cases(jc)[1:]:
        r1 = next(r for r in J1 if r["case"] == c["case"])
        r2 = next(r for r in J2 if r["case"] == c["case"])
        d = r2["exponent"] - base2["exponent"]
        se = math.hypot(r2["exponent_se"], base2["exponent_se"])
        same = decide(d, se)
        parts = [decide(r1["j_c"] - r1["j_out"], math.hypot(r1["j_c_se"], r1["j_out_se"])), same]
        Q.append({"case": c["case"], "q": c["q"], "rule": c["rule"], "exponent": r2["exponent"],
                  "exponent_se": r2["exponent_se"], "delta_exponent": d, "delta_exponent_se": se,
                  "j_out": r1["j_out"], "j_out_se": r1["j_out_se"], "d_j_out": r1["j_out"] - base1["j_out"],
                  "verdict": verdict(parts),
                  "reason": f"J_c − J_out z = {r1['z']:+.1f}; alpha {pm(r2['exponent'], r2['exponent_se'], 4)} against NS's "
                            f"{pm(base2['exponent'], base2['exponent_se'], 4)} (z = {d / se:+.1f}); J_out "
                            f"{'up' if directional(r1['j_out'] - base1['j_out'], math.hypot(r1['j_out_se'], base1['j_out_se'])) else 'not up'} "
                            f"from NS's"})
    return {"J1": J1, "J2": J2, "J2_controls": J2_controls, "J2_calibration": cal, "J3": J3, "J4": J4,
            "J4_calibration": J4_cal, "Q": Q, "states": ring_states(ring).to_dict(orient="records")}


CLAIMS = {
    "J1": "the outflow of a jam self-organizes to the state of maximal throughput",
    "J2": "small perturbations of the outflow create emergent jams with lifetimes P(t) ~ t^(-3/2)",
    "J3": "in a closed ring the critical state separates a lamellar and a jammed regime",
    "J4": "the density fluctuations show 1/f noise",
    "Q": "overtaking keeps the critical state (J1) and its exponent (J2)",
}


def _table(rows, cols) -> list[str]:
    out = ["| " + " | ".join(h for h, _ in cols) + " |", "|" + " --- |" * len(cols)]
    out += ["| " + " | ".join(f(r) for _, f in cols) + " |" for r in rows]
    return out


def markdown(sec: dict, jc: dict, stamp: str) -> str:
    """results/jams/jams.md."""
    lc = jc["lifetimes"]
    cal = sec["J2_calibration"]
    out = ["# Emergent jams at the cruise-control limit (Nagel & Paczuski 1995), and under overtaking", "",
           f"Generated by `snakemake -j2 jams` (docs/jams.md): NS with cruise control at vmax = {jc['vmax']}, "
           f"p = {jc['p']:g}, and NSOS at q = {', '.join(f'{q:g}' for q in jc['q'])} under the readings "
           f"{', '.join(jc['readings'])}.  The claims are the abstract's (the paper is not at hand); each verdict "
           "is reproduced within 2σ, not reproduced beyond 3σ, unresolved between (nsos.report.verdicts.decide).", ""]
    out += [f"## J1. {CLAIMS['J1']}", "",
            "J_out: the outflow of a compact jam by a detector downstream; J_c: the maximal flow of the infinite ring, where "
            "the closed ring's jammed branch (a weighted line over its jammed densities) meets the free branch u rho "
            "(u = vmax under cruise control, vmax − p without), on the largest ring; its σ scaled by sqrt(χ²/dof) where the "
            "line misses its points; the nearer half of the jammed densities shows how J_c moves with the line's range.  "
            "Control: NS without cruise control.", ""]
    out += _table(sec["J1"], [("case", lambda r: r["case"]), ("J_out", lambda r: pm(r["j_out"], r["j_out_se"], 4)),
                              ("J_c", lambda r: pm(r["j_c"], r["j_c_se"], 4)), ("rho_c", lambda r: f"{r['rho_c']:.4f}"),
                              ("fit rho", lambda r: "..".join(f"{x:g}" for x in r["fit_rho"])),
                              ("J_c, nearer half", lambda r: pm(r["j_c_near"], r["j_c_near_se"], 4)),
                              ("χ²/dof", lambda r: f"{r['chi2_dof']:.2g}"), ("z", lambda r: f"{r['z']:+.1f}"),
                              ("verdict", lambda r: f"**{r['verdict']}**")])
    out += ["", f"## J2. {CLAIMS['J2']}", "",
            f"{lc['perturbations']} perturbations per case: the vehicle {lc['vehicle']} places behind the front of a compact jam "
            f"is stopped once it cruises {lc['distance']} cells beyond the jam's front; the lifetime of the emergent jam is "
            f"fitted by the discrete power law's maximum likelihood on {lc['tmin']} <= t <= {lc['tmax']} (nsos.analysis.powerlaw).  "
            f"Calibration: {cal['walkers']} unbiased walks' first returns k = T/2 on the same range: alpha = "
            f"{pm(cal['exponent'], cal['exponent_se'], 4)} ({cal['n']} returns), **{cal['verdict']}** against 3/2.", ""]
    out += _table(sec["J2"] + sec["J2_controls"],
                  [("case", lambda r: r["case"]), ("alpha", lambda r: pm(r["exponent"], r["exponent_se"], 4)),
                   ("jams in range", lambda r: str(r["n"])), ("KS", lambda r: f"{r['ks']:.3f}" if np.isfinite(r["ks"]) else "n/a"),
                   ("median t", lambda r: f"{r['median']:g}"),
                   ("outcomes", lambda r: ", ".join(f"{k} {v}" for k, v in sorted(r["outcomes"].items()))),
                   ("verdict", lambda r: f"**{r['verdict']}**")])
    out += ["", "The controls perturb a homogeneous cruising ring below and above the critical density: the criterion "
            "must not find t^(-3/2) there (a biased walk: the jam dies quickly, or grows).", "",
            "How alpha moves with the fit's lower end tmin (the open choice):", ""]
    out += _table(sec["J2"], [("case", lambda r: r["case"])] +
                  [(f"tmin {s['tmin']}", (lambda k: lambda r: pm(r["scan"][k]["exponent"], r["scan"][k]["exponent_se"], 3))(i))
                   for i, s in enumerate(sec["J2"][0]["scan"])])
    out += ["", f"## J3. {CLAIMS['J3']}", "",
            "A density is lamellar where every seed's flow is u rho exactly (every vehicle cruising), jammed where none is.", ""]
    out += _table(sec["J3"], [("case", lambda r: r["case"]), ("rho_out", lambda r: pm(r["rho_out"], r["rho_out_se"], 4)),
                              ("reason", lambda r: r["reason"]), ("verdict", lambda r: f"**{r['verdict']}**")])
    out += ["", f"## J4. {CLAIMS['J4']}", "",
            "β of S(f) ~ f^(−β) of each detector cell's occupancy per interval on the closed ring, averaged over the "
            "detectors of a seed; σ over the seeds.", ""]
    out += _table(sec["J4"], [("case", lambda r: r["case"]), ("beta", lambda r: pm(r["beta"], r["beta_se"], 3)),
                              ("lower half", lambda r: pm(r["beta_low"], r["beta_low_se"], 3)),
                              ("upper half", lambda r: pm(r["beta_high"], r["beta_high_se"], 3)),
                              ("verdict", lambda r: f"**{r['verdict']}**")])
    out += ["", "Calibration on synthetic f^(−β) noise of the same length, band and number of series: the bias is "
            "the estimator's systematic σ in the verdicts above; white noise is the control (not 1/f).", ""]
    out += _table(sec["J4_calibration"], [("series", lambda r: r["case"]), ("known beta", lambda r: f"{r['known']:g}"),
                                          ("measured", lambda r: pm(r["beta"], r["beta_se"], 3)),
                                          ("bias", lambda r: f"{r['bias']:+.3f}"),
                                          ("1/f by the criterion", lambda r: f"**{r['one_over_f']}**")])
    out += ["", f"## Q. {CLAIMS['Q']}", ""]
    out += _table(sec["Q"], [("case", lambda r: r["case"]), ("alpha", lambda r: pm(r["exponent"], r["exponent_se"], 4)),
                             ("alpha − NS's", lambda r: pm(r["delta_exponent"], r["delta_exponent_se"], 2)),
                             ("J_out", lambda r: pm(r["j_out"], r["j_out_se"], 4)), ("reason", lambda r: r["reason"]),
                             ("verdict", lambda r: f"**{r['verdict']}**")])
    return "\n".join(out + ["", f"{REPORT_PREFIX}{stamp}", ""])


def write_report(tables: dict, jc: dict, record: dict | None, md_path, json_path) -> dict:
    from ...point.io import atomic_path
    from ...point.provenance import stamp

    sec = verdicts(tables, jc)
    doc = {"provenance": record, "config": jc, "sections": sec, "claims": CLAIMS}
    with atomic_path(json_path) as tmp:
        tmp.write_text(json.dumps(doc, indent=1, sort_keys=True, default=float) + "\n")
    with atomic_path(md_path) as tmp:
        tmp.write_text(markdown(sec, jc, stamp(record) if record else "no provenance record"))
    return doc


