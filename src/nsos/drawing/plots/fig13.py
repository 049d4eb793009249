"""Fig. 13: correlation length xi(rho) near the transition, p = 0.008, q = 0."""

import matplotlib.pyplot as plt
import numpy as np

from ..plotting import SYMBOL, fmt


def plot(data, spec):
    d = data["table"].sort_values("rho")
    fit = data["fit"]
    fig, ax = plt.subplots(figsize=(4.6, 3.5))
    for k, q in enumerate(sorted(d["q"].unique())):
        e = d[d["q"] == q]
        f = fit[fit["q"] == q].iloc[0]
        ax.errorbar(e["rho"], e["xi"], yerr=e["xi_se"], fmt="o-", ms=3, lw=0.8, color=f"C{k}",
                    label=f"q={fmt(q)}: ξ_max = {f['xi_max']:.1f} ± {f['xi_max_se']:.1f} at rho = {f['rho_at_max']:.4g}")
        if np.isfinite(f["rho_at_max"]):
            ax.axvline(f["rho_at_max"], color=f"C{k}", lw=0.6, ls="--")
    ax.set_xlabel(SYMBOL["rho"])
    ax.set_ylabel(SYMBOL["xi"])
    ax.set_title(f"p={fmt(d['p'].iloc[0])}, L={int(d['L'].iloc[0])}", fontsize="small")
    ax.legend(fontsize="x-small")
    return fig
