"""512- against 256-bit code, run at the same time, one process per core (the width is fixed per process).

    .venv/bin/python benchmarks/ab_width.py [ROUNDS [SECONDS]]     (default 6 rounds of 30 s)

Each round starts two workers at once: one with nsos.vector_width's 512-bit vectors, one with
NSOS_VECTOR_BITS=256 (LLVM's default width), each pinned to its own core, the cores swapped every
round, so that a drift of the VM in time hits both alike.  Each worker times NSOS and NS (rho =
0.17, q = 0.25 / 0, 100 lanes, 1000 steps) and the two readings of a variants job together (q =
0.5) for SECONDS, and the round prints the medians (ns per vehicle-update; for the readings per
seed-update, both readings together) and their ratio 512/256.
Two jobs at a time is also how `snakemake -j2` runs them.
"""

import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

CASES = ("NSOS", "NS", "readings")
STEPS = 1000


def worker(cpu: int, seconds: float, out: str) -> None:
    from nsos import bench, vector_width  # importing nsos sets the vector width before numba loads
    import numba

    bench.pin_to_cpu(cpu)
    numba.set_num_threads(1)
    calls = {"NSOS": bench.group_call(0.17, 0.25, STEPS)[:2], "NS": bench.group_call(0.17, 0.0, STEPS)[:2],
             "readings": bench.readings_call(0.17, 0.5, STEPS, (1, 2))}
    for fn, _ in calls.values():
        fn()  # compile and warm
    Path(out + ".ready").touch()
    while not os.path.exists(out + ".go"):
        time.sleep(0.01)
    times = {name: [] for name in calls}
    end = time.time() + seconds
    while time.time() < end:
        for name, (fn, N) in calls.items():
            t = time.perf_counter()
            fn()
            times[name].append((time.perf_counter() - t) / (N * bench.LANES * STEPS) * 1e9)
    json.dump({"width": vector_width.describe(), "times": times}, open(out, "w"))


def main(rounds: int, seconds: float) -> None:
    root = Path(__file__).resolve().parent.parent
    env = dict(os.environ, PYTHONPATH=str(root / "src"))
    env.pop("NUMBA_CPU_FEATURES", None)
    tmp = tempfile.mkdtemp(prefix="ab_width_")
    print(f"{rounds} rounds of {seconds:.0f} s; ns per vehicle-update, medians; ratio = 512-bit / 256-bit", flush=True)
    for k in range(rounds):
        cpus = {"512": k % 2, "256": 1 - k % 2}
        outs, procs = {}, []
        for width, cpu in cpus.items():
            outs[width] = f"{tmp}/r{k}.{width}"
            wenv = dict(env, NUMBA_CACHE_DIR=f"{tmp}/numba_{width}")
            if width == "256":
                wenv["NSOS_VECTOR_BITS"] = "256"
            procs.append(subprocess.Popen([sys.executable, __file__, "--worker", str(cpu), str(seconds),
                                           outs[width]], env=wenv))
        while not all(os.path.exists(o + ".ready") for o in outs.values()):
            if any(p.poll() not in (None, 0) for p in procs):
                sys.exit("a worker failed")
            time.sleep(0.05)
        for o in outs.values():
            Path(o + ".go").touch()
        for p in procs:
            if p.wait() != 0:
                sys.exit("a worker failed")
        res = {w: json.load(open(o))["times"] for w, o in outs.items()}
        cols = []
        for name in CASES:
            a, b = statistics.median(res["512"][name]), statistics.median(res["256"][name])
            cols.append(f"{name} {a:.2f} / {b:.2f} = {a / b:.2f}")
        print(f"round {k + 1} (512-bit on cpu {cpus['512']}): " + " | ".join(cols), flush=True)


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        worker(int(sys.argv[2]), float(sys.argv[3]), sys.argv[4])
    else:
        main(int(sys.argv[1]) if len(sys.argv) > 1 else 6, float(sys.argv[2]) if len(sys.argv) > 2 else 30)
