"""The claims table across readings of rule 2(II) (results/variants.md), from synthetic reports."""

import pandas as pd

from nsos import plan, report


def _report(verdicts):
    rows = [f"| {n} | claim {n} | 3 | x | value {n} = {n / 10:g}; more | **{v}** | note |" for n, v in verdicts.items()]
    return "\n".join(["# r", "", "| # | claim | figure | paper | reproduced | verdict | criterion / note |",
                      "| --- | --- | --- | --- | --- | --- | --- |", *rows, "", "Summary: x", ""])


def _fig3(fmax_q1):
    rows = []
    for p in (0.0, 0.25):
        for q in (0.0, 1.0):
            for rho in (0.1, 0.5):
                f = {0.0: 0.5, 1.0: fmax_q1}[q] if rho == 0.1 else 0.2 + q
                rows.append({"p": p, "q": q, "rho": rho, "flow_mean": f})
    return pd.DataFrame(rows)


def test_variants_markdown(tmp_path):
    paths = {}
    for rule, v in (("headway", "reproduced"), ("gap", "partly"), ("ns-failure", "unresolved at 40 seeds")):
        paths[rule] = tmp_path / f"{rule}.md"
        paths[rule].write_text(_report({1: v, 2: "not reproduced"}))
    flows = {r: _fig3(f) for r, f in (("headway", 0.9), ("gap", 0.7), ("ns-failure", 0.6))}
    md = report.variants_markdown(paths, flows)
    assert "| # | claim | headway | gap | ns-failure |" in md
    assert "| 1 | claim 1 | **reproduced** — value 1 = 0.1 | **partly** — value 1 = 0.1 | " \
           "**unresolved at 40 seeds** — value 1 = 0.1 |" in md
    assert "ns-failure: 0 reproduced, 0 partly, 1 not reproduced, 1 unresolved" in md
    # f_max at q = 1 per reading and p; f at rho = 0.5
    assert "| gap | 0.25 | 0.5000 | 1.2000 (q = 1) | 0.5 | 1.2000 |" in md


def test_every_reading_has_its_curves_and_q0_is_shared():
    import yaml

    cfg = yaml.safe_load(open("config/ci.yaml"))
    main = plan.build(cfg)
    gap = plan.build({**cfg, "rule": "gap"})
    assert all(c.rule == "headway" for c in main.curves.values())
    shared = set(main.curves) & set(gap.curves)
    assert shared == {i for i, c in main.curves.items() if c.q == 0}
    assert all(i.endswith("_gap") for i in set(gap.curves) - shared)
