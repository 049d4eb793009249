"""Fits and estimates of the paper's analysis, as pure functions of per-seed data.

Uncertainties are standard errors over seeds: analytic for means, bootstrap over seeds (fixed
generator seed, so results are reproducible) for everything non-linear.  Definitions chosen where
the paper is silent are written down here and in docs/figures.md.
"""

from __future__ import annotations

import warnings

import numpy as np

BOOTSTRAP_SEED = 20160419  # fixed: the same tables give the same uncertainties


def mean_se(x):
    """Mean and standard error of the mean over the first axis (NaNs ignored); SE = 0 for one value."""
    x = np.asarray(x, float)
    n = np.sum(np.isfinite(x), axis=0)
    with warnings.catch_warnings(), np.errstate(invalid="ignore", divide="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN columns (S without overtakers)
        m = np.nanmean(x, axis=0) if x.size else np.nan
        sd = np.nanstd(x, axis=0, ddof=1) if x.shape[0] > 1 else np.zeros_like(m)
        se = np.where(n > 1, sd / np.sqrt(np.maximum(n, 1)), 0.0)
    return m, se, n


def bootstrap(fn, n_seeds: int, B: int, seed: int = BOOTSTRAP_SEED):
    """Standard deviation of ``fn(idx)`` over B resamples ``idx`` of the seed indices (NaNs dropped)."""
    rng = np.random.default_rng(seed)
    vals = []
    for _ in range(B):
        idx = rng.integers(0, n_seeds, n_seeds)
        vals.append(fn(idx))
    vals = np.asarray(vals, float)
    with warnings.catch_warnings(), np.errstate(invalid="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)
        return np.nanstd(vals, axis=0, ddof=1)


# --- relaxation time, eq. (2) -----------------------------------------------------------------

def tau_from_means(transient_sum_mean, vinf_mean, p: float, t_relax: int):
    """tau = sum_{t=0}^{t_relax-1} [min((1-p) t, <v̄_inf>) - <v̄(t)>] (eq. 2); vectorised over points."""
    t = np.arange(t_relax, dtype=float)
    vinf = np.atleast_1d(np.asarray(vinf_mean, float))
    ref = np.array([np.minimum((1.0 - p) * t, v).sum() for v in vinf])
    out = ref - np.atleast_1d(np.asarray(transient_sum_mean, float))
    return out if np.ndim(vinf_mean) else float(out[0])


def tau_with_se(transient_sums, vinfs, p: float, t_relax: int, B: int):
    """tau and its bootstrap SE from per-seed arrays (seeds along axis 0, points along axis 1)."""
    S = np.asarray(transient_sums, float)
    V = np.asarray(vinfs, float)
    tau = tau_from_means(S.mean(axis=0), V.mean(axis=0), p, t_relax)
    se = bootstrap(lambda i: tau_from_means(S[i].mean(axis=0), V[i].mean(axis=0), p, t_relax), S.shape[0], B)
    return tau, se


def peak(rho, y):
    """Peak of a sampled curve: position and height from a parabola through the maximum and its two
    neighbours (the grid point itself at the edge of the grid), and the full width at half maximum
    (baseline 0) by linear interpolation between grid points; NaN where the curve does not fall
    below half its maximum on a side within the grid."""
    rho = np.asarray(rho, float)
    y = np.asarray(y, float)
    k = int(np.nanargmax(y))
    x0, h = rho[k], y[k]
    if 0 < k < len(y) - 1:
        xs, ys = rho[k - 1:k + 2], y[k - 1:k + 2]
        a, b, c = np.polyfit(xs, ys, 2)
        if a < 0:
            xv = -b / (2 * a)
            if xs[0] <= xv <= xs[-1]:
                x0, h = xv, c - b * b / (4 * a)
    half = h / 2
    left = right = np.nan
    for i in range(k, 0, -1):
        if y[i - 1] < half <= y[i]:
            left = rho[i - 1] + (half - y[i - 1]) * (rho[i] - rho[i - 1]) / (y[i] - y[i - 1])
            break
    for i in range(k, len(y) - 1):
        if y[i + 1] < half <= y[i]:
            right = rho[i] + (y[i] - half) * (rho[i + 1] - rho[i]) / (y[i] - y[i + 1])
            break
    return float(x0), float(h), float(right - left)


def power_law(L, y, yerr=None):
    """Fit y = A L^e by weighted least squares on log y vs log L.  Returns (e, se_e, A).

    The standard error comes from the weighted fit's covariance, scaled by the reduced chi^2 when
    that exceeds 1 (so scatter beyond the error bars widens the uncertainty)."""
    L = np.asarray(L, float)
    y = np.asarray(y, float)
    ok = (y > 0) & np.isfinite(y)
    if ok.sum() < 2:
        return np.nan, np.nan, np.nan
    X = np.log(L[ok])
    Y = np.log(y[ok])
    if yerr is None:
        w = np.ones_like(X)
    else:
        s = np.asarray(yerr, float)[ok] / y[ok]
        s = np.where(s > 0, s, np.nanmedian(s[s > 0]) if np.any(s > 0) else 1.0)
        w = 1 / s**2
    A = np.vstack([X, np.ones_like(X)]).T
    W = np.diag(w)
    cov = np.linalg.inv(A.T @ W @ A)
    beta = cov @ A.T @ W @ Y
    dof = len(X) - 2
    if dof > 0:
        chi2 = float(((Y - A @ beta) ** 2 * w).sum()) / dof
        cov = cov * max(chi2, 1.0)
    elif yerr is None:
        cov = cov * np.nan
    return float(beta[0]), float(np.sqrt(cov[0, 0])), float(np.exp(beta[1]))


# --- spatial correlation ----------------------------------------------------------------------

def window_maxima(g, window: int):
    """Maximum of g(r) in each window of ``window`` consecutive r centred on the multiples of
    ``window`` (= vmax + 1, where the peaks of g sit): window k covers
    k*window - window//2 ... k*window + (window - 1)//2, for k = 1, 2, ... as long as it fits.
    Returns (r_at_max, max) arrays."""
    g = np.asarray(g, float)
    rs, amps = [], []
    k = 1
    while True:
        a = k * window - window // 2
        b = k * window + (window - 1) // 2
        if b >= len(g):
            break
        seg = g[a:b + 1]
        i = int(np.argmax(seg))
        rs.append(a + i)
        amps.append(seg[i])
        k += 1
    return np.array(rs, dtype=int), np.array(amps)


def exp_fit(r, amp, amp_se, noise_sigmas: float, min_points: int):
    """Fit amp = A exp(-r/xi) on the leading windows whose amplitude stands ``noise_sigmas``
    standard errors above zero (the run of such windows from the first one on).  Weighted linear
    fit of log(amp) vs r.  Returns (xi, A, n_used); NaN when fewer than ``min_points`` qualify or
    the amplitude does not decay."""
    r = np.asarray(r, float)
    amp = np.asarray(amp, float)
    se = np.asarray(amp_se, float)
    good = (amp > noise_sigmas * se) & (amp > 0)
    n = 0
    while n < len(good) and good[n]:
        n += 1
    if n < min_points:
        return np.nan, np.nan, n
    x, y = r[:n], np.log(amp[:n])
    rel = np.where(se[:n] > 0, se[:n] / amp[:n], 1.0)
    slope, icpt = np.polyfit(x, y, 1, w=1 / rel)
    if slope >= 0:
        return np.nan, np.nan, n
    return float(-1 / slope), float(np.exp(icpt)), n


def correlation_length(G, window: int, noise_sigmas: float, min_points: int, B: int):
    """xi from per-seed g(r) (seeds x r): window maxima of the seed mean, fitted by ``exp_fit``;
    the SE of each window maximum is the SE over seeds of g at that r; bootstrap SE of xi.
    Returns dict(xi, xi_se, A, n_fit, r, amp, amp_se)."""
    G = np.asarray(G, float)

    def estimate(idx):
        Gi = G[idx]
        m = Gi.mean(axis=0)
        se = Gi.std(axis=0, ddof=1) / np.sqrt(len(idx)) if len(idx) > 1 else np.zeros_like(m)
        r, amp = window_maxima(m, window)
        return r, amp, se[r], exp_fit(r, amp, se[r], noise_sigmas, min_points)

    allidx = np.arange(G.shape[0])
    r, amp, amp_se, (xi, A, n) = estimate(allidx)
    xi_se = bootstrap(lambda i: estimate(i)[3][0], G.shape[0], B) if G.shape[0] > 1 else np.nan
    return {"xi": xi, "xi_se": float(xi_se), "A": A, "n_fit": n, "r": r, "amp": amp, "amp_se": amp_se}


# --- critical densities ------------------------------------------------------------------------

def flow_max_density(rho, f):
    """rho(f_max): vertex of a parabola through the largest flow and its two grid neighbours."""
    return peak(rho, f)[0]


def onset_density(rho, S, S_se, sigmas: float):
    """First density at which S exceeds its noise: S > 0 and S > sigmas * SE(S).  NaN if never."""
    rho = np.asarray(rho, float)
    S = np.asarray(S, float)
    se = np.asarray(S_se, float)
    hit = np.flatnonzero((S > 0) & (S > sigmas * se))
    return float(rho[hit[0]]) if hit.size else np.nan


def grid_step_at(rho, x):
    """Spacing of the grid around x (the resolution of a grid-based estimate)."""
    rho = np.sort(np.asarray(rho, float))
    if len(rho) < 2 or not np.isfinite(x):
        return np.nan
    k = int(np.clip(np.searchsorted(rho, x), 1, len(rho) - 1))
    return float(rho[k] - rho[k - 1])


def flow_max_density_se(rho, f, f_se, B: int, seed: int = BOOTSTRAP_SEED):
    """rho(f_max) of a curve, its SE (parametric bootstrap: the mean flows redrawn within their SEs,
    B times) and the grid step there.  Returns (rho_fmax, se, step)."""
    rho, f, f_se = (np.asarray(a, float) for a in (rho, f, f_se))
    x0 = flow_max_density(rho, f)
    rng = np.random.default_rng(seed)
    boots = [flow_max_density(rho, f + rng.normal(0, 1, len(f)) * f_se) for _ in range(B)]
    return x0, float(np.std(boots, ddof=1)), grid_step_at(rho, x0)


# --- measures on tables (one row per curve and density: rho, {obs}_mean, {obs}_se) ---------------

def onsets_by(d, by: str, sigmas: float, obs: str = "success_rate") -> dict:
    """The onset density (``onset_density``) of ``obs`` for each value of the column ``by``."""
    out = {}
    for v, e in d.groupby(by):
        e = e.sort_values("rho")
        out[v] = onset_density(e["rho"], e[f"{obs}_mean"], e[f"{obs}_se"], sigmas)
    return out


def monotone_in(d, by: str, obs: str, sign: int = 1, sigmas: float = 0.0, net: bool = False) -> list[bool]:
    """Per density (ascending): whether ``obs`` rises (sign = +1) or falls (-1) from one value of
    ``by`` to the next, each step allowed to go the other way by ``sigmas`` combined standard
    errors (0: strictly monotone); with ``net``, the last value must also lie beyond the first."""
    out = []
    for _, e in d.groupby("rho"):
        e = e.sort_values(by)
        m = e[f"{obs}_mean"].to_numpy()
        se = e[f"{obs}_se"].to_numpy()
        steps = sign * np.diff(m)
        slack = sigmas * np.hypot(se[1:], se[:-1]) if sigmas else 0.0
        ok = bool(np.all(steps > -slack))
        if net:
            ok = ok and sign * (m[-1] - m[0]) > 0
        out.append(ok)
    return out
