"""Paired A/B timing of two versions of the SoA kernels in one process, robust to the VM's drift.

    old=$(mktemp -d) && git archive REV src/nsos/kernels | tar -x -C "$old"
    CPU=1 STEPS=2000 python benchmarks/ab_kernels.py "$old"/src/nsos/kernels src/nsos/kernels [NAME q p]

Both folders are copied as packages `ka` and `kb` into a temporary folder of this run (removed at
the end, as is its numba cache unless NUMBA_CACHE_DIR is set); run_group of each is called alternately, 15
times per point (L = 1000, vmax = 5, 100 lanes, rho = 0.1, 0.17, 0.5), and the median of the
paired time ratios B/A is printed with both minima and whether the counters agree bit for bit.
RMAX=150 (G_EVERY=10 by default) times the runs with g(r), as the workflow samples it.
READINGS=1,2 times run_readings instead, the readings (indices into nsos.point.readings.READINGS) of a variants
job in one group.  SITES=0,250,500,750 times run_detected instead (loop detectors at those cells,
one-minute intervals, as the follow-up study's ring); RHOS=0.03,0.1 sets the densities.
MODEL=twolane times the two-lane road's run_batch instead (the lanes' replicas as its replicas, one
thread; RHOS are vehicles per road length), MODEL=open the open road's run (one replica per call,
alpha = beta = 0.5 unless ALPHA, BETA are set; RHOS ignored).
"""
import sys, os, time, shutil, importlib, inspect, statistics, tempfile, atexit
import numpy as np
os.sched_setaffinity(0, {int(os.environ.get("CPU", "1"))})
A, B = sys.argv[1], sys.argv[2]
root = tempfile.mkdtemp(prefix="nsos_ab_")  # a folder of this run: two runs never share one
atexit.register(shutil.rmtree, root, ignore_errors=True)
for name, src in (("ka", A), ("kb", B)):
    shutil.copytree(src, f"{root}/{name}", ignore=shutil.ignore_patterns("__pycache__"))
sys.path.insert(0, root)
os.environ.setdefault("NUMBA_CACHE_DIR", os.path.join(root, "numba_cache"))
from nsos import vector_width  # noqa: E402  (before ka/kb import numba: the production vector width)
print(vector_width.describe())
print(f"A = {A}\nB = {B}")
ka = importlib.import_module("ka"); kb = importlib.import_module("kb")
for _pkg in ("ka", "kb"):
    for _m in ("lanes", "twolane", "openroad"):
        importlib.import_module(f"{_pkg}.{_m}")
import numba; numba.set_num_threads(1)
from nsos.point.params import kernel_point, stream_state, threshold
from nsos.point.params import n_vehicles
steps = int(os.environ.get("STEPS", "1000")); L = 1000; lanes = 100
readings = np.array([int(k) for k in os.environ["READINGS"].split(",")], np.int64) if os.environ.get("READINGS") else None
K = 1 if readings is None else len(readings)
rmax = int(os.environ.get("RMAX", "0")); g_every = int(os.environ.get("G_EVERY", "10"))  # RMAX=150: with g(r)
sites = np.array([int(x) for x in os.environ["SITES"].split(",")], np.int64) if os.environ.get("SITES") else None
rhos = [float(x) for x in os.environ.get("RHOS", "0.1,0.17,0.5").split(",")]
cases = [("NS", 0.0, 0.25), ("NSOS", 0.25, 0.25)] if len(sys.argv) < 4 else [(sys.argv[3], float(sys.argv[4]), float(sys.argv[5]))]
model = os.environ.get("MODEL", "ring")
alpha, beta = float(os.environ.get("ALPHA", "0.5")), float(os.environ.get("BETA", "0.5"))
if model == "open":
    rhos = [None]


def point_args(fn, p, q, alpha=0.0, beta=0.0):
    """vmax and the point as this version's kernel ``fn`` takes them: the record alone (vmax in
    it), vmax and the record, or (older kernels) vmax and the thresholds of p and q."""
    params = inspect.signature(getattr(fn, "py_func", fn)).parameters
    if "vmax" not in params:
        return (kernel_point(5, p, q, alpha, beta),)
    if "kp" in params:
        return (5, kernel_point(5, p, q, alpha, beta))
    return (5, threshold(p), threshold(q))


for name, q, p in cases:
    for rho in rhos:
        N = n_vehicles(L, rho) if rho is not None else L // 5
        st = [stream_state(L, N, 5, p, q, s) for s in range(lanes)]
        s0 = np.array([a for a, _ in st], np.uint64); s1 = np.array([b for _, b in st], np.uint64)
        res = {}
        tt = {"a": [], "b": []}
        for k in range(15):
            for key, mod in (("a", ka), ("b", kb)):
                c = np.zeros((K, lanes, mod.N_COUNTERS), np.int64); g = np.zeros((K, lanes, rmax + 1), np.int64)
                t = time.perf_counter()
                if model == "twolane":
                    c = np.zeros((lanes, mod.twolane.N_COUNTERS_TWOLANE), np.int64)
                    mod.twolane.run_batch(L, np.full(lanes, N, np.int64), *point_args(mod.twolane.run_batch, p, q),
                                          steps, steps // 2, s0, s1, c)
                elif model == "open":
                    c = np.zeros((lanes, mod.openroad.N_COUNTERS), np.int64)
                    empty = np.zeros((0, 0, 7), np.int64)
                    for r in range(lanes):
                        mod.openroad.run(L, *point_args(mod.openroad.run, p, q, alpha, beta), 0, steps, steps // 2, s0[r], s1[r],
                                         c[r], np.full(L, -1, np.int64), 1, empty)
                elif sites is not None:
                    nint = (steps - steps // 2) // 60
                    d = np.zeros((1, lanes, nint, len(sites), mod.counters.D_PASS + 5), np.int64)
                    mod.lanes.run_detected(L, N, *point_args(mod.run_group, p, q), 0, steps, steps // 2, s0, s1, sites, 60,
                                           c, d)
                    g = d
                elif readings is None:
                    mod.run_group(L, N, *point_args(mod.run_group, p, q), 0, steps, steps // 2, s0, s1, rmax, g_every, c[0],
                                  g[0])
                else:
                    mod.run_readings(L, N, *point_args(mod.run_group, p, q), readings, steps, steps // 2, s0, s1, rmax,
                                     g_every, c, g)
                tt[key].append(time.perf_counter() - t)
                res[key] = (c.copy(), g.copy())
        same = all(np.array_equal(x, y) for x, y in zip(res["a"], res["b"]))
        ratios = [b / a for a, b in zip(tt["a"][1:], tt["b"][1:])]
        f = 1e9 / (N * steps * lanes)
        print(f"{name} rho={rho}: A {min(tt['a'])*f:.3f} B {min(tt['b'])*f:.3f} ns (min); B/A median {statistics.median(ratios):.3f}; identical={same}", flush=True)
