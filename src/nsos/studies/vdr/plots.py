"""The slow-to-start study's figures (docs/vdr.md), each from the study's tables and vdr.json:

  hysteresis  f(rho) from the homogeneous and the jammed start (σ bands) on the largest ring, NS under
              slow-to-start per p0 beside the control p = 0 with its exact branches rho vmax and
              (1 - p0)(1 - rho), and the detector's outflow J_out of a jam
  rings       the window's edges against the ring's length L per p0 (NS, the control), with the
              outflow's density rho_out = J_out / (vmax - p), the lower edge of the infinite road
  nsos        the same loop under NSOS at each q (the headway reading), first p0, largest NSOS ring
  windows     the window of metastability against q per reading and p0 (edges with their σ) on the
              largest NSOS ring, NS at q = 0
  lifetimes   the median time to the first jam from the homogeneous start against rho, per q
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...runs.outflow import exact_outflow_density
from ...drawing.plotting import SYMBOL, StudyFigure, band, find_figure, fmt, palette, plt, subtitle
from ...point.readings import DEFAULT, READINGS


def _loop(ax, b: pd.DataFrame, label: str, color):
    g = b.groupby(["start", "rho"])["flow"]
    m, se = g.mean(), g.std(ddof=1) / np.sqrt(g.count())
    for start, ls in (("homogeneous", "-"), ("jam", "--")):
        x = m.loc[start].index.to_numpy()
        band(ax, x, m.loc[start].to_numpy(), se.loc[start].to_numpy(), label=f"{label}, {start} start", color=color,
             ls=ls, ms=2)


def _panels(n: int, width: float, height: float):
    fig, axes = plt.subplots(1, n, figsize=(width * n, height), sharey=True, squeeze=False)
    return fig, axes[0]


def _finish(axes, ylabel: str):
    axes[0].set_ylabel(ylabel)
    axes[0].legend(fontsize=6)


def _ns_outflow(doc: dict, p0: float) -> dict:
    return next(o for o in doc["outflow"] if o["case"] == "NS" and np.isclose(o["p0"], p0))


def hysteresis(br: pd.DataFrame, vc: dict, doc: dict):
    p0s = list(vc["p0"])
    br = br[br["L"] == max(vc["L"])]
    fig, axes = _panels(len(p0s), 5, 3.8)
    vmax = int(vc["vmax"])
    for k, (ax, p0) in enumerate(zip(axes, p0s)):
        cols = palette(2)
        _loop(ax, br[(br["case"] == "NS") & (br["p0"] == p0)], f"p = {fmt(vc['p'])}", cols[0])
        ctl = br[(br["case"] == "control p = 0") & (br["p0"] == p0)]
        if len(ctl):
            _loop(ax, ctl, "p = 0", cols[1])
            x = np.linspace(0, 1, 201)
            ax.plot(x[x <= 1 / (vmax + 1)], vmax * x[x <= 1 / (vmax + 1)], ":", color="k", lw=0.8,
                    label=r"exact: $\rho\,v_{max}$, $(1-p_0)(1-\rho)$")
            r0 = exact_outflow_density(vmax, p0)
            ax.plot(x[x >= r0], (1 - p0) * (1 - x[x >= r0]), ":", color="k", lw=0.8)
        j = _ns_outflow(doc, p0)
        ax.axhline(j["j_out"], color=cols[0], lw=0.8, ls="-.", label=f"J_out = {j['j_out']:.3f} (detector)")
        ax.set_xlim(0, max(br["rho"]) * 1.02)
        ax.set_xlabel(SYMBOL["rho"])
        subtitle(ax, "abcd"[k], f"NS, p0 = {fmt(p0)}, L = {max(vc['L'])}")
    _finish(axes, SYMBOL["f"])
    return fig


def rings(win: pd.DataFrame, vc: dict, doc: dict):
    p0s = list(vc["p0"])
    fig, axes = _panels(len(p0s), 5, 3.6)
    cols = palette(2)
    for k, (ax, p0) in enumerate(zip(axes, p0s)):
        for case, c in (("NS", cols[0]), ("control p = 0", cols[1])):
            w = win[(win["case"] == case) & np.isclose(win["p0"], p0)].sort_values("L")
            if not len(w):
                continue
            for edge, marker in (("rho_lo", "v"), ("rho_hi", "^")):
                ax.errorbar(w["L"], w[edge], yerr=w[f"{edge}_se"], fmt=marker + "-", color=c, ms=4, lw=0.8,
                            label=f"{case}, {'lower' if edge == 'rho_lo' else 'upper'} edge")
        j = _ns_outflow(doc, p0)
        ax.axhspan(j["rho_out"] - j["rho_out_se"], j["rho_out"] + j["rho_out_se"], color=cols[0], alpha=0.3, lw=0)
        ax.axhline(j["rho_out"], color=cols[0], lw=0.8, ls="-.", label=r"NS: $\rho_{out} = J_{out}/(v_{max}-p)$")
        ax.set_xscale("log")
        ax.set_xticks(list(vc["L"]), [str(L) for L in vc["L"]])  # the rings themselves, no minor labels
        ax.minorticks_off()
        ax.set_xlabel("L")
        subtitle(ax, "abcd"[k], f"window's edges against the ring, p0 = {fmt(p0)}")
    _finish(axes, SYMBOL["rho"])
    return fig


def nsos(br: pd.DataFrame, vc: dict):
    p0 = vc["p0"][0]
    br = br[br["L"] == max(vc["nsos_L"])]
    qs = [0.0, *vc["q"]]
    fig, axes = _panels(len(qs), 3.3, 3.4)
    for k, (ax, q) in enumerate(zip(axes, qs)):
        case = "NS" if q == 0 else "NSOS"
        _loop(ax, br[(br["case"] == case) & (br["p0"] == p0) & (br["q"] == q) & (br["rule"] == DEFAULT)],
              "", palette(1)[0])
        ax.set_xlabel(SYMBOL["rho"])
        subtitle(ax, "abcdefgh"[k], f"q = {fmt(q)}, p0 = {fmt(p0)}, L = {max(vc['nsos_L'])}")
    _finish(axes, SYMBOL["f"])
    return fig


def windows(win: pd.DataFrame, vc: dict):
    p0s = list(vc["p0"])
    win = win[win["L"] == max(vc["nsos_L"])]
    fig, axes = _panels(len(p0s), 5, 3.6)
    for k, (ax, p0) in enumerate(zip(axes, p0s)):
        ns = win[(win["case"] == "NS") & (win["p0"] == p0)]
        cols = palette(len(READINGS))
        for j, rule in enumerate(READINGS):
            w = pd.concat([ns.assign(rule=rule), win[(win["case"] == "NSOS") & (win["p0"] == p0) & (win["rule"] == rule)]])
            w = w.sort_values("q")
            x = w["q"].to_numpy() + (j - 1) * 0.012
            for edge, marker in (("rho_lo", "v"), ("rho_hi", "^")):
                ax.errorbar(x, w[edge], yerr=w[f"{edge}_se"], fmt=marker, color=cols[j], ms=4, lw=0.8,
                            label=f"{rule}" if edge == "rho_lo" else None)
            ax.vlines(x, w["rho_lo"], w["rho_hi"], color=cols[j], lw=2, alpha=0.4)
        ax.set_xlabel("q")
        subtitle(ax, "abcd"[k], f"window of metastability, p0 = {fmt(p0)}, L = {max(vc['nsos_L'])}")
    _finish(axes, SYMBOL["rho"])
    return fig


def lifetimes(life: pd.DataFrame, vc: dict):
    p0 = vc["p0"][0]
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    d = life[(life["p0"] == p0) & (life["p"] > 0)]
    qs = sorted(d["q"].unique())
    for q, c in zip(qs, palette(len(qs))):
        g = d[d["q"] == q].sort_values("rho")
        ax.plot(g["rho"], g["t50"], "o-", color=c, ms=3, lw=1, label=f"q = {fmt(q)}")
        ax.fill_between(g["rho"], g["t25"], g["t75"], color=c, alpha=0.2, lw=0)
    if (d["t50"] > 0).any():
        ax.set_yscale("log")
    ax.set_xlabel(SYMBOL["rho"])
    ax.set_ylabel("time to the first jam (steps)")
    subtitle(ax, "a", f"homogeneous start, p = {fmt(vc['p'])}, p0 = {fmt(p0)}, L = {vc['L'][0]}: median and quartiles over seeds")
    ax.legend(fontsize=7)
    return fig


FIGURES = (
    StudyFigure("hysteresis", "f(rho) from the homogeneous and the jammed start, NS and the control p = 0",
                ("branches",), lambda t, doc, vc: hysteresis(t["branches"], vc, doc)),
    StudyFigure("rings", "the window's edges against the ring's length, with the outflow's density", (),
                lambda t, doc, vc: rings(pd.DataFrame(doc["windows"]), vc, doc)),
    StudyFigure("nsos", "the same loop under NSOS at each q", ("branches",),
                lambda t, doc, vc: nsos(t["branches"], vc)),
    StudyFigure("windows", "the window of metastability against q per reading", (),
                lambda t, doc, vc: windows(pd.DataFrame(doc["windows"]), vc)),
    StudyFigure("lifetimes", "time to the first jam against rho per q", (),
                lambda t, doc, vc: lifetimes(pd.DataFrame(doc["lifetimes"]), vc)),
)
NAMES = tuple(f.name for f in FIGURES)


def figure(name: str) -> StudyFigure:
    return find_figure(FIGURES, name)


def write_figure(name: str, tables: dict, doc: dict, vc: dict, record: dict | None, pdf, png) -> None:
    from ...drawing.plotting import save, setup

    setup()
    save(figure(name).draw(tables, doc, vc), pdf, png, record)
