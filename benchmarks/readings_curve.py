"""One variants job, its readings apart (two jobs' worth) against together (rule simulate_readings).

    python benchmarks/readings_curve.py [--cpu K]      (env STEPS=2000 REPEATS=3 P=0.25 Q=0.5)

The curve is Fig. 3's fundamental diagram (config.yaml's grid "fd", L = 1000, vmax = 5, 100 seeds)
under the variants' readings (config.yaml's variants.rules).  The workflow runs 20000 steps; a
step costs the same throughout (the kernels are branch-free), so STEPS = 2000 gives the same ratio
in a tenth of the time.  The two ways are called in turn, REPEATS times (only paired timings survive
the VM's drift, docs/performance.md); it prints each run's seconds, the median ratio together /
apart, and checks that both give the same tables.
"""

import argparse
import os
import statistics
import time

import yaml

from nsos import plan
from nsos.bench import pin_to_cpu
from nsos.simulate import curve_frame, curve_frames

ap = argparse.ArgumentParser()
ap.add_argument("--cpu", type=int, default=None)
args = ap.parse_args()
if args.cpu is not None:
    pin_to_cpu(args.cpu)
import numba  # noqa: E402  (after pinning)

numba.set_num_threads(1)
cfg = yaml.safe_load(open("config.yaml"))
steps = int(os.environ.get("STEPS", "2000"))
repeats = int(os.environ.get("REPEATS", "3"))
p, q = float(os.environ.get("P", "0.25")), float(os.environ.get("Q", "0.5"))
rules = list(cfg["variants"]["rules"])
rhos = plan.expand_grid(cfg["grids"]["fd"])
seeds = range(int(cfg["seeds"]))
L, vmax = int(cfg["L"]), int(cfg["vmax"])
print(f"readings {rules} of one curve: L={L} vmax={vmax} p={p} q={q}, {len(rhos)} densities (grid fd), "
      f"{len(seeds)} seeds, {steps} steps (discard {steps // 2}); pinned to CPU {args.cpu}")


def apart():
    return {r: curve_frame(L, rhos, seeds, vmax, p, q, steps, steps // 2, rule=r) for r in rules}


def together():
    return curve_frames(L, rhos, seeds, vmax, p, q, steps, steps // 2, rules=rules)


# warm (compile or load the cache), and the check that both give the same tables
a, b = apart(), together()
same = all(a[r].equals(b[r]) for r in rules)
ts = {"apart": [], "together": []}
for k in range(repeats):
    for name, fn in (("apart", apart), ("together", together)):
        t = time.perf_counter()
        fn()
        ts[name].append(time.perf_counter() - t)
    print(f"round {k + 1}: apart {ts['apart'][-1]:.1f} s, together {ts['together'][-1]:.1f} s", flush=True)
ratio = statistics.median(t / s for s, t in zip(ts["apart"], ts["together"]))
print(f"median: apart {statistics.median(ts['apart']):.1f} s, together {statistics.median(ts['together']):.1f} s; "
      f"together / apart {ratio:.3f}; identical tables: {same}")
