"""Fig. 9: tau(rho) near the transition for several L (p = q = 0); right: the peak height
tau_m(L) and width sigma(L) with the power-law fits (z, mu in the legend)."""

import matplotlib.pyplot as plt
import numpy as np

from .. import paper
from ..plotting import SYMBOL, band, palette


def plot(data, spec):
    d = data["table"]
    fit = data["fit"].sort_values("L")
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(8.6, 3.5))
    Ls = sorted(d["L"].unique())
    for L, c in zip(Ls, palette(len(Ls))):
        e = d[d["L"] == L].sort_values("rho")
        band(ax, e["rho"], e["tau"], e["tau_se"], label=f"L={L}", color=c)
    ax.set_xlabel(SYMBOL["rho"])
    ax.set_ylabel(SYMBOL["tau"])
    ax.set_title(f"p={d['p'].iloc[0]:g}, q={d['q'].iloc[0]:g}", fontsize="small")
    ax.legend(fontsize="x-small")
    r = fit.iloc[0]
    Lf = np.geomspace(fit["L"].min(), fit["L"].max(), 50)
    bx.errorbar(fit["L"], fit["tau_m"], yerr=fit["tau_m_se"], fmt="o", color="C0", ms=3, label=r"peak height $\tau_m$")
    bx.errorbar(fit["L"], fit["sigma"] * 1e3, yerr=fit["sigma_se"] * 1e3, fmt="s", color="C3", ms=3,
                label=r"width $\sigma \times 10^3$ (FWHM)")
    for y, e, col, lab in ((fit["tau_m"], r["z"], "C0", f"$L^{{z}}$, z = {r['z']:.2f} ± {r['z_se']:.2f} (paper {paper.Z})"),
                           (fit["sigma"] * 1e3, r["sigma_exponent"], "C3",
                            f"$L^{{-1/\\mu}}$, μ = {r['mu']:.1f} ± {r['mu_se']:.1f} (paper {paper.MU})")):
        ok = np.isfinite(y) & (y > 0)
        if np.isfinite(e) and ok.sum() >= 2:
            A = np.exp(np.mean(np.log(y[ok]) - e * np.log(fit["L"][ok])))
            bx.plot(Lf, A * Lf**e, color=col, lw=0.9, label=lab)
    bx.set_xscale("log")
    bx.set_yscale("log")
    bx.set_xlabel(SYMBOL["L"])
    bx.legend(fontsize="x-small")
    fig.tight_layout()
    return fig
