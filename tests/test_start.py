"""The start configurations (``start``, docs/model.md "Slow-to-start and start configurations") and the
extension parameters' plumbing: counted by hand, free flow exact, the fast lanes equal to the
scalar kernel, named only where set, bad values named."""

import importlib
import subprocess
import sys

import pandas as pd
import pytest

from nsos import open_point
from nsos.point.params import EXTENSIONS, ParameterError, Params, kernel_point
from nsos.planning.plan import Curve

S = importlib.import_module("nsos.runs.simulation")


def _key(r):
    """Every observable of a run, NaN (S without draws) comparable."""
    return repr((r.flow, r.mean_velocity, r.success_rate, r.order_parameter, r.transient_velocity_sum, r.draws,
                 r.successes, tuple(r.lanes.values())))


def test_start_configurations_by_hand():
    """L = 10, N = 3: homogeneous x = 0, 3, 6 with gaps 2, 2, 3 (the last across the seam), v = min(vmax, gap);
    jam x = 0, 1, 2 at rest."""
    h = S.record(Params(10, 0.3, 5, 0.0, 0.0, 1, 0, start="homogeneous"), 0)
    assert list(h.x[0]) == [0, 3, 6] and list(h.v[0]) == [2, 2, 3]
    assert list(S.record(Params(10, 0.3, 2, 0.0, 0.0, 1, 0, start="homogeneous"), 0).v[0]) == [2, 2, 2]
    j = S.record(Params(10, 0.3, 5, 0.0, 0.0, 1, 0, start="jam"), 0)
    assert list(j.x[0]) == [0, 1, 2] and list(j.v[0]) == [0, 0, 0]
    # deterministic: the front of the jam starts (gap 7), the others wait: one step moves only it
    assert list(j.x[1]) == [0, 1, 3] and list(j.v[1]) == [0, 0, 1]


@pytest.mark.parametrize("vmax", [1, 2, 5])
def test_the_homogeneous_start_stays_free_at_p_0(vmax):
    """A homogeneous start at rho <= 1/(vmax + 1) has every gap >= vmax: every step moves every vehicle
    by vmax (the counters exactly), with or without overtaking."""
    L = 600
    for N in (L // (vmax + 1), L // (2 * vmax + 2)):
        for q in (0.0, 0.5):
            r = S.simulate(Params(L, N / L, vmax, 0.0, q, 300, 100, start="homogeneous"), 0)
            assert r.mean_velocity == vmax and r.order_parameter == 0.0


def test_the_jam_dissolves_into_free_flow_without_randomness():
    """p = q = 0 (nothing drawn): a jam at rho <= 1/(vmax + 1) releases into free flow, rho vmax."""
    r = S.simulate(Params(600, 0.1, 5, 0.0, 0.0, 2000, 1000, start="jam"), 0)
    assert r.mean_velocity == 5 and r.draws == 0


@pytest.mark.parametrize("start", ["homogeneous", "jam"])
@pytest.mark.parametrize("p,q", [(0.25, 0.0), (1 / 64, 0.5), (0.25, 1.0), (0.0, 0.0)])
def test_the_structure_of_arrays_lanes_match_the_scalar_kernel(p, q, start):
    """Every reading of a batch (which share their draws) equals its scalar run bit for bit."""
    out = S.simulate_readings(Params(150, 0.1, 5, p, q, 300, 100, start=start),
                              range(5), rhos=[0.1, 0.35], rules=("headway", "gap", "ns-failure"))
    for rule, res in out.items():
        for r in res:
            s = S.simulate(Params(150, r.params.rho, 5, p, q, 300, 100, rule=rule, start=start), r.seed)
            assert _key(s) == _key(r), (rule, r.params.rho, r.seed)


def test_the_extension_parameters_are_named_only_where_set():
    P = Params(100, 0.2, 5, 0.25, 0.0, 100, 50)
    assert "start" not in P.columns() and P.start == "random" and P.extensions() == {}
    Q = Params(100, 0.2, 5, 0.25, 0.0, 100, 50, start="jam")
    assert Q.columns()["start"] == "jam" and Q.extensions() == {"start": "jam"}
    assert Q.stream(3) == P.stream(3)  # only the random start draws; the stream key is the same
    assert kernel_point(5, 0.25, 0.0, start="jam").start == 2
    c = Curve(Params(100, 0.2, 5, 0.25, 0.0, 100, 50), "g", (0.2,))
    assert c.job_point().keys() >= {"L", "vmax", "p", "q", "rule", "model"} and not set(c.job_point()) & set(EXTENSIONS)
    cj = Curve(Params(100, 0.2, 5, 0.25, 0.0, 100, 50, start="jam"), "g", (0.2,), declared=(("start", "jam"),))
    assert cj.job_point()["start"] == "jam" and cj.id == c.id + "_sjam"


@pytest.mark.parametrize("kw,msg", [({"start": "bogus"}, "start='bogus' is invalid"),
                                    ({"start": "jam", "model": "twolane"}, "does not apply to the twolane model")])
def test_a_bad_start_is_named(kw, msg):
    with pytest.raises(ParameterError, match=msg):
        Params(100, 0.2, 5, 0.25, 0.0, 100, 50, **kw)


def test_the_open_road_takes_no_start():
    with pytest.raises(ParameterError, match="does not apply to the open road"):
        open_point(100, 5, 0.25, 0.0, 0.5, 0.5, 100, 50, start="jam")
    with pytest.raises(ParameterError, match="bogus is not a parameter of the open road"):
        open_point(100, 5, 0.25, 0.0, 0.5, 0.5, 100, 50, bogus=1)


OPEN = ["--boundary", "open", "--alpha", "0.5", "--beta", "0.5"]


@pytest.mark.parametrize("args,msg", [
    (["--rho", "0.2", "--start", "jam", "--model", "twolane"], "does not apply to the twolane model"),
    (["--start", "jam", *OPEN], "does not apply to the open road"),
    (["--rho", "0.2", "--start", "bogus"], "invalid choice: 'bogus'"),
])
def test_the_cli_names_a_bad_start(tmp_path, args, msg):
    out = tmp_path / "out.csv"
    r = subprocess.run([sys.executable, "-m", "nsos", "simulate", "--L", "50", "--steps", "20", "--seeds", "0", "--out",
                        str(out), *args], capture_output=True, text=True)
    assert r.returncode == 2 and msg in r.stderr and not out.exists()


def test_the_cli_writes_the_start_column(tmp_path):
    out = tmp_path / "out.csv"
    r = subprocess.run([sys.executable, "-m", "nsos", "simulate", "--L", "60", "--rho", "0.1", "--p", "0", "--start",
                        "homogeneous", "--steps", "30", "--seeds", "0-1", "--out", str(out)], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    df = pd.read_csv(out)
    assert df.columns[-1] == "start" and (df.start == "homogeneous").all() and (df.mean_velocity == 5).all()


def test_the_speed_series_starts_with_the_start_configuration():
    """v̄(0) is the start's mean speed: vmax for a free homogeneous start, 0 from rest."""
    r = S.simulate(Params(600, 0.1, 5, 0.25, 0.0, 100, 10, start="homogeneous"), 0, series_every=10)
    assert r.vbar[0] == 5 and S.simulate(Params(600, 0.1, 5, 0.25, 0.0, 100, 10), 0, series_every=10).vbar[0] == 0
    assert S.simulate(Params(600, 0.1, 5, 0.25, 0.5, 100, 10, model="twolane"), 0, series_every=10).vbar[0] == 0
