"""How the simulation cost grows with the ring L, the seeds per job and the density grid:
wall seconds of one simulation job (nsos.simulate_batch, one thread), median of 3, printed as
markdown tables for docs/performance.md.

    python benchmarks/cost_scaling.py [--cpu 1]

Three sweeps, each from the point (rho = 1/6, vmax = 5, 4000 steps, 100 seeds, one density):
  L      1000 ... 20000 (NSOS p = q = 0.25): ns per vehicle-update, flat in L, so a job costs
         L * rho * steps * seeds * ns; beside it the deterministic relaxation run of Fig. 9
         (L = 1002 ... 19998, N = L/6, 10 L + 5000 steps), which stops once every replica is
         stationary (kernels.run_group): the steps it simulated and its seconds
  seeds  8 ... 128 seeds advanced together (SoA lanes): the per-update cost falls with the lanes
  grid   1 ... 16 densities (the same one) in one job: linear
"""

import argparse
import sys

import numba

from nsos import Params
from nsos import simulate_batch
from nsos.planning.bench import group_call, median_time, pin_to_cpu

STEPS = 4000


def job_seconds(L, rhos, seeds, p, q, repeats=3):
    return median_time(lambda: simulate_batch(Params(L, rhos[0], 5, p, q, STEPS, STEPS // 2),
                                              range(seeds), rhos=rhos, threads=1), repeats)


def relaxation_run(L, seeds=100, repeats=3):
    """(seconds, steps simulated, steps) of Fig. 9's deterministic run at rho_c = 1/6 (L divisible
    by 6): 10 L + 5000 steps, the first 10 L discarded."""
    steps = 10 * L + 5000
    fn, _, done = group_call(1 / 6, 0.0, steps, seeds, p=0.0, L=L, vmax=5, discard=10 * L)
    return median_time(fn, repeats), done[-1], steps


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
    print("| L | NSOS: s | NSOS: ns/update | Fig. 9 run at rho_c (L') | steps simulated of 10 L' + 5000 | s |"
          " ns per simulated update |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for L, Ld in ((1000, 1002), (2000, 1998), (5000, 4998), (10000, 9996), (20000, 19998)):
        n = job_seconds(L, [rho], 100, 0.25, 0.25)
        u = updates(L, [rho], 100)
        d, done, steps = relaxation_run(Ld)
        print(f"| {L} | {n:.2f} | {n / u * 1e9:.2f} | {Ld} | {done} of {steps} | {d:.3f} | "
              f"{d / (Ld // 6 * done * 100) * 1e9:.2f} |", flush=True)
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
