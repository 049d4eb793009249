"""Fig. 4: f(rho) for several vmax; panels (p, q) = (0,0), (0.25,0), (0,0.25), (0.25,0.25)."""

import matplotlib.pyplot as plt

from ..plotting import SYMBOL, band, fmt, palette, subtitle


def plot(data, spec):
    d = data["table"]
    pqs = [tuple(x) for x in spec["pq"]]
    names = {(0.0, 0.0): "deterministic NS", (0.25, 0.0): "NS", (0.0, 0.25): "deterministic NSOS", (0.25, 0.25): "NSOS"}
    n = len(pqs)
    cols = 2 if n > 1 else 1
    rows = -(-n // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.3 * rows), squeeze=False)
    for k, (p, q) in enumerate(pqs):
        ax = axes.flat[k]
        dp = d[(d["p"] == p) & (d["q"] == q)]
        vms = sorted(dp["vmax"].unique())
        for vm, c in zip(vms, palette(len(vms))):
            e = dp[dp["vmax"] == vm].sort_values("rho")
            band(ax, e["rho"], e["flow_mean"], e["flow_se"], label=f"vmax={vm}", color=c)
        subtitle(ax, "abcdefgh"[k], f"{names.get((p, q), '')} p={fmt(p)}, q={fmt(q)}")
        ax.set_xlabel(SYMBOL["rho"])
        ax.set_ylabel(SYMBOL["f"])
        ax.legend(fontsize="x-small")
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.tight_layout()
    return fig
