"""Compile the follow-up study's numba kernels (the ring's detectors, the open road's) once into
NUMBA_CACHE_DIR before its jobs fan out, so that they load the cache instead of racing to write it.
A script of its own: the main warm-up's script is part of the code its rule reruns on."""

import time

from nsos import Params, detect, open_point, simulate_open

t = time.perf_counter()
with open(snakemake.log[0], "w") as log:  # noqa: F821 (snakemake injects it)
    for q in (0.0, 0.25):
        detect(Params(60, 0.3, 5, 0.25, q, 40, 10), 0, [0, 30], 10)
        P = open_point(60, 5, 0.25, q, 0.5, 0.5, 40, 10)
        simulate_open(P, 0, sites=[10, 30], interval=10)
        simulate_open(P, 0)
    print(f"numba kernels compiled/loaded in {time.perf_counter() - t:.1f} s", file=log)
