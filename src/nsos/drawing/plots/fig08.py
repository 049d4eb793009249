"""Fig. 8: m(rho) and S(rho) together near the critical density (p = q = 0.25)."""

import matplotlib.pyplot as plt

from ..plotting import SYMBOL, band, fmt


def plot(data, spec):
    d = data["table"].sort_values("rho")
    fig, ax = plt.subplots(figsize=(4.6, 3.5))
    band(ax, d["rho"], d["order_parameter_mean"], d["order_parameter_se"], label=r"order parameter $m$", color="C0")
    band(ax, d["rho"], d["success_rate_mean"], d["success_rate_se"], label=r"success rate $S$", color="C3", marker="s")
    ax.set_xlabel(SYMBOL["rho"])
    ax.set_ylabel(r"$m$, $S$")
    ax.set_title(f"p={fmt(d['p'].iloc[0])}, q={fmt(d['q'].iloc[0])}, vmax={int(d['vmax'].iloc[0])}, L={int(d['L'].iloc[0])}",
                 fontsize="small")
    ax.legend(fontsize="small")
    return fig
