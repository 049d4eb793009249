"""The follow-up study's computed report (followup.md, followup.json): each question with its
number, σ and a verdict of the main report's four kinds, from the study's tables (nsos.studies.followup.study).

  1. exact currents: the open road at vmax = 1 against the parallel-update TASEP, per reading and q;
  2. the controls of the synchronized-flow criterion (nsos.analysis.synchronized): deterministic free flow,
     a deterministic jam and the plain NS model (which has free flow and jams, no synchronized state);
  3. "synchronized flow occurs in NSOS and not in NS", per (p, q, boundary), under the primary
     local density (a loop's occupancy) and, as the open choice, the other two estimates;
  4. the criterion against its own control: NSOS's decoupled density window against NS's;
  5. how q moves the open road's phase boundaries.
"""

from __future__ import annotations

import json

import numpy as np
import pandas as pd

from ...analysis import fits as analysis
from ...runs.detection import DENSITIES
from ...runs.openroad import extrapolate_current
from ...point.provenance import REPORT_PREFIX
from ...report.verdicts import NOT, OK, UNRESOLVED, directional, kind_of, pm, verdict
from ...analysis.synchronized import FREE, JAM, SYNC, classify, decide_sync, decoupled_width_se, density_jump, saturation

#: the primary local density of the criterion (nsos.runs.detection.DENSITIES: the others are its open choice)
PRIMARY = "occupancy"
Z_EXACT = 4.0


def _se(x) -> float:
    """The standard error over seeds (analysis.mean_se: NaNs ignored, exactly 0 for identical runs)."""
    return float(analysis.mean_se(x)[1])


def _mean(x) -> float:
    return float(analysis.mean_se(x)[0])


# --- 1. exact currents ------------------------------------------------------------------------

def calibration_rows(cal: pd.DataFrame) -> list[dict]:
    """Per (reading, q, alpha, beta): the simulated current (the maximal-current points extrapolated
    in 1/L), its σ, the exact current and z."""
    rows = []
    for (rule, q, a, b), d in cal.groupby(["rule", "q", "alpha", "beta"], sort=False):
        by_L = d.groupby("L")["flow"]
        Ls = sorted(d["L"].unique())
        if len(Ls) > 1:
            J, se, chi2 = extrapolate_current(Ls, [by_L.get_group(L).mean() for L in Ls],
                                              [_se(by_L.get_group(L)) for L in Ls])
            how = f"J_inf + c/L over L = {', '.join(map(str, Ls))} (chi2/dof {chi2:.2g})"
        else:
            J, se, how = _mean(d["flow"]), _se(d["flow"]), f"L = {Ls[0]}"
        exact = float(d["exact"].iloc[0])
        rows.append({"rule": rule, "p": float(d["p"].iloc[0]), "q": float(q), "alpha": float(a), "beta": float(b),
                     "flow": J, "se": se,
                     "exact": exact, "z": (J - exact) / se, "how": how, "seeds": int(d["seed"].nunique())})
    return rows


def calibration_verdicts(rows: list[dict]) -> list[dict]:
    out = []
    for (rule, q) in dict.fromkeys((r["rule"], r["q"]) for r in rows):
        rs = [r for r in rows if r["rule"] == rule and r["q"] == q]
        parts = [abs(r["z"]) <= Z_EXACT for r in rs]
        worst = max(rs, key=lambda r: abs(r["z"]))
        out.append({"question": f"the open road at vmax = 1 is the parallel-update TASEP ({rule}, q = {q:g})",
                    "value": f"{sum(parts)}/{len(parts)} points within {Z_EXACT:g}σ; largest |z| = "
                             f"{abs(worst['z']):.1f} at (α, β) = ({worst['alpha']:g}, {worst['beta']:g})",
                    "verdict": verdict(parts),
                    "reason": "every phase's exact current is met" if all(parts) else
                              "the current departs from the exact TASEP value where the failed overtaker moves "
                              "into the cell its leader leaves (docs/model.md, readings at vmax = 1)",
                    "criterion": f"|J - J_exact| <= {Z_EXACT:g}σ at every (α, β); low/high density at one L, maximal "
                                 "current extrapolated in 1/L"})
    return out


# --- 2./3. the synchronized-flow criterion -----------------------------------------------------

def point_states(d: pd.DataFrame, keys: list[str], crit: dict, density: str = PRIMARY) -> pd.DataFrame:
    """Per parameter point (``keys``): cc_{J,rho}(0) and the standing share, mean and σ over seeds,
    the states of the seeds (classify) and the point's decision (decide_sync: True/False/None)."""
    rows = []
    for k, g in d.groupby(keys, sort=True):
        cc, st = g[f"cc_{density}"].to_numpy(float), g["stopped"].to_numpy(float)
        states = [classify(c, s, crit["cc_max"], crit["stopped_max"]) for c, s in zip(cc, st)]
        row = dict(zip(keys, k if isinstance(k, tuple) else (k,)))
        row.update(cc=_mean(cc), cc_se=_se(cc), stopped=_mean(st), stopped_se=_se(st), flow=_mean(g["flow"]),
                   flow_se=_se(g["flow"]), seeds=len(g), free=states.count(FREE), sync=states.count(SYNC),
                   jam=states.count(JAM),
                   decision=decide_sync(_mean(cc), _se(cc), _mean(st), _se(st), crit["cc_max"], crit["stopped_max"],
                                        crit["sigmas"]))
        rows.append(row)
    return pd.DataFrame(rows)


def _rhos(s: pd.DataFrame, col="rho") -> str:
    r = s[col].to_numpy()
    return "none" if not len(r) else (f"{r.min():g}" if len(r) == 1 else f"{r.min():g} – {r.max():g} ({len(r)} points)")


def control_verdicts(ring: pd.DataFrame, crit: dict, density: str = PRIMARY) -> list[dict]:
    """The criterion's known answers: deterministic free flow is free (cc = +1 or a constant series),
    a deterministic jam is jammed, NS at each p has no synchronized point."""
    st = point_states(ring, ["case", "p", "q", "rho"], crit, density)
    out = []
    for case, want in (("control: deterministic free flow", FREE), ("control: deterministic jam", JAM)):
        r = st[st["case"] == case].iloc[0]
        got = FREE if r["free"] == r["seeds"] else JAM if r["jam"] == r["seeds"] else "mixed"
        out.append({"question": f"{case} (rho = {r['rho']:g}) is classed {want}",
                    "value": f"cc = {pm(r['cc'], r['cc_se'])}, standing share {pm(r['stopped'], r['stopped_se'])}: "
                             f"{got} in {r['seeds']} seeds",
                    "verdict": OK if got == want else NOT,
                    "reason": "the criterion gives the known answer" if got == want else
                              f"the criterion calls a known {want} state {got}",
                    "criterion": f"every seed classed {want} (cc_max = {crit['cc_max']:g}, stopped_max = "
                                 f"{crit['stopped_max']:g})"})
    ns = st[(st["case"] == "sweep") & (st["q"] == 0)]
    for p, g in ns.groupby("p"):
        sure = g[g["decision"] == True]  # noqa: E712 (a three-valued column)
        open_ = g[g["decision"].isna()]
        v = NOT if len(sure) else (OK if not len(open_) else f"{UNRESOLVED} at {int(g['seeds'].min())} seeds")
        out.append({"question": f"the plain NS model (p = {p:g}) has no synchronized state",
                    "value": f"synchronized at rho = {_rhos(sure)}; undecided at {_rhos(open_)}",
                    "verdict": v,
                    "reason": "no density of the sweep is classed synchronized" if v == OK else
                              ("the criterion calls NS synchronized where its flow-density correlation changes sign "
                               "(from free flow to jams): the criterion is at fault there, not NSOS" if v == NOT else
                               "points within the σ band of the thresholds"),
                    "criterion": f"no density with |cc| + {crit['sigmas']:g}σ < {crit['cc_max']:g} and standing share "
                                 f"+ {crit['sigmas']:g}σ < {crit['stopped_max']:g}"})
    return out


def sync_verdicts(ring: pd.DataFrame, open_: pd.DataFrame, crit: dict, density: str = PRIMARY) -> list[dict]:
    """"Synchronized flow occurs in NSOS and not in NS" per (p, q > 0, boundary)."""
    out = []
    rs = point_states(ring[ring["case"] == "sweep"], ["p", "q", "rho"], crit, density)
    os_ = point_states(open_, ["p", "q", "alpha", "beta"], crit, density) if len(open_) else pd.DataFrame()
    for boundary, st, where in (("ring", rs, "rho"), ("open", os_, "alpha")):
        if st.empty:
            continue
        for p in sorted(st["p"].unique()):
            ns = st[(st["p"] == p) & (st["q"] == 0)]
            ns_sync = ns[ns["decision"] == True]  # noqa: E712
            for q in sorted(st["q"].unique()):
                if q == 0:
                    continue
                g = st[(st["p"] == p) & (st["q"] == q)]
                sure, undecided = g[g["decision"] == True], g[g["decision"].isna()]  # noqa: E712
                seeds = int(g["seeds"].min())
                if boundary == "ring":
                    at = f"rho = {_rhos(sure)}"
                    ns_at = f"rho = {_rhos(ns_sync)}"
                else:
                    at = ", ".join(f"({a:g}, {b:g})" for a, b in zip(sure["alpha"], sure["beta"])) or "none"
                    ns_at = ", ".join(f"({a:g}, {b:g})" for a, b in zip(ns_sync["alpha"], ns_sync["beta"])) or "none"
                ns_open = ns[ns["decision"].isna()]
                if len(ns_sync):
                    v, reason = (UNRESOLVED,
                                 "the criterion fails its NS control at this p (NS is classed synchronized), so it "
                                 "cannot tell NSOS's synchronized flow from NS's crossover")
                elif len(ns_open):
                    v, reason = (f"{UNRESOLVED} at {seeds} seeds",
                                 "the NS control is undecided at this p (NS points within the σ band of the "
                                 "thresholds), so the criterion is not yet shown to separate the two")
                elif len(sure):
                    v, reason = OK, "NSOS has synchronized points and NS (the control) none, nor undecided ones"
                elif len(undecided):
                    v, reason = f"{UNRESOLVED} at {seeds} seeds", "points within the σ band of the thresholds"
                else:
                    v, reason = NOT, "no point of NSOS is classed synchronized"
                out.append({"question": f"synchronized flow occurs in NSOS and not in NS ({boundary}, p = {p:g}, "
                                        f"q = {q:g}, local density: {density})",
                            "value": f"NSOS synchronized at {at}; NS at {ns_at}",
                            "verdict": v, "reason": reason, "boundary": boundary, "p": float(p), "q": float(q),
                            "density": density,
                            "criterion": f"synchronized: |cc_J,rho(0)| + {crit['sigmas']:g}σ < {crit['cc_max']:g} and "
                                         f"standing share + {crit['sigmas']:g}σ < {crit['stopped_max']:g}"})
    return out


def window_verdicts(ring: pd.DataFrame, crit: dict, density: str = PRIMARY, B: int = 200) -> list[dict]:
    """The criterion against its own control: is NSOS's decoupled density window (|cc| < cc_max,
    synchronized.decoupled_width) wider than NS's at the same p?  Directional, at 3σ (bootstrap)."""
    d = ring[ring["case"] == "sweep"]
    widths = {}
    for (p, q), g in d.groupby(["p", "q"]):
        g = g.sort_values("rho")
        rhos = sorted(g["rho"].unique())
        cc = [g[g["rho"] == r][f"cc_{density}"].to_numpy(float) for r in rhos]
        widths[(p, q)] = decoupled_width_se(np.array(rhos), cc, crit["cc_max"], B)
    out = []
    for (p, q), (w, se) in widths.items():
        if q == 0 or (p, 0.0) not in widths:
            continue
        w0, se0 = widths[(p, 0.0)]
        part = directional(w - w0, float(np.hypot(se, se0)), 3.0)
        out.append({"question": f"NSOS decouples flow from density over a wider density range than NS (ring, p = {p:g}, "
                                f"q = {q:g}, local density: {density})",
                    "value": f"window {pm(w, se)} vs NS {pm(w0, se0)}",
                    "verdict": verdict([part], int(d["seed"].nunique())),
                    "reason": {True: "wider by more than 3σ", False: "narrower by more than 3σ",
                               None: "the difference is within 3σ"}[part],
                    "p": float(p), "q": float(q), "width": w, "width_se": se, "ns_width": w0, "ns_width_se": se0,
                    "criterion": f"the length of the density range with |cc(rho)| < {crit['cc_max']:g} (cc interpolated "
                                 "between grid densities; σ: bootstrap over seeds) exceeds NS's by 3σ"})
    return out


# --- 4. phase boundaries -------------------------------------------------------------------------

def phase_boundaries(ph: pd.DataFrame) -> pd.DataFrame:
    """Per q and entry rate alpha: the exit rate beta* of the density jump (the low-/high-density
    line) and its half-step uncertainty; and, per q, the maximal-current plateau's onset along
    beta = max and along alpha = max (saturation; NaN: no plateau on the grid)."""
    g = ph.groupby(["q", "alpha", "beta"]).agg(flow=("flow", "mean"), flow_se=("flow", _se),
                                                density=("density", "mean")).reset_index()
    rows = []
    for q, d in g.groupby("q"):
        amax, bmax = d["alpha"].max(), d["beta"].max()
        ea = d[d["beta"] == bmax]
        eb = d[d["alpha"] == amax]
        ac, ac_se = saturation(ea["alpha"], ea["flow"], ea["flow_se"])
        bc, bc_se = saturation(eb["beta"], eb["flow"], eb["flow_se"])
        jmax = d["flow"].max()
        for a, da in d.groupby("alpha"):
            if da["density"].max() - da["density"].min() < 0.2:  # no jump along this line
                continue
            b, b_se = density_jump(da["beta"], da["density"])
            rows.append({"q": q, "alpha": a, "beta_star": b, "beta_star_se": b_se, "alpha_c": ac, "alpha_c_se": ac_se,
                         "beta_c": bc, "beta_c_se": bc_se, "J_max": jmax})
    return pd.DataFrame(rows)


def phase_verdicts(b: pd.DataFrame) -> list[dict]:
    out = []
    base = b[b["q"] == 0].set_index("alpha")
    for q, d in b[b["q"] > 0].groupby("q"):
        d = d.set_index("alpha")
        common = d.index.intersection(base.index)
        shift = d.loc[common, "beta_star"] - base.loc[common, "beta_star"]
        unc = np.hypot(d.loc[common, "beta_star_se"], base.loc[common, "beta_star_se"])
        moved = shift[shift.abs() > 2 * unc]
        parts = [True if len(moved) else None]  # a shift within the grid resolution is undecidable here
        out.append({"question": f"q = {q:g} moves the open road's low-/high-density line (against q = 0)",
                    "value": (f"beta* shifted by {', '.join(f'{s:+.2f} at α = {a:g}' for a, s in moved.items())}"
                              if len(moved) else "no shift beyond the grid resolution")
                             + f"; J_max {d['J_max'].iloc[0]:.3f} (q = 0: {base['J_max'].iloc[0]:.3f})",
                    "verdict": verdict(parts) if len(moved) else UNRESOLVED,
                    "reason": "the density jump moves by more than two grid half-steps at these α" if len(moved) else
                              "the jump stays within the grid resolution at every α (a finer grid would decide)",
                    "criterion": "|beta*(q) - beta*(0)| > 2 × the combined half grid step at some α"})
    return out


# --- the document ------------------------------------------------------------------------------

def document(tables: dict[str, pd.DataFrame], fc: dict, provenance: dict | None = None) -> dict:
    crit = fc["criterion"]
    cal = calibration_rows(tables["calibration"])
    sections = {"exact currents": calibration_verdicts(cal),
                "controls": control_verdicts(tables["ring"], crit),
                "synchronized flow": sync_verdicts(tables["ring"], tables["open"], crit),
                "decoupled window": window_verdicts(tables["ring"], crit)}
    sens = [v for d in DENSITIES if d != PRIMARY for v in control_verdicts(tables["ring"], crit, d)[2:]
            + sync_verdicts(tables["ring"], tables["open"], crit, d) + window_verdicts(tables["ring"], crit, d)]
    bounds = phase_boundaries(tables["phase"])
    sections["phase boundaries"] = phase_verdicts(bounds)
    return {"sections": sections, "sensitivity": sens, "calibration": cal,
            "boundaries": json.loads(bounds.to_json(orient="records")),
            "ring_points": json.loads(point_states(tables["ring"], ["case", "p", "q", "rho"], crit)
                                      .to_json(orient="records")),
            "criterion": crit, "provenance": provenance or {}}


def _table(rows: list[dict]) -> list[str]:
    out = ["| question | value | verdict | reason | criterion |", "|---|---|---|---|---|"]
    out += [f"| {r['question']} | {r['value']} | **{r['verdict']}** | {r['reason']} | {r['criterion']} |" for r in rows]
    return out


def markdown(doc: dict, figures: list[str] = ()) -> str:
    counts = {}
    for rows in doc["sections"].values():
        for r in rows:
            counts[kind_of(r["verdict"])] = counts.get(kind_of(r["verdict"]), 0) + 1
    lines = ["# Follow-up study: synchronized flow, the open road and its phase diagram", "",
             "Generated by `snakemake -j2 followup` from `results/followup/` (nsos.studies.followup.report); every verdict "
             "is computed by the criterion in its row.  What the study does, its sources and its choices: "
             "docs/model.md (\"The open road\", \"Detectors\", \"Synchronized flow: the criterion\") and "
             "docs/figures.md (\"The follow-up study\").", "",
             "Verdicts: " + ", ".join(f"{k} {n}" for k, n in counts.items()), ""]
    for name, rows in doc["sections"].items():
        lines += [f"## {name[0].upper() + name[1:]}", "", *_table(rows), ""]
    lines += ["## Calibration points", "", "| reading | q | α | β | J | exact | z | how |", "|---|---|---|---|---|---|---|---|"]
    lines += [f"| {r['rule']} | {r['q']:g} | {r['alpha']:g} | {r['beta']:g} | {pm(r['flow'], r['se'], 4)} | "
              f"{r['exact']:.4f} | {r['z']:+.1f} | {r['how']} |" for r in doc["calibration"]]
    lines += ["", "## How the verdicts move with the local-density estimate", "",
              f"The primary estimate is `{PRIMARY}` (a loop's time occupancy); `density` is the hydrodynamic J/v̄ "
              "of the detector literature, `cell` the share of steps the detector cell is occupied.", "",
              *_table(doc["sensitivity"]), ""]
    b = pd.DataFrame([{k: float("nan") if v is None else v for k, v in r.items()} for r in doc["boundaries"]])
    if len(b):
        qs = sorted(b["q"].unique())
        lines += ["## Phase boundaries", "",
                  "beta*: the exit rate of the density jump (the low-/high-density line) at each entry rate α, ± half "
                  "the grid step.  α_c, β_c: the onsets of the maximal-current plateau along β = max and α = max "
                  "(n/a: no plateau on the grid); J_max the largest current of the grid.", "",
                  "| α | " + " | ".join(f"beta* (q = {q:g})" for q in qs) + " |", "|---" * (len(qs) + 1) + "|"]
        for a, g in b.groupby("alpha"):
            cells = []
            for q in qs:
                r = g[g["q"] == q]
                cells.append(pm(r["beta_star"].iloc[0], r["beta_star_se"].iloc[0]) if len(r) else "no jump")
            lines.append(f"| {a:g} | " + " | ".join(cells) + " |")
        lines += ["", "| q | α_c | β_c | J_max |", "|---|---|---|---|"]
        for q, g in b.groupby("q"):
            r = g.iloc[0]
            lines.append(f"| {q:g} | {pm(r['alpha_c'], r['alpha_c_se'])} | {pm(r['beta_c'], r['beta_c_se'])} | "
                         f"{r['J_max']:.3f} |")
        lines.append("")
    if figures:
        lines += ["## Figures", "", *[f"![{f}]({f})" for f in figures], ""]
    prov = doc.get("provenance") or {}
    if prov:
        lines += [f"{REPORT_PREFIX}{prov['stamp']}", ""]
    return "\n".join(lines)
