"""NSOS against the two-lane road at matched (vmax, p, q) and density per road length: (a) f(rho),
(b) S(rho) beside the two-lane road's completed passes per move to the passing lane, (c) m(rho),
(d) the share of vehicles on the passing lane, the paper's premise that overtakers "frequently
return to the original lane" (docs/model.md, "The two-lane road")."""


from ..plotting import SYMBOL, band, fmt, palette, plt, subtitle


def plot(one, two, qs=None):
    """``one``, ``two``: a stationary table (nsos.analysis.tables.stationary) of the same figure for NSOS and
    for the two-lane road; ``qs``: the q > 0 values drawn (default all in both).  Solid: NSOS,
    dashed: the two-lane road."""
    both = sorted(set(one["q"]) & set(two["q"]) - {0.0})
    qs = both if qs is None else [q for q in qs if q in both]
    p = float(one["p"].iloc[0])
    fig, axes = plt.subplots(1, 4, figsize=(16.4, 3.6))
    ns = one[one["q"] == 0].sort_values("rho")
    for q, c in zip(qs, palette(len(qs))):
        a = one[one["q"] == q].sort_values("rho")
        b = two[two["q"] == q].sort_values("rho")
        for ax, col in zip(axes[:3], ("flow", "success_rate", "order_parameter")):
            band(ax, a["rho"], a[f"{col}_mean"], a[f"{col}_se"], label=f"NSOS q={fmt(q)}", color=c)
            band(ax, b["rho"], b[f"{col}_mean"], b[f"{col}_se"], label=f"two-lane q={fmt(q)}", color=c, marker="s",
                 ls="--")
        if "passing_share_mean" in b:
            band(axes[3], b["rho"], b["passing_share_mean"], b["passing_share_se"], label=f"two-lane q={fmt(q)}",
                 color=c, marker="s", ls="--")
    if not ns.empty:
        axes[0].plot(ns["rho"], ns["flow_mean"], color="k", lw=0.8, label="NS (q=0)")
        axes[2].plot(ns["rho"], ns["order_parameter_mean"], color="k", lw=0.8, label="NS (q=0)")
    vmax = int(one["vmax"].iloc[0])
    labels = [SYMBOL["f"], SYMBOL["S"] + " (two-lane: passes per move)", SYMBOL["m"] + " (two-lane: both lanes)",
              "share on the passing lane"]
    for ax, k, ylab in zip(axes, "abcd", labels):
        subtitle(ax, k, f"p={fmt(p)}, vmax={vmax}")
        ax.set_xlabel(SYMBOL["rho"] + " (vehicles per road length)")
        ax.set_ylabel(ylab)
        ax.legend(fontsize="x-small")
    return fig
