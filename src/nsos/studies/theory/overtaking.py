"""The n-cluster approximation of NSOS (docs/theory.md, "NSOS: the cluster map with rule 2").

The measure is the NS approximation's (nsos.studies.theory.cluster: the order-(n−1) Markov chain of the
site symbols); the map is one NSOS step (docs/model.md, "One time step"), summed over a window from
its right end leftwards, i.e. over the vehicles from the front backwards — the order in which
rule 2(II) updates a chain of overtakers.  Besides what the NS map carries, a partial sum carries
what a vehicle's overtaking decision reads of the vehicle ahead of it (its leader at t, already
summed): the leader's displacement vl, whether it passed its own leader (s), and whether the cell
in front of its new cell is occupied at t + 1 (e).  These follow from the leader's own:
    success   v1 > h + vl, not s, not e  →  v = h + vl + 1, no braking, s' = 1
    failure   v = max(0, min(h + vl − a − [gap reading], v1)), a = 1 + s (ns-failure: min(h − 1, v1)),
              braked with p
    ordinary  v = min(v1, gap), braked with p
with h = gap + 1 the headway and, for the vehicle behind, e' = [h + vl − s − v = 1] (the vehicle
nearest ahead of its new cell is the leader, or the one the leader passed).  The overtaker draw is
q per vehicle (no first or last vehicle on the infinite road).

A platoon of failed overtakers carries its front vehicle's motion backwards without bound, so the
window cannot end on a free road (that loses vehicles, docs/theory.md): it reaches ``reach`` cells
beyond what the NS map needs, and beyond them lies a run of empty cells drawn from the measure's
empty share (geometric) and then a vehicle whose state (vl, s, e) is drawn from ``pi``, the
distribution of the state the map itself gave the vehicle on site 0 in the previous map — a closed
boundary, self-consistent at the fixed point.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ...point.params import ParameterError, check_probability
from ...point.readings import DEFAULT, READINGS
from .cluster import (ClusterState, chain_steps, chain_weights, check_cluster, cluster_marginals, ns_cluster_flow,
                      random_start)

#: the largest partial-sum array the map may hold (floats): n = 2 at vmax = 5 holds 82 944
MAX_STATES = 200_000


@njit(cache=True)
def _advance_nsos(P, n, vmax, p, q, rule, reach, pi, hist):
    """One NSOS step of the n-cluster measure ``P`` (flat, S**n, S = vmax + 1) under the reading
    ``rule`` (index in READINGS), the boundary state ``pi`` (vmax + 1, 2, 2): the n-site marginals at
    t + 1 and the flow of the step; ``hist`` (the shape of pi) receives the weights of the states
    the map gives the vehicle on site 0."""
    S = vmax + 1
    k = n - 1
    W = n + 2 * vmax + reach
    nc = S**k
    no = S**n
    D = vmax + 2  # the gap's cap: beyond it no decision and no e' depends on it
    pw, Pk = chain_weights(P, n, S)
    shape = (nc, D + 1, vmax + 1, 2, 2, no, 2)
    cur = np.zeros(shape)
    # the partial sums start with the rightmost k sites at their joint probability, the run of
    # empty cells beyond the window (geometric in the measure's empty share) and the state of the
    # vehicle there (pi, the previous map's vehicle states)
    P1 = np.zeros(S)
    for a in range(no):
        P1[a // pw[0]] += P[a]
    emp = P1[0]
    for ctx in range(nc):
        for d in range(D + 1):
            pd = emp**d * (1 - emp) if d < D else emp**D
            for vl in range(vmax + 1):
                for s in range(2):
                    for e in range(2):
                        cur[ctx, d, vl, s, e, 0, 0] = Pk[ctx] * pd * pi[vl, s, e]
    for w in range(W - 1, -1, -1):
        nxt = np.zeros(shape)
        moves, weights, m = chain_steps(P, Pk, w, W, k, S)
        for jm in range(m):
            ctx, sym, ctx2 = moves[jm, 0], moves[jm, 1], moves[jm, 2]
            t = weights[jm]
            for d in range(D + 1):
                for vl in range(vmax + 1):
                    for s in range(2):
                        for e in range(2):
                            for out in range(no):
                                for fl in range(2):
                                    x = cur[ctx, d, vl, s, e, out, fl]
                                    if x == 0.0:
                                        continue
                                    x *= t
                                    if sym == 0:
                                        nxt[ctx2, min(d + 1, D), vl, s, e, out, fl] += x
                                        continue
                                    i = w - vmax
                                    v1 = sym  # class sym - 1, accelerated (at most vmax)
                                    h = d + 1
                                    rc = h + vl
                                    # (velocity, success, probability) of the outcomes
                                    for typ in range(2):
                                        pt = (1.0 - q) if typ == 0 else q
                                        if pt == 0.0:
                                            continue
                                        if typ == 1 and v1 > rc and s == 0 and e == 0:
                                            _land(nxt, ctx2, x * pt, rc + 1, 1, h, vl, s, i, n, vmax, out, fl, pw, hist)
                                            continue
                                        if typ == 0:
                                            v2 = min(v1, d)
                                        elif rule == 2:
                                            v2 = min(h - 1, v1)
                                        else:
                                            v2 = max(0, min(rc - (1 + s) - (1 if rule == 1 else 0), v1))
                                        if v2 > 0 and p > 0.0:
                                            _land(nxt, ctx2, x * pt * p, v2 - 1, 0, h, vl, s, i, n, vmax, out, fl, pw, hist)
                                            if p < 1.0:
                                                _land(nxt, ctx2, x * pt * (1.0 - p), v2, 0, h, vl, s, i, n, vmax, out,
                                                      fl, pw, hist)
                                        else:
                                            _land(nxt, ctx2, x * pt, v2, 0, h, vl, s, i, n, vmax, out, fl, pw, hist)
        cur = nxt
    return cluster_marginals(cur, no, pw)


@njit(inline="always")
def _land(nxt, ctx2, x, v, succ, h, vl, s, i, n, vmax, out, fl, pw, hist):
    """The vehicle at site i moves v (``succ``: it passed its leader): place it if it lands on the n
    sites, and hand the vehicle behind it its leader's state (vl, s, e)."""
    j = i + v
    o, f = out, fl
    if 0 <= j < n:
        o = out + (min(v, vmax - 1) + 1) * pw[j]
        if j == 0 and v == vmax:
            f = 1
    if succ:
        e2 = 1  # the vehicle behind cannot pass a leader that passed: e is not read
    else:
        e2 = 1 if h + vl - s - v == 1 else 0
    nxt[ctx2, 0, v, succ, e2, o, f] += x
    if i == 0:
        hist[v, succ, e2] += x


def n_states(n: int, vmax: int) -> int:
    """The size of ``_advance_nsos``'s partial-sum array."""
    S = vmax + 1
    return S ** (n - 1) * (vmax + 3) * (vmax + 1) * 4 * S**n * 2


def check_overtaking(q, rule) -> None:
    """ParameterError naming a bad q or reading."""
    check_probability("q", q, ParameterError)
    if rule not in READINGS:
        raise ParameterError(f"rule={rule!r} is invalid: rule must be one of {', '.join(READINGS)}")


def check_nsos(q, rule, reach, n, vmax) -> None:
    """ParameterError naming the first bad NSOS argument (the NS ones: cluster.check_cluster)."""
    check_overtaking(q, rule)
    if not isinstance(reach, (int, np.integer)) or isinstance(reach, bool) or reach < 0:
        raise ParameterError(f"reach={reach!r} is invalid: the window's reach must be an integer >= 0")
    if n_states(n, vmax) > MAX_STATES:
        raise ParameterError(f"n={n} is too large at vmax={vmax} with overtaking (q > 0): the map would sum over "
                             f"{n_states(n, vmax):.2g} partial states (at most {MAX_STATES:.0e}; n = 2 at vmax = 5 "
                             "takes 8.3e4)")


def nsos_cluster_flow(rho: float, vmax: int, p: float, q: float, n: int, *, rule: str = DEFAULT,
                      reach: int | None = None, tol: float = 1e-10, max_iter: int = 100_000) -> ClusterState:
    """The flow of NSOS at (rho, vmax, p, q) under the reading ``rule`` in the n-cluster
    approximation, iterated as nsos.studies.theory.cluster_flow is (the same start and criterion; the
    boundary state starts as a vehicle at vmax that did not pass, with a free cell ahead);
    ``reach``: the cells the window extends beyond the NS map's (default 2 vmax)."""
    check_cluster(rho, vmax, p, n)
    reach = 2 * int(vmax) if reach is None else reach
    check_nsos(q, rule, reach, n, vmax)
    P = random_start(float(rho), int(vmax), int(n))
    pi = np.zeros((vmax + 1, 2, 2))
    pi[vmax, 0, 0] = 1.0
    prev, error, flow = math.inf, math.inf, 0.0
    for it in range(1, max_iter + 1):
        hist = np.zeros((vmax + 1, 2, 2))
        new, flow = _advance_nsos(P, int(n), int(vmax), float(p), float(q), READINGS.index(rule), int(reach), pi, hist)
        pi = hist / hist.sum()
        d = float(np.abs(new - P).max())
        P = new
        lam = d / prev if prev > 0 else 0.0
        error = max(d, d * lam / (1 - lam) if lam < 1 else math.inf)
        prev = d
        if error < tol:
            break
    return ClusterState(float(rho), int(vmax), float(p), int(n), float(flow), it, error, error < tol,
                        P.reshape((vmax + 1,) * n), float(q), rule)


def cluster_flow(rho: float, vmax: int, p: float, n: int, *, q: float = 0.0, rule: str = DEFAULT,
                 reach: int | None = None, tol: float = 1e-10, max_iter: int = 100_000) -> ClusterState:
    """The n-cluster approximation's stationary state at (rho, vmax, p, q): the NS map
    (nsos.studies.theory.cluster) at q = 0, the NSOS map (:func:`nsos_cluster_flow`) above; docs/theory.md."""
    check_overtaking(q, rule)
    if q == 0:
        return ns_cluster_flow(rho, vmax, p, n, tol=tol, max_iter=max_iter)
    return nsos_cluster_flow(rho, vmax, p, q, n, rule=rule, reach=reach, tol=tol, max_iter=max_iter)


def fundamental_diagram(rhos, vmax: int, p: float, n: int, **kw) -> list[ClusterState]:
    """:func:`cluster_flow` at each density of ``rhos``."""
    return [cluster_flow(r, vmax, p, n, **kw) for r in rhos]
