"""The 64-bit draw loop of an NSOS step timed alone, and the length of its vector loop.

    CPU=1 python benchmarks/draws_alone.py

Calls ``kernels.lanes._draws`` (all rows of one step: N rows of R lanes) 500 times per run, five
runs, at N = 170 (rho = 0.17, L = 1000) and R = 112 lanes (100 replicas padded to whole vectors),
and prints the fastest run in ns per draw, then the instructions of each vector loop of the
compiled function (read from its assembly) and what numba compiled for (docs/performance.md,
items 15 and 16).
"""
import os
import re
import time

import numpy as np

from nsos import bench, vector_width  # importing nsos sets the vector width before numba loads
from nsos.kernels import lanes
from nsos.params import threshold

if __name__ == "__main__":
    bench.pin_to_cpu(int(os.environ.get("CPU", "1")))

N, R, CALLS = 170, 112, 500
pthr, qthr = threshold(0.25), threshold(0.25)


def vector_loops(asm):
    """(label, instructions) of every loop in ``asm`` that uses vector registers."""
    lines = asm.splitlines()
    out = []
    for i, line in enumerate(lines):
        m = re.match(r"^(\.LBB\d+_\d+):", line)
        if not m:
            continue
        body = []
        for nxt in lines[i + 1:]:
            if re.match(r"^\.LBB", nxt):
                break
            if nxt.strip() and not nxt.strip().startswith("."):
                body.append(nxt)
            if re.search(r"j\w+\s+" + re.escape(m.group(1)) + r"$", nxt):
                if any("mm" in b for b in body):
                    out.append((m.group(1), len(body)))
                break
    return out


def fastest_ns(fn, args, updates, runs=5):
    """ns per update of ``fn(*args)`` (``updates`` each call), the fastest of ``runs`` runs of CALLS calls."""
    fn(*args)  # compile
    best = np.inf
    for _ in range(runs):
        t = time.perf_counter()
        for _ in range(CALLS):
            fn(*args)
        best = min(best, time.perf_counter() - t)
    return best / (CALLS * updates) * 1e9


def loops_of(fn):
    """The vector loops of fn's first compiled signature, or why they cannot be read."""
    try:
        return vector_loops(fn.inspect_asm(fn.signatures[0])) or "none found (cached code: set NUMBA_CACHE_DIR to an empty folder)"
    except Exception as exc:  # inspection is unavailable for code loaded from numba's cache
        return f"assembly not available: {exc}"


if __name__ == "__main__":
    S0 = np.arange(1, R + 1, dtype=np.uint64) * np.uint64(0x9E3779B97F4A7C15)
    S1 = S0 ^ np.uint64(12345)
    FLAGS = np.zeros(N * R, np.uint8)
    ns = fastest_ns(lanes._draws, (pthr, qthr, S0, S1, FLAGS, N, np.uint64(R)), N * R)
    mask = getattr(lanes, "MASK_COMPARES", "n/a (kernels before item 16)")
    print(f"{vector_width.describe()}; AVX-512 mask compares: {mask}")
    print(f"lanes._draws alone, N={N} R={R}: {ns:.3f} ns per draw (fastest of 5 runs)")
    print("vector loops (label, instructions):", loops_of(lanes._draws))
