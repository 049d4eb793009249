"""Loop detectors (nsos.runs.detection, nsos.detect, the open road's): exact results — deterministic free
flow, the sums over every site of a ring and of an open road — the bit-identity of a run with and
without detectors, the structure-of-arrays detectors against the scalar specification, and bad
input."""

import numpy as np
import pandas as pd
import pytest

from nsos import open_point
from nsos import cli
from nsos import kernels
from nsos.runs.detectors import detect, detect_seeds
from nsos.runs.detection import accumulator, lookup
from nsos.kernels import detectors
from nsos.runs.openroad import simulate_open
from nsos.point.params import ParameterError, Params
from nsos.point.readings import READINGS
from nsos.runs.simulation import simulate


def test_deterministic_free_flow_is_constant_and_exact():
    """p = q = 0, rho = 0.1 < 1/(vmax+1): once relaxed every vehicle drives vmax, and with
    vmax * interval = L every vehicle passes every detector once per interval: J = rho vmax,
    v = vmax, occupancy = J/v = rho in every interval at every site."""
    L, rho, vmax = 300, 0.1, 5
    res, s = detect(Params(L, rho, vmax, 0.0, 0.0, 3000, 1200), 4, [0, 17, 150, 299], 60)
    assert res.flow == rho * vmax
    assert (s.flow() == rho * vmax).all() and (s.speed() == vmax).all()
    assert np.allclose(s.occupancy(), rho, rtol=0, atol=1e-15) and np.allclose(s.density(), rho, rtol=0, atol=1e-15)
    assert (s.stopped() == 0).all()


@pytest.mark.parametrize("q,rule", [(0.0, "headway"), *((0.5, r) for r in READINGS)])
def test_every_site_of_the_ring_sums_to_the_global_flow(q, rule):
    """Detectors at all L sites: every vehicle moving v cells crosses v bonds, so the mean detector
    flow is the global flow (eq. f) exactly; the cell and loop occupancies average to rho."""
    L, rho = 200, 0.3
    res, s = detect(Params(L, rho, 5, 0.25, q, 1700, 500), 7, range(L), 60)
    assert s.intervals == 20
    assert abs(s.flow().mean() - res.flow) < 1e-12
    assert abs(s.cell().mean() - rho) < 1e-12 and abs(s.occupancy().mean() - rho) < 1e-12


@pytest.mark.parametrize("q,rule", [(0.0, "headway"), *((0.5, r) for r in READINGS), (1.0, "gap")])
def test_detectors_leave_the_ring_run_bit_identical(q, rule):
    res, _ = detect(Params(150, 0.25, 5, 0.3, q, 800, 300, rule=rule), 3, [5, 70], 50)
    np.testing.assert_equal(res.row(), simulate(Params(150, 0.25, 5, 0.3, q, 800, 300, rule=rule),
                                                3).row())  # NaN == NaN


@pytest.mark.parametrize("q,rule", [(0.0, "headway"), (0.5, "headway"), (0.5, "ns-failure"), (1.0, "gap")])
def test_open_road_detectors_sum_to_the_bond_current(q, rule):
    """On the open road detectors at cells 1 .. L-1 see every bond crossing inside the road: their
    mean flow is the road's current J exactly; the run is the same with and without them."""
    L = 120
    with_ = simulate_open(open_point(L, 5, 0.25, q, 0.6, 0.7, 3000, 600, rule), 2, sites=range(1, L), interval=60)
    without = simulate_open(open_point(L, 5, 0.25, q, 0.6, 0.7, 3000, 600, rule), 2)
    np.testing.assert_equal(with_.row(), without.row())
    assert without.detectors is None
    assert abs(with_.detectors.flow().mean() - with_.flow) < 1e-12


def _scalar_counts(L, rho, vmax, p, q, steps, discard, seed, sites, interval, rule, **ext):
    """The specification: kernels.detectors.run_ring, one replica on the scalar kernel."""
    P = Params(L, rho, vmax, p, q, steps, discard, 0, rule, **ext)
    s0, s1 = P.stream(seed)
    counters = np.zeros(kernels.N_COUNTERS, np.int64)
    acc = accumulator(sites, interval, steps - discard, vmax)
    detectors.run_ring(L, P.N, P.kernel_point(), P.rule_code, steps, discard, s0, s1, lookup(sites, L),
                       interval, counters, acc)
    return counters, acc


# (L, rho, vmax, p, q, rule, extensions, sites): every reading and NS, slow-to-start and every start,
# sites at the ring's seam (0, L-1) and closer together than vmax, one vehicle (N = 1), a full
# ring, a tiny ring whose every cell is a site, the fewest buckets of the lanes' queue (vmax = 1,
# waits of up to L - 2 = 13 steps in 16 buckets) and the follow-up study's layout
SPEC_CASES = [
    (50, 0.3, 5, 0.25, 0.5, "headway", {}, [0, 10, 49]),
    (50, 0.3, 5, 0.25, 0.5, "gap", {}, [0, 1, 2, 3, 49]),
    (60, 0.6, 5, 0.1, 1.0, "ns-failure", {}, [0, 30, 59]),
    (7, 0.5, 3, 0.3, 0.7, "headway", {}, [0, 3, 6]),
    (3, 1 / 3, 2, 0.2, 0.5, "headway", {}, [0, 1, 2]),
    (50, 0.02, 5, 0.25, 0.5, "headway", {}, [0, 49]),
    (40, 1.0, 5, 0.25, 0.5, "gap", {}, [0, 39]),
    (100, 0.1, 5, 0.25, 0.0, "headway", {}, [0, 99]),
    (100, 0.2, 5, 0.1, 0.25, "headway", {"p0": 0.6}, [5, 50]),
    (100, 0.2, 5, 0.1, 0.0, "headway", {"p0": 0.6, "start": "jam"}, [5, 50]),
    (100, 0.2, 5, 0.0, 0.0, "headway", {"start": "homogeneous"}, [0, 5, 50]),
    (100, 0.3, 5, 0.2, 0.5, "ns-failure", {"p0": 0.7, "start": "homogeneous"}, [1, 98]),
    (20, 0.95, 5, 0.25, 0.5, "gap", {}, [0, 19]),
    (15, 0.2, 1, 0.25, 0.5, "headway", {}, [0, 7, 14]),
    (1000, 0.15, 5, 0.25, 0.5, "headway", {}, [0, 250, 500, 750]),
]


@pytest.mark.parametrize("L,rho,vmax,p,q,rule,ext,sites", SPEC_CASES)
def test_lanes_detectors_match_the_scalar_specification(L, rho, vmax, p, q, rule, ext, sites):
    """The structure-of-arrays detectors (kernels.lanes.record_lanes, which reads only the vehicles
    near each site) count what the scalar specification counts (every vehicle, every step), bit
    for bit, seed by seed; the counters are the scalar run's too."""
    seeds = range(5)
    P = Params(L, rho, vmax, p, q, 400, 100, rule=rule, **ext)
    got = detect_seeds(P, seeds, sites, 30)
    for seed, (res, series) in zip(seeds, got):
        counters, acc = _scalar_counts(L, rho, vmax, p, q, 400, 100, seed, tuple(sorted(sites)), 30, rule, **ext)
        np.testing.assert_array_equal(series.counts, acc)
        np.testing.assert_equal(res.row(), simulate(P, seed).row())


def test_lanes_detectors_do_not_depend_on_the_grouping():
    """A replica's detector counts are the same alone, in one group of all seeds, in groups of 3
    (padded lanes) and spread over threads."""
    P = Params(300, 0.2, 5, 0.25, 0.5, 1000, 200)
    seeds = [4, 9, 1, 7, 0, 3, 11]
    alone = [detect(P, s, [0, 150], 40)[1].counts for s in seeds]
    for kw in ({}, {"lanes_max": 3}, {"lanes_max": 1, "threads": 2}):
        for a, (_, b) in zip(alone, detect_seeds(P, seeds, [0, 150], 40, **kw)):
            np.testing.assert_array_equal(a, b.counts)


def test_detector_flow_is_stationary():
    """Disjoint halves of the sampled intervals agree within 4σ (σ over seeds): the detectors' flow
    in a stationary state does not drift with the window (NSOS, p = 0.25, q = 0.5, rho = 0.2)."""
    got = detect_seeds(Params(400, 0.2, 5, 0.25, 0.5, 8000, 2000), range(16), [0, 100, 200, 300], 60)
    halves = np.array([[s.flow()[:50].mean(), s.flow()[50:].mean()] for _, s in got])
    diff = halves[:, 0] - halves[:, 1]
    assert abs(diff.mean()) < 4 * diff.std(ddof=1) / np.sqrt(len(diff))


@pytest.mark.parametrize("kw,needle", [({"seeds": []}, r"seeds=\[\]"), ({"lanes_max": 0}, "lanes_max=0"),
                                       ({"threads": 0}, "threads=0")])
def test_bad_batch_settings_are_named(kw, needle):
    args = {"seeds": [0], **kw}
    with pytest.raises(ParameterError, match=needle):
        detect_seeds(Params(200, 0.2, 5, 0.25, 0.0, 1500, 500), sites=[0], interval=60, **args)


def test_series_frame_has_one_row_per_site_and_interval():
    _, s = detect(Params(200, 0.2, 5, 0.25, 0.5, 1300, 100), 0, [10, 20, 30], 100)
    f = s.frame()
    assert len(f) == 3 * 12 and set(f["site"]) == {10, 20, 30}
    assert (f["count"] == np.round(f["flow"] * 100)).all()


@pytest.mark.parametrize("kw,needle", [({"sites": [0, 200]}, "detector site 200"), ({"sites": [3, 3]}, "given twice"),
                                       ({"sites": []}, "no detector site"), ({"interval": 0}, "interval=0"),
                                       ({"interval": 1001}, "interval=1001")])
def test_bad_detector_settings_are_named(kw, needle):
    args = {"sites": [0], "interval": 60, **kw}
    with pytest.raises(ParameterError, match=needle):
        detect(Params(200, 0.2, 5, 0.25, 0.0, 1500, 500), 0, **args)


def test_open_road_site_0_is_refused():
    with pytest.raises(ParameterError, match="1 .. L-1 on the open road"):
        simulate_open(open_point(100, 5, 0.25, 0.0, 0.5, 0.5, 500, 100), 0, sites=[0])


@pytest.mark.parametrize("argv,needle", [
    (["--detectors", "0,400"], "detector site 400"),
    (["--detectors", "0"], "--detectors needs --series-out"),
    (["--interval", "60"], "--interval 60 needs --detectors"),
    (["--detectors", "a,b"], "detectors='a,b'"),
    (["--detectors", "0", "--interval", "5000"], "interval=5000"),
    (["--boundary", "open", "--alpha", "0.5", "--beta", "1", "--detectors", "0"], "1 .. L-1 on the open road"),
    (["--model", "twolane", "--detectors", "0"], "--detectors does not apply to --model twolane")])
def test_cli_bad_detectors_exit_2_nothing_written(tmp_path, capsys, argv, needle):
    out, ser = tmp_path / "o.csv", tmp_path / "s.csv"
    extra = [] if "--series-out needs" in needle or "needs --series-out" in needle else ["--series-out", str(ser)]
    if argv[0] == "--interval":
        extra = []
    ring = [] if "--boundary" in argv else ["--rho", "0.2"]
    assert cli.main(["simulate", "--L", "300", *ring, "--seeds", "0", "--steps", "2000", "--out", str(out),
                     *argv, *extra]) == 2
    assert needle in capsys.readouterr().err
    assert not out.exists() and not ser.exists()


def test_cli_detectors_keep_the_table_and_write_the_series(tmp_path):
    base = ["simulate", "--L", "300", "--rho", "0.1,0.3", "--seeds", "0-1", "--steps", "1200", "--q", "0.5"]
    assert cli.main([*base, "--out", str(tmp_path / "plain.csv")]) == 0
    assert cli.main([*base, "--out", str(tmp_path / "det.csv"), "--detectors", "0,150", "--interval", "60",
                     "--series-out", str(tmp_path / "s.csv")]) == 0
    assert (tmp_path / "plain.csv").read_bytes() == (tmp_path / "det.csv").read_bytes()
    s = pd.read_csv(tmp_path / "s.csv")
    assert len(s) == 2 * 2 * 2 * 10 and list(s.columns[:3]) == ["rho", "seed", "site"]


def test_cli_followup_part_writes_its_tables(tmp_path):
    assert cli.main(["followup", "--configfile", "config/ci.yaml", "--part", "calibration", "--out", str(tmp_path)]) == 0
    d = pd.read_csv(tmp_path / "calibration.csv")
    assert {"rule", "L", "q", "alpha", "beta", "seed", "flow", "exact"} <= set(d.columns)
    assert set(d["L"]) == {50, 100}  # the maximal-current point at both lengths of its extrapolation


def test_followup_ring_case_is_named_when_unknown():
    from nsos.point import config as nsconfig
    from nsos.studies.followup import study

    fc = nsconfig.load("config/ci.yaml")["followup"]
    assert study.ring_cases(fc) == ["free", "jam", "p0.25_q0", "p0.25_q0.5"]
    with pytest.raises(ParameterError, match="case='p0.5_q0' is invalid: one of free, jam, p0.25_q0"):
        study.run_ring_case(fc, "p0.5_q0")


def test_followup_part_config_holds_only_what_the_part_reads():
    """A part's job takes only the keys its simulations read as its param: the ring's seeds are
    not the calibration's, the report's thresholds are no part's but tau_max."""
    from nsos.point import config as nsconfig
    from nsos.studies.followup import study

    fc = nsconfig.load("config/ci.yaml")["followup"]
    more = {**fc, "seeds": fc["seeds"] + 1, "criterion": {**fc["criterion"], "cc_max": 0.2}}
    for part in study.PARTS:
        same = study.part_config(fc, part) == study.part_config(more, part)
        assert same == (part != "ring"), part
    assert study.part_config(fc, "open")["criterion"] == {"tau_max": fc["criterion"]["tau_max"]}
    with pytest.raises(ValueError, match="part='x' is invalid"):
        study.part_config(fc, "x")


def test_cli_followup_bad_config_exit_2_nothing_written(tmp_path, capsys):
    import yaml

    cfg = yaml.safe_load(open("config/ci.yaml"))
    cfg["followup"]["ring"]["sites"] = [0, 300]  # L = 300
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump(cfg))
    out = tmp_path / "out"
    assert cli.main(["followup", "--configfile", str(tmp_path / "bad.yaml"), "--out", str(out)]) == 2
    assert "detector site 300" in capsys.readouterr().err and not out.exists()


def test_lanes_detectors_drop_the_incomplete_last_interval():
    """Sampled steps that do not fill a last interval are not counted, by the lanes (which gather
    an interval's counts apart and write them at its end) as by the specification."""
    L, rho, vmax, p, q, sites = 200, 0.2, 5, 0.25, 0.5, (0, 100)
    for seed, (_, series) in zip(range(3), detect_seeds(Params(L, rho, vmax, p, q, 400, 100), range(3), sites, 70)):
        _, acc = _scalar_counts(L, rho, vmax, p, q, 400, 100, seed, sites, 70, "headway")
        assert series.counts.shape[0] == 300 // 70
        np.testing.assert_array_equal(series.counts, acc)
