"""Fig. 2's table: the space-time record of one small ring, one row per (t, vehicle)."""

import pandas as pd

import nsos
from nsos.io import write_csv

sm = snakemake  # noqa: F821 (snakemake injects it)
s = sm.params.spec
rec = nsos.record(s["L"], s["rho"], s["vmax"], s["p"], s["q"], s["discard"] + s["steps"], s["seed"])
rows = []
for t in range(s["discard"] + 1 if s["discard"] else 0, rec.x.shape[0]):
    for j in range(rec.x.shape[1]):
        rows.append({"t": t - s["discard"], "slot": j, "x": int(rec.x[t, j]), "v": int(rec.v[t, j]),
                     "overtaker": bool(rec.overtaker[t, j]), "success": bool(rec.success[t, j])})
df = pd.DataFrame(rows)
for k in ("L", "rho", "vmax", "p", "q", "seed", "discard"):
    df[k] = s[k]
write_csv(df, sm.output.table)
with open(sm.log[0], "w") as log:
    print(f"{len(df)} rows; {int(df.overtaker.sum())} overtakers, {int(df.success.sum())} successes", file=log)
