"""The synchronized-flow criterion of the detector literature on one-minute aggregates
(docs/model.md, "Synchronized flow: the criterion"), and the phase boundaries of the open road.

Correlations (Neubert, Santen, Schadschneider & Schreckenberg, PRE 60, 6480 (1999), as used on a
CA model by Knospe et al., J. Phys. A 33, L477 (2000)), for two series x(t), y(t) of interval
aggregates:

    cc_xy(tau) = (<x(t) y(t + tau)> - <x(t)><y(t + tau)>) / (sd(x(t)) sd(y(t + tau)))

the autocorrelation ac_x(tau) = cc_xx(tau).  In free flow the flow follows the density
(cc_{J,rho}(0) near +1), on the jammed branch it falls with it (near -1); synchronized traffic is
the congested state in which flow and density are decoupled (cc_{J,rho}(0) near 0) while the
traffic still moves (no standing vehicles: a wide jam passing the detector is stop-and-go).

Our operational criterion, one point (one seed, one detector) at a time, with the thresholds in
config (``followup.criterion``): the state is

    "free"          cc(0) > +cc_max
    "jammed"        cc(0) < -cc_max, or standing vehicles in more than stopped_max of the steps
    "synchronized"  otherwise

and a parameter point's class is decided over its seeds: synchronized when |cc| + k sigma <
cc_max and the standing share + k sigma < stopped_max, not synchronized when either bound is
exceeded by k sigma, undecided in between (k = ``sigmas``).
"""

from __future__ import annotations

import numpy as np

FREE, SYNC, JAM = "free", "synchronized", "jammed"


def cross_correlation(x: np.ndarray, y: np.ndarray, tau: int = 0) -> float:
    """cc_xy(tau) over the pairs (x(t), y(t + tau)) where both are finite; NaN where either series of
    the pairs is constant (a correlation is not defined then)."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    if tau < 0 or tau >= len(x):
        raise ValueError(f"tau={tau} is invalid: need 0 <= tau < {len(x)} intervals")
    a, b = x[:len(x) - tau], y[tau:]
    m = np.isfinite(a) & np.isfinite(b)
    a, b = a[m], b[m]
    if len(a) < 3:
        return float("nan")
    a = a - a.mean()
    b = b - b.mean()
    sa, sb = np.sqrt((a * a).mean()), np.sqrt((b * b).mean())
    if sa == 0 or sb == 0:
        return float("nan")
    return float((a * b).mean() / (sa * sb))


def autocorrelation(x: np.ndarray, taus) -> np.ndarray:
    """ac_x(tau) for each lag in ``taus``."""
    return np.array([cross_correlation(x, x, int(t)) for t in taus])


def classify(cc: float, stopped: float, cc_max: float, stopped_max: float) -> str:
    """The state of one series by the criterion above (NaN cc: a constant series, free flow when
    nothing stands, else jammed)."""
    if stopped > stopped_max:
        return JAM
    if not np.isfinite(cc):
        return FREE if stopped == 0 else JAM
    if cc > cc_max:
        return FREE
    if cc < -cc_max:
        return JAM
    return SYNC


def decide_sync(cc_mean: float, cc_se: float, stop_mean: float, stop_se: float, cc_max: float,
                stopped_max: float, sigmas: float = 4.0):
    """A parameter point over its seeds: True (synchronized), False (not), None (undecided at this
    sigma).  A NaN cc (constant series) is not synchronized."""
    if not np.isfinite(cc_mean):
        return False
    cc_se = cc_se if np.isfinite(cc_se) else 0.0
    stop_se = stop_se if np.isfinite(stop_se) else 0.0
    if abs(cc_mean) - sigmas * cc_se > cc_max or stop_mean - sigmas * stop_se > stopped_max:
        return False
    if abs(cc_mean) + sigmas * cc_se < cc_max and stop_mean + sigmas * stop_se < stopped_max:
        return True
    return None


def saturation(x: np.ndarray, J: np.ndarray, se: np.ndarray, top: int = 3, sigmas: float = 2.0) -> tuple[float, float]:
    """The boundary of a maximal-current plateau along a line of the (alpha, beta) grid: the first
    ``x`` from which J stays within ``sigmas`` combined σ of the plateau (the mean of the ``top``
    largest x), and its uncertainty, half the grid step (the boundary lies between two grid points).
    NaN when no point below the top reaches the plateau."""
    x = np.asarray(x, float)
    o = np.argsort(x)
    x, J, se = x[o], np.asarray(J, float)[o], np.asarray(se, float)[o]
    plateau = J[-top:].mean()
    pse = np.sqrt((se[-top:] ** 2).sum()) / top
    ok = J >= plateau - sigmas * np.sqrt(se ** 2 + pse ** 2)
    # the first x after which every point is on the plateau
    k = len(x)
    while k > 0 and ok[k - 1]:
        k -= 1
    if k >= len(x) - top:
        return float("nan"), float("nan")
    step = x[k] - x[k - 1] if k > 0 else (x[1] - x[0])
    return float(x[k] - step / 2), float(step / 2)


def density_jump(x: np.ndarray, rho: np.ndarray) -> tuple[float, float]:
    """The first-order line along a line of the grid: where the bulk density jumps most between
    neighbouring grid points, as the midpoint of that step and half the step as its uncertainty."""
    x = np.asarray(x, float)
    o = np.argsort(x)
    x, rho = x[o], np.asarray(rho, float)[o]
    d = np.abs(np.diff(rho))
    k = int(np.argmax(d))
    return float((x[k] + x[k + 1]) / 2), float((x[k + 1] - x[k]) / 2)


def decoupled_width(rho: np.ndarray, cc: np.ndarray, cc_max: float, fine: int = 2001) -> float:
    """The length of the density range in which the mean cc(rho) lies within (-cc_max, cc_max),
    cc linearly interpolated between the grid densities (sorted ``rho``, ``cc`` their means).  A
    sign change of cc between free flow and jams gives a window as narrow as that crossover; a
    synchronized phase, flow decoupled from density over a range of densities, a wide one."""
    rho = np.asarray(rho, float)
    cc = np.asarray(cc, float)
    m = np.isfinite(cc)
    rho, cc = rho[m], cc[m]
    if len(rho) < 2:
        return float("nan")
    x = np.linspace(rho.min(), rho.max(), fine)
    inside = np.abs(np.interp(x, rho, cc)) < cc_max
    return float(inside.mean() * (rho.max() - rho.min()))


def decoupled_width_se(rho: np.ndarray, cc_seeds: list[np.ndarray], cc_max: float, B: int = 200,
                       seed: int = 0) -> tuple[float, float]:
    """:func:`decoupled_width` of the seed-mean curve and its bootstrap σ over the seeds (each
    density's seeds resampled with replacement; ``cc_seeds[i]`` are the seeds' cc at ``rho[i]``)."""
    means = np.array([np.nanmean(c) for c in cc_seeds])
    w = decoupled_width(rho, means, cc_max)
    rng = np.random.default_rng(seed)
    boot = []
    for _ in range(B):
        m = np.array([np.nanmean(rng.choice(c, len(c))) for c in cc_seeds])
        boot.append(decoupled_width(rho, m, cc_max))
    return w, float(np.nanstd(boot, ddof=1))
