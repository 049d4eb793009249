"""Fig. 9: (a) tau(rho) around rho_c for several L (p = q = 0) on the L-scaled grids; (b) the peak
height tau_m(L) and width sigma(L) with the power-law fits, for these grids (filled) and the
paper's apparent protocol (open); (c) the data collapse tau / L^z against (rho - rho_c) L^(1/mu)."""

import matplotlib.pyplot as plt
import numpy as np

from ...point import paper
from ..plotting import SYMBOL, band, palette


def _law(ax, L, y, e, color, label, ls="-"):
    """The fitted power law, drawn over the ring lengths it was fitted to."""
    ok = np.isfinite(y) & (y > 0)
    if np.isfinite(e) and ok.sum() >= 2:
        Lf = np.geomspace(L[ok].min(), L[ok].max(), 50)
        A = np.exp(np.mean(np.log(y[ok]) - e * np.log(L[ok])))
        ax.plot(Lf, A * Lf**e, color=color, lw=0.9, ls=ls, label=label)


def plot(data, spec):
    d = data["table"]
    fit = data["fit"].sort_values("L")
    fig, (ax, bx, cx) = plt.subplots(1, 3, figsize=(12.4, 3.6))
    new = d[d["protocol"] == "rho_c"]
    vmax = int(new["vmax"].iloc[0])
    rho_c = 1 / (vmax + 1)
    Ls = sorted(new["L"].unique())
    r = fit[fit["protocol"] == "rho_c"].iloc[0]
    for L, c in zip(Ls, palette(len(Ls))):
        e = new[new["L"] == L].sort_values("rho")
        band(ax, e["rho"], e["tau"], e["tau_se"], label=f"L={L}", color=c)
        x = (e["rho"] - rho_c) * L ** (1 / r["mu"])
        cx.errorbar(x, e["tau"] / L ** r["z"], yerr=e["tau_se"] / L ** r["z"], fmt="o-", ms=2, lw=0.6, color=c,
                    label=f"L={L}")
    ax.axvline(rho_c, color="0.6", lw=0.6, ls=":")
    ax.set_xlabel(SYMBOL["rho"])
    ax.set_ylabel(SYMBOL["tau"])
    ax.set_title(f"(a) p={d['p'].iloc[0]:g}, q={d['q'].iloc[0]:g}; dotted: rho_c", fontsize="small")
    ax.legend(fontsize="x-small")
    for proto, mk, mfc, ls, name in (("rho_c", "o", None, "-", "these grids"), ("paper_grid", "o", "none", "--",
                                                                                 "paper's grid")):
        f = fit[fit["protocol"] == proto]
        if f.empty:
            continue
        q = f.iloc[0]
        L = f["L"].to_numpy(float)
        bx.errorbar(L, f["tau_m"], yerr=f["tau_m_se"], fmt=mk, mfc=mfc, color="C0", ms=3)
        bx.errorbar(L, f["sigma"] * 1e3, yerr=f["sigma_se"] * 1e3, fmt="s", mfc=mfc, color="C3", ms=3)
        _law(bx, L, f["tau_m"].to_numpy(), q["z"], "C0", f"{name}: z = {q['z']:.3f} ± {q['z_se']:.3f}", ls)
        _law(bx, L, f["sigma"].to_numpy() * 1e3, q["sigma_exponent"], "C3",
             f"{name}: μ = {q['mu']:.2f} ± {q['mu_se']:.2f}", ls)
    bx.set_xscale("log")
    bx.set_yscale("log")
    bx.set_xlabel(SYMBOL["L"])
    bx.set_title(rf"(b) blue: $\tau_m$, red: FWHM $\sigma\times 10^3$ (paper z = {paper.Z}, μ = {paper.MU})",
                 fontsize="small")
    bx.legend(fontsize="x-small")
    cx.set_xlabel(r"$(\rho-\rho_c)\,L^{1/\mu}$")
    cx.set_ylabel(r"$\tau / L^{z}$")
    cx.set_title(f"(c) collapse with z = {r['z']:.3f}, μ = {r['mu']:.2f}", fontsize="small")
    cx.legend(fontsize="x-small")
    fig.tight_layout()
    return fig
