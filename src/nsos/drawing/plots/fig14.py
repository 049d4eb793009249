"""Fig. 14: the maximum correlation length xi_max (over rho) as a function of q, p = 0.008."""

import matplotlib.pyplot as plt
import numpy as np

from ...point import paper
from ..plotting import SYMBOL, fmt


def plot(data, spec):
    fit = data["fit"].sort_values("q")
    fig, ax = plt.subplots(figsize=(4.6, 3.5))
    ax.errorbar(fit["q"], fit["xi_max"], yerr=fit["xi_max_se"], fmt="o-", ms=3, lw=0.8, color="C0", label="this work")
    nsos_part = fit[fit["q"] > 0]
    if nsos_part["xi_max"].notna().any():
        i = nsos_part["xi_max"].idxmin()
        ax.plot([fit.at[i, "q"]], [fit.at[i, "xi_max"]], "s", mfc="none", ms=9, color="C3",
                label=f"minimum: ξ_max = {fit.at[i, 'xi_max']:.1f} ± {fit.at[i, 'xi_max_se']:.1f} at q = {fit.at[i, 'q']:g}")
    ax.plot([float(paper.Q_C)], [float(paper.XI_MAX_MIN)], "x", color="k", ms=7,
            label=f"paper: minimum {paper.XI_MAX_MIN} at q_c ≈ {paper.Q_C}")
    ax.set_xlabel(SYMBOL["q"])
    ax.set_ylabel(r"$\xi_{max}$")
    ax.set_yscale("log")
    ax.set_title(f"p={fmt(fit['p'].iloc[0])}, L={int(fit['L'].iloc[0])}", fontsize="small")
    ax.legend(fontsize="x-small")
    return fig
