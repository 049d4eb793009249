"""The follow-up study's figures (docs/model.md, "Synchronized flow"; the report:
docs/followup/followup.md), each from the study's tables:

  calibration  the open road at vmax = 1 against the exact TASEP current, J as a function of
               min(alpha, beta) (low/high density) with the maximal-current points at their limit
  series       one-minute detector series (flow, speed, occupancy) of NS and NSOS at one density
  scatter      one-minute (occupancy, flow) points beside the global fundamental diagram
  cc           cc_{J,rho}(0) against the density per q, one panel per p, with the criterion's band
               and the controls
  autocorr     autocorrelations of flow, speed and occupancy and the cross-correlation
               cc_{J,rho}(tau) in free flow, in NSOS's decoupled window and in jams (σ over seeds)
  phase        current and bulk density of the open road over (alpha, beta) per q, with the
               low-/high-density line beta*(alpha)
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...runs.openroad import tasep_current
from ...drawing.plotting import SYMBOL, StudyFigure, band, find_figure, fmt, palette, plt, subtitle

#: the density of the series figure: inside NSOS's decoupled window at p = 0.25, q = 0.5, where NS jams
SERIES_RHO = 0.2


def _mean_se(d: pd.DataFrame, keys, col):
    g = d.groupby(keys)[col]
    out = g.mean().rename("mean").to_frame()
    out["se"] = g.std(ddof=1) / np.sqrt(g.count())
    return out.reset_index()


def calibration(rows: list[dict]):
    """(a) J against min(alpha, beta) with the exact curve; (b) z of every point."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.6))
    keys = list(dict.fromkeys((r["rule"], r["q"]) for r in rows))
    for (rule, q), c in zip(keys, palette(len(keys))):
        rs = [r for r in rows if r["rule"] == rule and r["q"] == q]
        x = [min(r["alpha"], r["beta"]) for r in rs]
        a.errorbar(x, [r["flow"] for r in rs], yerr=[r["se"] for r in rs], ls="none", marker="o", ms=4, color=c,
                   label=f"{rule}, q={fmt(q)}", capsize=2)
        b.plot(range(len(rs)), [r["z"] for r in rs], marker="o", color=c, label=f"{rule}, q={fmt(q)}")
    if rows:
        # the exact current depends on min(alpha, beta) below alpha_c and is constant above it
        m = np.linspace(0.0, 1.0, 201)
        a.plot(m, [tasep_current(x, 1.0, 1 - rows[0]["p"]) for x in m], color="k", lw=1,
               label="exact (de Gier & Nienhuis; Evans et al.)")
    a.set_xlabel(r"min($\alpha$, $\beta$)")
    a.set_ylabel(r"current $J$")
    subtitle(a, "a", "open road, vmax=1 (maximal current: extrapolated in 1/L)")
    b.axhspan(-4, 4, color="0.9")
    b.set_xlabel("point (the order of the report's table)")
    b.set_ylabel(r"$z = (J - J_{exact})/\sigma$")
    subtitle(b, "b", "deviation in σ (grey: ±4σ)")
    for ax in (a, b):
        ax.legend(fontsize="small")
    fig.tight_layout()
    return fig


def series(ser: pd.DataFrame, rho: float):
    """Flow, speed and occupancy per minute at the sweep density nearest ``rho`` (first detector, seed 0)."""
    r = ser["rho"].iloc[(ser["rho"] - rho).abs().argsort().iloc[0]]
    d = ser[(ser["rho"] == r)]
    fig, axes = plt.subplots(3, 1, figsize=(10, 6.4), sharex=True)
    curves = list(d.groupby(["p", "q"]))
    for ((p, q), g), c in zip(curves, palette(len(curves))):
        for ax, col in zip(axes, ("flow", "speed", "occupancy")):
            ax.plot(g["interval"], g[col], lw=0.8, color=c, label=f"p={fmt(p)}, q={fmt(q)}")
    for ax, col, k in zip(axes, ("flow (vehicles / step)", "speed (cells / step)", "occupancy"), "abc"):
        ax.set_ylabel(col)
        subtitle(ax, k, f"one-minute aggregates at {SYMBOL['rho']} = {fmt(r)}")
    axes[0].legend(fontsize="small", ncol=2)
    axes[-1].set_xlabel("minute (60 steps)")
    fig.tight_layout()
    return fig


def scatter(ser: pd.DataFrame, ring: pd.DataFrame):
    """One-minute (occupancy, flow) of every sweep density beside the global fundamental diagram."""
    curves = list(ser.groupby(["p", "q"]))
    fig, axes = plt.subplots(1, len(curves), figsize=(5 * len(curves), 3.8), sharey=True, squeeze=False)
    for ax, ((p, q), g), k in zip(axes[0], curves, "abcd"):
        ax.scatter(g["occupancy"], g["flow"], s=2, alpha=0.25, c=g["rho"], cmap="viridis", rasterized=True)
        fd = _mean_se(ring[(ring["case"] == "sweep") & (ring["p"] == p) & (ring["q"] == q)], ["rho"], "flow")
        ax.plot(fd["rho"], fd["mean"], color="k", lw=1.2, label="global f(ρ)")
        ax.set_xlabel("occupancy (local density)")
        subtitle(ax, k, f"p={fmt(p)}, q={fmt(q)}")
        ax.legend(fontsize="small")
    axes[0][0].set_ylabel("flow (vehicles / step)")
    fig.tight_layout()
    return fig


def cc(points: pd.DataFrame, cc_max: float):
    """cc_{J,rho}(0) (occupancy) against the density, one panel per p; the band |cc| < cc_max."""
    sweep = points[points["case"] == "sweep"]
    ps = sorted(sweep["p"].unique())
    fig, axes = plt.subplots(1, len(ps), figsize=(5.2 * len(ps), 3.8), sharey=True, squeeze=False)
    for ax, p, k in zip(axes[0], ps, "abcd"):
        d = sweep[sweep["p"] == p]
        qs = sorted(d["q"].unique())
        for q, c in zip(qs, palette(len(qs))):
            g = d[d["q"] == q].sort_values("rho")
            band(ax, g["rho"], g["cc"], g["cc_se"], label=("NS" if q == 0 else "NSOS") + f" q={fmt(q)}", color=c)
        ax.axhspan(-cc_max, cc_max, color="0.9", zorder=0)
        for case, m in (("control: deterministic free flow", "^"), ("control: deterministic jam", "v")):
            r = points[points["case"] == case]
            ax.plot(r["rho"], r["cc"], m, color="k", ms=6, label=case.replace("control: ", "p=0: "))
        ax.set_xlabel(SYMBOL["rho"])
        subtitle(ax, k, f"p={fmt(p)} (grey: |cc| < {fmt(cc_max)})")
    axes[0][0].set_ylabel(r"$cc_{J,\rho}(0)$ (occupancy)")
    axes[0][0].legend(fontsize="small")
    fig.tight_layout()
    return fig


def autocorr(ac: pd.DataFrame, rhos=(0.06, 0.2, 0.5)):
    """ac(tau) of flow, speed and occupancy and cc_{J,rho}(tau) for the series curves at three
    densities: mean over seeds with its standard error."""
    d = ac[ac["case"] == "sweep"]
    quantities = ("flow", "speed", "occupancy", "cc")
    fig, axes = plt.subplots(1, 4, figsize=(19, 3.8), sharey=True)
    curves = [(p, q, d["rho"].iloc[(d["rho"] - r).abs().argsort().iloc[0]]) for p, q in
              sorted(set(zip(d["p"], d["q"]))) for r in rhos]
    colors = palette(len(curves))
    for ax, qn, k in zip(axes, quantities, "abcd"):
        for (p, q, r), c in zip(curves, colors):
            g = d[(d["p"] == p) & (d["q"] == q) & (d["rho"] == r) & (d["quantity"] == qn)]
            m = _mean_se(g, ["tau"], "ac")
            band(ax, m["tau"], m["mean"], m["se"], color=c, ls="-" if q == 0 else "--", marker=".",
                 label=f"q={fmt(q)}, ρ={fmt(r)}")
        ax.set_xlabel(r"$\tau$ (minutes)")
        subtitle(ax, k, r"cross-correlation $cc_{J,\rho}(\tau)$ (occupancy)" if qn == "cc" else
                 f"autocorrelation of the {qn}")
    axes[0].set_ylabel("correlation")
    axes[0].legend(fontsize="small", ncol=2)
    fig.tight_layout()
    return fig


def phase(ph: pd.DataFrame, bounds: pd.DataFrame):
    """Current (top) and bulk density (bottom) over (alpha, beta) per q; the line beta*(alpha)."""
    g = ph.groupby(["q", "alpha", "beta"])[["flow", "density"]].mean().reset_index()
    qs = sorted(g["q"].unique())
    fig, axes = plt.subplots(2, len(qs), figsize=(3.6 * len(qs), 6.6), squeeze=False)
    for j, q in enumerate(qs):
        d = g[g["q"] == q]
        for i, (col, cmap) in enumerate((("flow", "magma"), ("density", "viridis"))):
            ax = axes[i][j]
            m = d.pivot(index="beta", columns="alpha", values=col)
            im = ax.imshow(m.values, origin="lower", aspect="auto", cmap=cmap,
                           extent=(m.columns.min(), m.columns.max(), m.index.min(), m.index.max()))
            fig.colorbar(im, ax=ax, shrink=0.8)
            b = bounds[bounds["q"] == q] if len(bounds) else bounds
            if len(b):
                ax.plot(b["alpha"], b["beta_star"], color="w", lw=1.2, ls="--")
            ax.set_xlabel(r"$\alpha$")
            ax.set_ylabel(r"$\beta$")
            subtitle(ax, "abcdefgh"[i * len(qs) + j], f"{'current J' if col == 'flow' else 'bulk density'}, q={fmt(q)}")
    fig.tight_layout()
    return fig


#: the study's figures, each declared once (the workflow generates one rule per entry)
FIGURES = (
    StudyFigure("calibration", "the open road at vmax = 1 against the exact TASEP current, and z", (),
                lambda t, doc, fc: calibration(doc["calibration"])),
    StudyFigure("series", "one-minute detector series of NS and NSOS at one density", ("ring_series",),
                lambda t, doc, fc: series(t["ring_series"][t["ring_series"]["case"] == "sweep"], SERIES_RHO)),
    StudyFigure("scatter", "one-minute (occupancy, flow) beside the global fundamental diagram",
                ("ring_series", "ring"), lambda t, doc, fc: scatter(t["ring_series"], t["ring"])),
    StudyFigure("cc", "cc_{J,rho}(0) against the density per q, with the criterion's band and the controls", (),
                lambda t, doc, fc: cc(pd.DataFrame(doc["ring_points"]), fc["criterion"]["cc_max"])),
    StudyFigure("autocorr", "autocorrelations of flow, speed, occupancy and cc_{J,rho}(tau)", ("ring_ac",),
                lambda t, doc, fc: autocorr(t["ring_ac"])),
    StudyFigure("phase", "current and bulk density over (alpha, beta) per q, with the line beta*(alpha)", ("phase",),
                lambda t, doc, fc: phase(t["phase"], pd.DataFrame(doc["boundaries"]))),
)
NAMES = tuple(f.name for f in FIGURES)


def figure(name: str) -> StudyFigure:
    return find_figure(FIGURES, name)
