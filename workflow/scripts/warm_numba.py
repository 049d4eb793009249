"""Compile every numba kernel once into NUMBA_CACHE_DIR before the simulation fan-out, so that
parallel jobs load the cache instead of compiling (and racing to write it) at the same time.
With params.readings: the kernels of several readings in one group (rule simulate_readings, the
`variants` target only), after the others; with params.model: that model's kernels (nsos.point.variants);
with params.study: what that study's jobs run (nsos.studies.base.Study.warm).
Both integer widths of the lanes: a ring with L * vmax > 32767 (Fig. 9's largest) runs the int32
lanes, which compile apart from the int16 ones (kernels.lanes.lane_type)."""

import time

import nsos
from nsos.kernels.lanes import lane_type

L_INT32 = 7000  # at vmax = 5: L * vmax > 32767
assert lane_type(L_INT32, 5) is not lane_type(60, 5)

t = time.perf_counter()
with open(snakemake.log[0], "w") as log:  # noqa: F821 (snakemake injects it)
    if snakemake.params.get("study"):  # noqa: F821
        from nsos.studies import STUDIES

        STUDIES[snakemake.params.study].warm()  # noqa: F821
    elif snakemake.params.get("model"):  # noqa: F821
        P = nsos.Params(60, 0.2, 5, 0.25, 0.25, 20, 10, model=snakemake.params.model)  # noqa: F821
        nsos.simulate_batch(P, range(3), rhos=[0.2, 0.3], threads=1)
    elif snakemake.params.get("readings"):  # noqa: F821
        for L in (60, L_INT32):
            P = nsos.Params(L, 0.2, 5, 0.25, 0.25, 20, 10, rmax=5)
            nsos.simulate_readings(P, range(3), rules=["gap", "ns-failure"], rhos=[0.2, 0.3], threads=1)
    else:
        for p, q in ((0.0, 0.0), (0.25, 0.0), (0.25, 0.25)):
            nsos.simulate(nsos.Params(60, 0.3, 5, p, q, 20, 10, rmax=5), 0, series_every=2)
            for L in (60, L_INT32):
                nsos.simulate_batch(nsos.Params(L, 0.2, 5, p, q, 20, 10, rmax=5), range(3), rhos=[0.2, 0.3], threads=1)
        nsos.record(nsos.Params(30, 0.5, 5, 0.3, 0.25, 5, 0), 1)
    print(f"numba kernels compiled/loaded in {time.perf_counter() - t:.1f} s", file=log)
