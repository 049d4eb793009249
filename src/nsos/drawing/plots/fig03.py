"""Fig. 3: fundamental diagram f(rho) for several q; (a) p = 0, (b) p = 0.25 (vmax = 5)."""

import matplotlib.pyplot as plt

from ..plotting import SYMBOL, band, fmt, palette, subtitle


def plot(data, spec):
    d = data["table"]
    ps = sorted(d["p"].unique())
    fig, axes = plt.subplots(1, len(ps), figsize=(4.2 * len(ps), 3.4), squeeze=False)
    for k, (ax, p) in enumerate(zip(axes[0], ps)):
        dp = d[d["p"] == p]
        qs = sorted(dp["q"].unique())
        for q, c in zip(qs, palette(len(qs))):
            e = dp[dp["q"] == q].sort_values("rho")
            band(ax, e["rho"], e["flow_mean"], e["flow_se"], label=f"q={fmt(q)}", color=c)
        subtitle(ax, "ab"[k] if k < 2 else str(k), f"p={fmt(p)}, vmax={int(dp['vmax'].iloc[0])}")
        ax.set_xlabel(SYMBOL["rho"])
        ax.set_ylabel(SYMBOL["f"])
        ax.legend(fontsize="small")
    return fig
