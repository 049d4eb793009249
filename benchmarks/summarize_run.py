"""Summarise a finished workflow run for docs/performance.md (markdown on stdout).

Per figure: simulation jobs, vehicle-updates, summed job wall time (Snakemake `benchmark:` files),
the kernel time inside the jobs (the 'done in' line of each job log) and so the start-up overhead
(interpreter, imports, numba cache load) and its share; the peak resident memory of a job; and
the kernels' speed inside the jobs per kind, beside what nsos.planning.costmodel holds (``nsos calibrate``
fits those constants to the same benchmark files).
    python benchmarks/summarize_run.py [config.yaml] [total wall seconds]
"""

import re
import statistics
import sys
from pathlib import Path

import pandas as pd

from nsos.point import config as nsconfig
from nsos.planning import costmodel
from nsos.point import paths
from nsos.drawing.figures import FIGURES
from nsos.planning.plan import build

cfgfile = sys.argv[1] if len(sys.argv) > 1 else "config.yaml"
total_wall = float(sys.argv[2]) if len(sys.argv) > 2 else float("nan")
the_plan = build(nsconfig.load(cfgfile), FIGURES)  # the config as the workflow reads it
rows, seen = [], set()
loaded = {}  # kind -> ns per vehicle-update of each job (g(r) curves divided by the g factor)
all_s = all_k = 0.0
max_rss = 0.0
njobs = 0
for fig in sorted(the_plan.figure_curves):
    new = [i for i in the_plan.figure_curves[fig] if i not in seen]
    seen.update(new)
    s = k = 0.0
    jobs = 0
    upd = 0
    for cid in new:
        c = the_plan.curves[cid]
        upd += c.updates_per_seed() * c.seeds
        for blk in the_plan.blocks(cid):
            b = blk.name
            bench = Path(paths.sim_benchmark(cid, b))
            log = Path(paths.log("simulate", cid, f"seeds{b}"))
            if not bench.exists():
                continue
            d = pd.read_csv(bench, sep="\t")
            s += float(d["s"].iloc[0])
            max_rss = max(max_rss, float(d["max_rss"].iloc[0]))
            m = re.search(r"done in ([0-9.]+) s", log.read_text()) if log.exists() else None
            kernel_s = float(m.group(1)) if m else float("nan")
            k += kernel_s
            jobs += 1
            if m:
                g_factor = costmodel.G_COST_FACTOR if c.rmax else 1
                loaded.setdefault(costmodel.kind(c), []).append(kernel_s * 1e9 / costmodel.block_updates(c, blk) / g_factor)
    all_s += s
    all_k += k
    njobs += jobs
    rows.append((the_plan.figure_names[fig], jobs, upd, s, k))
print("| figure | new sim. jobs | vehicle-updates | job wall (core-s) | kernel (core-s) | start-up share |")
print("| --- | --- | --- | --- | --- | --- |")
for name, jobs, upd, s, k in rows:
    share = f"{100 * (s - k) / s:.1f}%" if s > 0 else "—"
    print(f"| {name} | {jobs} | {upd:.3g} | {s:.0f} | {k:.0f} | {share} |")
print(f"| total | {njobs} | {sum(r[2] for r in rows):.3g} | {all_s:.0f} | {all_k:.0f} | "
      f"{100 * (all_s - all_k) / all_s:.1f}% |")
print()
print(f"start-up per job: {(all_s - all_k) / max(njobs, 1):.2f} s on average; peak RSS of one simulation job "
      f"{max_rss:.0f} MB")
if total_wall == total_wall:
    print(f"total wall time of `snakemake -j2 all`: {total_wall / 60:.1f} min; the 2 cores were busy with "
          f"simulation jobs {100 * all_s / (2 * total_wall):.0f}% of it")
print()
print("ns per vehicle-update inside the jobs (median over jobs; g(r) curves divided by "
      f"G_COST_FACTOR = {costmodel.G_COST_FACTOR}), against nsos.planning.costmodel:")
for kd, xs in sorted(loaded.items()):
    print(f"  {kd}: {statistics.median(xs):.3f} ns over {len(xs)} jobs (cost model: {costmodel.LOADED_NS_PER_UPDATE[kd]})")
