"""The open road (docs/model.md, "The open road"): NS and NSOS between an entrance and an exit, and
the exact current of its vmax = 1 limit, the parallel-update TASEP, that calibrates it.

An open-road point is a ``nsos.point.params.Params`` with ``boundary="open"`` (:func:`open_point` builds
it from keywords); :func:`simulate_open` runs one replica of it from the empty road
(``nsos.kernels.openroad``).  Its random stream is keyed
by the physics parameters, the boundary rates and the seed (``Params.stream``), so a (point, seed)
has one stream however runs are batched.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from .detection import MINUTE, DetectorSeries, accumulator, check_detectors, lookup
from ..kernels import openroad
from ..point.params import EXTENSIONS, OPEN_POINT_COLUMNS, ParameterError, Params
from ..point.readings import DEFAULT, READINGS

#: columns of ``nsos simulate --boundary open``, one row per seed
OPEN_COLUMNS = [*OPEN_POINT_COLUMNS, "seed", "rule", "flow", "density", "inflow", "outflow", "mean_velocity",
                "success_rate"]


@dataclass(frozen=True)
class OpenResult:
    """One open-road run: ``flow`` J (crossings of the bonds between cells per bond and step, the
    time-averaged current, the same through every bond when stationary), ``density`` (occupation of
    the bulk cells [L/4, 3L/4)), ``inflow``/``outflow`` (vehicles entering/leaving per step), the
    mean speed of the vehicles on the road and S (eq. 4: successes / overtaker draws)."""

    L: int
    vmax: int
    p: float
    q: float
    alpha: float
    beta: float
    steps: int
    discard: int
    seed: int
    rule: str
    flow: float
    density: float
    inflow: float
    outflow: float
    mean_velocity: float
    success_rate: float
    #: the run's detector series when detector sites were given (``nsos.runs.detection``)
    detectors: DetectorSeries | None = field(default=None, compare=False)
    #: the extension parameters that differ from the paper's model (nsos.point.params.EXTENSIONS)
    extensions: dict = field(default_factory=dict)

    def row(self) -> dict:
        """OPEN_COLUMNS, then the extension parameters where they differ from the paper's model (as the
        ring's tables name them)."""
        return {**{c: getattr(self, c) for c in OPEN_COLUMNS}, **self.extensions}


def open_point(L, vmax, p, q, alpha, beta, steps, discard, rule=DEFAULT, **extensions) -> Params:
    """The open-road point of these keywords (ParameterError naming the first bad one; the
    extension parameters, nsos.point.params.EXTENSIONS, by name; None: the default)."""
    unknown = set(extensions) - set(EXTENSIONS)
    if unknown:
        raise ParameterError(f"{', '.join(sorted(unknown))} is not a parameter of the open road")
    return Params(L, None, vmax, p, q, steps, discard, rule=rule, boundary="open", alpha=alpha, beta=beta,
                  **extensions)


def simulate_open(P: Params, seed: int, sites: Sequence[int] = (), interval: int = MINUTE) -> OpenResult:
    """One replica of the open-road point ``P`` from the empty road; the last ``steps - discard``
    steps sampled.  With detector ``sites`` (cells 1 .. L-1) the result carries their series,
    aggregated every ``interval`` sampled steps; the run itself is the same bit for bit.  The
    extension parameters do not change the stream, as on the ring."""
    if not isinstance(P, Params):
        raise ParameterError(f"P={P!r} is invalid: the point must be an nsos.Params")
    if not P.is_open:
        raise ParameterError(f"boundary={P.boundary!r}: simulate_open runs open-road points (nsos.simulate runs the ring)")
    s0, s1 = P.stream(seed)
    L, T = P.L, P.T
    c = np.zeros(openroad.N_COUNTERS, np.int64)
    if len(sites):
        sites = check_detectors(sites, interval, L, T, boundary="open")
        acc = accumulator(sites, interval, T, P.vmax)
    else:
        acc, interval = accumulator((), 1, 0, P.vmax), 1
    openroad.run(L, P.kernel_point(), P.rule_code, P.steps, P.discard, s0, s1, c, lookup(sites, L),
                 int(interval), acc)
    series = DetectorSeries(tuple(sites), int(interval), acc, int(seed)) if len(sites) else None
    on = c[openroad.C_ON_ROAD]
    draws = c[openroad.C_DRAWS]
    return OpenResult(L, P.vmax, float(P.p), float(P.q), float(P.alpha), float(P.beta), P.steps, P.discard, int(seed),
                      P.rule, flow=float(c[openroad.C_CROSSINGS] / (T * (L - 1))),
                      density=float(c[openroad.C_BULK] / (T * ((3 * L) // 4 - L // 4))),
                      inflow=float(c[openroad.C_ENTRIES] / T), outflow=float(c[openroad.C_EXITS] / T),
                      mean_velocity=float(c[openroad.C_VSUM] / on) if on else float("nan"),
                      success_rate=float(c[openroad.C_SUCCESS] / draws) if draws else float("nan"), detectors=series,
                      extensions=P.extensions())


def tasep_current(alpha: float, beta: float, hop: float) -> float:
    """The exact stationary current of the parallel-update TASEP with hop probability ``hop`` = 1 − p,
    entry ``alpha`` and exit ``beta`` (de Gier & Nienhuis, PRE 59, 4899 (1999); Evans, Rajewsky &
    Speer, J. Stat. Phys. 95, 45 (1999)), L → ∞.  With alpha_c = 1 − sqrt(1 − hop): low density
    (alpha < beta, alpha < alpha_c) J = alpha(hop − alpha)/(hop − alpha²); high density the same with
    beta; maximal current (alpha, beta > alpha_c) J = (1 − sqrt(1 − hop))/2.  NaN on the phase
    boundaries, where the limit is not one of these."""
    ac = 1 - math.sqrt(1 - hop)
    if alpha < beta and alpha < ac:
        return alpha * (hop - alpha) / (hop - alpha**2)
    if beta < alpha and beta < ac:
        return beta * (hop - beta) / (hop - beta**2)
    if alpha > ac and beta > ac:
        return (1 - math.sqrt(1 - hop)) / 2
    return float("nan")


def extrapolate_current(Ls, means, ses) -> tuple[float, float, float]:
    """The current of the infinite road from runs at several L: the weighted least-squares fit
    J(L) = J_inf + c/L (the maximal-current phase's leading finite-size term); (J_inf, its σ from
    the fit, chi² per degree of freedom, NaN with only two L)."""
    Ls, means, ses = (np.asarray(a, float) for a in (Ls, means, ses))
    if len(Ls) < 2:
        raise ValueError(f"Ls={list(Ls)} is invalid: an extrapolation in 1/L needs two or more lengths")
    A = np.column_stack([np.ones(len(Ls)), 1 / Ls]) / ses[:, None]
    y = means / ses
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    cov = np.linalg.inv(A.T @ A)
    dof = len(Ls) - 2
    chi2 = float(((A @ coef - y) ** 2).sum() / dof) if dof else float("nan")
    return float(coef[0]), float(np.sqrt(cov[0, 0])), chi2
