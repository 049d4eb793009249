"""Compile the cluster approximation's map once, before the curve jobs run side by side."""

import time

from nsos.theory import cluster_flow

t = time.perf_counter()
with open(snakemake.log[0], "w") as log:  # noqa: F821 (snakemake injects it)
    cluster_flow(0.3, 2, 0.25, 2)
    print(f"numba kernels compiled/loaded in {time.perf_counter() - t:.1f} s", file=log)
