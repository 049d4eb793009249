"""Fig. 10: tau(rho) for NSOS (q = 0.1) and NS (q = 0) at p = 0.05."""

import matplotlib.pyplot as plt

from ..plotting import SYMBOL, band, fmt


def plot(data, spec):
    d = data["table"]
    fig, ax = plt.subplots(figsize=(4.6, 3.5))
    for k, q in enumerate(sorted(d["q"].unique())):
        e = d[d["q"] == q].sort_values("rho")
        band(ax, e["rho"], e["tau"], e["tau_se"], label=("NS" if q == 0 else "NSOS") + f" (q={fmt(q)})", color=f"C{k}")
    ax.axhline(0, color="0.3", lw=0.6)
    ax.set_xlabel(SYMBOL["rho"])
    ax.set_ylabel(SYMBOL["tau"])
    ax.set_title(f"p={fmt(d['p'].iloc[0])}, L={int(d['L'].iloc[0])}", fontsize="small")
    ax.legend(fontsize="small")
    return fig
