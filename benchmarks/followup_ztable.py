"""The follow-up study's report of two runs compared: every point of its JSON (ring points,
exact-current calibration, phase boundaries) in units of σ, and the verdicts that moved
(nsos.analysis.zscores).

    python benchmarks/followup_ztable.py OLD NEW [--nested N_OLD,N_NEW]

OLD and NEW are followup.json files (docs/followup/followup.json, results/followup/followup.json).
With --nested the old ring run's seeds are the first N_OLD of the new one's N_NEW (more seeds on
the same streams): its ring points are z-scored with the nested variance (nsos.analysis.zscores); the
calibration and phase parts, whose seeds did not change, must then agree exactly or within the
independent-runs z.  Prints a markdown table per part (points, exact and equal, exact and
differing, mean, sd and largest |z|, share beyond 3σ), then every verdict that changed with the
new report's reason.  Exits 2
on bad arguments.
"""

import json
import sys

import pandas as pd

from nsos.analysis import zscores


def ring(doc):
    d = pd.DataFrame(doc["ring_points"])
    return d[["case", "p", "q", "rho", "seeds", "flow", "flow_se", "cc", "cc_se", "stopped", "stopped_se"]]


def calibration(doc):
    d = pd.DataFrame(doc["calibration"]).rename(columns={"se": "flow_se"})
    d["L"] = d["how"]  # the row's system size or its 1/L extrapolation: part of the point's key
    return d[["rule", "q", "alpha", "beta", "L", "flow", "flow_se"]]


def boundaries(doc):
    d = pd.DataFrame(doc["boundaries"])
    return d[[c for c in d.columns if c in ("q", "alpha") or c.startswith(("beta_c", "beta_star", "alpha_c"))]]


def verdicts(doc):
    out = {}
    for section, items in [*doc["sections"].items(), ("sensitivity", doc["sensitivity"])]:
        for c in items:
            out[(section, c["question"], c.get("density", ""))] = (c["verdict"], c["value"], c["reason"])
    return out


def row(name, s):
    def f(x, fmt):
        return "—" if x != x else format(x, fmt)

    return (f"| {name} | {s.count} | {s.exact} | {s.differing} | {f(s.mean, '+.3f')} | {f(s.sd, '.3f')} | "
            f"{f(s.max_abs, '.2f')} | {f(100 * s.beyond, '.2f')} % |")


def main(argv):
    nested = None
    if "--nested" in argv:
        i = argv.index("--nested")
        try:
            nested = tuple(int(x) for x in argv[i + 1].split(","))
        except (IndexError, ValueError):
            nested = ()
        if len(nested) != 2 or not 1 <= nested[0] < nested[1]:
            print(f"--nested {' '.join(argv[i + 1:i + 2])!r} is invalid: N_OLD,N_NEW with 1 <= N_OLD < N_NEW",
                  file=sys.stderr)
            return 2
        argv = argv[:i] + argv[i + 2:]
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[3].strip(), file=sys.stderr)
        return 2
    old, new = (json.load(open(p)) for p in argv)
    print(f"new ({argv[1]}) against old ({argv[0]})" + (f"; ring points nested: the old run's {nested[0]} seeds "
          f"are the first of the new run's {nested[1]}" if nested else "") + "\n")
    print("| part | points | exact, equal | exact, differing | mean z | sd z | max abs z | beyond 3σ |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for name, table, nest in (("ring points", ring, nested), ("calibration", calibration, None),
                              ("phase boundaries", boundaries, None)):
        z = zscores.table_zscores(table(old), table(new), nested=nest)
        print(row(name, zscores.summarize(z)))
    a, b = verdicts(old), verdicts(new)
    moved = [(k, a.get(k), b.get(k)) for k in sorted(set(a) | set(b)) if (a.get(k) or (None,))[0] != (b.get(k) or (None,))[0]]
    print(f"\n{len(moved)} of {len(b)} verdicts moved:\n")
    for (section, question, density), va, vb in moved:
        print(f"- {section}{f' ({density})' if density else ''}: {question}: **{va[0] if va else '—'}** "
              f"({va[1] if va else ''}) -> **{vb[0] if vb else '—'}** ({vb[1] if vb else ''}); "
              f"{vb[2] if vb else 'no longer asked'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
