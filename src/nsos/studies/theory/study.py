"""The cluster approximations against the main run's fundamental diagrams (``snakemake -j2 theory``,
docs/theory.md): for every curve of Figs. 3 and 4, the n-cluster flows at the curve's own
densities beside the simulated flow and its σ (the NS map at q = 0 with the sizes ``theory.n``,
the NSOS map under the main run's reading at q > 0 with ``theory.n_overtaking``), and per
(vmax, p, q, n) the largest deviation.

It reads the tables of ``all`` (results/tables/fig03_*.csv, fig04_*.csv), whose rings have L
cells, and simulates each curve once more on a ring of ``theory.L_extrapolate`` cells with the same
seeds and steps: the theory is an infinite ring's, so it is compared with the simulated flow
extrapolated in 1/L from the two rings (:func:`extrapolate`; docs/theory.md, "The infinite ring").
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ...drawing.figures import figure
from ...point.params import ParameterError
from ...point.provenance import REPORT_PREFIX
from ...point.readings import DEFAULT
from .cluster import check_cluster
from .overtaking import check_nsos, cluster_flow

#: the figures whose tables it reads: number -> table name (the registry's, nsos.drawing.figures)
FIGURES = {n: figure(n).name for n in (3, 4)}

#: its table of one curve, and of the comparison
CURVE_COLUMNS = ["vmax", "p", "q", "n", "rho", "flow_sim", "flow_se", "flow_theory", "converged", "iterations", "error",
                 "L", "flow_L", "flow_L_se", "L2", "flow_L2", "flow_L2_se", "extrapolated"]
COMPARE_COLUMNS = ["vmax", "p", "q", "n", "points", "unconverged", "ring_only", "max_abs_dev", "at_rho", "mean_dev",
                   "max_z", "max_z_ring"]
#: where the two rings' flows differ by more than this fraction of the main ring's, the small ring is
#: in another state (it stays in free flow near a transition at which the large ring jams, or misses
#: the large ring's rigid platoon), not off by a 1/L bias (0.3 % at vmax = 1): the main ring alone
#: stands for the infinite one there (docs/theory.md, "The infinite ring")
SAME_STATE = 0.05
#: a σ below this is the rounding of an exact value (a deterministic run's seeds that agree): no z
SE_EXACT = 1e-12


def check(tc: dict) -> None:
    """ParameterError naming a bad key of the config's ``theory`` section."""
    for key in ("n", "n_overtaking"):
        ns = tc.get(key, [])
        if not ns or any(not isinstance(n, int) or isinstance(n, bool) or n < 1 for n in ns):
            raise ParameterError(f"theory.{key}={ns!r} is invalid: a list of cluster sizes, integers >= 1")
    L2 = tc.get("L_extrapolate")
    if isinstance(L2, bool) or not isinstance(L2, int) or L2 < 10:
        raise ParameterError(f"theory.L_extrapolate={L2!r} is invalid: a ring length, an integer >= 10")
    for key in ("tol", "max_iter"):
        v = tc.get(key)
        if not isinstance(v, (int, float)) or isinstance(v, bool) or not v > 0 or (key == "max_iter" and v != int(v)):
            raise ParameterError(f"theory.{key}={v!r} is invalid: a positive number" + (" (an integer)" if key == "max_iter" else ""))


def curves(config: dict) -> list[tuple[int, float, float]]:
    """The curves (vmax, p, q) of Figs. 3 and 4 in the config, each once, sorted."""
    f3, f4 = config["figures"]["fig03"], config["figures"]["fig04"]
    out = {(int(config["vmax"]), float(p), float(q)) for p in f3["p"] for q in f3["q"]}
    out |= {(int(v), float(p), float(q)) for v in f4["vmax"] for p, q in f4["pq"]}
    return sorted(out)


def sizes(vmax: int, q: float, tc: dict) -> list[int]:
    """The cluster sizes the approximation takes at (vmax, q): ``theory.n`` for the NS map,
    ``theory.n_overtaking`` for the NSOS map, less those too large at this vmax."""
    out = []
    for n in tc["n"] if q == 0 else tc["n_overtaking"]:
        try:
            check_cluster(0.5, vmax, 0.5, n)
            if q > 0:
                check_nsos(q, DEFAULT, 2 * vmax, n, vmax)  # the size limit, the same for every reading
        except ParameterError:
            continue
        out.append(n)
    return out


def curve_rows(table: pd.DataFrame, vmax: int, p: float, q: float) -> pd.DataFrame:
    """The simulated curve (vmax, p, q) of a figure table, by density."""
    t = table[(table["vmax"] == vmax) & np.isclose(table["p"], p) & np.isclose(table["q"], q)]
    return t.sort_values("rho")


def extrapolate(f1, s1, L1: int, f2, s2, L2: int):
    """The flow of the infinite ring from rings of L1 and L2 cells with independent seeds, assuming
    f(L) = f_inf + a / L: f_inf = f1 + (f1 - f2) L2 / (L1 - L2), and its σ from s1 and s2 (the
    weights (L1 / (L1 - L2)) and (L2 / (L1 - L2)) in quadrature)."""
    w1, w2 = L1 / (L1 - L2), L2 / (L1 - L2)
    return (w1 * np.asarray(f1) - w2 * np.asarray(f2),
            np.hypot(w1 * np.asarray(s1), w2 * np.asarray(s2)))


def infinite_ring(f1, s1, L1: int, f2, s2, L2: int):
    """(f_inf, σ, extrapolated): :func:`extrapolate` where the rings' flows agree within SAME_STATE of
    f1, the ring of L1 alone elsewhere."""
    f1, s1, f2, s2 = (np.asarray(a, dtype=float) for a in (f1, s1, f2, s2))
    f, s = extrapolate(f1, s1, L1, f2, s2, L2)
    same = np.abs(f1 - f2) <= SAME_STATE * np.abs(f1)
    return np.where(same, f, f1), np.where(same, s, s1), same


def ring_flows(vmax: int, p: float, q: float, rule: str, rhos, L: int, seeds: int, steps: int, discard: int):
    """(mean, σ) of the flow over ``seeds`` seeds at each density on a ring of L cells; ParameterError
    where a density is not N / L for an integer N (a ring of another density is another point)."""
    from ...point.params import Params, n_vehicles
    from ...runs.simulation import run_points

    for rho in rhos:
        if not math.isclose(n_vehicles(L, rho) / L, rho, rel_tol=0, abs_tol=1e-12):
            raise ParameterError(f"theory.L_extrapolate={L} is invalid: rho={rho:g} is not N/L on it (N = "
                                 f"{n_vehicles(L, rho)} gives {n_vehicles(L, rho) / L:g}); choose a ring whose "
                                 "length times every density of Figs. 3 and 4 is an integer")
    points = [Params(L, float(r), vmax, p, q, steps, discard, rule=rule if q > 0 else DEFAULT) for r in rhos]
    res = run_points(points, range(seeds), threads=1)[points[0].rule]
    f = np.array([r.flow for r in res]).reshape(len(points), seeds)
    return f.mean(axis=1), f.std(axis=1, ddof=1) / math.sqrt(seeds)


def run_curve(tables: dict[str, pd.DataFrame], vmax: int, p: float, q: float, tc: dict, rule: str,
              log=None) -> pd.DataFrame:
    """The theory at every density of the simulated curve (vmax, p, q) under the reading ``rule``
    beside the simulated flow of the infinite ring: CURVE_COLUMNS, one row per (n, rho).  ``tables``:
    the figure tables by name (FIGURES); the curve is taken from the first that has it (Fig. 3
    before Fig. 4: their points are the same simulations) and simulated again on a ring of
    ``tc["L_extrapolate"]`` cells with its seeds and steps (:func:`ring_flows`); ``flow_sim`` and
    ``flow_se`` are the extrapolation of the two where they are in the same state
    (:func:`infinite_ring`)."""
    sim = next((curve_rows(tables[name], vmax, p, q) for name in FIGURES.values()
                if name in tables and len(curve_rows(tables[name], vmax, p, q))), None)
    if sim is None:
        raise ParameterError(f"vmax={vmax}, p={p}, q={q}: no such curve in the tables {sorted(tables)}")
    L1, L2 = int(sim["L"].iloc[0]), int(tc["L_extrapolate"])
    if L2 >= L1:
        raise ParameterError(f"theory.L_extrapolate={L2} is invalid: it must be below the main run's L={L1}")
    f2, s2 = ring_flows(vmax, p, q, rule, sim["rho"].to_numpy(), L2, int(sim["n_seeds"].iloc[0]),
                        int(sim["steps"].iloc[0]), int(sim["discard"].iloc[0]))
    f_inf, s_inf, same = infinite_ring(sim["flow_mean"].to_numpy(), sim["flow_se"].to_numpy(), L1, f2, s2, L2)
    if log:
        log(f"vmax={vmax} p={p:g} q={q:g}: simulated on L = {L2}, extrapolated with L = {L1}")
    rows = []
    for n in sizes(vmax, q, tc):
        for i, r in enumerate(sim.itertuples()):
            st = cluster_flow(float(r.rho), vmax, p, n, q=q, rule=rule, tol=float(tc["tol"]),
                              max_iter=int(tc["max_iter"]))
            rows.append({"vmax": vmax, "p": p, "q": q, "n": n, "rho": float(r.rho), "flow_sim": float(f_inf[i]),
                         "flow_se": float(s_inf[i]), "flow_theory": st.flow, "converged": st.converged,
                         "iterations": st.iterations, "error": st.error, "L": L1, "flow_L": float(r.flow_mean),
                         "flow_L_se": float(r.flow_se), "L2": L2, "flow_L2": float(f2[i]), "flow_L2_se": float(s2[i]),
                         "extrapolated": bool(same[i])})
        if log:
            log(f"vmax={vmax} p={p:g} q={q:g} n={n}: {len(sim)} densities")
    return pd.DataFrame(rows, columns=CURVE_COLUMNS)


def _max_z(dev: pd.Series, se: pd.Series) -> float:
    ok = se > SE_EXACT
    return float((dev[ok].abs() / se[ok]).max()) if ok.any() else math.nan


def compare(curves_df: pd.DataFrame) -> pd.DataFrame:
    """Per (vmax, p, q, n): the converged points, the largest |f_theory − f_sim| and where, the mean
    signed deviation, the points where the main ring stands alone for the infinite one
    (``ring_only``), and the largest |z| = |Δ| / σ_sim (σ_sim > SE_EXACT only) against the infinite
    ring (``flow_sim``), and against the main run's ring alone (``max_z_ring``: the finite ring's bias
    counted as the theory's error)."""
    rows = []
    for (vmax, p, q, n), g in curves_df.groupby(["vmax", "p", "q", "n"], sort=True):
        ok = g[g["converged"]]
        dev = ok["flow_theory"] - ok["flow_sim"]
        k = dev.abs().idxmax() if len(ok) else None
        z = _max_z(dev, ok["flow_se"])
        z_ring = _max_z(ok["flow_theory"] - ok["flow_L"], ok["flow_L_se"])
        rows.append({"vmax": int(vmax), "p": float(p), "q": float(q), "n": int(n), "points": len(ok),
                     "unconverged": int(len(g) - len(ok)),
                     "ring_only": int((~ok["extrapolated"].astype(bool)).sum()) if "extrapolated" in ok else 0,
                     "max_abs_dev": float(dev.abs().max()) if len(ok) else math.nan,
                     "at_rho": float(ok.loc[k, "rho"]) if k is not None else math.nan,
                     "mean_dev": float(dev.mean()) if len(ok) else math.nan, "max_z": float(z),
                     "max_z_ring": z_ring})
    return pd.DataFrame(rows, columns=COMPARE_COLUMNS)


def markdown(cmp: pd.DataFrame, tc: dict, record: dict | None = None, own: dict | None = None) -> str:
    """results/theory/theory.md: the comparison table and how it was made (``record``: the simulated
    tables' provenance, ``own``: the theory's, nsos.point.provenance.collect)."""
    out = ["# The n-cluster approximation against the simulated fundamental diagrams", "",
           "Generated by `snakemake -j2 theory` from the curves of the main run's Figs. 3 and 4 (docs/theory.md: "
           "the NS map at q = 0, the NSOS map under the run's reading of rule 2(II) above).  Per (vmax, p, q) "
           "and cluster size n: the densities where the map converged "
           f"(tol = {tc['tol']:g}, at most {tc['max_iter']} maps), the largest |f_theory − f_sim| and its "
           "density, the mean signed deviation, and the largest |Δ|/σ_sim.  f_sim is the infinite ring's: the "
           f"main run's ring and a ring of L = {tc['L_extrapolate']} with the same seeds and steps, extrapolated "
           "in 1/L (docs/theory.md, \"The infinite ring\"), except at the densities of \"ring alone\", where the "
           f"two rings' flows differ by more than {SAME_STATE:.0%} (the small ring in another state: the main "
           "ring stands alone there); a σ below 1e-12 (an exact value) gives no z; the last column is the largest "
           "|z| against the main run's ring alone, which counts its finite size as the theory's error.", "",
           "| vmax | p | q | n | points | unconverged | ring alone | max abs dev | at rho | mean dev | max z | "
           "max z, ring L |",
           "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in cmp.itertuples():
        out.append(f"| {r.vmax} | {r.p:g} | {r.q:g} | {r.n} | {r.points} | {r.unconverged} | {r.ring_only} | "
                   f"{r.max_abs_dev:.4f} | "
                   f"{r.at_rho:g} | {r.mean_dev:+.4f} | {r.max_z:.3g} | {r.max_z_ring:.3g} |")
    tail = []
    if record:
        tail.append(f"the simulated tables: nsos {record.get('versions', {}).get('nsos', '?')}, commit "
                    f"{str(record.get('commit', '?'))[:12]}")
    if own:
        tail.append(f"the theory: nsos {own.get('versions', {}).get('nsos', '?')}, commit "
                    f"{str(own.get('commit', '?'))[:12]}{' (dirty)' if own.get('dirty') else ''}")
    if tail:
        out += ["", f"{REPORT_PREFIX}{'; '.join(tail)}"]
    return "\n".join(out + [""])


# --- the authors' two theory claims (arXiv:1806.02047, abstract), as verdicts -------------------

#: the density of the ablation: the jammed branch, where the rise is largest (docs/theory.md)
ABLATION_RHO = 0.5


def _peak(c: pd.DataFrame, col: str) -> float:
    """The density of the largest flow of a curve (grid maximum)."""
    return float(c.loc[c[col].idxmax(), "rho"])


def rise_verdict(cur: pd.DataFrame, vmax: int, rule: str, sigmas: float = 3.0) -> dict:
    """Claim T1: "overtaking raises the flow above the density of maximal flow" — does the n = 1 map
    reproduce the rise the simulation shows, and which term of rule 2 carries it?  For every (p, q > 0)
    at ``vmax``: above the NS curve's maximum, the densities where the simulated f(q) − f(0) exceeds
    ``sigmas`` σ, and the share of them where the map's f_1(q) − f_1(0) has its sign.  Reproduced
    where every (p, q) has the sign at ≥ 90 % of them, partly where some have it at ≥ 50 %.  The term:
    the map's rise at rho = ABLATION_RHO under the ns-failure reading (its failure branch is NS's,
    so only passing differs) as a share of the rise under ``rule``."""
    from ...report.verdicts import NOT, OK, PARTLY
    from .overtaking import cluster_flow as flow

    one = cur[(cur["vmax"] == vmax) & (cur["n"] == 1)]
    rows, shares = [], []
    for p in sorted(one["p"].unique()):
        base = one[np.isclose(one["p"], p) & (one["q"] == 0)].set_index("rho")
        if not len(base):
            continue
        peak = _peak(base.reset_index(), "flow_sim")
        ns = flow(ABLATION_RHO, vmax, p, 1).flow
        for q in sorted(x for x in one[np.isclose(one["p"], p)]["q"].unique() if x > 0):
            c = one[np.isclose(one["p"], p) & np.isclose(one["q"], q)].set_index("rho")
            common = [r for r in c.index if r > peak and r in base.index and c.loc[r, "converged"] and base.loc[r, "converged"]]
            d_sim = np.array([c.loc[r, "flow_sim"] - base.loc[r, "flow_sim"] for r in common])
            se = np.array([math.hypot(c.loc[r, "flow_se"], base.loc[r, "flow_se"]) for r in common])
            d_th = np.array([c.loc[r, "flow_theory"] - base.loc[r, "flow_theory"] for r in common])
            real = np.abs(d_sim) > sigmas * se
            agree = float(np.mean(np.sign(d_th[real]) == np.sign(d_sim[real]))) if real.any() else math.nan
            rows.append({"p": float(p), "q": float(q), "densities": int(real.sum()), "agree": agree,
                         "rises": int((d_sim[real] > 0).sum())})
            r0 = ABLATION_RHO
            shares.append({"p": float(p), "q": float(q), "rise": flow(r0, vmax, p, 1, q=q, rule=rule).flow - ns,
                           "passing": flow(r0, vmax, p, 1, q=q, rule="ns-failure").flow - ns})
    ok = [r for r in rows if r["densities"]]
    if not ok:
        verdict, why = NOT, "no density above the NS maximum where the simulated rise exceeds its σ band"
    elif all(r["agree"] >= 0.9 for r in ok):
        verdict, why = OK, "the map's rise has the simulation's sign at ≥ 90 % of the jammed densities for every (p, q)"
    elif any(r["agree"] >= 0.5 for r in ok):
        verdict, why = PARTLY, "the map's rise has the simulation's sign at ≥ 50 % of the jammed densities for some (p, q) only"
    else:
        verdict, why = NOT, "the map's rise has the opposite sign at most jammed densities"
    return {"claim": "overtaking raises the flow above the density of maximal flow (the theory says why)",
            "verdict": verdict, "reason": why, "curves": rows, "terms": shares}


def transition_verdict(cur: pd.DataFrame, vmax: int) -> dict:
    """Claim T2: "the influence on the transition density is dominated by p" — the density of
    maximal flow rho*(p, q) (grid maximum) moves more with p (at fixed q) than with q (at fixed p),
    in the simulation and in the map (n = 1, the size every q has).  Reproduced where both say so,
    partly where only one does, not reproduced where neither."""
    from ...report.verdicts import NOT, OK, PARTLY

    one = cur[(cur["vmax"] == vmax) & (cur["n"] == 1)]
    peaks = {}
    for (p, q), c in one.groupby(["p", "q"]):
        c = c[c["converged"]]
        if len(c):
            peaks[(float(p), float(q))] = (_peak(c, "flow_sim"), _peak(c, "flow_theory"))
    ps = sorted({p for p, _ in peaks})
    qs = sorted({q for _, q in peaks})
    out = {}
    for k, name in ((0, "simulation"), (1, "theory")):
        by_q = [max(peaks[(p, q)][k] for q in qs if (p, q) in peaks) - min(peaks[(p, q)][k] for q in qs if (p, q) in peaks)
                for p in ps]
        by_p = [max(peaks[(p, q)][k] for p in ps if (p, q) in peaks) - min(peaks[(p, q)][k] for p in ps if (p, q) in peaks)
                for q in qs if sum((p, q) in peaks for p in ps) > 1]
        out[name] = {"spread_over_q": max(by_q) if by_q else math.nan, "spread_over_p": max(by_p) if by_p else math.nan}
    says = {n: v["spread_over_p"] > v["spread_over_q"] for n, v in out.items()}
    verdict = OK if all(says.values()) else PARTLY if any(says.values()) else NOT
    why = "; ".join(f"{n}: rho* spreads {v['spread_over_p']:.3g} over p, {v['spread_over_q']:.3g} over q"
                    for n, v in out.items())
    return {"claim": "the transition density's dependence on overtaking is dominated by p",
            "verdict": verdict, "reason": why, "peaks": {f"p={p:g},q={q:g}": v for (p, q), v in sorted(peaks.items())},
            **out}


def claims_markdown(claims: list[dict]) -> str:
    """The verdicts' section of theory.md."""
    out = ["", "## The authors' theory claims (arXiv:1806.02047, abstract)", "",
           "| claim | verdict | reason |", "| --- | --- | --- |"]
    out += [f"| {c['claim']} | **{c['verdict']}** | {c['reason']} |" for c in claims]
    rise = next((c for c in claims if "terms" in c), None)
    if rise and rise["curves"]:
        out += ["", "Claim T1 per curve: above the NS curve's maximum, the densities where the simulated "
                "f(q) − f(0) exceeds 3σ, how many of them rise, and the share where the n = 1 map's rise has "
                "the same sign:", "", "| p | q | densities | rising | same sign |", "| --- | --- | --- | --- | --- |"]
        out += [f"| {r['p']:g} | {r['q']:g} | {r['densities']} | {r['rises']} | {r['agree']:.0%} |" for r in rise["curves"]]
    if rise and rise["terms"]:
        out += ["", f"The rise at rho = {ABLATION_RHO:g} in the n = 1 map, and the part of it that remains when a "
                "failed overtaker moves as an ordinary vehicle (the ns-failure reading: only passing differs "
                "from NS):", "", "| p | q | rise | by passing alone |", "| --- | --- | --- | --- |"]
        out += [f"| {t['p']:g} | {t['q']:g} | {t['rise']:+.4f} | {t['passing']:+.4f} |" for t in rise["terms"]]
    return "\n".join(out + [""])


def warm() -> None:
    """Compile the cluster map and the ring runs of a curve once, before the curves run side by side."""
    cluster_flow(0.3, 2, 0.25, 2)
    for q in (0.0, 0.25):
        ring_flows(2, 0.25, q, "headway", [0.2, 0.3], 20, 2, 20, 10)
