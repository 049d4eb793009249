"""Per-figure tables from the per-seed simulation tables: mean, standard error, seeds per point.

The ``*_tables`` functions are the registry's table builders (``nsos.drawing.figures``): each takes
``runs``, the concatenation of a figure's simulation outputs, and ``cfg``, the sub-config its
entry declares, and returns {"table": DataFrame} plus {"fit": DataFrame} for the figures with
fits.  ``runs`` is sorted here by (curve, rho, seed), so the result never depends on how seeds
were split into jobs.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from . import fits as analysis
from ..point.variants import MODELS

KEY = ["L", "vmax", "p", "q", "steps", "discard"]
OBS = ["flow", "mean_velocity", "success_rate", "order_parameter"]


def _sorted(runs: pd.DataFrame) -> pd.DataFrame:
    return runs.sort_values(KEY + ["rho", "seed"], kind="mergesort").reset_index(drop=True)


def g_columns(runs: pd.DataFrame) -> list[str]:
    return sorted((c for c in runs.columns if c.startswith("g") and c[1:].isdigit()), key=lambda c: int(c[1:]))


def stationary(runs: pd.DataFrame) -> pd.DataFrame:
    """One row per (curve, rho): n_seeds and {obs}_mean, {obs}_se for f, f/rho, S, m (and the two-lane
    road's own observables, nsos.point.variants.Model.columns, where the runs have them)."""
    rows = []
    obs = OBS + [c for m in MODELS.values() for c in m.columns if c in runs.columns]
    for key, d in _sorted(runs).groupby(KEY + ["rho", "N"], sort=True):
        row = dict(zip(KEY + ["rho", "N"], key))
        row["n_seeds"] = len(d)
        for o in obs:
            m, se, n = analysis.mean_se(d[o].to_numpy())
            row[f"{o}_mean"], row[f"{o}_se"] = float(m), float(se)
        rows.append(row)
    return pd.DataFrame(rows)


def _per_seed_matrix(d: pd.DataFrame, col: str):
    """seeds x rho matrix of one column (every rho of a curve has the same seeds)."""
    w = d.pivot(index="seed", columns="rho", values=col).sort_index()
    return w.columns.to_numpy(float), w.to_numpy(float)


def relaxation(runs: pd.DataFrame, B: int) -> pd.DataFrame:
    """tau(rho) per curve (eq. 2) with its bootstrap SE, and v_inf."""
    rows = []
    for key, d in _sorted(runs).groupby(KEY, sort=True):
        k = dict(zip(KEY, key))
        t_relax = int(k["discard"])
        rho, S = _per_seed_matrix(d, "transient_velocity_sum")
        _, V = _per_seed_matrix(d, "mean_velocity")
        Ns = d.groupby("rho")["N"].first().to_numpy()
        tau, tau_se = analysis.tau_with_se(S, V, k["p"], t_relax, B)
        vm, vse, n = analysis.mean_se(V)
        for i, r in enumerate(rho):
            rows.append({**k, "rho": r, "N": int(Ns[i]), "n_seeds": int(n[i]), "t_relax": t_relax,
                         "vinf_mean": vm[i], "vinf_se": vse[i], "tau": tau[i], "tau_se": tau_se[i]})
    return pd.DataFrame(rows)


def relaxation_critical(runs: pd.DataFrame, cfg: dict):
    """Fig. 9: tau(rho) per ring and the finite-size scaling of its peak under two protocols.

    ``rho_c`` (rings ``figures.fig09.L``, grids through rho_c = 1/(vmax+1)): tau_m = tau(rho_c) and
    the FWHM at half of it (``analysis.peak_at``); ``paper_grid`` (rings ``figures.fig09.paper_grid.L``
    on a fixed grid): the parabola vertex and FWHM of ``analysis.peak``, the paper's apparent
    protocol.  Per protocol: tau_m ~ L^z and sigma ~ L^(-1/mu), weighted fits with their reduced
    chi^2; the SEs of z and mu from refitting B bootstrap replicates (seeds resampled per ring)."""
    B = int(cfg["bootstrap"])
    rho_c = 1.0 / (int(cfg["vmax"]) + 1)
    scaled = set(int(L) for L in cfg["figures"]["fig09"]["L"])
    table = relaxation(runs, B)
    table["protocol"] = np.where(table["L"].isin(scaled), "rho_c", "paper_grid")
    peaks, reps = [], {}
    for key, d in _sorted(runs).groupby(KEY, sort=True):
        k = dict(zip(KEY, key))
        proto = "rho_c" if int(k["L"]) in scaled else "paper_grid"
        t_relax = int(k["discard"])
        rho, S = _per_seed_matrix(d, "transient_velocity_sum")
        _, V = _per_seed_matrix(d, "mean_velocity")

        def estimate(idx, rho=rho, S=S, V=V, p=k["p"], t_relax=t_relax, proto=proto):
            tau = analysis.tau_from_means(S[idx].mean(0), V[idx].mean(0), p, t_relax)
            return analysis.peak_at(rho, tau, rho_c) if proto == "rho_c" else analysis.peak(rho, tau)

        x0, h, w = estimate(np.arange(S.shape[0]))
        boot = analysis.bootstrap_values(estimate, S.shape[0], B)
        reps[tuple(key)] = boot
        se = analysis.spread(boot)
        peaks.append({"protocol": proto, **k, "rho_peak": x0, "rho_peak_se": se[0], "tau_m": h, "tau_m_se": se[1],
                      "sigma": w, "sigma_se": se[2], "n_seeds": S.shape[0], "n_rho": len(rho),
                      "grid_step": analysis.grid_step_at(rho, rho_c)})
        peaks[-1]["width_steps"] = w / peaks[-1]["grid_step"]  # how finely the grid resolves the FWHM
    fit = pd.DataFrame(peaks)
    laws = []
    for (proto, p, q, vmax), d in fit.groupby(["protocol", "p", "q", "vmax"], sort=True):
        d = d.sort_values("L")
        boot = np.stack([reps[tuple(r[c] for c in KEY)] for _, r in d.iterrows()])  # (L, B, 3)
        z, _, z_chi2 = analysis.power_law_chi2(d["L"], d["tau_m"], d["tau_m_se"])
        e, _, e_chi2 = analysis.power_law_chi2(d["L"], d["sigma"], d["sigma_se"])
        zb = [analysis.power_law_chi2(d["L"], boot[:, b, 1], d["tau_m_se"])[0] for b in range(boot.shape[1])]
        eb = [analysis.power_law_chi2(d["L"], boot[:, b, 2], d["sigma_se"])[0] for b in range(boot.shape[1])]
        e_se = float(analysis.spread(eb))
        mu = -1 / e if np.isfinite(e) and e != 0 else np.nan
        laws.append({"protocol": proto, "p": p, "q": q, "vmax": vmax, "z": z, "z_se": float(analysis.spread(zb)),
                     "z_chi2_red": z_chi2, "sigma_exponent": e, "sigma_exponent_se": e_se,
                     "sigma_chi2_red": e_chi2, "mu": mu, "mu_se": e_se / e**2 if np.isfinite(mu) else np.nan,
                     "n_L": len(d)})
    fit = fit.merge(pd.DataFrame(laws), on=["protocol", "p", "q", "vmax"], how="left")
    return table, fit


def correlation(runs: pd.DataFrame) -> pd.DataFrame:
    """Long table of g(r): one row per (curve, rho, r) with g_mean, g_se, n_seeds."""
    gc = g_columns(runs)
    rows = []
    for key, d in _sorted(runs).groupby(KEY + ["rho", "N"], sort=True):
        m, se, n = analysis.mean_se(d[gc].to_numpy())
        for r in range(len(gc)):
            rows.append({**dict(zip(KEY + ["rho", "N"], key)), "r": r, "g_mean": m[r], "g_se": se[r],
                         "n_seeds": int(n[r])})
    return pd.DataFrame(rows)


XI_COLUMNS = ["xi", "xi_se", "A", "xi_tail", "xi_tail_se", "B", "n_fit", "chi2_red", "model"]


def xi(runs: pd.DataFrame, cfg: dict, B: int, rho_only=None):
    """Correlation length per (curve, rho) (``analysis.leading_decay``), the window maxima it was
    fitted to and, at ``rho_only``, the sensitivity rows (rule 'all', 'K2'..'K8'; the estimate itself
    is rule 'leading')."""
    c = cfg["correlation"]
    gc = g_columns(runs)
    rows, amps = [], []
    for key, d in _sorted(runs).groupby(KEY + ["rho", "N"], sort=True):
        k = dict(zip(KEY + ["rho", "N"], key))
        if rho_only is not None and not np.isclose(k["rho"], rho_only):
            continue
        res = analysis.correlation_length(d[gc].to_numpy(), int(k["vmax"]) + 1, c["noise_sigmas"], c["min_points"],
                                          B, sensitivity=rho_only is not None)
        base = {**k, "n_seeds": len(d)}
        rows.append({**base, "rule": "leading", **{col: res[col] for col in XI_COLUMNS}})
        for alt in res.get("rules", []):
            rows.append({**base, **{col: np.nan for col in XI_COLUMNS}, **alt, "model": "one"})
        fitted = res["n_fit"] if np.isfinite(res["xi"]) else 0
        for i, (r, a, s) in enumerate(zip(res["r"], res["amp"], res["amp_se"])):
            amps.append({**k, "r": int(r), "amp": a, "amp_se": s, "used_in_fit": i < fitted})
    return pd.DataFrame(rows), pd.DataFrame(amps)


def xi_max(xit: pd.DataFrame) -> pd.DataFrame:
    """Per curve: the largest xi over rho (the SE is that of xi at the maximising rho)."""
    rows = []
    for key, d in xit.groupby(KEY, sort=True):
        d = d[np.isfinite(d["xi"])]
        if d.empty:
            rows.append({**dict(zip(KEY, key)), "xi_max": np.nan, "xi_max_se": np.nan, "rho_at_max": np.nan})
            continue
        i = d["xi"].idxmax()
        rows.append({**dict(zip(KEY, key)), "xi_max": d.at[i, "xi"], "xi_max_se": d.at[i, "xi_se"],
                     "rho_at_max": d.at[i, "rho"]})
    return pd.DataFrame(rows)


# --- the registry's table builders ---------------------------------------------------------------

def stationary_tables(runs: pd.DataFrame, cfg: dict) -> dict:
    return {"table": stationary(runs)}


def relaxation_critical_tables(runs: pd.DataFrame, cfg: dict) -> dict:
    table, fit = relaxation_critical(runs, cfg)
    return {"table": table, "fit": fit}


def relaxation_table_only(runs: pd.DataFrame, cfg: dict) -> dict:
    return {"table": relaxation(runs, int(cfg["bootstrap"]))}


def correlation_tables(runs: pd.DataFrame, cfg: dict) -> dict:
    return {"table": correlation(runs)}


def window_maxima_tables(runs: pd.DataFrame, cfg: dict) -> dict:
    """Fig. 12: the window maxima at the one density figures.fig12.rho, and their fits."""
    xit, amps = xi(runs, cfg, int(cfg["bootstrap"]), rho_only=cfg["figures"]["fig12"]["rho"])
    return {"table": amps, "fit": xit}


def xi_tables(runs: pd.DataFrame, cfg: dict) -> dict:
    xit, _ = xi(runs, cfg, int(cfg["bootstrap"]))
    return {"table": xit.drop(columns="rule"), "fit": xi_max(xit)}


def spacetime(spec: dict) -> dict:
    """Fig. 2's table: the space-time record of one small ring, one row per (t, vehicle)."""
    from ..point.params import Params
    from ..runs.simulation import record

    rec = record(Params(spec["L"], spec["rho"], spec["vmax"], spec["p"], spec["q"], spec["discard"] + spec["steps"], 0),
                 spec["seed"])
    rows = []
    for t in range(spec["discard"] + 1 if spec["discard"] else 0, rec.x.shape[0]):
        for j in range(rec.x.shape[1]):
            rows.append({"t": t - spec["discard"], "slot": j, "x": int(rec.x[t, j]), "v": int(rec.v[t, j]),
                         "overtaker": bool(rec.overtaker[t, j]), "success": bool(rec.success[t, j])})
    df = pd.DataFrame(rows)
    for k in ("L", "rho", "vmax", "p", "q", "seed", "discard"):
        df[k] = spec[k]
    return {"table": df}
