"""The slow-to-start study's verdicts (the main report's four kinds) from its tables, and vdr.md /
vdr.json (docs/vdr.md says what each criterion is and why).

The *window of metastability* of a curve is the set of densities where the flow from the homogeneous
start exceeds the flow from the jammed start by more than ``sigmas`` standard errors and by more than
the fraction ``min_gap`` of the homogeneous flow (both stationary averages over the sampled steps of
the same seeds: the common random numbers make σ so small that a relaxation of the headways,
not a second branch, would pass the first test alone); its edges are the first and the last such
density and its width the number of such densities times the grid step.  Their σ is
the standard deviation over ``bootstrap`` resamples of the seeds (the two starts of a seed share its
random numbers and are resampled together).  Calibrated on the control p = 0, whose branches are exact (docs/model.md): the homogeneous start
never has a standing vehicle up to rho = 1/2 and flows f = rho vmax up to 1/(vmax + 1), 1 - rho
above; the jam carries (1 - p0)(1 - rho) above rho_out = (1 - p0)/(vmax + 1 - p0) while it lasts
(on a finite ring its length wanders and it can dissolve close to rho_out).
"""

from __future__ import annotations

import json

import numpy as np
import pandas as pd

from ...point.grids import expand_grid
from ...runs.outflow import exact_outflow, exact_outflow_density
from ...point.provenance import REPORT_PREFIX
from .study import gather, grid_step

#: the verdict kinds (nsos.report's)
REPRODUCED, PARTLY, NOT_REPRODUCED, UNRESOLVED = "reproduced", "partly", "not reproduced", "unresolved"
KEY = ["case", "L", "p", "p0", "q", "rule"]
#: the outflow table's key of a curve (nsos.studies.vdr.study.run_outflow)
OUTFLOW_KEY = ["case", "p", "p0", "q", "rule"]


def _flows(b: pd.DataFrame) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(rhos, flow[start, rho, seed]) of one curve's rows (homogeneous first, then jam)."""
    rhos = np.sort(b["rho"].unique())
    f = np.stack([b[b["start"] == s].pivot(index="rho", columns="seed", values="flow").loc[rhos].to_numpy()
                  for s in ("homogeneous", "jam")])
    return rhos, f, b["seed"].unique()


def window_of(rhos: np.ndarray, f: np.ndarray, sigmas: float, min_gap: float) -> np.ndarray:
    """The metastable densities' mask: mean(f_hom - f_jam) above sigmas times its standard error over
    seeds and above min_gap times the homogeneous branch's mean flow."""
    d = f[0] - f[1]
    n = d.shape[1]
    se = d.std(axis=1, ddof=1) / np.sqrt(n) if n > 1 else np.zeros(len(rhos))
    m = d.mean(axis=1)
    return (m > sigmas * se) & (m > min_gap * f[0].mean(axis=1))


def _edges(rhos, mask, step) -> tuple[float, float, float]:
    if not mask.any():
        return float("nan"), float("nan"), 0.0
    idx = np.flatnonzero(mask)
    return float(rhos[idx[0]]), float(rhos[idx[-1]]), float(mask.sum() * step)


def windows(branches: pd.DataFrame, sigmas: float, min_gap: float, bootstrap: int, step: float,
            seed: int = 0) -> pd.DataFrame:
    """Per curve (KEY): the window's edges rho_lo, rho_hi, its width (grid points x step) and their
    bootstrap σ, the branches' largest flows and the seeds."""
    rng = np.random.default_rng(seed)
    rows = []
    for key, b in branches.groupby(KEY, sort=True):
        rhos, f, seeds = _flows(b)
        lo, hi, width = _edges(rhos, window_of(rhos, f, sigmas, min_gap), step)
        boots = []
        for _ in range(bootstrap):
            pick = rng.integers(0, f.shape[2], f.shape[2])
            boots.append(_edges(rhos, window_of(rhos, f[:, :, pick], sigmas, min_gap), step))
        boots = np.array(boots)
        fm = f.mean(axis=2)
        fse = f.std(axis=2, ddof=1) / np.sqrt(f.shape[2])
        ih, ij = int(np.argmax(fm[0])), int(np.argmax(fm[1]))
        rows.append({**dict(zip(KEY, key)), "seeds": int(f.shape[2]), "rho_lo": lo, "rho_hi": hi, "width": width,
                     "rho_lo_se": float(np.nanstd(boots[:, 0])) if np.isfinite(boots[:, 0]).any() else float("nan"),
                     "rho_hi_se": float(np.nanstd(boots[:, 1])) if np.isfinite(boots[:, 1]).any() else float("nan"),
                     "width_se": float(boots[:, 2].std()),
                     "fmax_hom": float(fm[0, ih]), "fmax_hom_se": float(fse[0, ih]), "rho_fmax_hom": float(rhos[ih]),
                     "fmax_jam": float(fm[1, ij]), "fmax_jam_se": float(fse[1, ij]), "rho_fmax_jam": float(rhos[ij])})
    return pd.DataFrame(rows)


def lifetime_summary(lifetimes: pd.DataFrame) -> pd.DataFrame:
    """Per (p, p0, q, rho): the seeds whose homogeneous start broke down within the run, and the
    quartiles of the breakdown time over all seeds (a survivor counts as longer than the run, so a
    quartile is only given where more seeds than that broke down)."""
    rows = []
    for (p, p0, q, rho), g in lifetimes.groupby(["p", "p0", "q", "rho"], sort=True):
        steps = int(g["steps"].iloc[0])
        broken = int((g["breakdown"] >= 0).sum())
        t = np.sort(np.where(g["breakdown"] >= 0, g["breakdown"], steps + 1))  # survivors last
        n = len(t)
        out = {}
        for name, level in (("t25", 0.25), ("t50", 0.5), ("t75", 0.75)):
            # the quartile interpolates order statistics up to this one: a survivor there leaves it unknown
            out[name] = float(np.quantile(t, level)) if int(np.ceil(level * (n - 1))) < broken else float("nan")
        rows.append({"p": p, "p0": p0, "q": q, "rho": rho, "seeds": n, "broken": broken, "steps": steps, **out})
    return pd.DataFrame(rows)


def _v(verdict, reason, **numbers) -> dict:
    return {"verdict": verdict, "reason": reason, **numbers}


def _fmt_window(w) -> str:
    if w["width"] == 0:
        return "empty"
    return (f"[{w['rho_lo']:.3f} ± {w['rho_lo_se']:.3f}, {w['rho_hi']:.3f} ± {w['rho_hi_se']:.3f}], width "
            f"{w['width']:.3f} ± {w['width_se']:.3f}")


def _outflow_of(out: pd.DataFrame, case: str, p0: float, q: float = 0.0, rule: str | None = None) -> pd.Series:
    """The outflow row of one curve (NS and the control: their one row, whatever the reading)."""
    o = out[(out["case"] == case) & np.isclose(out["p0"], p0) & np.isclose(out["q"], q)]
    if rule is not None and case == "NSOS":
        o = o[o["rule"] == rule]
    return o.iloc[0]


def _edges_by_ring(win: pd.DataFrame) -> str:
    return "; ".join(f"L = {int(w['L'])}: {_fmt_window(w)}" for _, w in win.sort_values("L").iterrows())


def verdicts(win: pd.DataFrame, life: pd.DataFrame, vc: dict, branches: pd.DataFrame, out: pd.DataFrame) -> dict:
    """The sections of the report: the control, Barlovic et al.'s statements, the window of the
    infinite road, the lifetimes and the new questions (one verdict per NSOS curve: its window, its
    jam's outflow).  Each claim is decided on the largest ring that simulates it (``L``'s last for
    NS and the control, ``nsos_L``'s last for NSOS); the smaller rings show what a finite ring does."""
    k, vmax = float(vc["sigmas"]), int(vc["vmax"])
    step = grid_step(vc)
    rhos = np.array(expand_grid(vc["grid"]))
    big, big_nsos = max(vc["L"]), max(vc["nsos_L"])
    out_sections = {name: [] for name in SECTION_TITLES}
    # the control: p = 0, whose branches are exact
    ctl = win[win["case"] == "control p = 0"]
    for p0, ws in ctl.groupby("p0"):
        w = ws[ws["L"] == big].iloc[0]
        rho_out = exact_outflow_density(vmax, p0)
        hom = branches[(branches["case"] == "control p = 0") & (branches["p0"] == p0) & (branches["start"] == "homogeneous")]
        N = np.floor(hom["rho"].to_numpy() * hom["L"].to_numpy() + 0.5)
        exact = np.where(hom["rho"].to_numpy() <= 0.5, np.minimum(N * vmax, hom["L"].to_numpy() - N) / hom["L"].to_numpy(),
                         np.nan)
        inside = np.isfinite(exact)
        hom_ok = bool(np.allclose(hom["flow"].to_numpy()[inside], exact[inside], rtol=0, atol=1e-12))
        top = float(max(r for r in rhos if r <= 0.5 + 1e-12))
        hi_ok = np.isclose(w["rho_hi"], top)
        lo_ok = w["rho_lo"] > rho_out and w["rho_lo"] <= rho_out + 3 * step + 1e-12
        verdict = REPRODUCED if hom_ok and hi_ok and lo_ok else (PARTLY if hom_ok and hi_ok else NOT_REPRODUCED)
        j = _outflow_of(out, "control p = 0", p0)
        out_sections["control"].append(_v(
            verdict, f"p = 0, p0 = {p0:g}: the homogeneous branch {'equals' if hom_ok else 'differs from'} "
                     f"min(rho vmax, 1 - rho) at every density up to 1/2 on every ring; on L = {big} the criterion's "
                     f"window {_fmt_window(w)}, exact (rho_out = {rho_out:.4f}, 1/2] on the grid up to {top:.3f} (lower "
                     f"edge {'within' if lo_ok else 'not within'} 3 grid steps above rho_out); the detector's outflow "
                     f"{j['j_out']:.4f} ± {j['j_out_se']:.4f} against the exact {exact_outflow(vmax, p0):.4f}; "
                     f"by ring: {_edges_by_ring(ws)}",
            claim="the criterion finds the exact window at p = 0", p0=p0, L=big, rho_lo=w["rho_lo"], rho_hi=w["rho_hi"],
            rho_out=rho_out, homogeneous_exact=hom_ok, j_out=float(j["j_out"]), j_out_se=float(j["j_out_se"])))
    ns = win[win["case"] == "NS"]
    for p0, ws in ns.groupby("p0", sort=False):
        w = ws[ws["L"] == big].iloc[0]
        n = int(w["seeds"])
        verdict = REPRODUCED if w["width"] >= 2 * step else (PARTLY if w["width"] > 0 else NOT_REPRODUCED)
        out_sections["barlovic"].append(_v(
            verdict, f"vmax = {vmax}, p = {w['p']:g}, p0 = {p0:g}, L = {big}, {n} seeds: window {_fmt_window(w)} (a "
                     f"metastable density: the homogeneous start's flow above the jammed start's by more than {k:g}σ); "
                     f"by ring: {_edges_by_ring(ws)}",
            claim="the VDR model has metastable homogeneous states of high flow (hysteresis)", p0=p0, L=big,
            rho_lo=w["rho_lo"], rho_hi=w["rho_hi"], width=w["width"]))
        j = _outflow_of(out, "NS", p0)
        gap = w["fmax_hom"] - j["j_out"]
        se = float(np.hypot(w["fmax_hom_se"], j["j_out_se"]))
        verdict = REPRODUCED if gap > k * se else (UNRESOLVED if gap > 0 else NOT_REPRODUCED)
        out_sections["barlovic"].append(_v(
            verdict, f"p0 = {p0:g}: the outflow of a jam of {int(j['N'])} vehicles by a detector {int(j['detector'])} "
                     f"cells ahead of its front, {j['j_out']:.4f} ± {j['j_out_se']:.4f} ({int(j['seeds'])} seeds), "
                     f"against the homogeneous branch's largest flow {w['fmax_hom']:.4f} ± {w['fmax_hom_se']:.4f} "
                     f"(rho = {w['rho_fmax_hom']:.3f}, L = {big}): {gap / w['fmax_hom']:.0%} lower",
            claim="the outflow of a jam lies well below the maximal flow of homogeneous traffic", p0=p0,
            fmax_hom=w["fmax_hom"], j_out=float(j["j_out"]), j_out_se=float(j["j_out_se"])))
        # the window of the infinite road: its lower edge is the outflow's density
        small = ws[ws["L"] == min(vc["L"])].iloc[0]
        d = w["rho_lo"] - j["rho_out"]
        sc = float(np.hypot(np.nan_to_num(w["rho_lo_se"]), j["rho_out_se"]))
        if not np.isfinite(d):
            verdict, what = NOT_REPRODUCED, "the ring has no window"
        elif -k * sc - 1e-12 <= d <= step + k * sc + 1e-12:
            verdict, what = REPRODUCED, f"within one grid step ({step:g}) and {k:g}σ above it"
        elif d > 0 and w["rho_lo"] < small["rho_lo"]:
            verdict, what = PARTLY, f"above it by {d:.3f}, falling towards it with L (from {small['rho_lo']:.3f} at L = {int(small['L'])})"
        else:
            verdict, what = NOT_REPRODUCED, f"{d:+.3f} from it"
        his = ws.sort_values("L")["rho_hi"].to_numpy()
        trend = ("falls" if his[-1] < his[0] else "rises" if his[-1] > his[0] else "stays") + \
            f" from {his[0]:.3f} to {his[-1]:.3f}"
        out_sections["road"].append(_v(
            verdict, f"p0 = {p0:g}: rho_out = J_out / (vmax - p) = {j['rho_out']:.4f} ± {j['rho_out_se']:.4f}; the lower "
                     f"edge on L = {big} is {w['rho_lo']:.3f}, {what}; the upper edge at {vc['steps'] - vc['discard']} "
                     f"sampled steps {trend} over L = {min(vc['L'])} … {big} (a larger ring nucleates a jam sooner)",
            claim="in the infinite road the window starts at the density of a jam's outflow", p0=p0, L=big,
            rho_lo=w["rho_lo"], rho_out=float(j["rho_out"]), rho_out_se=float(j["rho_out_se"]),
            rho_hi_by_L={int(x["L"]): float(x["rho_hi"]) for _, x in ws.iterrows()},
            rho_lo_by_L={int(x["L"]): float(x["rho_lo"]) for _, x in ws.iterrows()}))
    # lifetimes: inside the NS window, the median time to the first jam falls with rho
    for (p0, q), g in life[life["p"] > 0].groupby(["p0", "q"]):
        g = g.sort_values("rho")
        t = g["t50"].to_numpy()
        fin = np.isfinite(t)
        if fin.sum() >= 3 and np.ptp(t[fin]) > 0:
            from scipy.stats import spearmanr

            r = float(spearmanr(g["rho"][fin], t[fin]).statistic)
            verdict = REPRODUCED if r < -0.5 else (PARTLY if r < 0 else NOT_REPRODUCED)
            reason = (f"p0 = {p0:g}, q = {q:g}: the median time to the first jam over {int(g['seeds'].iloc[0])} "
                      f"seeds, at the {int(fin.sum())} densities where more than half broke down, falls from "
                      f"{t[fin][0]:.0f} steps (rho = {g['rho'][fin].iloc[0]:.3f}) to {t[fin][-1]:.0f} (rho = "
                      f"{g['rho'][fin].iloc[-1]:.3f}); Spearman {r:.2f}")
        else:
            verdict, r = UNRESOLVED, float("nan")
            reason = (f"p0 = {p0:g}, q = {q:g}: at {int(fin.sum())} densities did more than half of the "
                      f"{int(g['seeds'].iloc[0])} seeds break down within {int(g['steps'].iloc[0])} steps (with "
                      "different medians); elsewhere the homogeneous state outlives the run")
        out_sections["lifetimes"].append(_v(verdict, reason, claim="the metastable state lives shorter at higher density",
                                            p0=float(p0), q=float(q), spearman=r))
    # the new questions: does overtaking shrink, close or widen the window; does it raise a jam's outflow?
    nsos = win[win["case"] == "NSOS"]
    for _, w in nsos[nsos["L"] == big_nsos].iterrows():
        base = ns[(ns["p0"] == w["p0"]) & (ns["L"] == big_nsos)].iloc[0]
        d = w["width"] - base["width"]
        se = float(np.hypot(w["width_se"], base["width_se"]))
        # a width is a count of grid densities: a change of one grid step is the edges' resolution
        decided = max(k * se, step + 1e-12)
        if w["width"] == 0:
            verdict, what = REPRODUCED, "closes it"
        elif d < -decided:
            verdict, what = PARTLY, "shrinks it"
        elif d > decided:
            verdict, what = NOT_REPRODUCED, "widens it"
        elif k * se <= step:
            verdict, what = NOT_REPRODUCED, "leaves it as it is (within one grid step)"
        else:
            verdict, what = UNRESOLVED, f"moves it by less than {k:g}σ (unresolved at {int(w['seeds'])} seeds)"
        end = "; it reaches the grid's last density and may extend beyond" if w["rho_hi"] >= rhos[-1] - 1e-12 else ""
        others = nsos[(nsos["p0"] == w["p0"]) & (nsos["q"] == w["q"]) & (nsos["rule"] == w["rule"]) & (nsos["L"] != big_nsos)]
        elsewhere = "".join(f"; on L = {int(o['L'])}: {_fmt_window(o)} against NS's "
                            f"{_fmt_window(ns[(ns['p0'] == w['p0']) & (ns['L'] == o['L'])].iloc[0])}"
                            for _, o in others.sort_values("L").iterrows())
        j, j0 = _outflow_of(out, "NSOS", w["p0"], w["q"], w["rule"]), _outflow_of(out, "NS", w["p0"])
        out_sections["overtaking"].append(_v(
            verdict, f"q = {w['q']:g}, {w['rule']}, p0 = {w['p0']:g}, L = {big_nsos}: overtaking {what}: "
                     f"{_fmt_window(w)} against NS's {_fmt_window(base)} (width {d:+.3f} ± {se:.3f}){end}; its jam's "
                     f"rho_out {j['rho_out']:.4f} (NS {j0['rho_out']:.4f}){elsewhere}",
            claim="overtaking dissolves the metastable branch", p0=w["p0"], q=w["q"], rule=w["rule"], L=big_nsos,
            width=w["width"], width_ns=base["width"], change=d, change_se=se))
    for _, j in out[out["case"] == "NSOS"].iterrows():
        j0 = _outflow_of(out, "NS", j["p0"])
        d = j["j_out"] - j0["j_out"]
        se = float(np.hypot(j["j_out_se"], j0["j_out_se"]))
        if d > k * se:
            verdict, what = REPRODUCED, "raises it"
        elif d < -k * se:
            verdict, what = NOT_REPRODUCED, "lowers it"
        elif k * se < 0.01 * j0["j_out"]:
            verdict, what = NOT_REPRODUCED, f"leaves it as it is (within {k:g}σ, below 1 %)"
        else:
            verdict, what = UNRESOLVED, f"moves it by less than {k:g}σ (unresolved at {int(j['seeds'])} seeds)"
        out_sections["outflow"].append(_v(
            verdict, f"q = {j['q']:g}, {j['rule']}, p0 = {j['p0']:g}: overtaking {what}: J_out = {j['j_out']:.4f} ± "
                     f"{j['j_out_se']:.4f} against NS's {j0['j_out']:.4f} ± {j0['j_out_se']:.4f} ({d / j0['j_out']:+.0%})",
            claim="overtaking raises a jam's outflow", p0=float(j["p0"]), q=float(j["q"]), rule=j["rule"],
            j_out=float(j["j_out"]), j_out_ns=float(j0["j_out"]), change=float(d), change_se=se))
    return out_sections


SECTION_TITLES = {"control": "The control: p = 0, where the window is exact",
                  "barlovic": "Barlovic et al.'s statements (vmax = 5, p = 1/64)",
                  "road": "The window of the infinite road",
                  "lifetimes": "The lifetime of the homogeneous state",
                  "overtaking": "The new question: what overtaking does to the window",
                  "outflow": "The new question: what overtaking does to a jam's outflow"}


def markdown(sections: dict, vc: dict, stamp: str) -> str:
    lines = ["# Slow-to-start under overtaking: the study's verdicts", "",
             f"{REPORT_PREFIX}{stamp}", "",
             f"Rings L = {', '.join(str(L) for L in vc['L'])} with {', '.join(str(s) for s in vc['seeds'])} seeds per "
             f"point (NSOS on L = {', '.join(str(L) for L in vc['nsos_L'])}), vmax = {vc['vmax']}, p = {vc['p']:g}, "
             f"p0 ∈ {{{', '.join(f'{x:g}' for x in vc['p0'])}}}, densities every {grid_step(vc):g}, steps "
             f"{vc['discard']}–{vc['steps']} sampled; a density is metastable where the homogeneous start's flow "
             f"exceeds the jammed start's by more than {vc['sigmas']:g}σ; a jam's outflow from {vc['outflow']['N']} "
             f"vehicles at rest, {vc['outflow']['seeds']} seeds, by a detector {vc['outflow']['detector']} cells ahead "
             "(docs/vdr.md).", ""]
    for name, title in SECTION_TITLES.items():
        lines += [f"## {title}", "", "| claim | verdict | reason |", "| --- | --- | --- |"]
        lines += [f"| {v['claim']} | **{v['verdict']}** | {v['reason']} |" for v in sections[name]]
        lines.append("")
    return "\n".join(lines)


def write_report(tables: dict, vc: dict, record: dict, md_path, json_path) -> dict:
    from ...point.io import atomic_path
    from ...point.provenance import stamp

    tables = gather(tables)
    win = windows(tables["branches"], float(vc["sigmas"]), float(vc["min_gap"]), int(vc["bootstrap"]), grid_step(vc))
    life = lifetime_summary(tables["lifetimes"])
    sections = verdicts(win, life, vc, tables["branches"], tables["outflow"])
    doc = {"provenance": record, "config": vc, "sections": sections, "windows": win.to_dict(orient="records"),
           "outflow": tables["outflow"].to_dict(orient="records"), "lifetimes": life.to_dict(orient="records")}
    with atomic_path(json_path) as tmp:
        tmp.write_text(json.dumps(doc, indent=1, sort_keys=True, default=float) + "\n")
    with atomic_path(md_path) as tmp:
        tmp.write_text(markdown(sections, vc, stamp(record) if record else "no provenance record") + "\n")
    return doc
