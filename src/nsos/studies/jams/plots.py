"""The emergent-jams study's figures (docs/jams.md), each from the study's tables and jams.json:

  lifetimes  the lifetime distribution P(t) of emergent jams on log axes per case, binned
             logarithmically, with the fitted t^(-alpha) drawn over its fit range only, the
             controls and the random walk's t^(-3/2) for reference
  spacetime  a space-time diagram of one emergent jam in a jam's outflow (NS under cruise control)
  diagram    the closed ring's flow against rho on the largest ring per case, the free branch u rho,
             the fitted jammed branch over its densities and the jam's outflow J_out
"""

from __future__ import annotations

import numpy as np


from ...drawing.plotting import SYMBOL, StudyFigure, band, find_figure, fmt, palette, plt, subtitle
from .study import lifetime_parts


def _log_bins(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(centres, P per unit t, its σ) of the lifetimes in logarithmic bins."""
    edges = np.unique(np.round(np.logspace(0, np.log10(t.max() + 1), 30)))
    n, _ = np.histogram(t, bins=edges)
    w = np.diff(edges)
    c = np.sqrt(edges[:-1] * edges[1:])
    ok = n > 0
    return c[ok], (n / w / len(t))[ok], (np.sqrt(n) / w / len(t))[ok]


def lifetimes(tables: dict, doc: dict, jc: dict):
    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    fits = {r["case"]: r for r in doc["sections"]["J2"] + doc["sections"]["J2_controls"]}
    parts = lifetime_parts(jc)
    cols = palette(len(parts))
    for (k, c), col in zip(parts.items(), cols):
        df = tables[k]
        t = df.loc[df["status"] == "died", "t"].to_numpy()
        if not len(t):
            continue
        x, y, s = _log_bins(t)
        mk = "o" if "rho" not in c else "s"
        ax.errorbar(x, y, yerr=s, fmt=mk, ms=2.5, lw=0.7, color=col, label=c["case"], mfc="none" if "rho" in c else col)
        f = fits[c["case"]]
        if np.isfinite(f["exponent"]) and "rho" not in c:
            # the fit drawn over its range only, normalised to the binned points inside it
            inside = (x >= f["tmin"]) & (x <= f["tmax"])
            if inside.any():
                xx = np.logspace(np.log10(f["tmin"]), np.log10(f["tmax"]), 50)
                amp = np.exp(np.mean(np.log(y[inside]) + f["exponent"] * np.log(x[inside])))
                ax.plot(xx, amp * xx ** -f["exponent"], "-", color=col, lw=1.0,
                        label=rf"{c['case']}: fit $\alpha$ = {f['exponent']:.3f} ± {f['exponent_se']:.3f}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("lifetime t (steps)")
    ax.set_ylabel("P(t)")
    subtitle(ax, "a", f"emergent jams, vmax = {jc['vmax']}, p = {fmt(jc['p'])}, cruise control; "
                      f"fit on {jc['lifetimes']['tmin']} ≤ t ≤ {jc['lifetimes']['tmax']}")
    ax.legend(fontsize=5.5)
    return fig


def spacetime(tables: dict, doc: dict, jc: dict):
    st = tables["spacetime"]
    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    sc = ax.scatter(st["x"], st["t"], c=st["v"], s=1.2, marker="s", cmap="viridis_r", vmin=0, vmax=int(jc["vmax"]), lw=0)
    ax.invert_yaxis()
    ax.set_xlabel("cell (relative)")
    ax.set_ylabel("time since the perturbation (steps)")
    fig.colorbar(sc, ax=ax, label="v")
    subtitle(ax, "b", f"an emergent jam in a jam's outflow (seed {int(st['seed'].iloc[0])}, lifetime "
                      f"{int(st['lifetime'].iloc[0])} steps); traffic moves right")
    return fig


def diagram(tables: dict, doc: dict, jc: dict):
    ring = tables["ring"]
    Lmax = int(ring["L"].max())
    ring = ring[ring["L"] == Lmax]
    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    J1 = {r["case"]: r for r in doc["sections"]["J1"]}
    names = list(dict.fromkeys(ring["case"]))
    for case, col in zip(names, palette(len(names))):
        g = ring[ring["case"] == case].groupby("rho")["flow"]
        x = g.mean().index.to_numpy()
        band(ax, x, g.mean().to_numpy(), (g.std(ddof=1) / np.sqrt(g.count())).to_numpy(), label=case, color=col, ms=2)
        r = J1.get(case)
        if r and np.isfinite(r["j_c"]):
            xx = np.linspace(*r["fit_rho"], 20)
            ax.plot(xx, r["a"] + r["b"] * xx, ":", color=col, lw=0.9)
            ax.axhline(r["j_out"], color=col, lw=0.5, ls="--")
    lo, hi = float(ring["rho"].min()), float(ring["rho"].max())
    top = float(ring["flow"].max())
    # the free line up to just above the cusp, so that the axes show the transition, not the line
    x = np.linspace(lo, min(hi, 1.1 * top / int(jc["vmax"])), 50)
    ax.plot(x, int(jc["vmax"]) * x, "k-", lw=0.5, label=r"$\rho\, v_{max}$")
    ax.set_xlim(lo - 0.005, hi + 0.005)
    ax.set_ylim(0.9 * float(ring["flow"].min()), 1.08 * top)
    ax.set_xlabel(SYMBOL["rho"])
    ax.set_ylabel("flow")
    subtitle(ax, "c", f"closed ring L = {Lmax}: flow, fitted jammed branch (dotted, over its densities), J_out (dashed)")
    ax.legend(fontsize=5.5)
    return fig


def _lifetime_tables(jc: dict) -> tuple:
    return tuple(lifetime_parts(jc))


FIGURES = (
    StudyFigure("lifetimes", "the lifetime distribution of emergent jams, the fit over its range", ("lifetimes",),
                lifetimes),
    StudyFigure("spacetime", "a space-time diagram of an emergent jam", ("spacetime",), spacetime),
    StudyFigure("diagram", "the closed ring's flow, the jammed branch's fit and the jam's outflow", ("ring",), diagram),
)
NAMES = tuple(f.name for f in FIGURES)


def figure(name: str) -> StudyFigure:
    return find_figure(FIGURES, name)


def tables_of(jc: dict, name: str) -> tuple[str, ...]:
    """The tables a figure reads; ``lifetimes`` stands for every lifetimes part's."""
    return tuple(t for table in figure(name).tables for t in (_lifetime_tables(jc) if table == "lifetimes" else [table]))


def write_figure(name: str, tables: dict, doc: dict, jc: dict, record: dict | None, pdf, png) -> None:
    from ...drawing.plotting import save, setup

    setup()
    save(figure(name).draw(tables, doc, jc), pdf, png, record)



