"""``nsos bench``: ns per vehicle-update of the kernels, median of repeated runs, on one core.

Kernels timed (all with f, S and m accumulated, L = 1000, vmax = 5, p = 0.25; then the SoA NSOS
kernel with and without g(r)):
  reference   nsos.kernels.reference, plain numba with np.random per vehicle
  scalar      the production scalar kernel (kernels.run_replica), one replica
  NS / NSOS   the production structure-of-arrays kernel (kernels.run_group), LANES replicas
then the readings of a variants job apart and together (kernels.run_readings), and the two-lane
road (kernels.twolane, one replica after the other) paired with the NSOS SoA kernel, and the
loop detectors on the SoA kernel (kernels.lanes.run_detected) paired with it without them, beside
their scalar specification (kernels.detectors.run_ring).
"""

from __future__ import annotations

import platform
import statistics
import sys
import time

import numpy as np

from .. import kernels
from ..point import vector_width
from ..runs.detection import MINUTE, accumulator, lookup
from ..kernels import reference as reference_kernel
from ..kernels import detectors, twolane
from ..kernels import lanes as lanes_kernel
from ..point.readings import DEFAULT, READINGS
from ..point.params import ParameterError, kernel_point, n_vehicles, stream_state

L, VMAX, P_BRAKE = 1000, 5, 0.25
RHOS = (0.1, 0.17, 0.5)
QS = (0.0, 0.25)
LANES = 100  # the paper's 100 initial configurations per point
G_RMAX, G_EVERY, G_TARGET = 150, 10, 1.5  # config.yaml's correlation settings; the performance issue's target
TWOLANE_BUDGET = 2.0  # the two-lane kernel's budget: ns per vehicle-update against NSOS's (the two-lane issue)
DETECTOR_SITES = (0, 250, 500, 750)  # the follow-up study's ring detectors (config followup.ring.sites)
DETECTOR_BUDGET = 1.3  # the detectors' budget: SoA with detectors against SoA without (the follow-up issue)
DETECTOR_RHOS = (0.03, *RHOS)  # the follow-up sweep starts at rho = 0.01, where a step has few vehicles
SWEEP_RHOS = tuple(round(0.01 + 0.05 * i, 2) for i in range(12))  # config followup.ring.grid, every 5th density
TWOLANE_REPLICAS = 4  # replicas of a two-lane timing (its cost per update does not depend on their number)
#: the readings a variants job simulates together (every reading but the default)
VARIANT_RULES = tuple(r for r in READINGS if r != DEFAULT)
P0_SLOW = 0.75  # slow-to-start: the braking probability of a standing vehicle of Barlovic et al. (1998)


def streams(L, N, vmax, p, q, replicas):
    """The stream states (s0, s1) of seeds 0 .. replicas-1 of a point, as the kernels take them."""
    st = [stream_state(L, N, vmax, p, q, s) for s in range(replicas)]
    return np.array([a for a, _ in st], np.uint64), np.array([b for _, b in st], np.uint64)


def median_time(fn, repeats):
    fn()  # compile / warm
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def group_call(rho, q, steps, lanes=LANES, p=P_BRAKE, L=L, vmax=VMAX, rmax=0, g_every=1, discard=None, rule=0,
               **extensions):
    """(fn, N, simulated): fn runs run_group once for one point (lanes replicas; the extension
    parameters of nsos.point.params.EXTENSIONS by name) and appends the
    steps it simulated to the list ``simulated``; the last steps - discard steps are sampled
    (default discard: steps // 2), and with rmax > 0 it accumulates g(r), r <= rmax, every
    g_every-th sampled step; ``rule`` indexes nsos.point.readings.READINGS."""
    N = n_vehicles(L, rho)
    s0, s1 = streams(L, N, vmax, p, q, lanes)
    c = np.zeros((lanes, kernels.N_COUNTERS), np.int64)
    g = np.zeros((lanes, rmax + 1), np.int64)
    simulated = []
    discard = steps // 2 if discard is None else discard

    def fn():
        simulated.append(kernels.run_group(L, N, kernel_point(vmax, p, q, **extensions), rule, steps, discard, s0, s1,
                                           rmax, g_every, c, g))

    return fn, N, simulated


def readings_call(rho, q, steps, rules, lanes=LANES, p=P_BRAKE, L=L, vmax=VMAX, **extensions):
    """(fn, N): fn runs kernels.run_readings once for one point, ``lanes`` replicas under each
    reading of ``rules`` (indices into nsos.point.readings.READINGS) in one group, as a variants job does."""
    N = n_vehicles(L, rho)
    s0, s1 = streams(L, N, vmax, p, q, lanes)
    codes = np.array(rules, np.int64)
    c = np.zeros((len(rules), lanes, kernels.N_COUNTERS), np.int64)
    g = np.zeros((len(rules), lanes, 1), np.int64)

    def fn():
        kernels.run_readings(L, N, kernel_point(vmax, p, q, **extensions), codes, steps, steps // 2, s0, s1, 0, 1, c, g)

    return fn, N


def twolane_call(rho, q, steps, replicas=TWOLANE_REPLICAS, p=P_BRAKE, L=L, vmax=VMAX, **extensions):
    """(fn, N): fn runs the two-lane road's kernels.twolane.run_batch once, ``replicas`` replicas."""
    N = n_vehicles(L, rho)
    s0, s1 = streams(L, N, vmax, p, q, replicas)
    c = np.zeros((replicas, twolane.N_COUNTERS_TWOLANE), np.int64)
    Ns = np.full(replicas, N, np.int64)

    def fn():
        twolane.run_batch(L, Ns, kernel_point(vmax, p, q, **extensions), steps, steps // 2, s0, s1, c)

    return fn, N


def time_group(rho, q, steps, lanes=LANES, repeats=3, p=P_BRAKE, L=L, vmax=VMAX, rmax=0, g_every=1, requested=False,
               **extensions):
    """Median ns per vehicle-update of run_group for one point (``group_call``).  p = q = 0 runs
    stop once stationary (kernels.run_group): per simulated update, and with ``requested`` also
    per update of all ``steps`` (what such a run costs), as a pair."""
    fn, N, simulated = group_call(rho, q, steps, lanes, p, L, vmax, rmax, g_every, **extensions)
    ns = median_time(fn, repeats) / (N * lanes) * 1e9
    return (ns / simulated[-1], ns / steps) if requested else ns / simulated[-1]


def paired_times(fns, repeats):
    """Seconds of each of ``fns`` per round, the fns called in turn in every round (after one warm
    call each), so that the VM's drift hits all of them alike: a list of ``repeats`` per fn."""
    for fn in fns:
        fn()
    ts = [[] for _ in fns]
    for _ in range(repeats):
        for fn, out in zip(fns, ts):
            t = time.perf_counter()
            fn()
            out.append(time.perf_counter() - t)
    return ts


def time_scalar(rho, q, steps, repeats=3):
    N = n_vehicles(L, rho)
    s0, s1 = stream_state(L, N, VMAX, P_BRAKE, q, 0)
    c = np.zeros(kernels.N_COUNTERS, np.int64)
    g = np.zeros(1, np.int64)
    e = np.zeros(0, np.int64)

    def fn():
        kernels.run_replica(L, N, kernel_point(VMAX, P_BRAKE, q), 0, (steps, steps // 2), s0, s1, c, (0, 1, g), (e, 0))

    return median_time(fn, repeats) / (N * steps) * 1e9


def detector_calls(rho, q, steps, lanes=LANES, sites=DETECTOR_SITES, interval=MINUTE):
    """(SoA, SoA with detectors, scalar with detectors, N): ``lanes`` replicas on the structure-of-
    arrays kernel without and with loop detectors (kernels.lanes.run_detected), and one replica
    of the scalar specification with them (kernels.detectors.run_ring), the last half sampled."""
    N = n_vehicles(L, rho)
    kp = kernel_point(VMAX, P_BRAKE, q)
    s0, s1 = streams(L, N, VMAX, P_BRAKE, q, lanes)
    c = np.zeros((1, lanes, kernels.N_COUNTERS), np.int64)
    g = np.zeros((1, lanes, 1), np.int64)
    acc = np.zeros((1, lanes, *accumulator(sites, interval, steps - steps // 2, VMAX).shape), np.int64)
    site_array = np.array(sites, np.int64)
    c1 = np.zeros(kernels.N_COUNTERS, np.int64)
    acc1 = accumulator(sites, interval, steps - steps // 2, VMAX)
    lut = lookup(sites, L)

    def plain():
        kernels.run_readings(L, N, kp, 0, steps, steps // 2, s0, s1, 0, 1, c, g)

    def detected():
        lanes_kernel.run_detected(L, N, kp, 0, steps, steps // 2, s0, s1, site_array, interval, c, acc)

    def scalar():
        acc1[:] = 0
        detectors.run_ring(L, N, kp, 0, steps, steps // 2, s0[0], s1[0], lut, interval, c1, acc1)

    return plain, detected, scalar, N


def time_reference(ref, rho, q, steps, repeats=3):
    N = n_vehicles(L, rho)
    return median_time(lambda: ref.run(L, N, VMAX, P_BRAKE, q, steps, steps // 2, 1), repeats) / (N * steps) * 1e9


def pin_to_cpu(cpu: int) -> None:
    """Run this process on CPU ``cpu`` only (the bench is single-threaded; shared VMs differ per core)."""
    import os

    allowed = sorted(os.sched_getaffinity(0))
    if cpu not in allowed:
        raise ParameterError(f"cpu={cpu!r} is invalid: this process may run on CPUs {allowed}")
    os.sched_setaffinity(0, {cpu})


def main(quick: bool = False, reference: bool = True, cpu: int | None = None) -> int:
    import numba

    if cpu is not None:
        pin_to_cpu(cpu)
    numba.set_num_threads(1)
    steps = 2000 if quick else 20000
    repeats = 1 if quick else 3
    lanes = 16 if quick else LANES
    ref = reference_kernel if reference else None
    print(f"nsos bench: L={L} vmax={VMAX} p={P_BRAKE} steps={steps} one thread, median of {repeats}; "
          f"SoA kernels with {lanes} replicas")
    print(f"machine: {platform.processor() or platform.machine()}, python {sys.version.split()[0]}, numba {numba.__version__}; "
          f"{vector_width.describe()}" + (f"; pinned to CPU {cpu}" if cpu is not None else ""))
    print(f"{'model':<5} {'rho':>5} {'reference':>10} {'scalar':>8} {'SoA':>8} {'SoA/ref':>8} {'target':>7}")
    rows = []
    for q in QS:
        for rho in RHOS:
            t_ref = time_reference(ref, rho, q, steps, repeats) if ref is not None else float("nan")
            t_sc = time_scalar(rho, q, steps, repeats)
            t_soa = time_group(rho, q, steps, lanes, repeats)
            name = "NS" if q == 0 else "NSOS"
            target = 0.5 if q == 0 else 1.2  # the performance issue's targets
            rows.append((name, rho, t_ref, t_sc, t_soa))
            print(f"{name:<5} {rho:>5.2f} {t_ref:>10.2f} {t_sc:>8.2f} {t_soa:>8.2f} {t_soa / t_ref:>8.3f} {target:>7.1f}",
                  flush=True)
    for name in ("NS", "NSOS"):
        med = statistics.median(r[4] for r in rows if r[0] == name)
        print(f"median {name} SoA: {med:.2f} ns per vehicle-update")
    dets = [time_group(rho, 0.0, steps, lanes, repeats, p=0.0, requested=True) for rho in RHOS]
    det = statistics.median(d[0] for d in dets)
    det_all = statistics.median(d[1] for d in dets)
    print(f"deterministic p = q = 0 (no random numbers) SoA: {det:.2f} ns per simulated vehicle-update; the runs "
          f"stop once stationary: {det_all:.4f} ns per vehicle-update of all {steps} steps")
    print(f"g(r), r <= {G_RMAX} (Figs. 11-14; the workflow samples every {G_EVERY}th step), NSOS q = 0.25, SoA, "
          f"target with/without <= {G_TARGET} at the same g_every (ratios: medians of paired runs):")
    print(f"{'rho':>5} {'without':>8} {'g/' + str(G_EVERY):>8} {'ratio':>6} {'g/1':>8} {'ratio':>6}")
    ratios = []
    for rho in RHOS:
        # without, every 10th and every sampled step, called in turn: the ratio is the median of
        # the paired ratios (docs/performance.md: only paired timings survive the VM's drift)
        calls = [group_call(rho, 0.25, steps, lanes, rmax=r, g_every=e)
                 for r, e in ((0, 1), (G_RMAX, G_EVERY), (G_RMAX, 1))]
        ts = paired_times([fn for fn, _, _ in calls], repeats)
        per_update = 1e9 / (calls[0][1] * lanes * steps)
        t0, tg, t1 = (statistics.median(t) * per_update for t in ts)
        ratio = statistics.median(b / a for a, b in zip(ts[0], ts[1]))
        ratio1 = statistics.median(b / a for a, b in zip(ts[0], ts[2]))
        ratios.append(ratio)
        print(f"{rho:>5.2f} {t0:>8.2f} {tg:>8.2f} {ratio:>6.2f} {t1:>8.2f} {ratio1:>6.2f}", flush=True)
    print(f"median g(r) cost ratio at g_every = {G_EVERY}: {statistics.median(ratios):.2f}")
    variants = [READINGS.index(r) for r in VARIANT_RULES]
    print(f"the readings {' and '.join(VARIANT_RULES)} of a variants job (NSOS q = 0.25, {lanes} seeds): one after "
          f"the other (run_group each) against together in one group (run_readings); paired runs:")
    print(f"{'rho':>5} {'apart':>8} {'together':>9} {'ratio':>6}")
    ratios = []
    for rho in RHOS:
        apart = [group_call(rho, 0.25, steps, lanes, rule=k)[0] for k in variants]
        together, N = readings_call(rho, 0.25, steps, variants, lanes)
        ts = paired_times([lambda: [fn() for fn in apart], together], repeats)
        per_update = 1e9 / (N * lanes * steps * len(variants))
        ratio = statistics.median(b / a for a, b in zip(ts[0], ts[1]))
        ratios.append(ratio)
        t_apart, t_together = (statistics.median(t) * per_update for t in ts)
        print(f"{rho:>5.2f} {t_apart:>8.2f} {t_together:>9.2f} {ratio:>6.2f}", flush=True)
    print(f"median time of the readings together / apart: {statistics.median(ratios):.2f}")
    print(f"slow-to-start (p0 = {P0_SLOW}, Barlovic et al.'s) against p0 = p, SoA, {lanes} seeds, paired runs:")
    print(f"{'q':>5} {'rho':>5} {'p0 = p':>8} {'p0':>8} {'ratio':>6}")
    for q in (0.0, 0.25):
        ratios = []
        for rho in RHOS:
            base, N, _ = group_call(rho, q, steps, lanes)
            slow = group_call(rho, q, steps, lanes, p0=P0_SLOW)[0]
            ts = paired_times([base, slow], repeats)
            t_base, t_slow = (statistics.median(t) * 1e9 / (N * lanes * steps) for t in ts)
            ratios.append(statistics.median(b / a for a, b in zip(ts[0], ts[1])))
            print(f"{q:>5.2f} {rho:>5.2f} {t_base:>8.2f} {t_slow:>8.2f} {ratios[-1]:>6.2f}", flush=True)
        print(f"median slow-to-start / p0 = p ({'NS' if q == 0 else 'NSOS'}): {statistics.median(ratios):.2f}")
    print(f"the two-lane road (kernels.twolane, {TWOLANE_REPLICAS} replicas one after the other) against the NSOS SoA "
          f"kernel at the same (rho, q), paired runs; budget two-lane/NSOS <= {TWOLANE_BUDGET:g}:")
    print(f"{'q':>5} {'rho':>5} {'two-lane':>9} {'NSOS SoA':>9} {'ratio':>6}")
    ratios = []
    for q in (0.0, 0.25):
        for rho in RHOS:
            two, N = twolane_call(rho, q, steps)
            one = group_call(rho, q, steps, lanes)[0]
            ts = paired_times([two, one], repeats)
            t_two = statistics.median(ts[0]) * 1e9 / (N * TWOLANE_REPLICAS * steps)
            t_one = statistics.median(ts[1]) * 1e9 / (N * lanes * steps)
            ratios.append(t_two / t_one)
            print(f"{q:>5.2f} {rho:>5.2f} {t_two:>9.2f} {t_one:>9.2f} {t_two / t_one:>6.2f}", flush=True)
    print(f"median two-lane / NSOS (q = 0.25): {statistics.median(ratios[len(RHOS):]):.2f}")
    print(f"loop detectors ({len(DETECTOR_SITES)} sites, one-minute intervals) on the SoA kernel "
          f"(kernels.lanes.run_detected, {lanes} replicas) against it without them, paired runs, budget "
          f"<= {DETECTOR_BUDGET:g}; and the scalar specification with them (kernels.detectors.run_ring, one replica):")
    print(f"{'q':>5} {'rho':>5} {'SoA':>8} {'+det':>8} {'ratio':>6} {'scalar+det':>11}")
    ratios = []
    for q in (0.0, 0.25):
        for rho in DETECTOR_RHOS:
            plain, detected, scalar, N = detector_calls(rho, q, steps, lanes)
            ts = paired_times([plain, detected, scalar], repeats)
            t_plain, t_det = (statistics.median(t) * 1e9 / (N * lanes * steps) for t in ts[:2])
            t_scalar = statistics.median(ts[2]) * 1e9 / (N * steps)
            ratios.append(statistics.median(b / a for a, b in zip(ts[0], ts[1])))
            print(f"{q:>5.2f} {rho:>5.2f} {t_plain:>8.2f} {t_det:>8.2f} {ratios[-1]:>6.2f} {t_scalar:>11.2f}", flush=True)
    print(f"median SoA with detectors / without: {statistics.median(ratios):.2f}")
    # what the follow-up study pays: its ring sweep's densities summed (the cost with detectors is
    # O(sites) per replica and step, the kernel's O(N): the low densities weigh little)
    sweep_steps = max(steps // 4, 200)
    print(f"the follow-up ring sweep (rho = {SWEEP_RHOS[0]:g} ... {SWEEP_RHOS[-1]:g}, {len(SWEEP_RHOS)} densities, "
          f"{sweep_steps} steps each), summed, with detectors / without, paired runs:")
    for q in (0.0, 0.25):
        calls = [detector_calls(rho, q, sweep_steps, lanes) for rho in SWEEP_RHOS]
        ts = paired_times([lambda: [c[0]() for c in calls], lambda: [c[1]() for c in calls]], repeats)
        print(f"  {'NS' if q == 0 else 'NSOS'} q = {q:g}: {statistics.median(b / a for a, b in zip(*ts)):.2f}", flush=True)
    print("(ns per vehicle-update; 'SoA/ref' = production / reference; targets: docs/performance.md)")
    return 0


if __name__ == "__main__":
    sys.exit(main(quick="--quick" in sys.argv))
