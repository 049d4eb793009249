"""Slow-to-start (p0, Barlovic et al. 1998): known answers.

The exact results of docs/model.md, "Slow-to-start": at p = 0 a standing vehicle starts with
probability 1 - p0, so a jam releases vehicles at time headways tau + 1/vmax (tau = 1 + a geometric
number of failures), the outflow J_out = vmax (1 - p0) / (vmax + 1 - p0), and the phase-separated
ring carries f = (1 - p0)(1 - rho); a homogeneous start at p = 0 never has a standing vehicle and
stays free, f = rho vmax, up to rho = 1/(vmax + 1).
"""

import importlib
import subprocess
import sys

import numpy as np
import pytest

from nsos import open_point
from nsos.runs.detectors import detect
from nsos.runs.detection import D_PASS
from nsos.runs.openroad import simulate_open
from nsos.point.params import ParameterError, Params

S = importlib.import_module("nsos.runs.simulation")


def _key(r):
    """Every observable of a run, NaN (S without draws) comparable."""
    return repr((r.flow, r.mean_velocity, r.success_rate, r.order_parameter, r.transient_velocity_sum, r.draws,
                 r.successes, tuple(r.lanes.values())))


@pytest.mark.parametrize("model,q", [("nsos", 0.0), ("nsos", 0.5), ("twolane", 0.0), ("twolane", 0.5)])
def test_p0_equal_to_p_is_the_model_without_it(model, q):
    base = S.simulate_batch(Params(200, 0.1, 5, 0.25, q, 400, 100, model=model), range(6), rhos=[0.1, 0.4])
    same = S.simulate_batch(Params(200, 0.1, 5, 0.25, q, 400, 100, model=model, p0=0.25), range(6), rhos=[0.1, 0.4])
    assert [_key(a) for a in base] == [_key(b) for b in same]
    other = S.simulate_batch(Params(200, 0.1, 5, 0.25, q, 400, 100, model=model, p0=0.75), range(6), rhos=[0.1, 0.4])
    assert [_key(a) for a in base] != [_key(b) for b in other]


def test_p0_equal_to_p_on_the_open_road_and_with_detectors():
    a = simulate_open(open_point(200, 5, 0.25, 0.5, 0.6, 0.8, 1000, 200), 3, sites=[50], interval=60)
    b = simulate_open(open_point(200, 5, 0.25, 0.5, 0.6, 0.8, 1000, 200, p0=0.25), 3, sites=[50], interval=60)
    assert a == b and np.array_equal(a.detectors.counts, b.detectors.counts)
    assert a.row() == b.row() and "p0" not in a.row()
    c = simulate_open(open_point(200, 5, 0.25, 0.5, 0.6, 0.8, 1000, 200, p0=0.9), 3)
    assert c.flow != a.flow and c.row()["p0"] == 0.9
    for p0 in (None, 0.25, 0.75):
        ext = {} if p0 is None else {"p0": p0}
        P = Params(300, 0.3, 5, 0.25, 0.5, 1000, 200, **ext)
        r, _ = detect(P, 4, [10], 60)
        assert _key(r) == _key(S.simulate(P, 4))


@pytest.mark.parametrize("start", ["random", "homogeneous", "jam"])
@pytest.mark.parametrize("p,q", [(1 / 64, 0.0), (1 / 64, 0.5), (0.25, 1.0), (0.0, 0.25), (0.0, 0.0)])
def test_the_structure_of_arrays_lanes_match_the_scalar_kernel(p, q, start):
    """p0 != p: every reading of a batch (which share their draws) equals its scalar run bit for bit."""
    out = S.simulate_readings(Params(150, 0.1, 5, p, q, 300, 100, p0=0.75, start=start),
                              range(5), rhos=[0.1, 0.35], rules=("headway", "gap", "ns-failure"))
    for rule, res in out.items():
        for r in res:
            s = S.simulate(Params(150, r.params.rho, 5, p, q, 300, 100, rule=rule, p0=0.75, start=start), r.seed)
            assert _key(s) == _key(r), (rule, r.params.rho, r.seed)


@pytest.mark.parametrize("vmax", [1, 2, 5])
@pytest.mark.parametrize("p0", [0.0, 0.75, 1.0])
def test_the_homogeneous_start_stays_free_at_p_0(vmax, p0):
    """No vehicle of a homogeneous start at rho <= 1/(vmax + 1) ever stands, so p0 never acts:
    every step moves every vehicle by vmax (the counters exactly)."""
    L = 600
    for N in (L // (vmax + 1), L // (2 * vmax + 2)):
        r = S.simulate(Params(L, N / L, vmax, 0.0, 0.0, 300, 100, start="homogeneous", p0=p0), 0)
        assert r.mean_velocity == vmax and r.order_parameter == 0.0


@pytest.mark.parametrize("model,q", [("nsos", 0.0), ("nsos", 0.5), ("nsos", 1.0), ("twolane", 0.5)])
def test_p0_1_from_rest_nothing_moves(model, q):
    starts = ("random", "jam") if model == "nsos" else ("random",)
    for start in starts:
        for r in S.simulate_batch(Params(100, 0.05, 5, 0.3, q, 300, 50, model=model, p0=1.0, start=start),
                                  range(4), rhos=[0.05, 0.3, 0.9]):
            assert r.flow == 0.0 and r.transient_velocity_sum == 0.0


def test_free_flow_is_exact_without_randomness():
    """p = p0 = 0 (no random number drawn, p0 set explicitly): the homogeneous start and the jam's
    deterministic release both end in free flow at rho vmax when rho <= 1/(vmax + 1)."""
    for start in ("homogeneous", "jam"):
        r = S.simulate(Params(600, 0.1, 5, 0.0, 0.0, 2000, 1000, start=start, p0=0.0), 0)
        assert r.flow == pytest.approx(0.5, abs=1e-12) and r.draws == 0


def _outflow(vmax, p0, seeds, window=(300, 1500)):
    """Vehicles per step through a detector 100 cells ahead of a jam's front (jam start, p = 0)."""
    L, rho = 4000, 0.25
    N = int(L * rho)
    a, b = window
    out = []
    for s in seeds:
        _, ser = detect(Params(L, rho, vmax, 0.0, 0.0, b, a, p0=p0, start="jam"), s, [N + 100], 50)
        out.append(ser.counts[:, 0, D_PASS:D_PASS + vmax].sum() / (b - a))
    return np.array(out)


@pytest.mark.parametrize("vmax,p0", [(5, 0.75), (3, 0.5), (1, 0.3), (5, 0.0)])
def test_the_jam_outflow_is_exact(vmax, p0):
    J = vmax * (1 - p0) / (vmax + 1 - p0)
    f = _outflow(vmax, p0, range(32))
    se = f.std(ddof=1) / np.sqrt(len(f)) if f.std() > 0 else 0.0
    assert abs(f.mean() - J) <= 4 * se + 1e-12, (f.mean(), J, se)


def test_the_jam_outflow_is_stationary():
    """Two disjoint windows of the release measure the same rate within 4σ."""
    a = _outflow(5, 0.75, range(32), (300, 900))
    b = _outflow(5, 0.75, range(32), (900, 1500))
    se = np.hypot(a.std(ddof=1), b.std(ddof=1)) / np.sqrt(32)
    assert abs(a.mean() - b.mean()) <= 4 * se


@pytest.mark.parametrize("vmax,p0,rho", [(5, 0.75, 0.3), (5, 0.75, 0.5), (3, 0.5, 0.5), (1, 0.3, 0.6)])
def test_the_phase_separated_flow(vmax, p0, rho):
    """The jam start at p = 0 above the outflow's density stays phase separated: f = (1 - p0)(1 - rho)."""
    assert rho > (1 - p0) / (vmax + 1 - p0)
    f = np.array([r.flow for r in S.simulate_batch(Params(2000, rho, vmax, 0.0, 0.0, 12000, 4000, p0=p0, start="jam"),
                                                   range(16))])
    se = f.std(ddof=1) / 4
    assert abs(f.mean() - (1 - p0) * (1 - rho)) <= 4 * se, (f.mean(), se)


def test_p0_is_named_only_where_it_differs_from_p():
    P = Params(100, 0.2, 5, 0.25, 0.0, 100, 50)
    assert "p0" not in P.columns() and P.p0 == 0.25 and Params(100, 0.2, 5, 0.25, 0.0, 100, 50, p0=0.25) == P
    Q = Params(100, 0.2, 5, 0.25, 0.0, 100, 50, p0=0.5, start="jam")
    assert Q.columns()["p0"] == 0.5 and Q.columns()["start"] == "jam"
    assert Q.stream(3) == P.stream(3)  # the same random numbers decide differently (docs/model.md)


def test_the_vdr_variant_takes_p0_from_its_config_and_owns_its_ns_curves():
    from nsos.planning.plan import Curve
    from nsos.point.variants import VARIANTS

    v = VARIANTS["vdr"]
    assert v.extensions({}) == (("p0", 0.75),) and v.extensions({"variants": {"vdr": {"p0": 0.5}}}) == (("p0", 0.5),)
    ns = Curve(Params(100, 0.2, 5, 0.25, 0.0, 100, 50), "g", (0.2,)).under("vdr", {})
    assert ns.variant == "vdr" and ns.job_point()["p0"] == 0.75 and ns.id.endswith("_g_p00.75_vdr")
    gap = Curve(Params(100, 0.2, 5, 0.25, 0.0, 100, 50), "g", (0.2,)).under("gap", {})
    assert gap.variant == "headway"  # a reading at q = 0 is the NS model: the main run's curve


@pytest.mark.parametrize("kw,msg", [({"p0": 1.5}, "p0=1.5"), ({"p0": float("nan")}, "p0=nan"), ({"p0": "0.5"}, "p0='0.5'")])
def test_a_bad_p0_is_named(kw, msg):
    with pytest.raises(ParameterError, match=msg):
        Params(100, 0.2, 5, 0.25, 0.0, 100, 50, **kw)


@pytest.mark.parametrize("args,msg", [
    (["--p0", "-0.1"], "p0=-0.1 is invalid"),
    (["--p0", "2", "--boundary", "open", "--alpha", "0.5", "--beta", "0.5", "--rho", None], "p0=2.0 is invalid"),
])
def test_the_cli_names_a_bad_p0(tmp_path, args, msg):
    out = tmp_path / "out.csv"
    argv = ["--L", "50", "--rho", "0.2", "--steps", "20", "--seeds", "0", "--out", str(out)]
    if None in args:  # the open road takes no density
        args = args[:-2]
        argv = argv[:2] + argv[4:]
    r = subprocess.run([sys.executable, "-m", "nsos", "simulate", *argv, *args], capture_output=True, text=True)
    assert r.returncode == 2 and msg in r.stderr and not out.exists()


def test_the_cli_writes_the_p0_column(tmp_path):
    out = tmp_path / "out.csv"
    r = subprocess.run([sys.executable, "-m", "nsos", "simulate", "--L", "60", "--rho", "0.2", "--p", "0", "--p0",
                        "1", "--start", "jam", "--steps", "30", "--seeds", "0-1", "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    import pandas as pd

    df = pd.read_csv(out)
    assert set(df.columns[-2:]) == {"p0", "start"} and (df.flow == 0).all() and (df.start == "jam").all()
