"""Power laws from samples and from spectra, with their σ and goodness of fit: the estimators that
the emergent jams of Nagel & Paczuski (PRE 51, 2909 (1995); abstract only: jam lifetimes
P(t) ~ t^(−3/2), 1/f noise) are measured with, each calibrated on a case with a known answer
(tests/test_powerlaw.py): exact discrete power-law samples, the first-return times of an unbiased
random walk (P(n) ~ n^(−3/2), n = half the return time) and synthetic 1/f^β noise.

- :func:`fit_exponent`: the maximum-likelihood exponent α of a discrete power law
  P(t) = t^(−α) / Z on tmin ≤ t ≤ tmax (Clauset, Shalizi & Newman, SIAM Rev. 51, 661 (2009),
  eq. (3.5), with the upper cut-off in Z), its σ from the observed Fisher information and the
  Kolmogorov–Smirnov distance of the fit (their section 4).  Below tmin a sample need not follow the
  power law: where the fit begins is a choice, shown by :func:`exponent_scan`.
- :func:`first_return_times`: the known answer.
- :func:`spectrum_slope`: β of a power spectrum S(f) ~ f^(−β) by least squares of the log
  periodogram on log f in a band; each periodogram ordinate of a Gaussian series is S(f) times an
  exponential variable, so the log's scatter is π²/6 and σ_β follows exactly (Geweke &
  Porter-Hudak, J. Time Ser. Anal. 4, 221 (1983)).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ExponentFit:
    """α ± σ of P(t) ~ t^(−α) over [tmin, tmax] from n samples, and the KS distance of the fit."""

    exponent: float
    exponent_se: float
    tmin: int
    tmax: int | None
    n: int
    ks: float


def _norm(alpha: float, tmin: int, tmax: int | None) -> float:
    from scipy.special import zeta

    z = zeta(alpha, tmin)
    return float(z - zeta(alpha, tmax + 1)) if tmax is not None else float(z)


def _log_likelihood(alpha: float, log_sum: float, n: int, tmin: int, tmax: int | None) -> float:
    return -alpha * log_sum - n * np.log(_norm(alpha, tmin, tmax))


def fit_exponent(t, tmin: int = 1, tmax: int | None = None, bounds=(1.0001, 8.0)) -> ExponentFit:
    """The maximum-likelihood α of P(t) ∝ t^(−α) for the integers ``t`` in [tmin, tmax] (the others
    are left out), its σ = 1/sqrt(−d² ln L/dα²) and the KS distance between the samples' and the
    fit's distribution functions.  ValueError naming the bad setting where fewer than 10 samples
    fall in the range."""
    from scipy.optimize import minimize_scalar

    t = np.asarray(t)
    if not np.issubdtype(t.dtype, np.integer):
        raise ValueError("t is invalid: the samples of a discrete power law are integers")
    if int(tmin) < 1 or (tmax is not None and int(tmax) < int(tmin)):
        raise ValueError(f"tmin={tmin!r}, tmax={tmax!r} are invalid: need 1 <= tmin <= tmax")
    keep = t[(t >= tmin) & ((t <= tmax) if tmax is not None else True)]
    n = int(keep.size)
    if n < 10:
        raise ValueError(f"tmin={tmin}, tmax={tmax}: {n} samples in the range, too few for a fit (need 10)")
    log_sum = float(np.log(keep).sum())
    res = minimize_scalar(lambda a: -_log_likelihood(a, log_sum, n, tmin, tmax), bounds=bounds, method="bounded",
                          options={"xatol": 1e-10})
    a = float(res.x)
    h = 1e-4
    curv = (_log_likelihood(a + h, log_sum, n, tmin, tmax) - 2 * _log_likelihood(a, log_sum, n, tmin, tmax)
            + _log_likelihood(a - h, log_sum, n, tmin, tmax)) / h**2
    se = float(1 / np.sqrt(-curv)) if curv < 0 else float("nan")
    return ExponentFit(a, se, int(tmin), None if tmax is None else int(tmax), n, _ks(keep, a, tmin, tmax))


def _ks(keep: np.ndarray, alpha: float, tmin: int, tmax: int | None) -> float:
    """max |F_samples(t) − F_fit(t)| over the support's values that occur (F: P(T <= t))."""
    values, counts = np.unique(keep, return_counts=True)
    emp = np.cumsum(counts) / keep.size
    z = _norm(alpha, tmin, tmax)
    from scipy.special import zeta

    fit = 1 - (zeta(alpha, values + 1) - (zeta(alpha, tmax + 1) if tmax is not None else 0.0)) / z
    return float(np.max(np.abs(emp - fit)))


def exponent_scan(t, tmins, tmax: int | None = None) -> list[ExponentFit]:
    """:func:`fit_exponent` from each lower end of ``tmins``: how α moves with where the fit begins."""
    return [fit_exponent(t, int(m), tmax) for m in tmins]


def first_return_times(walkers: int, steps: int, seed: int) -> np.ndarray:
    """The first-return times to the origin of ``walkers`` unbiased ±1 random walks of at most
    ``steps`` steps (a walk that has not returned by then is left out).  The times are even; n = T/2
    has P(n) = C(2n, n) / ((2n − 1) 4^n) ~ n^(−3/2) / (2 sqrt(pi)) (Feller, vol. 1, III.4): the
    known exponent 3/2 that :func:`fit_exponent` is calibrated on."""
    rng = np.random.default_rng(seed)
    x = np.zeros(walkers, np.int64)
    first = np.zeros(walkers, np.int64)
    open_ = np.ones(walkers, bool)
    for s in range(1, steps + 1):
        idx = np.flatnonzero(open_)
        if idx.size == 0:
            break
        x[idx] += 2 * rng.integers(0, 2, idx.size) - 1
        back = idx[x[idx] == 0]
        first[back] = s
        open_[back] = False
    return first[first > 0]


def first_return_probability(n: np.ndarray) -> np.ndarray:
    """P(T = 2n) of the unbiased ±1 walk, exactly (:func:`first_return_times`)."""
    from scipy.special import gammaln

    n = np.asarray(n, float)
    return np.exp(gammaln(2 * n + 1) - 2 * gammaln(n + 1) - n * np.log(4.0)) / (2 * n - 1)


@dataclass(frozen=True)
class SlopeFit:
    """β ± σ of S(f) ~ f^(−β) over [fmin, fmax] (in cycles per sample) from ``n`` periodogram ordinates."""

    beta: float
    beta_se: float
    fmin: float
    fmax: float
    n: int


def periodogram(x) -> tuple[np.ndarray, np.ndarray]:
    """(f, S(f)) at f = k/N, k = 1 .. N/2, of the series ``x`` less its mean."""
    x = np.asarray(x, float)
    N = x.size
    X = np.fft.rfft(x - x.mean())
    f = np.arange(X.size) / N
    return f[1:], (np.abs(X[1:]) ** 2) / N


def spectrum_slope(x, fmin: float, fmax: float) -> SlopeFit:
    """β of S(f) ~ f^(−β) from the series ``x``: least squares of ln S on ln f over the periodogram's
    ordinates in [fmin, fmax] (the Nyquist ordinate left out: it is a χ² of one degree), σ_β =
    sqrt(π²/6 / Σ (ln f − mean)²).  ValueError where fewer than 10 ordinates lie in the band."""
    f, S = periodogram(x)
    keep = (f >= fmin) & (f <= fmax) & (f < 0.5)
    if keep.sum() < 10:
        raise ValueError(f"fmin={fmin}, fmax={fmax}: {int(keep.sum())} frequencies in the band, too few (need 10)")
    lf, lS = np.log(f[keep]), np.log(S[keep])
    d = lf - lf.mean()
    slope = float((d * (lS - lS.mean())).sum() / (d**2).sum())
    return SlopeFit(-slope, float(np.sqrt(np.pi**2 / 6 / (d**2).sum())), float(fmin), float(fmax), int(keep.sum()))


def power_law_noise(N: int, beta: float, seed: int) -> np.ndarray:
    """A Gaussian series of N samples with the power spectrum f^(−β) exactly in expectation (random
    Fourier amplitudes of that variance): the known answer :func:`spectrum_slope` is calibrated on."""
    rng = np.random.default_rng(seed)
    k = np.arange(1, N // 2 + 1)
    amp = (k / N) ** (-beta / 2)
    c = amp * (rng.standard_normal(k.size) + 1j * rng.standard_normal(k.size)) / np.sqrt(2)
    if N % 2 == 0:
        c[-1] = amp[-1] * rng.standard_normal()  # the Nyquist ordinate is real
    return np.fft.irfft(np.concatenate([[0], c]), n=N) * np.sqrt(N)
