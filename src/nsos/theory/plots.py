"""The theory figures (paper_figures/theory/, docs/theory.md): the simulated NS fundamental diagrams
of Figs. 3 and 4 with their σ, and the n-cluster flows at the same densities (hollow where the map
did not converge)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..plotting import SYMBOL, band, palette, subtitle

#: the figures: name -> (the paper's figure whose curves it draws, its caption)
NAMES = {"fig03_theory": (3, "Fig. 3's NS curves (vmax = 5) and the n-cluster approximation"),
         "fig04_theory": (4, "Fig. 4's NS curves per vmax and the n-cluster approximation")}


def _panel(ax, cur: pd.DataFrame, vmax: int, ps, colors):
    for p, color in zip(ps, colors):
        c = cur[(cur["vmax"] == vmax) & np.isclose(cur["p"], p)]
        if not len(c):
            continue
        sim = c.drop_duplicates("rho").sort_values("rho")
        band(ax, sim["rho"], sim["flow_sim"], sim["flow_se"], label=f"simulation, p = {p:g}", color=color, ms=2)
        for n, ls in zip(sorted(c["n"].unique()), ("--", "-.", ":", (0, (1, 3)), (0, (5, 2)))):
            t = c[c["n"] == n].sort_values("rho")
            ax.plot(t["rho"], t["flow_theory"], ls=ls, color=color, lw=1.0, label=f"n = {n}, p = {p:g}")
            bad = t[~t["converged"].astype(bool)]
            ax.plot(bad["rho"], bad["flow_theory"], "o", mfc="none", color=color, ms=3)
    ax.set_xlabel(SYMBOL["rho"])


def draw(name: str, cur: pd.DataFrame):
    number, _ = NAMES[name]
    ps = sorted(cur["p"].unique())
    colors = palette(len(ps))
    if number == 3:
        vmaxes = [int(cur["vmax"].max())]
    else:
        vmaxes = sorted(int(v) for v in cur["vmax"].unique())
    fig, axes = plt.subplots(1, len(vmaxes), figsize=(3.2 * len(vmaxes), 3.0), sharey=True, squeeze=False)
    for k, (ax, vmax) in enumerate(zip(axes[0], vmaxes)):
        _panel(ax, cur, vmax, ps, colors)
        subtitle(ax, "abcdefgh"[k], f"vmax = {vmax}, q = 0")
    axes[0][0].set_ylabel(SYMBOL["f"])
    axes[0][0].legend(fontsize=5)
    return fig


def write_figure(name: str, cur: pd.DataFrame, record: dict | None, pdf, png) -> None:
    from ..plotting import save, setup

    setup()
    save(draw(name, cur), pdf, png, record)
