"""The slow-to-start study's estimators on cases with known answers (synthetic tables, counted by
hand) and its config checks; the study itself runs in tests/test_workflow.py on the reduced config."""

import numpy as np
import pandas as pd
import pytest

from nsos.point.params import ParameterError
from nsos.studies.vdr import report, study


def _branches(rhos, hom, jam, seeds=8, noise=0.0, case="NS", p0=0.75, q=0.0, rule="headway", L=1000):
    """A synthetic branches table: flow = the given curve + seed noise (the same noise for both starts)."""
    rng = np.random.default_rng(1)
    rows = []
    for i, rho in enumerate(rhos):
        for s in range(seeds):
            e = noise * rng.standard_normal()
            for start, f in (("homogeneous", hom[i]), ("jam", jam[i])):
                rows.append({"case": case, "L": L, "p": 0.015625, "p0": p0, "q": q, "rule": rule, "start": start, "rho": rho,
                             "seed": s, "flow": f + e + noise * rng.standard_normal()})
    return pd.DataFrame(rows)


def test_the_window_is_the_densities_where_the_branches_differ():
    rhos = np.round(np.arange(0.02, 0.31, 0.02), 2)
    hom = 5 * rhos
    jam = np.where((rhos > 0.05) & (rhos < 0.17), 0.25 * (1 - rhos), hom)  # two branches on 0.06 .. 0.16
    w = report.windows(_branches(rhos, hom, jam, noise=1e-3), 3, 0.05, 50, 0.02).iloc[0]
    assert (w["rho_lo"], w["rho_hi"]) == (0.06, 0.16) and w["width"] == pytest.approx(6 * 0.02)
    assert w["rho_lo_se"] == 0 and w["width_se"] == 0  # far above 3σ at every seed resample
    assert w["fmax_hom"] == pytest.approx(1.5, abs=0.01) and w["rho_fmax_hom"] == 0.3


def test_a_difference_below_min_gap_or_within_sigma_is_no_window():
    rhos = np.round(np.arange(0.02, 0.31, 0.02), 2)
    hom = 5 * rhos
    tiny = report.windows(_branches(rhos, hom, hom - 1e-3), 3, 0.05, 20, 0.02).iloc[0]  # 3σ-significant, 0.1 %
    assert tiny["width"] == 0 and np.isnan(tiny["rho_lo"])
    noisy = report.windows(_branches(rhos, hom, hom - 0.02, noise=0.2), 3, 0.0, 20, 0.02).iloc[0]
    assert noisy["width"] <= 0.02  # 0.02 against a σ of about 0.1: at most a chance density


def test_breakdown_time_by_hand():
    v = np.array([5.0, 4.98, 4.99, 4.2, 3.9, 2.0])
    assert study.breakdown_time(v, 10) == 40
    assert study.breakdown_time(np.full(6, 4.99), 10) == -1
    assert study.breakdown_time(np.array([4.0, 3.0, 2.9]), 10) == 20  # a drop of exactly 1 is not yet a jam



def test_lifetime_quartiles_count_survivors_as_longer_than_the_run():
    d = pd.DataFrame({"p": 0.1, "p0": 0.75, "q": 0.0, "rho": 0.1, "seed": range(4), "steps": 1000,
                      "breakdown": [100, 200, -1, -1]})
    s = report.lifetime_summary(d).iloc[0]
    assert s["broken"] == 2 and s["t25"] == pytest.approx(175) and np.isnan(s["t50"])


def _vc(**kw):
    vc = {"L": [200, 400], "seeds": [2, 2], "nsos_L": [200], "vmax": 5, "p": 1 / 64, "p0": [0.75], "q": [0.5],
          "readings": ["headway"], "grid": ["0.04:0.2:0.04"], "steps": 100, "discard": 50, "sigmas": 3,
          "min_gap": 0.05, "bootstrap": 10, "lifetime": {"grid": [0.1], "steps": 100, "seeds": 2, "every": 10},
          "outflow": {"N": 40, "seeds": 2, "detector": 20, "skip": 5}}
    vc.update(kw)
    return vc


@pytest.mark.parametrize("kw,msg", [({"discard": 100}, "vdr.discard=100"), ({"grid": [0.1]}, "vdr.grid="),
                                    ({"grid": [0.1, 0.2, 0.25]}, "equally spaced"), ({"p0": [1.5]}, "p0=1.5"),
                                    ({"readings": ["bogus"]}, "rule='bogus'"), ({"seeds": [2]}, r"vdr.seeds=\[2\]"),
                                    ({"L": [400, 200]}, r"vdr.L=\[400, 200\]"), ({"nsos_L": [300]}, "vdr.nsos_L="),
                                    ({"outflow": {"N": 1, "seeds": 2, "detector": 20, "skip": 0}}, "vdr.outflow: N=1"),
                                    ({"outflow": {"N": 40, "seeds": 2, "detector": 0, "skip": 5}},
                                     "vdr.outflow: detector=0")])
def test_a_bad_study_config_is_named(kw, msg):
    with pytest.raises(ParameterError, match=msg):
        study.check(_vc(**kw))


def test_the_cases_are_the_controls_then_ns_and_nsos():
    vc = _vc(p0=[0.75, 0.5], q=[0.25, 1.0], readings=["headway", "gap"])
    cs = study.cases(vc)
    assert [c["case"] for c in cs] == ["control p = 0", "NS", "NSOS", "NSOS", "NS", "NSOS", "NSOS"]
    assert cs[0]["p"] == 0 and cs[0]["p0"] == 0.75 and cs[2]["readings"] == ["headway", "gap"]
    assert [c["case"] for c in study.cases(vc, 400)] == ["control p = 0", "NS", "NS"]  # NSOS on nsos_L only
    assert study.cases(vc, 200) == cs


def test_the_parts_are_a_branches_table_per_ring_then_outflow_and_lifetimes():
    vc = _vc()
    vc = _vc(p0=[0.75, 0.5])
    names = ["branches_L200_p0_0_75", "branches_L200_p0_0_5", "branches_L400_p0_0_75", "branches_L400_p0_0_5"]
    assert study.parts(vc) == {**{n: (n,) for n in names}, "outflow": ("outflow",), "lifetimes": ("lifetimes",)}
    assert study.branch_parts(vc)["branches_L400_p0_0_5"] == (400, 0.5)
    assert [c["case"] for c in study.cases(vc, 200, 0.5)] == ["NS", "NSOS"]  # the control goes with p0 = 0.75
    a, b = pd.DataFrame({"L": [200], "x": [1]}), pd.DataFrame({"L": [400], "x": [2]})
    g = study.gather({"branches_L400_p0_0_75": b, "branches_L200_p0_0_75": a, "outflow": a})
    assert set(g) == {"branches", "outflow"} and list(g["branches"]["L"]) == [200, 400]
    with pytest.raises(ValueError, match="part='branches'"):
        study.run_part(vc, "branches")


def test_the_longest_parts_start_first():
    """NSOS rings before the lifetimes before the NS-only rings, the outflow last; among the rings by
    vehicle-updates times readings (the control adds to the first p0's part)."""
    vc = _vc(p0=[0.75, 0.5], nsos_L=[400], seeds=[2, 2])
    order = sorted(study.parts(vc), key=lambda part: -study.part_priority(vc, part))
    assert order == ["branches_L400_p0_0_75", "branches_L400_p0_0_5", "lifetimes", "branches_L200_p0_0_75",
                     "branches_L200_p0_0_5", "outflow"]
    assert sorted(study.part_priority(vc, part) for part in study.parts(vc)) == list(range(1, 7))


def _outflow(p0=0.75, j=0.24, se=0.002, case="NS", q=0.0, rule="headway", vmax=5, p=0.015625):
    return {"case": case, "N": 400, "L": 10000, "vmax": vmax, "p": p if case != "control p = 0" else 0.0, "p0": p0,
            "q": q, "rule": rule, "steps": 2000, "detector": 100, "skip": 10, "seeds": 64, "vehicles": 380,
            "j_out": j, "j_out_se": se, "rho_out": j / (vmax - p), "rho_out_se": se / (vmax - p)}


def test_the_infinite_roads_window_starts_at_the_outflows_density():
    """Synthetic rings whose lower edge falls towards rho_out = 0.05 with L: the largest ring's edge
    within a grid step above it is reproduced; an edge far above it but falling is partly; rising
    or absent is not reproduced.  The upper edge's trend is reported."""
    rhos = np.round(np.arange(0.02, 0.301, 0.01), 2)
    hom = np.minimum(5 * rhos, 0.75)

    def ring(L, lo, hi):
        jam = np.where((rhos >= lo - 1e-9) & (rhos <= hi + 1e-9), 0.24 * (1 - rhos), hom)
        return _branches(rhos, hom, jam, noise=1e-3, L=L)

    vc = {"vmax": 5, "sigmas": 3, "grid": ["0.02:0.30:0.01"], "L": [1000, 8000], "nsos_L": [1000],
          "steps": 20000, "discard": 10000}
    life = pd.DataFrame(columns=["p", "p0", "q", "rho", "seeds", "broken", "steps", "t25", "t50", "t75"])
    out = pd.DataFrame([_outflow(j=0.05 * (5 - 0.015625))])  # rho_out = 0.05 exactly
    for lo_big, want in ((0.06, report.REPRODUCED), (0.09, report.PARTLY), (0.13, report.NOT_REPRODUCED)):
        br = pd.concat([ring(1000, 0.12, 0.16), ring(8000, lo_big, 0.14)])
        win = report.windows(br, 3, 0.05, 20, 0.01)
        (v,) = report.verdicts(win, life, vc, br, out)["road"]
        assert v["verdict"] == want, v["reason"]
        assert v["rho_hi_by_L"] == {1000: 0.16, 8000: 0.14} and "falls from 0.160 to 0.140" in v["reason"]


@pytest.mark.parametrize("j,want", [(0.30, "reproduced"), (0.20, "not reproduced"), (0.2405, "not reproduced"),
                                    (0.245, "unresolved")])
def test_the_outflow_verdict_against_ns(j, want):
    """Overtaking raises (> 3σ), lowers (< -3σ), leaves (within 3σ, 3σ below 1 % of NS's) or leaves
    undecided a jam's outflow; the NS row is the reference at the same p0."""
    se = 0.0003 if j == 0.2405 else 0.002
    ns = _outflow(j=0.24, se=se)
    out = pd.DataFrame([ns, _outflow(j=j, se=se, case="NSOS", q=0.5)])
    vc = {"vmax": 5, "sigmas": 3, "grid": ["0.02:0.30:0.01"], "L": [1000], "nsos_L": [1000], "steps": 2, "discard": 1}
    empty = pd.DataFrame(columns=["case", "L", "p", "p0", "q", "rule"])
    life = pd.DataFrame(columns=["p", "p0", "q", "rho", "seeds", "broken", "steps", "t25", "t50", "t75"])
    (v,) = report.verdicts(empty, life, vc, pd.DataFrame(columns=["case"]), out)["outflow"]
    assert v["verdict"] == want, v["reason"]
