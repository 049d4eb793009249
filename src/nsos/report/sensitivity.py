"""The sensitivity tables printed below the claims (the reasons of the checks point at them):
how the onsets of S move with the onset rule, the correlation lengths with the fit range, and the
exponents of Fig. 9 with the protocol."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..analysis import fits as analysis
from ..point import paper
from .checks import ONSET_RULES, agree_within_step, onsets, rule_name
from .context import Context
from .verdicts import pm


def onset_sensitivity(ctx: Context) -> list[str]:
    d5, d6 = ctx.table(5), ctx.table(6)
    qs, ps = sorted(d5["q"].unique()), sorted(d6["p"].unique())
    head = ("| onset rule | " + " | ".join(f"Fig. 5 q={q:g}" for q in qs) + " | "
            + " | ".join(f"Fig. 6 p={p:g}" for p in ps) + " | claim 7: S onsets within a grid step |")
    out = ["### Onsets of S (claims 5–8)", "", head, "|" + " --- |" * (len(qs) + len(ps) + 2)]
    for r in ONSET_RULES:
        o5, o6 = onsets(ctx, d5, "q", r), onsets(ctx, d6, "p", r)
        mark = " (used)" if r == ctx.fraction else ""
        out.append(f"| {rule_name(r).format(sig=ctx.sigmas)}{mark} | " + " | ".join(pm(*o5[q]) for q in qs) + " | "
                   + " | ".join(pm(*o6[p]) for p in ps) + f" | {'yes' if agree_within_step(ctx, d5, o5) else 'no'} |")
    return out + [""]


def xi_sensitivity(ctx: Context) -> list[str]:
    f = ctx.fit(12)
    rules = ["leading", "all"] + [f"K{k}" for k in analysis.SENSITIVITY_K]
    names = {"leading": "leading regime (used)", "all": "one exponential, all windows > noise (before)"}
    qs = sorted(f["q"].unique())
    out = [f"### Correlation length at rho = {ctx.rho_corr:g} by fit range (claims 11, 12)", "",
           "| fit | " + " | ".join(f"q={q:g}" for q in qs) + " |", "|" + " --- |" * (len(qs) + 1)]
    for rule in rules:
        cells = []
        for q in qs:
            e = f[np.isclose(f["q"], q) & (f["rule"] == rule)]
            if e.empty:
                cells.append("n/a")
                continue
            x = e.iloc[0]
            chi = f" (χ²/dof {x['chi2_red']:.2g})" if np.isfinite(x["chi2_red"]) else ""
            cells.append(pm(x["xi"], x["xi_se"]) + chi)
        out.append(f"| {names.get(rule, 'first ' + rule[1:] + ' windows')} | " + " | ".join(cells) + " |")
    out.append("| paper | " + " | ".join(str(paper.XI.get(q, "—")) for q in qs) + " |")
    return out + [""]


def relaxation_sensitivity(ctx: Context) -> list[str]:
    f = ctx.fit(9)
    out = ["### Fig. 9 protocols (claim 9)", "",
           "| protocol | rings L | seeds | tau_m | FWHM sigma | z | mu |", "| --- | --- | --- | --- | --- | --- | --- |"]
    names = {"rho_c": "tau(rho_c) on L-scaled grids (used)", "paper_grid": "parabola vertex on the paper's grid"}
    for proto, e in f.groupby("protocol", sort=False):
        e = e.sort_values("L")
        r = e.iloc[0]
        out.append(f"| {names.get(proto, proto)} | {', '.join(str(int(x)) for x in e['L'])} | {int(r['n_seeds'])} | "
                   + ", ".join(f"{x:.1f}" for x in e["tau_m"]) + " | " + ", ".join(f"{x:.4f}" for x in e["sigma"])
                   + f" | {pm(r['z'], r['z_se'])} (χ²/dof {r['z_chi2_red']:.2g}) | {pm(r['mu'], r['mu_se'])} "
                   f"(χ²/dof {r['sigma_chi2_red']:.2g}) |")
    out.append(f"| paper | | | | | {paper.Z} | {paper.MU} |")
    return out + [""]


SENSITIVITY = (onset_sensitivity, xi_sensitivity, relaxation_sensitivity)




def sensitivity(tables_dir, analysis_dir, config: dict) -> list[str]:
    """The sensitivity tables (markdown lines); a table that cannot be built (a reduced config
    without its inputs) says so instead."""
    ctx = Context(Path(tables_dir), Path(analysis_dir), config)
    out = ["## Sensitivity tables", ""]
    for fn in SENSITIVITY:
        try:
            out += fn(ctx)
        except Exception as e:  # reported, not hidden
            out += [f"({fn.__name__} could not be built: {type(e).__name__}: {e})", ""]
    return out
