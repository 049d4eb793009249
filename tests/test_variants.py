"""The claims table across readings of rule 2(II) (results/variants.md), from synthetic claims.json
documents, and the readings' plans."""

from nsos.point import config as nsconfig
from nsos.planning import plan
from nsos import report
from nsos.drawing.figures import FIGURES


def _claims(reading, verdicts, fmax_q1):
    claims = [{"id": n, "text": f"claim {n}", "figure": "3", "paper": "x", "value": f"value {n} = {n / 10:g}; more",
               "verdict": v, "kind": report.kind_of(v), "reason": "", "criterion": "note", "data": {}}
              for n, v in verdicts.items()]
    flows = [{"p": p, "fmax_q0": 0.5, "fmax": fmax_q1, "rho_fmax": 0.1, "f_half": 1.2, "q": 1.0} for p in (0.0, 0.25)]
    claims.append({"id": 4, "text": "claim 4", "figure": "3", "paper": "x", "value": "v", "verdict": "partly",
                   "kind": "partly", "reason": "r", "criterion": "c", "data": {"largest_q_flows": flows}})
    return {"reading": reading, "summary": "Summary: x", "claims": claims}


def test_variants_markdown():
    docs = {r: _claims(r, {1: v, 2: "not reproduced"}, f)
            for r, v, f in (("headway", "reproduced", 0.9), ("gap", "partly", 0.7),
                            ("ns-failure", "unresolved at 40 seeds", 0.6))}
    md = report.variants_markdown(docs)
    assert "| # | claim | headway | gap | ns-failure |" in md
    assert "| 1 | claim 1 | **reproduced** — value 1 = 0.1 | **partly** — value 1 = 0.1 | " \
           "**unresolved at 40 seeds** — value 1 = 0.1 |" in md
    assert "ns-failure: 0 reproduced, 1 partly, 1 not reproduced, 1 unresolved" in md
    # the flows at the largest q per reading and p, from claim 4's data
    assert "| gap | 0.25 | 0.5000 | 0.7000 (q = 1) | 0.1 | 1.2000 |" in md


def test_every_reading_has_its_curves_and_q0_is_shared():
    cfg = nsconfig.load("config/ci.yaml", base="")
    main = plan.build(cfg, FIGURES)
    gap = plan.build(cfg, FIGURES, rule="gap")
    assert all(c.rule == "headway" for c in main.curves.values())
    shared = set(main.curves) & set(gap.curves)
    assert shared == {i for i, c in main.curves.items() if c.q == 0}
    assert all(i.endswith("_gap") for i in set(gap.curves) - shared)
