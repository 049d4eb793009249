"""The theory figures (paper_figures/theory/, docs/theory.md): the simulated fundamental diagrams of
Figs. 3 and 4 with their σ, extrapolated to the infinite ring (nsos.studies.theory.study.extrapolate), and at
the same densities the n-cluster flow of the largest cluster
size computed for each curve (the NS map at q = 0, the NSOS map above; hollow where the map did
not converge)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...drawing.plotting import SYMBOL, band, palette, plt, subtitle

#: the figures: name -> (the paper's figure whose curves it draws, its caption)
NAMES = {"fig03_theory": (3, "Fig. 3's curves (vmax = 5, per p) and the n-cluster approximation"),
         "fig04_theory": (4, "Fig. 4's curves (per vmax) and the n-cluster approximation")}


def _curve(ax, c: pd.DataFrame, label: str, color):
    sim = c.drop_duplicates("rho").sort_values("rho")
    band(ax, sim["rho"], sim["flow_sim"], sim["flow_se"], label=f"simulation (L → ∞), {label}", color=color, ms=2)
    n = int(c["n"].max())
    t = c[c["n"] == n].sort_values("rho")
    ax.plot(t["rho"], t["flow_theory"], ls="--", color=color, lw=1.0, label=f"n = {n}, {label}")
    bad = t[~t["converged"].astype(bool)]
    ax.plot(bad["rho"], bad["flow_theory"], "o", mfc="none", color=color, ms=3)


def draw(name: str, cur: pd.DataFrame):
    number, _ = NAMES[name]
    if number == 3:
        vmax = int(cur["vmax"].max())
        sel = cur[cur["vmax"] == vmax]
        panels = [(f"vmax = {vmax}, p = {p:g}", sel[np.isclose(sel["p"], p)], "q") for p in sorted(sel["p"].unique())]
    else:
        panels = [(f"vmax = {v}", cur[cur["vmax"] == v], "pq") for v in sorted(cur["vmax"].unique())]
    fig, axes = plt.subplots(1, len(panels), figsize=(3.2 * len(panels), 3.0), sharey=True, squeeze=False)
    for k, (ax, (title, sel, by)) in enumerate(zip(axes[0], panels)):
        keys = sorted({(float(r.p), float(r.q)) for r in sel[["p", "q"]].drop_duplicates().itertuples()},
                      key=lambda pq: (pq[1], pq[0]) if by == "q" else pq)
        for (p, q), color in zip(keys, palette(len(keys))):
            c = sel[np.isclose(sel["p"], p) & np.isclose(sel["q"], q)]
            _curve(ax, c, f"q = {q:g}" if by == "q" else f"p = {p:g}, q = {q:g}", color)
        subtitle(ax, "abcdefgh"[k], title)
        ax.set_xlabel(SYMBOL["rho"])
        ax.legend(fontsize=4.5)
    axes[0][0].set_ylabel(SYMBOL["f"])
    return fig


def write_figure(name: str, cur: pd.DataFrame, record: dict | None, pdf, png) -> None:
    from ...drawing.plotting import save, setup

    setup()
    save(draw(name, cur), pdf, png, record)
