"""How the simulation cost grows with the ring L, the seeds per job and the density grid:
wall seconds of one simulation job (nsos.simulate_batch, one thread), median of 3, printed as
markdown tables for docs/performance.md.

    python benchmarks/cost_scaling.py [--cpu 1]

Three sweeps, each from the point (rho = 1/6, vmax = 5, 4000 steps, 100 seeds, one density):
  L      1000 ... 20000 (deterministic p = q = 0 and NSOS p = q = 0.25): ns per vehicle-update,
         flat in L, so a job costs L * rho * steps * seeds * ns (a relaxation curve of Fig. 9 runs
         10 L + T steps: its cost grows like L^2)
  seeds  8 ... 128 seeds advanced together (SoA lanes): the per-update cost falls with the lanes
  grid   1 ... 16 densities (the same one) in one job: linear
"""

import argparse
import sys

import numba

from nsos import simulate_batch
from nsos.bench import median_time, pin_to_cpu

STEPS = 4000


def job_seconds(L, rhos, seeds, p, q, repeats=3):
    return median_time(lambda: simulate_batch(L, rhos, range(seeds), 5, p, q, STEPS, STEPS // 2, threads=1), repeats)


def updates(L, rhos, seeds):
    return sum(round(r * L) for r in rhos) * STEPS * seeds


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--cpu", type=int, default=None)
    a = ap.parse_args(argv)
    if a.cpu is not None:
        pin_to_cpu(a.cpu)
    numba.set_num_threads(1)
    rho = 1 / 6
    print(f"cost of one simulation job, {STEPS} steps, vmax = 5, one thread, median of 3\n")
    print("| L | det: s | det: ns/update | NSOS: s | NSOS: ns/update |")
    print("| --- | --- | --- | --- | --- |")
    for L in (1000, 2000, 5000, 10000, 20000):
        d = job_seconds(L, [rho], 100, 0.0, 0.0)
        n = job_seconds(L, [rho], 100, 0.25, 0.25)
        u = updates(L, [rho], 100)
        print(f"| {L} | {d:.2f} | {d / u * 1e9:.2f} | {n:.2f} | {n / u * 1e9:.2f} |", flush=True)
    print("\n| seeds (lanes) | det: ns/update | NSOS: ns/update |")
    print("| --- | --- | --- |")
    for s in (8, 16, 32, 64, 100, 128):
        u = updates(1000, [rho], s)
        d = job_seconds(1000, [rho], s, 0.0, 0.0)
        n = job_seconds(1000, [rho], s, 0.25, 0.25)
        print(f"| {s} | {d / u * 1e9:.2f} | {n / u * 1e9:.2f} |", flush=True)
    print("\n| densities per job (all at rho = 1/6) | NSOS: s | s per density | NSOS: ns/update |")
    print("| --- | --- | --- | --- |")
    for k in (1, 4, 16):
        rhos = [rho] * k
        n = job_seconds(1000, rhos, 100, 0.25, 0.25)
        print(f"| {k} | {n:.2f} | {n / k:.3f} | {n / updates(1000, rhos, 100) * 1e9:.2f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
