"""Same (point, seed) => bit-identical results alone, in a batch, in SoA groups, with 1 or 2 threads,
and in another process."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from nsos import Params
from nsos import simulate, simulate_batch
from nsos.runs.simulation import simulate_readings
from nsos.point.readings import READINGS as RULES

POINTS = [(0.1, 0.25, 0.0), (0.3, 0.25, 0.25), (0.6, 0.0, 0.5), (0.17, 0.008, 0.1)]


def _key(r):
    # repr() is exact for floats and makes NaN (no overtaker drawn) comparable
    return (tuple((k, repr(v)) for k, v in r.row().items()), r.g.tobytes())


@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("rho,p,q", POINTS)
def test_alone_vs_batch_vs_threads(rho, p, q, rule):
    L, steps, discard, rmax = 300, 400, 200, 25
    alone = {s: _key(simulate(Params(L, rho, 5, p, q, steps, discard, rmax=rmax, rule=rule), s)) for s in range(6)}
    for threads in (1, 2):
        for lanes in (1, 4, 128):
            batch = simulate_batch(Params(L, 0.05, 5, p, q, steps, discard, rmax=rmax, rule=rule),
                                   range(6), rhos=[0.05, rho], threads=threads, lanes=lanes)
            got = {r.seed: _key(r) for r in batch if r.params.rho == rho}
            assert got == alone


@pytest.mark.parametrize("rules", [("gap", "ns-failure"), RULES, ("ns-failure", "headway")])
@pytest.mark.parametrize("L,rho,p,q", [(300, 0.3, 0.25, 0.25), (10, 0.5, 0.5, 1.0), (10, 0.3, 0.0, 0.5),
                                       (300, 0.2, 0.25, 0.0), (40000, 0.001, 0.25, 0.5)])
def test_readings_run_together_equal_each_alone(rules, L, rho, p, q):
    """kernels.run_readings advances the readings of the same seeds in one group (shared draws,
    wider rows): each reading's results are those of its own run, padding, small rings (the
    wrap-around rows), q = 0 (run once) and int32 lanes (L = 40000) included."""
    seeds = range(19)  # 19 seeds: padded to 32 lanes per reading
    together = simulate_readings(Params(L, rho, 5, p, q, 300, 100, rmax=min(L - 1, 12)), seeds, g_every=3, rules=rules)
    assert list(together) == list(rules)
    for rule in rules:
        alone = simulate_batch(Params(L, rho, 5, p, q, 300, 100, rmax=min(L - 1, 12), rule=rule), seeds, g_every=3)
        assert [_key(r) for r in together[rule]] == [_key(r) for r in alone]
        assert {r.params.rule for r in together[rule]} == {rule}


def test_readings_are_checked():
    for bad in ((), ("gap", "gap")):
        with pytest.raises(ValueError, match=r"rules=.* is invalid: need one or more distinct readings"):
            simulate_readings(Params(300, 0.3, 5, 0.25, 0.5, 30, 10), range(2), rules=bad)
    with pytest.raises(ValueError, match=r"rule='lane' is invalid"):
        simulate_readings(Params(300, 0.3, 5, 0.25, 0.5, 30, 10), range(2), rules=("gap", "lane"))


def test_seed_subset_is_independent_of_the_rest():
    a = simulate_batch(Params(200, 0.3, 5, 0.25, 0.25, 300, 100), [5, 6, 7])
    b = simulate_batch(Params(200, 0.3, 5, 0.25, 0.25, 300, 100), range(10))
    assert [_key(r) for r in a] == [_key(r) for r in b[5:8]]


def test_across_processes():
    code = ("import json,nsos;r=nsos.simulate(nsos.Params(300,0.3,5,0.25,0.25,300,100,rmax=10),7);"
            "print(json.dumps([r.row(), list(r.g)]))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    row, g = json.loads(out)
    r = simulate(Params(300, 0.3, 5, 0.25, 0.25, 300, 100, rmax=10), 7)
    assert row == json.loads(json.dumps(r.row())) and g == list(r.g)


def test_the_rules_differ_and_are_checked():
    a, b, c = (simulate(Params(300, 0.3, 5, 0.25, 0.5, 300, 100, rule=r), 1).flow for r in RULES)
    assert len({a, b, c}) == 3
    with pytest.raises(ValueError, match=r"rule='lane' is invalid: rule must be one of headway, gap, ns-failure"):
        simulate(Params(300, 0.3, 5, 0.25, 0.5, 300, 100, rule="lane"), 1)


def test_different_seeds_and_points_differ():
    a = simulate(Params(300, 0.3, 5, 0.25, 0.25, 300, 100), 1)
    b = simulate(Params(300, 0.3, 5, 0.25, 0.25, 300, 100), 2)
    c = simulate(Params(300, 0.3, 5, 0.25, 0.26, 300, 100), 1)
    assert a.row()["flow"] != b.row()["flow"] and a.row()["flow"] != c.row()["flow"]
    assert np.isfinite(a.success_rate)


@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("N", [1, 2, 3, 4, 5, 9])
@pytest.mark.parametrize("p,q", [(0.0, 0.5), (0.5, 1.0), (0.25, 0.25)])
def test_small_rings_soa_equals_scalar(N, p, q, rule):
    # the SoA step special-cases the wrap-around rows (slots 0, 1, N-1 and N = 3); a ring of L = 10
    # puts them next to each other and makes successful overtakes frequent
    L, rho = 10, N / 10
    alone = {s: _key(simulate(Params(L, rho, 5, p, q, 300, 100, rmax=4, rule=rule), s)) for s in range(5)}
    batch = simulate_batch(Params(L, rho, 5, p, q, 300, 100, rmax=4, rule=rule), range(5), lanes=4)
    assert {r.seed: _key(r) for r in batch} == alone


def test_vector_width_does_not_change_results():
    # kernels are integer code: 256- and 512-bit vectors (nsos.point.vector_width) must agree bit for bit
    # (on a CPU without AVX-512 both runs use the same code and this only checks the env switch)
    code = ("import json,nsos;rs=nsos.simulate_batch(nsos.Params(300,0.1,5,0.25,0.25,300,100,rmax=10),range(8),rhos=[0.1,0.3]);"
            "print(json.dumps([[r.row(), [int(x) for x in r.g]] for r in rs]))")
    outs = []
    for bits in ("256", "512"):
        env = dict(os.environ, NSOS_VECTOR_BITS=bits)
        env.pop("NUMBA_CPU_FEATURES", None)
        outs.append(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                                   env=env).stdout)
    assert outs[0] == outs[1] and len(json.loads(outs[0])) == 16


@pytest.mark.parametrize("features,nbytes", [("+sse2,+avx2,+avx512f,-prefer-256-bit", 64),
                                             ("+sse2,+avx2,+avx512f", 32), ("+sse2,+avx", 32), ("+sse2", 16)])
def test_vector_bytes_follow_the_cpu_features(monkeypatch, features, nbytes):
    # the groups are padded to whole vectors of this many bytes (kernels.lanes._group_width)
    from nsos.point import vector_width

    monkeypatch.setenv("NUMBA_CPU_FEATURES", features)
    assert vector_width.vector_bytes() == nbytes


@pytest.mark.parametrize("mask_compares", [True, False])
def test_both_forms_of_the_draw_flags_are_brake_plus_twice_overtaker(monkeypatch, mask_compares):
    # kernels.decisions.flag_byte compiles one of two forms, by the CPU (AVX-512 or not); the CI machine
    # runs only one of them, so both are checked here in Python, at the thresholds' edges 0 and 2**32;
    # and the byte's two bits read back as the brake and the overtaker flag
    from nsos.kernels import decisions

    monkeypatch.setattr(decisions, "MASK_COMPARES", mask_compares)
    rng = np.random.default_rng(7)
    words = [int(w) for w in rng.integers(0, 2**63, 200, dtype=np.int64)] + [0, 2**64 - 1, 2**32 - 1, 2**32]
    edges = [0, 1, 2**31, 2**32 - 1, 2**32]
    for w in words:
        hi, lo = w >> 32, w & (2**32 - 1)
        for pthr in edges + [hi, hi + 1]:
            for qthr in edges + [lo, lo + 1]:
                for can in (False, True):
                    got = decisions.flag_byte.py_func(np.uint64(w), np.uint64(pthr), np.uint64(qthr), can)
                    assert int(got) == (hi < pthr) + 2 * ((lo < qthr) and can), (w, pthr, qthr, can)
                    assert decisions.brake_bit.py_func(got) == (hi < pthr)
                    assert decisions.is_overtaker.py_func(got) == ((lo < qthr) and can)


@pytest.mark.parametrize("L,rmax", [(40, 39), (64, 17), (300, 150)])
def test_g_of_r_of_the_lanes_equals_the_scalar_walk(L, rmax):
    """kernels.lanes counts g(r) by dense windows over an occupancy ring (W >= rmax + 1 cells, a
    multiple of 16, which exceeds L for the smallest ring); rules.accumulate_g walks the vehicles."""
    for rho, q in ((0.2, 0.0), (0.8, 0.3)):
        alone = {s: _key(simulate(Params(L, rho, 5, 0.25, q, 200, 100, rmax=rmax), s, g_every=3)) for s in range(5)}
        batch = simulate_batch(Params(L, rho, 5, 0.25, q, 200, 100, rmax=rmax), range(5), g_every=3, lanes=5)
        assert {r.seed: _key(r) for r in batch} == alone


def _det_group(L, N, vmax, steps, discard, seeds, rmax=0):
    """kernels.run_group for p = q = 0: (counters, steps simulated)."""
    from nsos import kernels
    from nsos.point.params import kernel_point, stream_state

    st = [stream_state(L, N, vmax, 0.0, 0.0, s) for s in seeds]
    s0 = np.array([a for a, _ in st], np.uint64)
    s1 = np.array([b for _, b in st], np.uint64)
    c = np.zeros((len(seeds), kernels.N_COUNTERS), np.int64)
    g = np.zeros((len(seeds), rmax + 1), np.int64)
    return c, kernels.run_group(L, N, kernel_point(vmax, 0.0, 0.0), 0, steps, discard, s0, s1, rmax, 1, c, g)


def _scalar_counters(L, N, vmax, steps, discard, seed):
    from nsos import kernels
    from nsos.point.params import kernel_point, stream_state

    s0, s1 = stream_state(L, N, vmax, 0.0, 0.0, seed)
    c = np.zeros(kernels.N_COUNTERS, np.int64)
    kernels.run_replica(L, N, kernel_point(vmax, 0.0, 0.0), 0, (steps, discard), s0, s1, c, (0, 1, np.zeros(1, np.int64)),
                        (np.zeros(0, np.int64), 0))
    return c


@pytest.mark.parametrize("vmax", [1, 2, 5])
@pytest.mark.parametrize("steps,discard", [(300, 0), (300, 1), (300, 63), (300, 64), (300, 65), (300, 200),
                                           (300, 299), (300, 300), (129, 64)])
def test_deterministic_runs_that_stop_early_equal_the_full_run(vmax, steps, discard):
    """p = q = 0: a group whose replicas have all entered an invariant set (free flow or the jammed
    set, docs/model.md) stops and adds the remaining steps in closed form; its counters must be
    those of the scalar kernel, which simulates every step.  L = 61, N = 1 … 60 covers both sets,
    rho_c = 1/(vmax+1) and the stops before, at and after the discarded steps."""
    L, seeds = 61, range(4)
    stopped = 0
    for N in range(1, L, 3):
        c, simulated = _det_group(L, N, vmax, steps, discard, seeds)
        stopped += simulated < steps
        for i, s in enumerate(seeds):
            assert c[i].tolist() == _scalar_counters(L, N, vmax, steps, discard, s).tolist(), (N, s)
    assert stopped >= 15  # the shortcut is taken, not only harmless


def test_fig9_relaxation_stops_early_and_equals_the_full_run():
    """A Fig. 9 point (L = 1002, 10 L + 5000 steps) at and around rho_c = 1/6."""
    L, steps, discard = 1002, 15020, 10020
    for N in (153, 167, 181):
        c, simulated = _det_group(L, N, 5, steps, discard, range(6))
        assert simulated < steps // 10
        for s in range(6):
            assert c[s].tolist() == _scalar_counters(L, N, 5, steps, discard, s).tolist(), (N, s)


def test_no_early_stop_with_g_of_r():
    # g(r) samples configurations, which the jammed set does not keep fixed: simulate every step
    _, simulated = _det_group(61, 20, 5, 300, 100, range(4), rmax=5)
    assert simulated == 300


@pytest.mark.parametrize("p,q", [(0.25, 0.0), (0.25, 0.25), (0.0, 0.0)])
def test_int16_and_int32_lanes_agree(p, q):
    """run_group keeps the lanes in int16 when a run fits (layout.fits_int16); the int32 lanes of
    the same run give the same bits, and so does any padding of the group (lanes per vector)."""
    from nsos.kernels.lanes import layout, run as lanes
    from nsos.point.params import kernel_point, stream_state

    L, N, vmax, steps, rmax = 300, 90, 5, 400, 12
    assert layout.fits_int16(L, vmax)
    st = [stream_state(L, N, vmax, p, q, s) for s in range(20)]
    s0 = np.array([a for a, _ in st], np.uint64)
    s1 = np.array([b for _, b in st], np.uint64)
    out = []
    for width, per_vector in ((np.int16, 32), (np.int16, 8), (np.int32, 16), (np.int32, 64)):
        c = np.zeros((2, 20, lanes.N_COUNTERS), np.int64)
        g = np.zeros((2, 20, rmax + 1), np.int64)
        lanes._run_lanes(width, per_vector, L, N, kernel_point(vmax, p, q), np.array([0, 2]), (steps, 200), s0, s1,
                         c, (rmax, 1, g), (np.zeros(0, np.int64), 1, np.zeros((2, 20, 0, 0, 0), np.int64)))
        out.append((c, g))
    for c, g in out[1:]:
        assert np.array_equal(out[0][0], c) and np.array_equal(out[0][1], g)


@pytest.mark.parametrize("per_vector", [8, 16, 32, 64])
@pytest.mark.parametrize("K", [1, 2, 3])
def test_groups_are_padded_to_whole_vectors(K, per_vector):
    """lanes._group_width: the rows' K*D lanes fill whole vectors, the draws' D lanes whole vectors of
    64-bit words, with less than one padding unit added; p = q = 0 groups are never padded."""
    from nsos.kernels.lanes import layout, run as lanes

    words = lanes.VECTOR_BYTES // 8
    for R in (1, 5, 16, 19, 100, 112, 128, 2000):
        D = lanes._group_width(R, K, per_vector, True)
        assert D >= R and (K * D) % per_vector == 0 and D % words == 0
        assert D - R < max(per_vector, words)
        assert lanes._group_width(R, K, per_vector, False) == R


@pytest.mark.parametrize("q", [0.0, 0.25])
def test_int32_lanes_equal_the_scalar_kernel(q):
    # L * vmax > 32767: run_group takes the int32 lanes
    from nsos.kernels.lanes import layout, run as lanes

    L, vmax = 400, 90
    assert not layout.fits_int16(L, vmax)
    alone = {s: _key(simulate(Params(L, 0.2, vmax, 0.25, q, 300, 100, rmax=8), s)) for s in range(5)}
    batch = simulate_batch(Params(L, 0.2, vmax, 0.25, q, 300, 100, rmax=8), range(5), lanes=5)
    assert {r.seed: _key(r) for r in batch} == alone


def test_every_lanes_entry_point_runs_one_compiled_kernel():
    # the batch (threads around it), the group, several readings' group and the detectors all call
    # lanes._run_lanes with the same argument types, so a process compiles (or loads) it once per
    # integer width and reading argument; a slice or a literal argument would add a specialization
    # (docs/performance.md, "The test suite")
    from nsos.runs.detectors import detect_seeds
    from nsos.kernels.lanes import layout, run as lanes
    from nsos.point.params import kernel_point

    L, vmax = 300, 5
    assert lanes.lane_type(L, vmax) is np.int16 and lanes.lane_type(400, 90) is np.int32
    simulate_batch(Params(L, 0.1, vmax, 0.25, 0.25, 100, 50), range(6), rhos=[0.1, 0.2], threads=2, lanes=2)
    simulate_readings(Params(L, 0.1, vmax, 0.25, 0.25, 100, 50), range(2), rules=("gap", "ns-failure"))
    known = set(lanes._run_lanes.signatures)
    detect_seeds(Params(L, 0.1, vmax, 0.25, 0.25, 200, 50), range(4), [0, 150], 30, threads=2)
    s0, s1 = np.arange(1, 5, dtype=np.uint64), np.arange(11, 15, dtype=np.uint64)
    c, g = np.zeros((4, lanes.N_COUNTERS), np.int64), np.zeros((4, 3), np.int64)
    lanes.run_group(L, 30, kernel_point(vmax, 0.25, 0.25), 0, 100, 50, s0, s1, 2, 1, c, g)
    c, g = np.zeros((2, 4, lanes.N_COUNTERS), np.int64), np.zeros((2, 4, 3), np.int64)
    lanes.run_readings(L, 30, kernel_point(vmax, 0.25, 0.25), np.array([0, 2]), 100, 50, s0, s1, 2, 1, c, g)
    assert set(lanes._run_lanes.signatures) == known
