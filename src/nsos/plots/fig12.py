"""Fig. 12: maximum amplitude of g(r) in each window of vmax+1 consecutive r vs r, with the fits of
the leading regime (``analysis.leading_decay``: xi, and xi_tail where the two-scale model is
taken), each drawn only over the windows it was fitted to; p = 0.008 at rho_c = 0.1666."""

import matplotlib.pyplot as plt
import numpy as np

from .. import paper
from ..plotting import SYMBOL, fmt, palette


def plot(data, spec):
    d = data["table"]
    fit = data["fit"]
    fit = fit[fit["rule"] == "leading"]
    fig, ax = plt.subplots(figsize=(5.2, 3.8))
    qs = sorted(d["q"].unique())
    for q, c in zip(qs, palette(len(qs))):
        e = d[d["q"] == q].sort_values("r")
        f = fit[fit["q"] == q].iloc[0]
        used = e["used_in_fit"].astype(bool)
        pos = e["amp"] > 0
        ax.errorbar(e["r"][used], e["amp"][used], yerr=e["amp_se"][used], fmt="o", ms=3, color=c)
        ax.errorbar(e["r"][~used & pos], e["amp"][~used & pos], yerr=e["amp_se"][~used & pos], fmt="o", ms=3,
                    color=c, mfc="none", alpha=0.5)
        ref = f" (paper {paper.XI[q]})" if q in paper.XI else ""
        if np.isfinite(f["xi"]):
            rr = np.linspace(e["r"][used].min(), e["r"][used].max(), 100)
            y = f["A"] * np.exp(-rr / f["xi"])
            tail = ""
            if f["model"] == "two":
                y = y + f["B"] * np.exp(-rr / f["xi_tail"])
                tail = f", tail {f['xi_tail']:.0f}"
            ax.plot(rr, y, color=c, lw=0.9,
                    label=f"q={fmt(q)}: ξ = {f['xi']:.1f} ± {f['xi_se']:.1f}{tail}; χ²/dof {f['chi2_red']:.2g}{ref}")
        else:
            ax.plot([], [], color=c, label=f"q={fmt(q)}: no fit{ref}")
    ax.set_yscale("log")
    ax.set_xlabel(SYMBOL["r"])
    ax.set_ylabel(r"max. amplitude of $g(r)$ per window")
    ax.set_title(f"p={fmt(d['p'].iloc[0])}, rho={fmt(d['rho'].iloc[0])}, L={int(d['L'].iloc[0])}; open: not fitted",
                 fontsize="small")
    ax.legend(fontsize="xx-small")
    return fig
