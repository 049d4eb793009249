"""The site-oriented n-cluster approximation of the NS model (docs/theory.md, "Cluster approximations").

The state of a site is one symbol: 0 empty, or c = 1 .. vmax a vehicle of velocity class c - 1,
where class vmax - 1 holds both v = vmax - 1 and v = vmax (the rules treat them alike: either
accelerates to vmax), so at vmax = 1 a site is only empty or occupied.  The approximation keeps the
probabilities P(s_0 .. s_{n-1}) of n consecutive sites and takes the configuration at time t to be
the translation-invariant Markov chain of order n - 1 they define (Kolmogorov's consistent
extension; n = 1: the product measure).  One NS step maps it to a measure whose n-site marginals
are computed exactly: a site's symbol at t + 1 is set by the vehicle that lands on it, which
started at most vmax cells behind it and whose gap reaches at most vmax cells ahead, so the n sites
at t + 1 are a function of a window of n + 2 vmax sites at t and of the braking draws of the
vehicles in it.  ``_advance`` sums over that window from its right end leftwards (the chain read
backwards, which is the same chain), carrying per partial sum the k = n - 1 symbols to the right,
the run of empty cells ahead of the next site (capped at vmax) and the symbols placed so far in
the n sites.  The fixed point of the map is the approximation's stationary state; its flow is the
mean displacement of the vehicle landing on a site (zero where none does).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from ...point.params import ParameterError, check_probability

#: the largest partial-sum array ``_advance`` may hold (floats): n = 3 at vmax = 5 holds 93 312,
#: n = 4 at vmax = 5 would hold 3.4e6 and take minutes per density
MAX_STATES = 1_000_000


@njit(inline="always")
def _site(vmax, n, p, w, sym, d, out, flag, S, pw):
    """The site at window position ``w`` (site w - vmax of the n sites 0 .. n-1 at t + 1) holds
    ``sym``; the partial sum's run of empty cells ahead ``d``, placed symbols ``out`` (base S, the
    leftmost site the most significant digit, ``pw[j] = S**(n-1-j)``) and ``flag`` (the vehicle
    landing on site 0 moved vmax).  Returns up to two outcomes (d, out, flag, probability)."""
    if sym == 0:
        return min(d + 1, vmax), out, flag, 1.0, -1, out, flag, 0.0
    v1 = min(sym, d)  # rules 1-2: accelerate (class c-1 -> c, at most vmax) and keep the gap
    i = w - vmax
    if v1 == 0:
        j = i
        if 0 <= j < n:
            return 0, out + 1 * pw[j], flag, 1.0, -1, out, flag, 0.0
        return 0, out, flag, 1.0, -1, out, flag, 0.0
    # rule 3: brake with p (v1 - 1), else keep v1; rule 4: move
    o1, f1 = out, flag
    j = i + v1 - 1
    if 0 <= j < n:
        o1 = out + (min(v1 - 1, vmax - 1) + 1) * pw[j]
        if j == 0 and v1 - 1 == vmax:
            f1 = 1
    o2, f2 = out, flag
    j = i + v1
    if 0 <= j < n:
        o2 = out + (min(v1, vmax - 1) + 1) * pw[j]
        if j == 0 and v1 == vmax:
            f2 = 1
    return 0, o1, f1, p, 0, o2, f2, 1.0 - p


@njit(inline="always")
def chain_weights(P, n, S):
    """The digit weights of a cluster index (``pw[j] = S**(n-1-j)``, site 0 the most significant)
    and the (n−1)-site marginals P_k of the right n − 1 sites, for the chain read right to left:
    P(s_w | the k symbols to its right) = P_n(s_w, ctx) / P_k(ctx)."""
    nc = S ** (n - 1)
    pw = np.empty(n, np.int64)
    for j in range(n):
        pw[j] = S ** (n - 1 - j)
    Pk = np.zeros(nc)
    for a in range(P.shape[0]):
        Pk[a % nc] += P[a]
    return pw, Pk


@njit(inline="always")
def chain_symbol(P, Pk, ctx, sym, w, W, k, S):
    """The weight of symbol ``sym`` at window position ``w`` after the context ``ctx`` (the k
    symbols to its right) and the context it leaves: the rightmost k sites are the start block,
    whose symbols are the context's own digits (weight 1: the block came at P_k), every other site
    is one step of the chain."""
    nc = S**k
    if w >= W - k:
        return (1.0 if (ctx // S ** (k - 1 - (w - (W - k)))) % S == sym else 0.0), ctx
    a = sym * nc + ctx
    return P[a] / Pk[ctx], a // S


@njit(inline="always")
def chain_steps(P, Pk, w, W, k, S):
    """The steps of the chain into window position ``w`` that carry weight, in the order (context,
    symbol): ``moves[j] = (ctx, sym, ctx2)`` and ``weights[j]`` (:func:`chain_symbol`) for
    j < m; returns (moves, weights, m).  Every cluster map walks the window through these."""
    nc = S**k
    moves = np.empty((nc * S, 3), np.int64)
    weights = np.empty(nc * S)
    m = 0
    for ctx in range(nc):
        if Pk[ctx] == 0.0:
            continue
        for sym in range(S):
            t, ctx2 = chain_symbol(P, Pk, ctx, sym, w, W, k, S)
            if t != 0.0:
                moves[m, 0], moves[m, 1], moves[m, 2] = ctx, sym, ctx2
                weights[m] = t
                m += 1
    return moves, weights, m


@njit(inline="always")
def cluster_marginals(cur, no, pw):
    """The n-site marginals and the flow from the final partial sums (..., placed symbols, flag)."""
    flat = cur.reshape((-1, no, 2))
    new = np.zeros(no)
    flow = 0.0
    for r in range(flat.shape[0]):
        for out in range(no):
            for fl in range(2):
                x = flat[r, out, fl]
                if x == 0.0:
                    continue
                new[out] += x
                c0 = out // pw[0]
                if c0 > 0:
                    flow += x * (c0 - 1 + fl)
    return new, flow


@njit(cache=True)
def _advance(P, n, vmax, p):
    """One NS step of the n-cluster measure ``P`` (flat, S**n, S = vmax + 1): the n-site marginals
    at t + 1 and the flow of the step."""
    S = vmax + 1
    k = n - 1
    W = n + 2 * vmax
    nc = S**k
    no = S**n
    pw, Pk = chain_weights(P, n, S)
    cur = np.zeros((nc, vmax + 1, no, 2))
    for ctx in range(nc):  # the start block at its joint probability; beyond it a free road
        cur[ctx, vmax, 0, 0] = Pk[ctx]
    for w in range(W - 1, -1, -1):
        nxt = np.zeros((nc, vmax + 1, no, 2))
        moves, weights, m = chain_steps(P, Pk, w, W, k, S)
        for j in range(m):
            ctx, sym, ctx2 = moves[j, 0], moves[j, 1], moves[j, 2]
            t = weights[j]
            for d in range(vmax + 1):
                for out in range(no):
                    for fl in range(2):
                        x = cur[ctx, d, out, fl]
                        if x == 0.0:
                            continue
                        d1, o1, f1, q1, d2, o2, f2, q2 = _site(vmax, n, p, w, sym, d, out, fl, S, pw)
                        nxt[ctx2, d1, o1, f1] += x * t * q1
                        if q2 > 0.0:
                            nxt[ctx2, d2, o2, f2] += x * t * q2
        cur = nxt
    return cluster_marginals(cur, no, pw)


def n_states(n: int, vmax: int) -> int:
    """The size of ``_advance``'s partial-sum array: (context, run ahead, placed symbols, flag)."""
    S = vmax + 1
    return S ** (n - 1) * (vmax + 1) * S**n * 2


def check_cluster(rho, vmax, p, n) -> None:
    """ParameterError naming the first bad argument."""
    if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 1:
        raise ParameterError(f"n={n!r} is invalid: the cluster size n must be an integer >= 1")
    if not isinstance(vmax, (int, np.integer)) or isinstance(vmax, bool) or vmax < 1:
        raise ParameterError(f"vmax={vmax!r} is invalid: vmax must be an integer >= 1")
    check_probability("p", p, ParameterError)
    if not isinstance(rho, (int, float, np.floating)) or isinstance(rho, bool) or math.isnan(rho) or not 0 < rho <= 1:
        raise ParameterError(f"rho={rho!r} is invalid: rho must lie in (0, 1]")
    if n_states(n, vmax) > MAX_STATES:
        raise ParameterError(f"n={n} is too large at vmax={vmax}: the cluster map would sum over "
                             f"{n_states(n, vmax):.2g} partial states (at most {MAX_STATES:.0e}; n = 3 at vmax = 5 takes 9.3e4)")


@dataclass(frozen=True)
class ClusterState:
    """The n-cluster approximation's stationary state at (rho, vmax, p, q): its ``flow``, the
    ``iterations`` of the map it took, the estimated distance ``error`` of the last iterate from
    the fixed point (max over the cluster probabilities) and whether it is below the tolerance
    (``converged``); ``P[s_0, ..., s_{n-1}]`` the cluster probabilities (0 empty, c a vehicle of
    velocity class c - 1, the last class v >= vmax - 1)."""

    rho: float
    vmax: int
    p: float
    n: int
    flow: float
    iterations: int
    error: float
    converged: bool
    P: np.ndarray = field(repr=False, compare=False)
    #: overtaking and the reading of rule 2(II) (nsos.studies.theory.overtaking; q = 0: the NS model)
    q: float = 0.0
    rule: str = "headway"

    def density(self) -> float:
        """The occupied share of a site (equals rho: the map conserves vehicles)."""
        first = self.P.reshape(self.vmax + 1, -1).sum(axis=1)
        return float(first[1:].sum())


def random_start(rho: float, vmax: int, n: int) -> np.ndarray:
    """The iteration's start: the product measure of density rho, every vehicle at rest (the
    simulations' random start)."""
    one = np.zeros(vmax + 1)
    one[0], one[1] = 1 - rho, rho
    P = one
    for _ in range(n - 1):
        P = np.multiply.outer(P, one).ravel()
    return P


def ns_cluster_flow(rho: float, vmax: int, p: float, n: int, *, tol: float = 1e-10,
                    max_iter: int = 100_000) -> ClusterState:
    """The flow of the NS model at (rho, vmax, p) in the site-oriented n-cluster approximation
    (n = 1: the site-oriented mean field; docs/theory.md).  The map is iterated from
    :func:`random_start` until the distance to the fixed point, estimated from two successive
    changes d_t, d_{t-1} of the cluster probabilities as d_t λ/(1 − λ) with λ = d_t/d_{t-1} (the
    tail of a geometric convergence), and d_t itself are below ``tol``; or ``max_iter`` maps
    (``converged`` False: at p = 0 near the critical density the map slows down as the
    deterministic model's relaxation does)."""
    check_cluster(rho, vmax, p, n)
    P = random_start(float(rho), int(vmax), int(n))
    prev, error, flow = math.inf, math.inf, 0.0
    for it in range(1, max_iter + 1):
        new, flow = _advance(P, int(n), int(vmax), float(p))
        d = float(np.abs(new - P).max())
        P = new
        lam = d / prev if prev > 0 else 0.0
        error = d * lam / (1 - lam) if lam < 1 else math.inf
        error = max(error, d)
        prev = d
        if error < tol:
            break
    return ClusterState(float(rho), int(vmax), float(p), int(n), float(flow), it, error, error < tol,
                        P.reshape((vmax + 1,) * n))


def exact_flow_vmax1(rho: float, p: float) -> float:
    """The exact stationary flow of the NS model at vmax = 1 (parallel update, the ring's L → ∞):
    J = [1 − sqrt(1 − 4(1 − p) rho (1 − rho))] / 2, the 2-cluster approximation's fixed point,
    exact there (Schreckenberg, Schadschneider, Nagel & Ito, PRE 51, 2939 (1995), abstract: "for cars
    with maximum velocity 1 the simplest non-trivial approximation gives the exact result").
    At p = 0 it is min(rho, 1 − rho)."""
    check_cluster(rho, 1, p, 1)
    return (1 - math.sqrt(max(0.0, 1 - 4 * (1 - p) * rho * (1 - rho)))) / 2
