"""Compile the cluster approximation's map and the ring's kernels (each curve is simulated on a second
ring) once, before the curve jobs run side by side."""

import time

from nsos.theory import cluster_flow, study

t = time.perf_counter()
with open(snakemake.log[0], "w") as log:  # noqa: F821 (snakemake injects it)
    cluster_flow(0.3, 2, 0.25, 2)
    for q in (0.0, 0.25):
        study.ring_flows(2, 0.25, q, "headway", [0.2, 0.3], 20, 2, 20, 10)
    print(f"numba kernels compiled/loaded in {time.perf_counter() - t:.1f} s", file=log)
