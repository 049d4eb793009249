"""Figs. 5, 6, 7: one observable against rho, one curve per value of the varied parameter.

The registry draws Fig. 5 (S, curves q), Fig. 6 (S, curves p) and Fig. 7 (m, curves q) with it;
``obs`` names the observable, the varied parameter is the one of p, q with several values."""

import matplotlib.pyplot as plt

from ..plotting import SYMBOL, band, fmt, palette


def plot(obs, data, spec):
    d = data["table"]
    vary = "q" if d["q"].nunique() > 1 else "p"
    fixed = [k for k in ("p", "q", "vmax") if k != vary]
    col = {"S": "success_rate", "m": "order_parameter"}[obs]
    fig, ax = plt.subplots(figsize=(4.6, 3.5))
    vals = sorted(d[vary].unique())
    for v, c in zip(vals, palette(len(vals))):
        e = d[d[vary] == v].sort_values("rho")
        band(ax, e["rho"], e[f"{col}_mean"], e[f"{col}_se"], label=f"{vary}={fmt(v)}", color=c)
    ax.set_xlabel(SYMBOL["rho"])
    ax.set_ylabel(SYMBOL[obs])
    ax.set_title(", ".join(f"{k}={fmt(d[k].iloc[0])}" for k in fixed) + f", L={int(d['L'].iloc[0])}", fontsize="small")
    ax.legend(fontsize="small")
    return fig
