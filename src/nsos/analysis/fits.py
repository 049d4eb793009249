"""Fits and estimates of the paper's analysis, as pure functions of per-seed data.

Uncertainties are standard errors over seeds: analytic for means, bootstrap over seeds (fixed
generator seed, so results are reproducible) for everything non-linear.  Definitions chosen where
the paper is silent are written down here and in docs/figures.md.
"""

from __future__ import annotations

import warnings
from functools import lru_cache

import numpy as np

BOOTSTRAP_SEED = 20160419  # fixed: the same tables give the same uncertainties


def spread(x):
    """Sample standard deviation (ddof = 1) over the first axis, NaNs ignored (NaN where fewer than
    two values are finite), taken about the first finite value of each column: exactly 0 when the
    values are all equal.  The plain formula subtracts their mean, and the mean of n equal numbers
    is not always that number (its rounding also differs between CPUs), which left a spread of
    ~1e-17 for identical deterministic runs; shifting by a data value is the textbook remedy and
    changes other spreads only in their last bits.  Every uncertainty of the analysis is one."""
    x = np.asarray(x, float)
    if x.ndim == 0 or x.shape[0] == 0:
        return np.full(x.shape[1:], np.nan)
    first = np.argmax(np.isfinite(x), axis=0)
    ref = np.take_along_axis(x, np.expand_dims(first, 0), axis=0)[0]
    with warnings.catch_warnings(), np.errstate(invalid="ignore", divide="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)  # columns with fewer than two finite values
        return np.nanstd(x - np.where(np.isfinite(ref), ref, 0.0), axis=0, ddof=1)


def mean_se(x):
    """Mean and standard error of the mean over the first axis (NaNs ignored); SE = 0 for one value."""
    x = np.asarray(x, float)
    n = np.sum(np.isfinite(x), axis=0)
    with warnings.catch_warnings(), np.errstate(invalid="ignore", divide="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN columns (S without overtakers)
        m = np.nanmean(x, axis=0) if x.size else np.nan
        se = np.where(n > 1, spread(x) / np.sqrt(np.maximum(n, 1)), 0.0)
    return m, se, n


def bootstrap_values(fn, n_seeds: int, B: int, seed: int = BOOTSTRAP_SEED) -> np.ndarray:
    """``fn(idx)`` for B resamples ``idx`` of the seed indices (fixed generator seed)."""
    rng = np.random.default_rng(seed)
    return np.asarray([fn(rng.integers(0, n_seeds, n_seeds)) for _ in range(B)], float)


def bootstrap(fn, n_seeds: int, B: int, seed: int = BOOTSTRAP_SEED):
    """Standard deviation of ``fn(idx)`` over B resamples ``idx`` of the seed indices (NaNs dropped)."""
    return spread(bootstrap_values(fn, n_seeds, B, seed))


# --- relaxation time, eq. (2) -----------------------------------------------------------------

@lru_cache(maxsize=16)
def _free_ramp(p: float, t_relax: int) -> np.ndarray:
    """(1 - p) t for t = 0 .. t_relax - 1, read-only: the bootstrap asks for the same ramp thousands
    of times, and the same values give the same sums."""
    ramp = (1.0 - p) * np.arange(t_relax, dtype=float)
    ramp.flags.writeable = False
    return ramp


def tau_from_means(transient_sum_mean, vinf_mean, p: float, t_relax: int):
    """tau = sum_{t=0}^{t_relax-1} [min((1-p) t, <v̄_inf>) - <v̄(t)>] (eq. 2); vectorised over points."""
    ramp = _free_ramp(float(p), int(t_relax))
    vinf = np.atleast_1d(np.asarray(vinf_mean, float))
    buf = np.empty_like(ramp)
    ref = np.array([np.minimum(ramp, v, out=buf).sum() for v in vinf])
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
    neighbours (the grid point itself at the edge of the grid), and the full width at half of that
    height (:func:`fwhm_at`)."""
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
    return float(x0), float(h), fwhm_at(rho, y, h)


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


def correlation_length(G, window: int, noise_sigmas: float, min_points: int, B: int, sensitivity: bool = False):
    """xi from per-seed g(r) (seeds x r): the window maxima of the seed mean (the SE of each is the SE
    over seeds of g at its r), fitted by :func:`leading_decay`; bootstrap SEs of xi and xi_tail.
    Returns dict(xi, xi_se, xi_tail, xi_tail_se, A, B, n_fit, chi2_red, model, r, amp, amp_se) and,
    with ``sensitivity``, ``rules``: the same for today's single exponential over every window above
    noise (:func:`exp_fit`, rule 'all') and for the first K windows (:func:`first_windows_fit`,
    rules 'K2' .. 'K8'), each with its bootstrap SE."""
    G = np.asarray(G, float)

    def maxima(idx):
        Gi = G[idx]
        m = Gi.mean(axis=0)
        se = spread(Gi) / np.sqrt(len(idx)) if len(idx) > 1 else np.zeros_like(m)
        r, amp = window_maxima(m, window)
        return r, amp, se[r]

    def leading(idx):
        res = leading_decay(*maxima(idx), noise_sigmas, min_points)
        return np.array([res["xi"], res["xi_tail"]])

    allidx = np.arange(G.shape[0])
    r, amp, amp_se = maxima(allidx)
    out = leading_decay(r, amp, amp_se, noise_sigmas, min_points)
    se = bootstrap(leading, G.shape[0], B) if G.shape[0] > 1 else np.array([np.nan, np.nan])
    out.update(xi_se=float(se[0]), xi_tail_se=float(se[1]) if out["model"] == "two" else np.nan,
               r=r, amp=amp, amp_se=amp_se)
    if sensitivity:
        def others(idx):
            rr, a, s = maxima(idx)
            return np.array([exp_fit(rr, a, s, noise_sigmas, min_points)[0]]
                            + [first_windows_fit(rr, a, s, K)[0] for K in SENSITIVITY_K])
        vals = others(allidx)
        ses = bootstrap(others, G.shape[0], B) if G.shape[0] > 1 else np.full(len(vals), np.nan)
        xi_all, A_all, n_all = exp_fit(r, amp, amp_se, noise_sigmas, min_points)
        rules = [{"rule": "all", "xi": vals[0], "xi_se": ses[0], "A": A_all, "n_fit": n_all,
                  "chi2_red": _log_chi2(r[:n_all], amp[:n_all], amp_se[:n_all], xi_all, A_all)}]
        for k, K in enumerate(SENSITIVITY_K):
            xi_k, A_k, c_k = first_windows_fit(r, amp, amp_se, K)
            rules.append({"rule": f"K{K}", "xi": vals[k + 1], "xi_se": ses[k + 1], "A": A_k, "n_fit": K,
                          "chi2_red": c_k})
        out["rules"] = rules
    return out


#: the numbers of leading windows of Fig. 12's sensitivity table
SENSITIVITY_K = tuple(range(2, 9))


def _log_chi2(r, amp, se, xi, A):
    """Reduced chi^2 of a log-linear exponential fit (as :func:`exp_fit` weighs it)."""
    if not np.isfinite(xi) or len(r) <= 2:
        return np.nan
    rel = np.where(se > 0, se / amp, 1.0)
    return float((((np.log(amp) - np.log(A) + r / xi) / rel) ** 2).sum() / (len(r) - 2))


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
    return x0, float(spread(boots)), grid_step_at(rho, x0)


# --- measures on tables (one row per curve and density: rho, {obs}_mean, {obs}_se) ---------------

def onsets_by(d, by: str, fraction: float | None, B: int = 0, sigmas: float = 3.0,
              obs: str = "success_rate") -> dict:
    """The onset density of ``obs`` and its SE for each value of the column ``by``: where it first
    reaches ``fraction`` of its maximum, with the bootstrap SE of :func:`onset_fraction_se` (``B``
    resamples), or, without a fraction, the first density where it exceeds ``sigmas`` standard
    errors (:func:`onset_density`; SE NaN).  Returns {value: (onset, se)}."""
    out = {}
    for v, e in d.groupby(by):
        e = e.sort_values("rho")
        if fraction is None:
            out[v] = (onset_density(e["rho"], e[f"{obs}_mean"], e[f"{obs}_se"], sigmas), np.nan)
        else:
            out[v] = onset_fraction_se(e["rho"], e[f"{obs}_mean"], e[f"{obs}_se"], fraction, B)
    return out


def onset_fraction_se(rho, S, S_se, frac: float, B: int, seed: int = BOOTSTRAP_SEED):
    """:func:`onset_fraction` and its SE (parametric bootstrap: S redrawn within its SEs, B times)."""
    rho, S, S_se = (np.nan_to_num(np.asarray(a, float)) for a in (rho, S, S_se))
    rng = np.random.default_rng(seed)
    boots = [onset_fraction(rho, S + rng.normal(0, 1, len(S)) * S_se, frac) for _ in range(B)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return onset_fraction(rho, S, frac), float(spread(boots))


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


# --- estimators of the leading regime (Figs. 9, 12-14, claims 5-8) ------------------------------

def fwhm_at(rho, y, h):
    """Full width of a sampled peak at half of the height ``h`` (baseline 0): the half-height
    crossings on either side of the maximum, each by linear interpolation between the two grid points
    that bracket it; NaN where the curve does not fall below h/2 within the grid on a side."""
    rho = np.asarray(rho, float)
    y = np.asarray(y, float)
    k = int(np.nanargmax(y))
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
    return float(right - left)


def peak_at(rho, y, x_c):
    """The peak measured at a known position x_c on the grid (Fig. 9 at rho_c = N_c/L, where the
    deterministic tau has a cusp a parabola cannot follow): height = y at the grid point nearest
    x_c, width = :func:`fwhm_at` at that height, and the grid maximum's position."""
    rho = np.asarray(rho, float)
    y = np.asarray(y, float)
    i = int(np.argmin(np.abs(rho - x_c)))
    return float(rho[int(np.nanargmax(y))]), float(y[i]), fwhm_at(rho, y, y[i])


def power_law_chi2(L, y, yerr):
    """Weighted fit of log y = e log L + log A (errors yerr/y): returns (e, A, reduced chi^2)."""
    L, y, s = (np.asarray(a, float) for a in (L, y, yerr))
    ok = (y > 0) & np.isfinite(y) & (s > 0)
    if ok.sum() < 2:
        return np.nan, np.nan, np.nan
    X, Y, w = np.log(L[ok]), np.log(y[ok]), (y[ok] / s[ok]) ** 2
    e, a = np.polyfit(X, Y, 1, w=np.sqrt(w))
    dof = ok.sum() - 2
    chi2 = float((w * (Y - e * X - a) ** 2).sum() / dof) if dof > 0 else np.nan
    return float(e), float(np.exp(a)), chi2


def _leading_run(amp, se, noise_sigmas):
    """Length of the run of windows, from the first one on, standing noise_sigmas SEs above 0."""
    good = (amp > noise_sigmas * se) & (amp > 0)
    n = 0
    while n < len(good) and good[n]:
        n += 1
    return n


#: two regimes means two well-separated scales: the tail's decay length is at least this many times
#: the leading one (otherwise a curved single decay, as at q = 0, would be split in two)
SCALE_SEPARATION = 3.0

_RATES = np.geomspace(1 / 1000, 2.0, 161)  # candidate 1/xi: xi from 0.5 to 1000 windows of r


_DECAYS: dict = {}


def _decays(rates, r):
    """exp(-rates x r); the coarse grid's matrix is cached per r (the bootstrap refits the same
    windows hundreds of times)."""
    if rates is not _RATES:
        return np.exp(-np.outer(rates, r))
    key = np.asarray(r, float).tobytes()
    if key not in _DECAYS:
        if len(_DECAYS) > 256:
            _DECAYS.clear()
        _DECAYS[key] = np.exp(-np.outer(rates, r))
    return _DECAYS[key]


@lru_cache(maxsize=64)
def _refinement(step: float) -> np.ndarray:
    """The 21 factors from 1/step to step of a finer log grid around a best rate, read-only: the
    bootstrap refines with the same few steps every time (the coarse grid's, then the first
    refinement's), and the same factors give the same grid."""
    f = np.geomspace(1 / step, step, 21)
    f.flags.writeable = False
    return f


def _best_exponentials(r, y, w, two: bool):
    """Weighted least squares of y by A e^{-a r} (+ B e^{-b r}, a > b, A, B >= 0) over a log grid of
    the rates, refined twice around the best cell (variable projection: A, B are linear).
    Returns (chi2, a, A, b, B)."""
    def solve(a_grid, b_grid):
        E1 = _decays(a_grid, r)  # (na, n)
        S11 = (E1 * E1 * w).sum(1)
        y1 = (E1 * y * w).sum(1)
        yy = float((w * y * y).sum())
        if not two:
            A = y1 / S11
            chi = np.where(A >= 0, yy - A * y1, np.inf)
            i = int(np.argmin(chi))
            return chi[i], a_grid[i], A[i], np.nan, 0.0, i, 0
        E2 = _decays(b_grid, r)
        S22 = (E2 * E2 * w).sum(1)
        y2 = (E2 * y * w).sum(1)
        S12 = (E1 * w) @ E2.T  # (na, nb)
        det = S11[:, None] * S22[None, :] - S12 ** 2
        with np.errstate(invalid="ignore", divide="ignore"):
            A = (S22[None, :] * y1[:, None] - S12 * y2[None, :]) / det
            B = (S11[:, None] * y2[None, :] - S12 * y1[:, None]) / det
            chi = yy - A * y1[:, None] - B * y2[None, :]
        bad = ~((A > 0) & (B > 0) & (a_grid[:, None] >= b_grid[None, :] * SCALE_SEPARATION) & (det > 0))
        chi = np.where(bad, np.inf, chi)
        i, j = np.unravel_index(int(np.argmin(chi)), chi.shape)
        return chi[i, j], a_grid[i], A[i, j], b_grid[j], B[i, j], i, j

    a_grid = b_grid = _RATES
    best = solve(a_grid, b_grid)
    for _ in range(2):  # refine on a finer grid around the best rates
        _, a, _, b, _, _, _ = best
        if not np.isfinite(best[0]):
            break
        step = a_grid[1] / a_grid[0] if len(a_grid) > 1 else 1.05
        a_grid = a * _refinement(step)
        if two:
            bstep = b_grid[1] / b_grid[0] if len(b_grid) > 1 else 1.05
            b_grid = b * _refinement(bstep)
        best = solve(a_grid, b_grid)
    return best[:5]


#: the two-scale model replaces the single exponential only when it lowers chi^2 (scaled by its own
#: reduced chi^2 where that exceeds 1) by more than this: the 3-sigma (99.73%) point of a chi^2
#: with 2 degrees of freedom, the two parameters it adds
TWO_SCALE_DCHI2 = -2 * np.log(1 - 0.9973)


def leading_decay(r, amp, amp_se, noise_sigmas: float, min_points: int) -> dict:
    """The decay length xi of the *leading* window maxima of g(r) (Fig. 12's "maximum amplitude").

    Fitted in amplitude space, weighted by the SEs, over the run of windows that stand
    ``noise_sigmas`` SEs above zero (as :func:`exp_fit`): a single exponential A e^{-r/xi}, and —
    with 5 windows or more — the two-scale decay A e^{-r/xi} + B e^{-r/xi_tail} (xi_tail >= SCALE_SEPARATION * xi,
    A, B > 0).  The two-scale model is taken when its fast part carries the first window and it lowers
    chi^2 by more than ``TWO_SCALE_DCHI2`` (after scaling by its reduced chi^2 where > 1); xi is then
    the short, leading scale and xi_tail the slow tail's (model 'two').  When the fast part carries
    only the first window, the leading regime is one window long and the fit cannot resolve its
    length: xi is then the decay over the first two windows (:func:`first_windows_fit`, K = 2;
    model 'first2'), xi_tail still the fit's.  Returns dict(xi, A, xi_tail, B, n_fit, chi2_red,
    model = 'one' | 'two' | 'first2' | 'none').
    """
    r, amp, se = (np.asarray(a, float) for a in (r, amp, amp_se))
    n = _leading_run(amp, se, noise_sigmas)
    out = {"xi": np.nan, "A": np.nan, "xi_tail": np.nan, "B": np.nan, "n_fit": n, "chi2_red": np.nan,
           "model": "none"}
    if n < min_points:
        return out
    x, y = r[:n], amp[:n]
    w = 1 / np.where(se[:n] > 0, se[:n], np.nanmin(se[:n][se[:n] > 0]) if np.any(se[:n] > 0) else 1.0) ** 2
    c1, a1, A1, _, _ = _best_exponentials(x, y, w, two=False)
    out.update(xi=1 / a1, A=A1, model="one", chi2_red=c1 / (n - 2) if n > 2 else np.nan)
    if n >= 5:
        c2, a2, A2, b2, B2 = _best_exponentials(x, y, w, two=True)
        if np.isfinite(c2):
            scale = max(1.0, c2 / (n - 4)) if n > 4 else 1.0
            fast, slow = A2 * np.exp(-a2 * x[:2]), B2 * np.exp(-b2 * x[:2])
            if fast[0] > slow[0] and (c1 - c2) / scale > TWO_SCALE_DCHI2:
                if fast[1] > slow[1]:  # the fast part carries the first two windows: a leading regime
                    out.update(xi=1 / a2, A=A2, xi_tail=1 / b2, B=B2, model="two",
                               chi2_red=c2 / (n - 4) if n > 4 else np.nan)
                else:  # a leading regime of one window: the two-scale fit cannot resolve its length
                    xi2, A_2, _ = first_windows_fit(r, amp, se, 2)
                    out.update(xi=xi2, A=A_2, xi_tail=1 / b2, B=B2, model="first2", chi2_red=np.nan)
    return out


def first_windows_fit(r, amp, amp_se, K: int):
    """Single exponential through the first K window maxima (log-linear, weighted): (xi, A, chi2_red);
    NaN when one of them is not positive or the amplitude does not decay (Fig. 12's sensitivity
    table)."""
    r, amp, se = (np.asarray(a, float)[:K] for a in (r, amp, amp_se))
    if len(amp) < K or K < 2 or np.any(amp <= 0):
        return np.nan, np.nan, np.nan
    rel = np.where(se > 0, se / amp, 1.0)
    slope, icpt = np.polyfit(r, np.log(amp), 1, w=1 / rel)
    if slope >= 0:
        return np.nan, np.nan, np.nan
    chi2 = float((((np.log(amp) - slope * r - icpt) / rel) ** 2).sum() / (K - 2)) if K > 2 else np.nan
    return float(-1 / slope), float(np.exp(icpt)), chi2


def onset_fraction(rho, S, frac: float):
    """The onset of a rising curve where it first reaches ``frac`` of its maximum: the density,
    interpolated linearly between the two grid points that bracket the first crossing (claims 5-7;
    the tiny S that random braking produces at low density stays below any fixed fraction).
    NaN when the curve starts above the level or has no positive maximum."""
    rho = np.asarray(rho, float)
    S = np.nan_to_num(np.asarray(S, float), nan=0.0)
    top = S.max() if len(S) else 0.0
    if not top > 0:
        return np.nan
    level = frac * top
    hit = np.flatnonzero(S >= level)
    i = int(hit[0])
    if i == 0:
        return float(rho[0]) if S[0] == level else np.nan
    return float(rho[i - 1] + (level - S[i - 1]) * (rho[i] - rho[i - 1]) / (S[i] - S[i - 1]))
