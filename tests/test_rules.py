"""The numba kernels against the independent pure-Python rules, and the invariants of the model."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import reference
from nsos import Params
from nsos import kernels
from nsos.point.params import STARTS, kernel_point, n_vehicles, stream_state, threshold
from nsos.point.readings import READINGS as RULES


def numba_trajectory(L, N, vmax, p, q, steps, seed, rule="headway", start="random", p0=None, cruise=False):
    s0, s1 = stream_state(L, N, vmax, p, q, seed)
    xs = np.zeros((steps + 1, N), np.int64)
    vs = np.zeros((steps + 1, N), np.int64)
    ovs = np.zeros((steps + 1, N), np.uint8)
    sus = np.zeros((steps + 1, N), np.uint8)
    kernels.run_record(L, N, kernel_point(vmax, p, q, start=start, p0=p0, cruise=cruise), RULES.index(rule), steps, s0, s1, xs, vs,
                       ovs, sus)
    return xs, vs, ovs.astype(bool), sus.astype(bool), (s0, s1)


points = st.tuples(
    st.integers(2, 60),  # L
    st.floats(0.0, 1.0),  # rho fraction
    st.integers(1, 7),  # vmax
    st.sampled_from([0.0, 0.1, 0.25, 0.5, 0.9, 1.0]),  # p
    st.sampled_from([0.0, 0.1, 0.25, 0.5, 0.9, 1.0]),  # q
    st.integers(0, 10**6),  # seed
    st.sampled_from(RULES),  # the reading of rule 2(II)
)
#: the start configuration, the slow-to-start braking p0 (None: p) and cruise control
extensions = st.tuples(st.sampled_from(STARTS), st.sampled_from([None, 0.0, 0.5, 0.75, 1.0]), st.booleans())


def _n(L, frac):
    return max(1, min(L, int(round(frac * L))))


@settings(max_examples=200, deadline=None)
@given(points, extensions)
def test_kernel_matches_reference(pt, ext):
    L, frac, vmax, p, q, seed, rule = pt
    start, p0, cruise = ext
    N = _n(L, frac)
    steps = 25
    xs, vs, ovs, sus, (s0, s1) = numba_trajectory(L, N, vmax, p, q, steps, seed, rule, start, p0, cruise)
    ref = reference.run(L, N, vmax, int(threshold(p)), int(threshold(q)), steps, int(s0), int(s1), rule,
                        int(threshold(p if p0 is None else p0)), start, cruise)
    for t, (x, v, ov, su) in enumerate(ref):
        assert list(xs[t]) == x, f"positions differ at t={t}"
        assert list(vs[t]) == v, f"velocities differ at t={t}"
        if t:
            assert list(ovs[t]) == ov and list(sus[t]) == su, f"flags differ at t={t}"


@settings(max_examples=150, deadline=None)
@given(points)
def test_invariants(pt):
    L, frac, vmax, p, q, seed, rule = pt
    N = _n(L, frac)
    steps = 40
    xs, vs, ovs, sus, _ = numba_trajectory(L, N, vmax, p, q, steps, seed, rule)
    ident = np.arange(N)  # which vehicle sits in each slot
    for t in range(steps + 1):
        x, v = xs[t], vs[t]
        assert len(np.unique(x)) == N, "two vehicles share a cell"
        assert ((0 <= x) & (x < L)).all()
        assert ((0 <= v) & (v <= vmax)).all()
        # ring order: the slot order is the cyclic order of the cells
        assert np.sum(np.diff(x) < 0) <= 1, "slots are not in cyclic order"
        if t == 0:
            continue
        ov, su = ovs[t], sus[t]
        assert not ov[0] and not ov[N - 1], "slots 0 and N-1 must stay ordinary"
        assert not (su & ~ov).any(), "only overtakers succeed"
        assert not (su[:-1] & su[1:]).any(), "two consecutive vehicles both succeeded"
        xp, vp = xs[t - 1], vs[t - 1]
        new_ident = ident.copy()
        for j in np.flatnonzero(su):
            # the overtaker (old slot j) is now in slot j+1, directly in front of the one it passed
            assert x[j + 1] == (x[j] + 1) % L, "overtaker not directly in front of the passed vehicle"
            assert (xp[j] + v[j + 1]) % L == x[j + 1]
            new_ident[j], new_ident[j + 1] = ident[j + 1], ident[j]
        # apart from the swaps every vehicle keeps its slot and moved by its velocity
        moved = np.ones(N, bool)
        moved[np.flatnonzero(su)] = False
        moved[np.flatnonzero(su) + 1] = False
        assert ((xp[moved] + v[moved]) % L == x[moved]).all()
        ident = new_ident
        # overtakers never exceed vmax and ordinary ones never exceed their gap at t-1
        gaps = (np.roll(xp, -1) - xp - 1) % L if N > 1 else np.array([L - 1])
        ordinary = ~ov
        assert (v[ordinary & moved] <= gaps[ordinary & moved]).all()


@pytest.mark.parametrize("rule", RULES)
def test_no_overtaking_at_vmax_1(rule):
    # every reading shares the success branch: an overtaker needs v1 > h + vl >= 1 (docs/model.md)
    xs, vs, ovs, sus, _ = numba_trajectory(200, 100, 1, 0.2, 1.0, 500, 3, rule)
    assert ovs[1:, 1:-1].any() and not sus.any()


@pytest.mark.parametrize("rule", RULES[1:])
def test_q0_is_ns_for_every_rule(rule):
    """The rule only reads the failure branch of overtakers: at q = 0 every reading is the NS model."""
    a = numba_trajectory(80, 30, 5, 0.25, 0.0, 200, 4, "headway")
    b = numba_trajectory(80, 30, 5, 0.25, 0.0, 200, 4, rule)
    assert all(np.array_equal(u, w) for u, w in zip(a[:4], b[:4]))


def test_the_stream_is_common_to_every_rule():
    """A (point, seed) draws the same random numbers under every rule: same first-step flags."""
    runs = [numba_trajectory(60, 25, 5, 0.3, 0.5, 1, 9, rule) for rule in RULES]
    assert all(np.array_equal(runs[0][2][1], r[2][1]) for r in runs)  # the overtaker draws


ALL_OVERTAKE = (0, 2**32)  # pthr, qthr: no braking, every vehicle but slots 0 and N-1 an overtaker


def _step(x, v, rule, L=40, vmax=5):
    return reference.step(L, vmax, *ALL_OVERTAKE, list(x), list(v), reference.Xoroshiro128Plus(1, 2), rule)


@pytest.mark.parametrize("rule,want", [("headway", [38, 35]), ("gap", [37, 35]), ("ns-failure", [38, 33])])
def test_a_chain_behind_a_stopped_leader(rule, want):
    """Slot 3 is stopped (slot 0 right in front); overtakers 2 and 1 both fail.  headway: each to the
    cell behind its leader's new cell; gap: one cell further back; ns-failure: within its gap at t."""
    x, v, ov, su = _step([0, 30, 34, 39], [0, 4, 4, 0], rule)
    assert ov == [False, True, True, False] and not any(su)
    assert [x[2], x[1]] == want and x[3] == 39


@pytest.mark.parametrize("rule,want", [("headway", 36), ("gap", 35), ("ns-failure", 33)])
def test_a_failing_overtaker_behind_a_successful_one(rule, want):
    """Slot 2 overtakes slot 3 (lands at 38, in front of 3's new cell 37); slot 1 fails: headway
    stops behind the vehicle its leader passed, gap one cell further back, ns-failure within its gap."""
    x, v, ov, su = _step([10, 32, 34, 36], [0, 4, 4, 0], rule)
    assert su == [False, False, True, False]
    assert x[3] == 38 and x[2] == 37  # the overtaker took slot 3, the passed vehicle slot 2
    assert x[1] == want


def test_q1_platoons_move_rigidly_only_under_headway():
    """p = 0, q = 1: under the headway reading chains of failing overtakers follow their leaders'
    new cells and the ring ends in a rigid rotation at vmax (f = vmax rho); the other readings
    leave gaps behind and stay below it."""
    from nsos import simulate

    rho = 0.5
    f = {rule: simulate(Params(200, rho, 5, 0.0, 1.0, 3000, 2000, rule=rule), 5).flow for rule in RULES}
    assert f["headway"] == pytest.approx(5 * rho, abs=1e-12)
    assert f["gap"] < 5 * rho and f["ns-failure"] < 5 * rho


def test_deterministic_free_flow_state_has_no_successes():
    # an overtaker needs v1 > h + vl: impossible when everybody drives at vmax with gaps >= vmax
    from nsos import simulate

    r = simulate(Params(600, 0.1, 5, 0.0, 0.5, 4000, 3000), 2)
    assert r.draws > 0 and r.successes == 0 and r.flow == 0.5


def test_n_vehicles_rounds_half_up():
    assert n_vehicles(30, 0.05) == 2  # 1.5 -> 2 (Python's round would give 2)
    assert n_vehicles(10, 0.25) == 3  # 2.5 -> 3 (Python's round would give 2)
    assert n_vehicles(1000, 0.1666) == 167
