"""Fig. 12: maximum amplitude of g(r) in each window of vmax+1 consecutive r vs r, with the
exponential fits A exp(-r/xi) (xi in the legend), p = 0.008 at rho_c = 0.1666."""

import matplotlib.pyplot as plt
import numpy as np

from .. import paper
from ..plotting import SYMBOL, fmt, palette


def plot(data, spec):
    d = data["table"]
    fit = data["fit"]
    fig, ax = plt.subplots(figsize=(4.8, 3.6))
    qs = sorted(d["q"].unique())
    for q, c in zip(qs, palette(len(qs))):
        e = d[d["q"] == q].sort_values("r")
        f = fit[fit["q"] == q].iloc[0]
        used = e["used_in_fit"].astype(bool)
        ax.errorbar(e["r"][used], e["amp"][used], yerr=e["amp_se"][used], fmt="o", ms=3, color=c)
        ax.errorbar(e["r"][~used], e["amp"][~used], yerr=e["amp_se"][~used], fmt="o", ms=3, color=c, mfc="none", alpha=0.5)
        ref = f" (paper {paper.XI[q]})" if q in paper.XI else ""
        if np.isfinite(f["xi"]):
            rr = np.linspace(1, e["r"][used].max(), 100)
            ax.plot(rr, f["A"] * np.exp(-rr / f["xi"]), color=c, lw=0.9,
                    label=f"q={fmt(q)}: ξ = {f['xi']:.1f} ± {f['xi_se']:.1f}{ref}")
        else:
            ax.plot([], [], color=c, label=f"q={fmt(q)}: no fit{ref}")
    ax.set_yscale("log")
    ax.set_xlabel(SYMBOL["r"])
    ax.set_ylabel(r"max. amplitude of $g(r)$ per window")
    ax.set_title(f"p={fmt(d['p'].iloc[0])}, rho={fmt(d['rho'].iloc[0])}, L={int(d['L'].iloc[0])}; open: not fitted",
                 fontsize="small")
    ax.legend(fontsize="x-small")
    return fig
