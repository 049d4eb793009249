"""The one-lane abstraction against the explicit two-lane road (docs/model.md, "The two-lane road"):
per regime of the fundamental diagram, NSOS (the paper's reading) and the two-lane road at the same
(vmax, p, q) and density per road length, from one figure's stationary tables of both.

Regimes, each a number with its σ (standard errors over seeds, combined in quadrature):
free flow (the lowest density), the maximum flow and its density (vertex of the parabola through
the largest flow and its neighbours, as claim 3's check), the jammed branch (rho = 0.5 and the
largest density), and the plateau (the width of the density interval with f >= 0.95 f_max, claim
4's measure).  |z| <= 3 counts as agreement.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..analysis import fits as analysis

#: agreement within this many combined σ
Z_AGREE = 3.0


def _at(d: pd.DataFrame, rho: float, col: str = "flow") -> tuple[float, float]:
    e = d.iloc[(d["rho"] - rho).abs().argsort()[:1]]
    return float(e[f"{col}_mean"].iloc[0]), float(e[f"{col}_se"].iloc[0])


def _fmax(d: pd.DataFrame, B: int = 200) -> tuple[float, float, float, float]:
    """(rho(f_max), its bootstrap σ, the largest flow, its σ)."""
    x, se, _ = analysis.flow_max_density_se(d["rho"], d["flow_mean"], d["flow_se"], B)
    k = int(d["flow_mean"].to_numpy().argmax())
    return x, se, float(d["flow_mean"].iloc[k]), float(d["flow_se"].iloc[k])


def _plateau(d: pd.DataFrame) -> float:
    f = d["flow_mean"].to_numpy()
    rho = d["rho"].to_numpy()
    keep = rho[f >= 0.95 * f.max()]
    return float(keep.max() - keep.min())


def regimes(one: pd.DataFrame, two: pd.DataFrame) -> list[dict]:
    """Per q > 0 present in both tables: each regime's value for NSOS and the two-lane road, the
    difference two − one, its σ and z."""
    out = []
    for (p, q), a in one[one["q"] > 0].groupby(["p", "q"]):
        b = two[(two["p"] == p) & (two["q"] == q)]
        if b.empty:
            continue
        a, b = a.sort_values("rho"), b.sort_values("rho")
        lo = float(a["rho"].min())
        rows = [("free flow: f at rho = %g" % lo, _at(a, lo), _at(b, lo)),
                ("jammed: f at rho = 0.5", _at(a, 0.5), _at(b, 0.5)),
                ("jammed: f at rho = %g" % a["rho"].max(), _at(a, a["rho"].max()), _at(b, a["rho"].max()))]
        fa, fb = (_fmax(x) for x in (a, b))
        rows += [("maximum flow f_max (largest grid value)", fa[2:], fb[2:]),
                 ("density of f_max (parabola vertex)", fa[:2], fb[:2]),
                 ("plateau width (f >= 0.95 f_max)", (_plateau(a), np.nan), (_plateau(b), np.nan))]
        share = [(r, _at(b, r, "passing_share")) for r in (lo, 0.5) if "passing_share_mean" in b]
        for name, (x1, s1), (x2, s2) in rows:
            se = float(np.hypot(s1, s2))
            z = (x2 - x1) / se if np.isfinite(se) and se > 0 else np.nan
            out.append({"p": float(p), "q": float(q), "regime": name, "nsos": x1, "nsos_se": s1, "twolane": x2,
                        "twolane_se": s2, "diff": x2 - x1, "se": se, "z": z,
                        "agrees": bool(abs(z) <= Z_AGREE) if np.isfinite(z) else x1 == x2})
        for r, (x, s) in share:  # the premise: overtakers return to the driving lane (NSOS: 0 by construction)
            out.append({"p": float(p), "q": float(q), "regime": f"premise: share on the passing lane at rho = {r:g}",
                        "nsos": 0.0, "nsos_se": np.nan, "twolane": x, "twolane_se": s, "diff": x, "se": s,
                        "z": x / s if s > 0 else np.nan, "agrees": bool(s > 0 and abs(x / s) <= Z_AGREE)})
    return out


def _num(x, s) -> str:
    return f"{x:.4g}" if not np.isfinite(s) else f"{x:.4g} ± {s:.2g}"


def markdown(one: pd.DataFrame, two: pd.DataFrame, figure: str) -> str:
    """The regimes as a markdown section for variants.md."""
    rows = regimes(one, two)
    out = [f"## The one-lane abstraction against the two-lane road ({figure}'s curves)", "",
           "NSOS (rule II read with the headway) and the two-lane road at the same vmax, p, q and density per "
           "road length (docs/model.md, \"The two-lane road\"); σ: standard errors over seeds combined; "
           f"\"agrees\": |z| ≤ {Z_AGREE:g} (the plateau width has no σ: agrees only when equal).", "",
           "| p | q | regime | NSOS | two-lane road | two-lane − NSOS | z | agrees |",
           "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        z = f"{r['z']:.1f}" if np.isfinite(r["z"]) else "—"
        out.append(f"| {r['p']:g} | {r['q']:g} | {r['regime']} | {_num(r['nsos'], r['nsos_se'])} | "
                   f"{_num(r['twolane'], r['twolane_se'])} | {r['diff']:+.4g} | {z} | {'yes' if r['agrees'] else 'no'} |")
    n = sum(r["agrees"] for r in rows)
    out += ["", f"{n} of {len(rows)} regime values agree.", ""]
    return "\n".join(out)
