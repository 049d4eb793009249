"""The slow-to-start study's estimators on cases with known answers (synthetic tables, counted by
hand) and its config checks; the study itself runs in tests/test_workflow.py on the reduced config."""

import numpy as np
import pandas as pd
import pytest

from nsos.params import ParameterError
from nsos.vdr import report, study


def _branches(rhos, hom, jam, seeds=8, noise=0.0, case="NS", p0=0.75, q=0.0, rule="headway"):
    """A synthetic branches table: flow = the given curve + seed noise (the same noise for both starts)."""
    rng = np.random.default_rng(1)
    rows = []
    for i, rho in enumerate(rhos):
        for s in range(seeds):
            e = noise * rng.standard_normal()
            for start, f in (("homogeneous", hom[i]), ("jam", jam[i])):
                rows.append({"case": case, "p": 0.015625, "p0": p0, "q": q, "rule": rule, "start": start, "rho": rho,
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
    vc = {"L": 200, "vmax": 5, "p": 1 / 64, "p0": [0.75], "q": [0.5], "readings": ["headway"], "grid": ["0.04:0.2:0.04"],
          "steps": 100, "discard": 50, "seeds": 2, "sigmas": 3, "min_gap": 0.05, "bootstrap": 10,
          "lifetime": {"grid": [0.1], "steps": 100, "seeds": 2, "every": 10}}
    vc.update(kw)
    return vc


@pytest.mark.parametrize("kw,msg", [({"discard": 100}, "vdr.discard=100"), ({"grid": [0.1]}, "vdr.grid="),
                                    ({"grid": [0.1, 0.2, 0.25]}, "equally spaced"), ({"p0": [1.5]}, "p0=1.5"),
                                    ({"readings": ["bogus"]}, "rule='bogus'")])
def test_a_bad_study_config_is_named(kw, msg):
    with pytest.raises(ParameterError, match=msg):
        study.check(_vc(**kw))


def test_the_cases_are_the_controls_then_ns_and_nsos():
    cs = study.cases(_vc(p0=[0.75, 0.5], q=[0.25, 1.0], readings=["headway", "gap"]))
    assert [c["case"] for c in cs] == ["control p = 0", "NS", "NSOS", "NSOS", "NS", "NSOS", "NSOS"]
    assert cs[0]["p"] == 0 and cs[0]["p0"] == 0.75 and cs[2]["readings"] == ["headway", "gap"]
