"""The simulations of the emergent-jams study (config ``jams``; docs/jams.md): Nagel & Paczuski's
cruise-control limit of the NS model (``cruise=True``), and the same under overtaking (NSOS at each
q and reading of rule 2(II)), one part at a time, each a tidy table:

  outflow        the outflow J_out of a compact jam, counted by a loop detector downstream of its
                 front (the method of ``nsos.runs.outflow``: the inverse mean time headway of the
                 vehicles that left it), per case, and for plain NS (no cruise control) as control
  ring           the closed ring's stationary flow per seed on a density grid, per ring length of
                 ``ring.L`` and case (the random start)
  lifetimes_<k>  per perturbation of a jam's outflow (``emergent``): its outcome and the emergent
                 jam's lifetime, for case k; the controls perturb homogeneous cruising rings below
                 and above the critical density
  noise          per seed and detector of the closed ring at ``noise.rho``: the spectral slope β of
                 the detector cell's occupancy (``nsos.analysis.powerlaw.spectrum_slope``)
  spacetime      the state around one perturbation, step by step (the figure of an emergent jam)
"""

from __future__ import annotations

import math
import sys

import numpy as np
import pandas as pd

from ...runs.detectors import detect_seeds
from ...point.grids import expand_grid
from ...runs.outflow import jam_passage_times, outflow_of
from ...point.params import ParameterError, Params
from ...analysis.powerlaw import spectrum_slope
from ...point.readings import DEFAULT, READINGS
from ...runs.simulation import simulate_batch
from .emergent import STATUS, layout, perturb

CONTROL_NS = "NS without cruise control"
LAMELLAR, JAMMED = "lamellar", "jammed"
OUTFLOW_COLUMNS = ["case", "cruise", "q", "rule", "N", "L", "seeds", "detector", "skip", "j_out", "j_out_se",
                   "free_speed", "rho_out", "rho_out_se"]
RING_COLUMNS = ["case", "cruise", "q", "rule", "L", "rho", "seed", "flow", "free_flow"]
LIFETIME_COLUMNS = ["case", "q", "rule", "start", "rho", "seed", "status", "t", "t_perturb", "size"]
NOISE_COLUMNS = ["case", "q", "rule", "L", "rho", "seed", "site", "beta", "beta_se", "beta_low", "beta_high", "fmin", "fmax",
                 "intervals"]
SPACETIME_COLUMNS = ["t", "x", "v"]


def _log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def cases(jc: dict) -> list[dict]:
    """The cruise-control cases: NS (q = 0), then NSOS at each q > 0 of ``q`` under each reading."""
    out = [{"case": "NS", "q": 0.0, "rule": DEFAULT, "cruise": True}]
    out += [{"case": f"NSOS q={float(q):g} {rule}", "q": float(q), "rule": rule, "cruise": True}
            for q in jc["q"] if q > 0 for rule in jc["readings"]]
    return out


def with_control(jc: dict) -> list[dict]:
    """:func:`cases` and plain NS without cruise control (the control of the outflow and the ring)."""
    return cases(jc) + [{"case": CONTROL_NS, "q": 0.0, "rule": DEFAULT, "cruise": False}]


def controls(jc: dict) -> list[dict]:
    """The lifetimes' controls: homogeneous cruising rings at each ``lifetimes.controls.rho``."""
    cc = jc["lifetimes"]["controls"]
    return [{"case": f"control rho={float(r):g}", "q": 0.0, "rule": DEFAULT, "cruise": True, "rho": float(r)}
            for r in cc["rho"]]


def slug(case: str) -> str:
    return "".join(ch if ch.isalnum() else "_" for ch in case.lower()).strip("_")


def lifetime_parts(jc: dict) -> dict[str, dict]:
    """{part: case} of the lifetimes, one part per case and control."""
    return {f"lifetimes_{slug(c['case'])}": c for c in cases(jc) + controls(jc)}


def parts(jc: dict) -> dict[str, tuple[str, ...]]:
    """{part: its tables}."""
    out = {"outflow": ("outflow",), "ring": ("ring",)}
    out.update({k: (k,) for k in lifetime_parts(jc)})
    out.update({"noise": ("noise",), "spacetime": ("spacetime",)})
    return out


def free_speed(jc: dict, cruise: bool) -> float:
    """The speed of a vehicle alone: vmax under cruise control, vmax - p without."""
    return float(jc["vmax"]) - (0.0 if cruise else float(jc["p"]))


def _point(jc: dict, c: dict, L: int, rho: float, steps: int, discard: int, start: str = "random") -> Params:
    return Params(int(L), float(rho), int(jc["vmax"]), float(jc["p"]), c["q"], int(steps), int(discard), rule=c["rule"],
                  start=start, cruise=c["cruise"])


# --- the parts ----------------------------------------------------------------------------------

def run_outflow(jc: dict) -> pd.DataFrame:
    """J_out of a compact jam of ``outflow.N`` vehicles per case (module docstring): the vehicles
    pass a detector ``outflow.detector`` cells ahead of the front; the first and last ``skip`` are
    left out; rho_out = J_out / (free speed)."""
    oc, vmax = jc["outflow"], int(jc["vmax"])
    N, det, skip = int(oc["N"]), int(oc["detector"]), int(oc["skip"])
    steps = int(math.ceil(2 * N / 0.2 + 2 * det / 1.0 + 100))
    L = N + vmax * steps
    rows = []
    for c in with_control(jc):
        P = _point(jc, c, L, N / L, steps, 0, start="jam")
        # the run's length is the study's, not a setting: an error names the section
        times = _named("jams.outflow", lambda: jam_passage_times(P, range(int(oc["seeds"])), det))
        J, se = outflow_of(times, skip + 1, N - skip)
        u = free_speed(jc, c["cruise"])
        rows.append({"case": c["case"], "cruise": c["cruise"], "q": c["q"], "rule": c["rule"], "N": N, "L": L,
                     "seeds": len(times), "detector": det, "skip": skip, "j_out": J, "j_out_se": se, "free_speed": u,
                     "rho_out": J / u, "rho_out_se": se / u})
        _log(f"outflow {c['case']}: J_out = {J:.4f} ± {se:.4f}")
    return pd.DataFrame(rows, columns=OUTFLOW_COLUMNS)


def run_ring(jc: dict) -> pd.DataFrame:
    """The closed ring's flow per (case, L, rho, seed) from the random start."""
    rc = jc["ring"]
    rhos = expand_grid(rc["grid"])
    rows = []
    for c in with_control(jc):
        u = free_speed(jc, c["cruise"])
        for L in rc["L"]:
            P = _point(jc, c, L, rhos[0], rc["steps"], rc["discard"])
            res = simulate_batch(P, range(int(rc["seeds"])), rhos=rhos)
            rows += [{"case": c["case"], "cruise": c["cruise"], "q": c["q"], "rule": c["rule"], "L": int(L),
                      "rho": float(r.params.rho), "seed": int(r.seed), "flow": float(r.flow),
                      "free_flow": u * float(r.params.rho)} for r in res]
            _log(f"ring {c['case']} L={L}: {len(rhos)} densities")
    return pd.DataFrame(rows, columns=RING_COLUMNS)


def _lifetime_point(jc: dict, c: dict) -> tuple[Params, dict]:
    lc = jc["lifetimes"]
    vmax, tmax = int(jc["vmax"]), int(lc["tmax"])
    if "rho" in c:
        L, N, wait = layout(vmax, 0, 0, tmax, "homogeneous", L=int(lc["controls"]["L"]), rho=c["rho"])
        return (_point(jc, c, L, N / L, 10, 0, start="homogeneous"),
                {"m": N // 2, "D": 0, "tmax": tmax, "wait": wait, "n": int(lc["controls"]["perturbations"])})
    L, N, wait = layout(vmax, int(lc["vehicle"]), int(lc["distance"]), tmax, "jam")
    return (_point(jc, c, L, N / L, 10, 0, start="jam"),
            {"m": int(lc["vehicle"]), "D": int(lc["distance"]), "tmax": tmax, "wait": wait,
             "n": int(lc["perturbations"])})


def run_lifetimes(jc: dict, c: dict) -> pd.DataFrame:
    """One row per perturbation (seed) of case ``c`` (``emergent.perturb``)."""
    P, e = _lifetime_point(jc, c)
    rows = []
    for s in range(e["n"]):
        st, t, t0, size = perturb(P, s, m=e["m"], D=e["D"], tmax=e["tmax"], wait=e["wait"])
        rows.append({"case": c["case"], "q": c["q"], "rule": c["rule"], "start": P.start, "rho": c.get("rho", math.nan),
                     "seed": s, "status": STATUS[st], "t": t, "t_perturb": t0, "size": size})
    df = pd.DataFrame(rows, columns=LIFETIME_COLUMNS)
    _log(f"lifetimes {c['case']}: {e['n']} perturbations, " + ", ".join(f"{k} {v}" for k, v in df["status"].value_counts().items()))
    return df


def noise_band(nc: dict) -> tuple[float, float]:
    """The band of the spectral fit in cycles per detector interval (``noise.band`` is per step)."""
    return float(nc["band"][0]) * int(nc["interval"]), float(nc["band"][1]) * int(nc["interval"])


def _halves(fmin: float, fmax: float) -> list[tuple[float, float]]:
    """The band, its lower and its upper half on the log scale."""
    mid = math.sqrt(fmin * fmax)
    return [(fmin, fmax), (fmin, mid), (mid, fmax)]


def run_noise(jc: dict) -> pd.DataFrame:
    """β of each detector's occupancy series per case (cruise control) at ``noise.rho``."""
    nc = jc["noise"]
    fmin, fmax = noise_band(nc)
    rows = []
    for c in cases(jc):
        P = _point(jc, c, nc["L"], nc["rho"], nc["steps"], nc["discard"])
        for r, series in detect_seeds(P, range(int(nc["seeds"])), list(nc["sites"]), int(nc["interval"])):
            occ = series.cell()
            for d, site in enumerate(series.sites):
                x = occ[:, d] - occ[:, d].mean()
                # the band, and its lower and upper halves (on the log scale): a straight spectrum
                # gives them the same slope
                f = [spectrum_slope(x, a, b) if np.any(x) else None for a, b in _halves(fmin, fmax)]
                rows.append({"case": c["case"], "q": c["q"], "rule": c["rule"], "L": P.L, "rho": P.rho, "seed": r.seed,
                             "site": int(site), "beta": f[0].beta if f[0] else math.nan,
                             "beta_se": f[0].beta_se if f[0] else math.nan,
                             "beta_low": f[1].beta if f[1] else math.nan, "beta_high": f[2].beta if f[2] else math.nan,
                             "fmin": fmin, "fmax": fmax, "intervals": series.intervals})
        _log(f"noise {c['case']}: {nc['seeds']} seeds x {len(nc['sites'])} detectors")
    return pd.DataFrame(rows, columns=NOISE_COLUMNS)


def run_spacetime(jc: dict) -> pd.DataFrame:
    """The occupied cells (t, x, v) within ``spacetime.cells`` behind the perturbed vehicle, from 10
    steps before its stop for ``spacetime.steps`` steps (NS under cruise control, ``spacetime.seed``):
    the first seed from it whose emergent jam lives at least ``spacetime.steps`` / 2 steps."""
    sc, lc = jc["spacetime"], jc["lifetimes"]
    c = cases(jc)[0]
    P, e = _lifetime_point(jc, c)
    keep = int(sc["steps"])
    for s in range(int(sc["seed"]), int(sc["seed"]) + 1000):
        st, t, t0, size, xs, vs = perturb(P, s, m=e["m"], D=e["D"], tmax=keep - 10, wait=e["wait"], keep=keep)
        if t >= keep // 2:
            break
    j = P.N - 1 - int(lc["vehicle"])
    front = xs[10, j] + 20
    rows = []
    for k in range(keep):
        sel = (xs[k] <= front) & (xs[k] > front - int(sc["cells"]))
        rows += [{"t": k - 10, "x": int(x - front + int(sc["cells"])), "v": int(v)} for x, v in zip(xs[k, sel], vs[k, sel])]
    return pd.DataFrame(rows, columns=SPACETIME_COLUMNS).assign(seed=s, lifetime=t)


def run_part(jc: dict, part: str) -> dict[str, pd.DataFrame]:
    """The tables of one part (:func:`parts`) of the study configured by ``jc`` (config ``jams``)."""
    if part not in parts(jc):
        raise ValueError(f"part={part!r} is invalid: one of {', '.join(parts(jc))}")
    if part in lifetime_parts(jc):
        return {part: run_lifetimes(jc, lifetime_parts(jc)[part])}
    return {part: {"outflow": run_outflow, "ring": run_ring, "noise": run_noise, "spacetime": run_spacetime}[part](jc)}


def _named(section: str, build):
    """``build()``, its ParameterError prefixed with the config section whose settings made the point
    or ran it."""
    try:
        return build()
    except ParameterError as e:
        raise ParameterError(f"{section}: {e}") from None


def check(jc: dict) -> None:
    """ParameterError naming the first bad setting of a ``jams`` section beyond the schema's checks
    (every point is built once before anything runs)."""
    bad = [r for r in jc["readings"] if r not in READINGS]
    if bad:
        raise ParameterError(f"jams.readings={list(jc['readings'])!r} is invalid: {bad[0]!r} is not one of {READINGS}")
    rc, nc, lc = jc["ring"], jc["noise"], jc["lifetimes"]
    for key, sec in (("ring", rc), ("noise", nc)):
        if sec["discard"] >= sec["steps"]:
            raise ParameterError(f"jams.{key}.discard={sec['discard']} is invalid: it must be below "
                                 f"jams.{key}.steps={sec['steps']}")
    try:
        rhos = expand_grid(rc["grid"])
    except ValueError as e:
        raise ParameterError(f"jams.ring.grid={rc['grid']!r} is invalid: {e}") from None
    if len(rhos) < 3:
        raise ParameterError(f"jams.ring.grid={rc['grid']!r} is invalid: the branches need three or more densities")
    for c in with_control(jc):
        _named("jams.ring", lambda: [_point(jc, c, L, r, rc["steps"], rc["discard"]) for L in rc["L"] for r in rhos])
        _named("jams.noise", lambda: _point(jc, c, nc["L"], nc["rho"], nc["steps"], nc["discard"]))
    for site in nc["sites"]:
        if not 0 <= site < nc["L"]:
            raise ParameterError(f"jams.noise.sites={list(nc['sites'])!r} is invalid: {site} is not a cell of "
                                 f"the ring of jams.noise.L={nc['L']}")
    T = (nc["steps"] - nc["discard"]) // nc["interval"]
    fmin, fmax = noise_band(nc)
    if not 0 < fmin < fmax <= 0.5 or fmin * T < 10:
        raise ParameterError(f"jams.noise.band={list(nc['band'])!r} is invalid: it must lie in (0, 0.5 / interval] "
                             f"cycles per step, from at least 10 / {T * nc['interval']} (ten cycles of the sampled run)")
    if not lc["tmin"] < lc["tmax"]:
        raise ParameterError(f"jams.lifetimes.tmin={lc['tmin']} is invalid: it must be below jams.lifetimes.tmax={lc['tmax']}")
    if any(t >= lc["tmax"] for t in lc["tmins"]):
        raise ParameterError(f"jams.lifetimes.tmins={list(lc['tmins'])!r} is invalid: each below tmax={lc['tmax']}")
    for c in cases(jc) + controls(jc):
        _named("jams.lifetimes", lambda: _lifetime_point(jc, c))
    if jc["spacetime"]["steps"] > lc["tmax"]:
        raise ParameterError(f"jams.spacetime.steps={jc['spacetime']['steps']} is invalid: at most "
                             f"jams.lifetimes.tmax={lc['tmax']}")


def warm() -> None:
    """Compile the kernels the parts run, once, before they fan out."""
    for q, rule in ((0.0, DEFAULT), (0.25, DEFAULT)):
        c = {"q": q, "rule": rule, "cruise": True}
        jc = {"vmax": 5, "p": 0.5}
        P = _point(jc, c, 40, 0.2, 20, 10)
        simulate_batch(P, [0, 1])
        detect_seeds(_point(jc, c, 60, 0.2, 20, 0, start="jam"), [0], [20], 1)
        L, N, wait = layout(5, 2, 10, 20, "jam")
        perturb(_point(jc, c, L, N / L, 10, 0, start="jam"), 0, m=2, D=10, tmax=20, wait=wait)
