"""Every table of two main runs compared point by point in units of their combined σ, and the
report's verdicts of both (the performance issue's check of new random streams; nsos.analysis.zscores).

    python benchmarks/ztable.py OLD NEW        e.g.  python benchmarks/ztable.py docs results

OLD and NEW are a run's results/ or a published docs/ tree: their tables are DIR/tables/*.csv or
DIR/results/tables/*.csv, their verdicts DIR/claims.json.  Prints a markdown table: per table the
z-scored points, the exact ones (both errors 0) that agree and that differ, and the z's mean,
standard deviation, largest |z| and share beyond 3σ (N(0, 1): 0, 1, about 3-4 for a few thousand
draws, 0.27 %); then the verdicts that changed.  Exits 1 when a table is missing from NEW or an
exact point differs, 2 on bad arguments.
"""

import glob
import json
import os
import sys

import pandas as pd

from nsos.analysis import zscores


def tables_dir(root):
    for d in (os.path.join(root, "tables"), os.path.join(root, "results", "tables")):
        if os.path.isdir(d):
            return d
    return None


def row(name, s):
    def f(x, fmt):
        return "—" if x != x else format(x, fmt)  # NaN: nothing to score

    return (f"| {name} | {s.count} | {s.exact} | {s.differing} | {f(s.mean, '+.3f')} | {f(s.sd, '.3f')} | "
            f"{f(s.max_abs, '.2f')} | {f(100 * s.beyond, '.2f')} % |")


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    old_root, new_root = argv
    old_dir, new_dir = tables_dir(old_root), tables_dir(new_root)
    for root, d in ((old_root, old_dir), (new_root, new_dir)):
        if d is None:
            print(f"{root!r} is invalid: it has no tables/ or results/tables/", file=sys.stderr)
            return 2
    print(f"new ({new_root}) against old ({old_root}): z = (new - old) / sqrt(se_old^2 + se_new^2) per point "
          "and value\n")
    print("| table | points | exact, equal | exact, differing | mean z | sd z | max abs z | beyond 3σ |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    parts, bad = [], 0
    for path in sorted(glob.glob(os.path.join(old_dir, "*.csv"))):
        name = os.path.basename(path)
        other = os.path.join(new_dir, name)
        if not os.path.exists(other):
            print(f"| {name} | missing from {new_root} | | | | | | |")
            bad += 1
            continue
        z = zscores.table_zscores(pd.read_csv(path), pd.read_csv(other))
        if z.empty:
            continue  # no value with a standard error (the space-time table)
        s = zscores.summarize(z)
        bad += s.differing
        parts.append(z)
        print(row(name[:-4], s))
    if parts:
        s = zscores.summarize(pd.concat(parts, ignore_index=True))
        print(row("**all**", s))
        print(f"\n(n independent N(0, 1) draws: mean 0 ± {s.mean_error:.3f}, sd 1 ± {s.sd_error:.3f}; the points of "
              "a table share runs, so their scatter is wider)")
    claims = [os.path.join(r, "claims.json") for r in (old_root, new_root)]
    if all(os.path.exists(c) for c in claims):
        old, new = (json.load(open(c)) for c in claims)
        changes = zscores.verdict_changes(old, new)
        print(f"\nverdicts: {old['summary']} -> {new['summary']}")
        for k, a, b in changes:
            print(f"  claim {k}: {a} -> {b}")
        if not changes:
            print("  every verdict unchanged")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
