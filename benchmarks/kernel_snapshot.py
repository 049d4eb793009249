"""Every kernel path in one fingerprint: run it before and after a change that must not move any
result, and compare the two hashes it prints (or the two .npz files it writes).

    python benchmarks/kernel_snapshot.py before.npz      # on the old checkout
    python benchmarks/kernel_snapshot.py after.npz       # on the new one: the same count and hash

2133 runs, a minute on one core: the ring's lanes (the three readings in one group) and its scalar
kernel (with the v-bar series, every reading, p0), space-time records, starts (random,
homogeneous, jam), p = q = 0, p0 != p, the two-lane road, the open road with detectors under
every reading and p0, the ring's detectors on the lanes.  Each run's table row (and detector
counts) goes in; extension parameters that are off by default (cruise) are left at their default,
so a new rule's default must give the same hash.
"""
import sys
import hashlib
import numpy as np
from nsos import Params, detect_seeds, open_point, record, run_points, simulate, simulate_open

out = {}
seeds = list(range(7))
def add(key, arr):
    out[key] = np.asarray(arr)

for model in ("nsos", "twolane"):
    for (p, q, ext) in [(0.25, 0.0, {}), (0.25, 0.5, {}), (0.0, 0.0, {}), (0.0, 0.3, {}), (0.5, 0.5, {"p0": 0.75}),
                        (0.1, 0.0, {"p0": 0.6}), (0.25, 0.25, {"start": "homogeneous"}), (0.25, 0.7, {"start": "jam", "p0": 0.5})]:
        if model == "twolane" and ext.get("start"):
            continue
        for L in (60, 400, 12000):
            rhos = [0.05, 0.15, 0.3, 0.6] if model == "nsos" else [0.1, 0.4, 0.9, 1.5]
            if L == 12000:
                rhos = rhos[1:3]
            pts = [Params(L, r, 5 if L > 60 else 3, p, q, 300, 100, 8 if model == "nsos" else 0, model=model, **ext) for r in rhos]
            rules = ["headway", "gap", "ns-failure"] if model == "nsos" else None
            res = run_points(pts, seeds, rules=rules)
            for rule, rs in res.items():
                for i, rr in enumerate(rs):
                    add(f"{model}|{p}|{q}|{ext}|{L}|{rule}|{i}", np.concatenate([np.atleast_1d(np.asarray(v, float)).ravel() for v in rr.row().values() if isinstance(v, (int, float, np.integer, np.floating))]))
# scalar replica with series
for rule in ("headway", "gap", "ns-failure"):
    P = Params(200, 0.2, 5, 0.25, 0.5, 400, 100, 5, rule, p0=0.5)
    r = simulate(P, 3, series_every=7)
    add(f"run|{rule}", np.concatenate([r.vbar, [v for v in r.row().values() if isinstance(v, (int, float))]]))
    rec = record(Params(100, 0.3, 5, 0.25, 0.6, 50, 0, rule=rule, p0=0.5), 11)
    add(f"rec|{rule}", np.concatenate([np.asarray(a, float).ravel() for a in (rec.x, rec.v)]))
# open road
for (p, q, a, b, ext) in [(0.25, 0.0, 0.6, 0.7, {}), (0.25, 0.5, 0.8, 0.9, {}), (0.3, 0.5, 0.5, 0.4, {"p0": 0.7})]:
    for rule in ("headway", "gap", "ns-failure"):
        P = open_point(200, 5, p, q, a, b, 600, 200, rule, **ext)
        r = simulate_open(P, 5, sites=[20, 100], interval=30)
        add(f"open|{p}|{q}|{ext}|{rule}", np.array([v for v in r.row().values() if isinstance(v, (int, float))], float))
# detectors
for rule in ("headway", "gap", "ns-failure"):
    for ext in ({}, {"p0": 0.6}):
        res = detect_seeds(Params(300, 0.2, 5, 0.25, 0.5, 500, 200, rule=rule, **ext), [1, 2, 3], [10, 150], 20)
        for i, (r, ds) in enumerate(res):
            add(f"det|{rule}|{ext}|{i}", np.concatenate([np.asarray(ds.counts, float).ravel(), [v for v in r.row().values() if isinstance(v, (int, float))]]))
np.savez(sys.argv[1], **out)
h = hashlib.sha256()
for k in sorted(out):
    h.update(k.encode()); h.update(np.ascontiguousarray(out[k]).tobytes())
print(len(out), h.hexdigest())
