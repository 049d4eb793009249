"""Fig. 12: maximum amplitude of g(r) in each window of vmax+1 consecutive r vs r, with the fits of
the leading regime (``analysis.leading_decay``: xi, and xi_tail where the two-scale model is
taken), each drawn only over the windows it was fitted to; p = 0.008 at rho_c = 0.1666."""

import matplotlib.pyplot as plt
import numpy as np

from ...point import paper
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
            ru = e["r"][used].to_numpy()
            rr = np.linspace(ru.min(), ru.max(), 100)
            tail, chi = "", f"; χ²/dof {f['chi2_red']:.2g}"
            if f["model"] == "two":
                y = f["A"] * np.exp(-rr / f["xi"]) + f["B"] * np.exp(-rr / f["xi_tail"])
                tail = f", tail {f['xi_tail']:.0f}"
            elif f["model"] == "first2":  # xi from the first two windows; the tail of the two-scale fit
                r2 = np.linspace(ru[0], ru[1], 20)
                ax.plot(r2, f["A"] * np.exp(-r2 / f["xi"]), color=c, lw=1.4)
                y = f["B"] * np.exp(-rr / f["xi_tail"])
                tail, chi = f" (first 2 windows), tail {f['xi_tail']:.0f} (dashed)", ""
            else:
                y = f["A"] * np.exp(-rr / f["xi"])
            ax.plot(rr, y, color=c, lw=0.9, ls="--" if f["model"] == "first2" else "-",
                    label=f"q={fmt(q)}: ξ = {f['xi']:.1f} ± {f['xi_se']:.1f}{tail}{chi}{ref}")
        else:
            ax.plot([], [], color=c, label=f"q={fmt(q)}: no fit{ref}")
    ax.set_yscale("log")
    ax.set_xlabel(SYMBOL["r"])
    ax.set_ylabel(r"max. amplitude of $g(r)$ per window")
    ax.set_title(f"p={fmt(d['p'].iloc[0])}, rho={fmt(d['rho'].iloc[0])}, L={int(d['L'].iloc[0])}; open: not fitted",
                 fontsize="small")
    ax.legend(fontsize="xx-small")
    return fig
