"""Compile the kernels the slow-to-start study runs (a density sweep under several readings, one
scalar replica with its speed series) once, before its parts run side by side."""

import time

from nsos.vdr import study

t = time.perf_counter()
with open(snakemake.log[0], "w") as log:  # noqa: F821 (snakemake injects it)
    study.warm()
    print(f"numba kernels compiled/loaded in {time.perf_counter() - t:.1f} s", file=log)
