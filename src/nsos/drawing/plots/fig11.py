"""Fig. 11: g(r): (a) p = q = 0 near rho_c, (b) q = 0 and (c) q = 0.1 at p = 0.008, rho = 0.1666."""

import matplotlib.pyplot as plt
import numpy as np

from ..plotting import SYMBOL, fmt, palette, subtitle


def plot(data, spec):
    d = data["table"]
    fig, axes = plt.subplots(3, 1, figsize=(6.4, 7.2), sharex=True)
    det = d[(d["p"] == 0) & (d["q"] == 0)]
    rhos = sorted(det["rho"].unique())
    for rho, c in zip(rhos, palette(len(rhos))):
        e = det[det["rho"] == rho].sort_values("r")
        axes[0].plot(e["r"], e["g_mean"], lw=0.8, color=c, label=f"rho={rho:.4g} (N={int(e['N'].iloc[0])})")
    subtitle(axes[0], "a", f"p=q=0, L={int(det['L'].iloc[0])}")
    for k, q in enumerate(spec["q"]):
        ax = axes[k + 1]
        e = d[(d["p"] == spec["p"]) & (d["q"] == q) & np.isclose(d["rho"], spec["rho"])].sort_values("r")
        ax.fill_between(e["r"], e["g_mean"] - e["g_se"], e["g_mean"] + e["g_se"], color="C0", alpha=0.3, lw=0)
        ax.plot(e["r"], e["g_mean"], lw=0.8, color="C0")
        subtitle(ax, "bc"[k] if k < 2 else str(k), f"p={fmt(spec['p'])}, q={fmt(q)}, rho={fmt(spec['rho'])}")
    for ax in axes:
        ax.set_ylabel(SYMBOL["g"])
    axes[0].legend(fontsize="x-small")
    axes[-1].set_xlabel(SYMBOL["r"])
    fig.tight_layout()
    return fig
