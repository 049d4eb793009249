"""Two runs of the same tables compared point by point, in units of their combined standard error.

When the random streams change (a new flag generator, a new seeding), every simulated number moves
within its σ and no further: for a value X with standard error s in the old and the new run,
``z = (X_new - X_old) / sqrt(s_old**2 + s_new**2)`` is then a draw of N(0, 1), and a table of the
z's distribution (count, mean, standard deviation, the largest |z|, the share beyond 3σ) shows
whether it looks like one (docs/performance.md, "New random streams").  Points whose two standard
errors are both 0 (deterministic runs, exact results) are not z-scored: they must agree exactly and
are counted as exact or as differing.

When the old run's seeds are a subset of the new run's (more seeds on the same streams: n_old of
n_new), the two means share their first n_old runs, and new - old has the variance
sigma^2 (1/n_old - 1/n_new) for a per-run spread sigma; ``table_zscores(..., nested=(n_old,
n_new))`` divides by that, sigma estimated from the new run (se_new * sqrt(n_new)), so that z is
again a draw of N(0, 1).

The z's of one table are not independent (the points of a g(r) curve share their runs, a fit's
parameters share its points), so their mean and standard deviation scatter more than n independent
draws would; ``summarize`` reports the independent-draw error of both as a scale, not as a test.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

#: columns that name a point (parameters of the run, the distance r, a protocol or reading label,
#: a lag) unless the table measures them (a "<name>_se" partner makes a column a value, as tau in
#: the relaxation tables); the columns that are neither are ignored
KEYS = ("L", "vmax", "p", "q", "steps", "discard", "rho", "N", "r", "T", "t_relax", "protocol", "rule",
        "case", "alpha", "beta", "quantity", "tau", "site", "interval")
#: |z| beyond which a point counts as an outlier; N(0, 1) puts 0.27 % of its draws there
OUTLIER = 3.0


def value_columns(df: pd.DataFrame) -> list[tuple[str, str]]:
    """(value, standard error) column pairs of a table: ``X_mean``/``X_se`` or ``X``/``X_se``."""
    pairs = []
    for col in df.columns:
        if not col.endswith("_se"):
            continue
        name = col[:-3]
        for value in (f"{name}_mean", name):
            if value in df.columns:
                pairs.append((value, col))
                break
    return pairs


def table_zscores(old: pd.DataFrame, new: pd.DataFrame, nested: tuple[int, int] | None = None) -> pd.DataFrame:
    """One row per (point, value) present in both tables: the value, old and new with their
    standard errors, ``z`` (NaN where both errors are 0) and ``exact`` (both errors 0 and the values
    equal).  Points are matched on the KEYS columns both tables have; NaN values are dropped.
    ``nested=(n_old, n_new)``: the old run's n_old seeds are the first of the new run's n_new
    (module docstring)."""
    if nested is not None and not (isinstance(nested, tuple) and len(nested) == 2 and 1 <= nested[0] < nested[1]):
        raise ValueError(f"nested={nested!r} is invalid: (n_old, n_new) with 1 <= n_old < n_new")
    pairs = [pr for pr in value_columns(old) if pr in value_columns(new)]
    measured = {c for pr in pairs for c in pr}
    keys = [k for k in KEYS if k in old.columns and k in new.columns and k not in measured]
    if not pairs:
        return pd.DataFrame(columns=["value", "old", "new", "se_old", "se_new", "z", "exact"])
    cols = keys + [c for pr in pairs for c in pr]
    both = old[cols].merge(new[cols], on=keys, how="inner", suffixes=("_old", "_new"), validate="one_to_one")
    rows = []
    for value, se in pairs:
        part = pd.DataFrame({
            "value": value,
            "old": both[f"{value}_old"].astype(float), "new": both[f"{value}_new"].astype(float),
            "se_old": both[f"{se}_old"].astype(float), "se_new": both[f"{se}_new"].astype(float),
        })
        part = pd.concat([both[keys].reset_index(drop=True), part.reset_index(drop=True)], axis=1)
        rows.append(part[part["old"].notna() & part["new"].notna()])
    out = pd.concat(rows, ignore_index=True)
    if nested is None:
        sigma = np.hypot(out["se_old"].fillna(0.0), out["se_new"].fillna(0.0))
    else:
        n_old, n_new = nested
        sigma = out["se_new"].fillna(0.0) * math.sqrt(n_new / n_old - 1)
    exact_points = sigma == 0
    out["z"] = np.where(exact_points, np.nan, (out["new"] - out["old"]) / sigma.where(~exact_points, 1.0))
    out["exact"] = exact_points & (out["new"] == out["old"])
    return out


@dataclass(frozen=True)
class Summary:
    """The distribution of one set of z's (``summarize``)."""

    count: int  # z-scored points
    mean: float
    sd: float
    max_abs: float
    beyond: float  # share with |z| > OUTLIER
    exact: int  # points with both errors 0 that agree exactly
    differing: int  # points with both errors 0 that do not

    @property
    def mean_error(self) -> float:
        """The standard error of the mean of ``count`` independent N(0, 1) draws."""
        return 1 / math.sqrt(self.count) if self.count else math.nan

    @property
    def sd_error(self) -> float:
        """The standard error of the standard deviation of ``count`` independent N(0, 1) draws."""
        return 1 / math.sqrt(2 * (self.count - 1)) if self.count > 1 else math.nan


def summarize(z: pd.DataFrame) -> Summary:
    """The Summary of ``table_zscores`` rows (of one table or several concatenated)."""
    zs = z["z"].dropna().to_numpy(float)
    fixed = z[z["z"].isna()]
    n = zs.size
    return Summary(count=int(n), mean=float(zs.mean()) if n else math.nan,
                   sd=float(zs.std(ddof=1)) if n > 1 else math.nan,
                   max_abs=float(np.abs(zs).max()) if n else math.nan,
                   beyond=float((np.abs(zs) > OUTLIER).mean()) if n else math.nan,
                   exact=int(fixed["exact"].sum()), differing=int((~fixed["exact"]).sum()))


def verdict_changes(old_claims: dict, new_claims: dict) -> list[tuple]:
    """(claim id, old verdict, new verdict) for every claim of a report's claims.json whose
    verdict differs between two runs (a claim missing from one run has verdict None there)."""
    old = {c["id"]: c["verdict"] for c in old_claims["claims"]}
    new = {c["id"]: c["verdict"] for c in new_claims["claims"]}
    return [(k, old.get(k), new.get(k)) for k in sorted(set(old) | set(new), key=str) if old.get(k) != new.get(k)]
