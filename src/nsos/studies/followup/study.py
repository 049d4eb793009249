"""The simulations of the follow-up study (config ``followup``; docs/model.md, "Synchronized flow"), one part at a time,
each a set of tidy tables:

  calibration  the open road at vmax = 1 against the exact TASEP currents (per reading, q, phase;
               the maximal-current point at several L for the 1/L extrapolation)
  ring         loop detectors on the ring over a density sweep per (p, q), with the controls
               (deterministic free flow and jam: p = 0, q = 0): per seed the detector means, the
               cross-correlation cc_{J,rho}(0) under each local-density estimate, and (for the
               ``series`` curves) the autocorrelations and the one-minute series themselves; one
               case (ring_cases) at a time, the part's tables their concatenation in case order
  open         the same detector analysis on the open road at chosen (alpha, beta)
  phase        current and bulk density of the open road over an (alpha, beta) grid per q
"""

from __future__ import annotations

import sys
import time

import numpy as np
import pandas as pd

from ...runs.detectors import detect, detect_seeds
from ...runs.detection import DENSITIES, SERIES_COLUMNS, DetectorSeries, check_detectors
from ...point.grids import expand_grid
from ...runs.openroad import open_point, simulate_open, tasep_current
from ...point.params import ParameterError, Params
from ...analysis.synchronized import autocorrelation, cross_correlation

#: the tables each part writes (results/followup/<name>.csv)
PARTS = {"calibration": ("calibration",), "ring": ("ring", "ring_ac", "ring_series"), "open": ("open", "open_ac"),
         "phase": ("phase",)}
#: the series whose autocorrelations are kept: flow, speed and the local density (occupancy); beside
#: them the cross-correlation of flow and occupancy at the same lags
AC_QUANTITIES = ("flow", "speed", "occupancy")
#: the columns of the ring's tables (a case may have no rows in one of them)
RING_KEYS = ["case", "L", "vmax", "p", "q", "rho", "seed"]
RING_COLUMNS = {"ring": [*RING_KEYS, "flow", "det_flow", "det_speed", "det_occupancy", "stopped",
                         *(f"cc_{name}" for name in DENSITIES)],
                "ring_ac": [*RING_KEYS, "quantity", "tau", "ac"],
                "ring_series": [*(c for c in SERIES_COLUMNS if c != "seed"), *(k for k in RING_KEYS if k != "seed")]}


def _log(msg: str) -> None:
    print(f"nsos followup: {msg}", file=sys.stderr, flush=True)


def detector_summary(series: DetectorSeries) -> dict:
    """Per run: the detectors' means and cc_{J,rho}(0) under each density estimate (averaged over
    the detectors, each detector's own series correlated)."""
    J = series.flow()
    out = {"det_flow": float(J.mean()), "det_speed": float(np.nanmean(series.speed())),
           "det_occupancy": float(series.occupancy().mean()), "stopped": float(series.stopped().mean())}
    for name in DENSITIES:
        rho = getattr(series, name)()
        cc = [cross_correlation(J[:, d], rho[:, d]) for d in range(J.shape[1])]
        out[f"cc_{name}"] = float(np.nanmean(cc)) if np.isfinite(cc).any() else float("nan")
    return out


def _over_detectors(c: np.ndarray, n: int) -> np.ndarray:
    """The mean over detectors (rows) of per-detector curves of length n, NaN where none is finite."""
    with np.errstate(invalid="ignore"):
        return np.nanmean(c, axis=0) if np.isfinite(c).any() else np.full(n, np.nan)


def autocorrelations(series: DetectorSeries, tau_max: int) -> list[dict]:
    """ac(tau), tau = 0 .. tau_max intervals, of flow, speed and occupancy, and the cross-correlation
    cc_{J,rho}(tau) of flow and occupancy (quantity "cc"), each averaged over the detectors."""
    taus = range(min(tau_max, series.intervals - 3) + 1)
    curves = {}
    for qname in AC_QUANTITIES:
        x = getattr(series, qname)()
        curves[qname] = [autocorrelation(x[:, d], taus) for d in range(x.shape[1])]
    J, rho = series.flow(), series.occupancy()
    curves["cc"] = [[cross_correlation(J[:, d], rho[:, d], t) for t in taus] for d in range(J.shape[1])]
    return [{"quantity": qname, "tau": t, "ac": float(a)}
            for qname, c in curves.items() for t, a in zip(taus, _over_detectors(np.array(c), len(taus)))]


def _ring_curves(fc: dict) -> list[tuple[str, str, float, float, list[float]]]:
    """(case id, case, p, q, densities) of the ring part, in the order of its tables."""
    r = fc["ring"]
    c = fc["controls"]
    curves = [("free", "control: deterministic free flow", 0.0, 0.0, [c["free"]]),
              ("jam", "control: deterministic jam", 0.0, 0.0, [c["jam"]])]
    grid = expand_grid(r["grid"])
    curves += [(f"p{float(p):g}_q{float(q):g}", "sweep", float(p), float(q), grid) for p in r["p"] for q in r["q"]]
    return curves


def ring_cases(fc: dict) -> list[str]:
    """The ids of the ring part's cases (one job each in the workflow), in the order of its tables."""
    return [cid for cid, *_ in _ring_curves(fc)]


def run_ring_case(fc: dict, case_id: str, threads: int | None = None) -> dict[str, pd.DataFrame]:
    """The ring tables (RING_COLUMNS) of one case of ``ring_cases``: every seed of a density in one
    structure-of-arrays call (nsos.runs.detectors.detect_seeds, on ``threads`` threads)."""
    curves = {cid: rest for cid, *rest in _ring_curves(fc)}
    if case_id not in curves:
        raise ParameterError(f"case={case_id!r} is invalid: one of {', '.join(curves)}")
    case, p, q, rhos = curves[case_id]
    r, crit = fc["ring"], fc["criterion"]
    series_of = {(float(r["series"]["p"]), float(x)) for x in r["series"]["q"]}
    keep_series = case != "sweep" or (p, q) in series_of
    rows, acs, ser = [], [], []
    t0 = time.perf_counter()
    for rho in rhos:
        P = Params(r["L"], rho, fc["vmax"], p, q, r["steps"], r["discard"], rule=fc["rule"])
        runs = detect_seeds(P, range(fc["seeds"]), r["sites"], fc["interval"], threads=threads)
        for seed, (res, s) in enumerate(runs):
            key = {"case": case, "L": r["L"], "vmax": fc["vmax"], "p": p, "q": q, "rho": rho, "seed": seed}
            rows.append({**key, "flow": res.flow, **detector_summary(s)})
            if keep_series:
                acs += [{**key, **a} for a in autocorrelations(s, crit["tau_max"])]
                if seed == 0:
                    f = s.frame()
                    f = f[f["site"] == s.sites[0]].drop(columns=["seed"])
                    ser.append(f.assign(**{k: v for k, v in key.items() if k != "seed"}))
    _log(f"ring {case} p={p:g} q={q:g}: {len(rhos)} densities x {fc['seeds']} seeds, {time.perf_counter() - t0:.0f} s")
    return {"ring": pd.DataFrame(rows, columns=RING_COLUMNS["ring"]),
            "ring_ac": pd.DataFrame(acs, columns=RING_COLUMNS["ring_ac"]),
            "ring_series": (pd.concat(ser, ignore_index=True)[RING_COLUMNS["ring_series"]] if ser
                            else pd.DataFrame(columns=RING_COLUMNS["ring_series"]))}


def combine_ring(parts: list[dict[str, pd.DataFrame]]) -> dict[str, pd.DataFrame]:
    """The ring part's tables from its cases' (``run_ring_case``, in ``ring_cases`` order)."""
    out = {}
    for name, cols in RING_COLUMNS.items():
        frames = [t[name] for t in parts if len(t[name])]
        out[name] = pd.concat(frames, ignore_index=True)[cols] if frames else pd.DataFrame(columns=cols)
    return out


def run_ring(fc: dict) -> dict[str, pd.DataFrame]:
    return combine_ring([run_ring_case(fc, cid) for cid in ring_cases(fc)])


def run_open(fc: dict) -> dict[str, pd.DataFrame]:
    o, crit = fc["open"], fc["criterion"]
    rows, acs = [], []
    for p in o["p"]:
        for q in o["q"]:
            for alpha, beta in o["points"]:
                P = open_point(o["L"], fc["vmax"], p, q, alpha, beta, o["steps"], o["discard"], fc["rule"])
                for seed in range(o["seeds"]):
                    res = simulate_open(P, seed, sites=o["sites"], interval=fc["interval"])
                    key = {"L": o["L"], "vmax": fc["vmax"], "p": float(p), "q": float(q), "alpha": float(alpha),
                           "beta": float(beta), "seed": seed}
                    rows.append({**key, "flow": res.flow, "density": res.density, **detector_summary(res.detectors)})
                    acs += [{**key, **a} for a in autocorrelations(res.detectors, crit["tau_max"])]
            _log(f"open p={p:g} q={q:g}: {len(o['points'])} points")
    return {"open": pd.DataFrame(rows), "open_ac": pd.DataFrame(acs)}


def run_phase(fc: dict) -> dict[str, pd.DataFrame]:
    ph = fc["phase"]
    alphas, betas = expand_grid(ph["alpha"]), expand_grid(ph["beta"])
    rows = []
    for q in ph["q"]:
        t0 = time.perf_counter()
        for a in alphas:
            for b in betas:
                P = open_point(ph["L"], fc["vmax"], ph["p"], q, a, b, ph["steps"], ph["discard"], fc["rule"])
                for seed in range(ph["seeds"]):
                    res = simulate_open(P, seed)
                    rows.append({"L": ph["L"], "vmax": fc["vmax"], "p": float(ph["p"]), "q": float(q), "alpha": a,
                                 "beta": b, "seed": seed, "flow": res.flow, "density": res.density})
        _log(f"phase q={q:g}: {len(alphas)} x {len(betas)} points, {time.perf_counter() - t0:.0f} s")
    return {"phase": pd.DataFrame(rows)}


def run_calibration(fc: dict) -> dict[str, pd.DataFrame]:
    c = fc["calibration"]
    rows = []
    for rule in c["rules"]:
        for q in c["q"]:
            for alpha, beta in c["points"]:
                exact = tasep_current(alpha, beta, 1 - c["p"])
                Ls = c["L_extrapolate"] if alpha > 1 - np.sqrt(c["p"]) and beta > 1 - np.sqrt(c["p"]) else [c["L"]]
                for L in Ls:
                    P = open_point(L, 1, c["p"], q, alpha, beta, c["steps"], c["discard"], rule)
                    for seed in range(c["seeds"]):
                        res = simulate_open(P, seed)
                        rows.append({"rule": rule, "L": L, "vmax": 1, "p": float(c["p"]), "q": float(q),
                                     "alpha": float(alpha), "beta": float(beta), "seed": seed, "flow": res.flow,
                                     "density": res.density, "exact": exact})
            _log(f"calibration {rule} q={q:g}: {len(c['points'])} points")
    return {"calibration": pd.DataFrame(rows)}


def check(fc: dict) -> None:
    """ParameterError naming the first bad setting of a follow-up config (its keys' cross-checks:
    densities, rates and detector sites of each part, the interval against the sampled steps)."""
    r, o, ph, c = fc["ring"], fc["open"], fc["phase"], fc["calibration"]
    for part, d in (("ring", r), ("open", o), ("phase", ph), ("calibration", c)):
        if d["discard"] >= d["steps"]:
            raise ParameterError(f"{part}.discard={d['discard']} is invalid: it must be below {part}.steps={d['steps']}")
    check_detectors(r["sites"], fc["interval"], r["L"], r["steps"] - r["discard"])
    check_detectors(o["sites"], fc["interval"], o["L"], o["steps"] - o["discard"], boundary="open")
    for _, _, p, q, rhos in _ring_curves(fc):
        for rho in rhos:
            Params(r["L"], rho, fc["vmax"], p, q, r["steps"], r["discard"], rule=fc["rule"])
    for p in o["p"]:
        for q in o["q"]:
            for a, b in o["points"]:
                open_point(o["L"], fc["vmax"], p, q, a, b, o["steps"], o["discard"], fc["rule"])
    for a in expand_grid(ph["alpha"]):
        for b in expand_grid(ph["beta"]):
            open_point(ph["L"], fc["vmax"], ph["p"], 0.0, a, b, ph["steps"], ph["discard"], fc["rule"])
    for L in [c["L"], *c["L_extrapolate"]]:
        for a, b in c["points"]:
            open_point(L, 1, c["p"], 0.0, a, b, c["steps"], c["discard"])
    if fc["criterion"]["tau_max"] > (r["steps"] - r["discard"]) // fc["interval"] - 3:
        raise ParameterError(f"criterion.tau_max={fc['criterion']['tau_max']} is invalid: it must be at least 3 "
                             "intervals below the ring's sampled intervals")


RUNNERS = {"calibration": run_calibration, "ring": run_ring, "open": run_open, "phase": run_phase}
#: the config keys each part's simulations read (criterion: only its tau_max)
PART_KEYS = {"calibration": ("calibration",), "phase": ("phase", "vmax", "rule"),
             "open": ("open", "vmax", "rule", "interval", "criterion"),
             "ring": ("ring", "controls", "seeds", "vmax", "interval", "rule", "criterion")}


def part_config(fc: dict, part: str) -> dict:
    """The part of the follow-up config that ``part``'s simulations read (a ring case's: the ring's),
    so that a workflow job takes it as its param and reruns when, and only when, it changes."""
    if part not in PART_KEYS:
        raise ValueError(f"part={part!r} is invalid: one of {', '.join(PART_KEYS)}")
    out = {k: fc[k] for k in PART_KEYS[part]}
    if "criterion" in out:
        out["criterion"] = {"tau_max": fc["criterion"]["tau_max"]}
    return out


def run(fc: dict, part: str) -> dict[str, pd.DataFrame]:
    """The tables of one part (PARTS) of the follow-up study configured by ``fc`` (config ``followup``)."""
    if part not in RUNNERS:
        raise ValueError(f"part={part!r} is invalid: one of {', '.join(RUNNERS)}")
    return RUNNERS[part](fc)


def warm() -> None:
    """Compile what the parts run (the ring's detectors on the lanes, the open road with and without
    detectors) once, so that the parts side by side load numba's cache instead of racing to write it."""
    for q in (0.0, 0.25):
        detect(Params(60, 0.3, 5, 0.25, q, 40, 10), 0, [0, 30], 10)
        P = open_point(60, 5, 0.25, q, 0.5, 0.5, 40, 10)
        simulate_open(P, 0, sites=[10, 30], interval=10)
        simulate_open(P, 0)
