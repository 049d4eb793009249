"""The n-cluster approximation of the NS model (nsos.studies.theory, docs/theory.md) on its known answers:
exact at vmax = 1 from n = 2 on, the site-oriented mean field's closed form at n = 1, vehicles
conserved, p = 1 at rest, the vmax = 1 flow against the simulation, and at vmax = 2 a deviation from
the simulation that shrinks with n, as Schreckenberg et al. (1995) report."""

import math
import re

import numpy as np
import pytest

from nsos import Params
import nsos
from nsos import cli
from nsos.point.params import ParameterError
from nsos.studies.theory import cluster_flow, exact_flow_vmax1

RHOS = (0.05, 0.2, 0.35, 0.5, 0.65, 0.9)


@pytest.mark.parametrize("p", [0.1, 0.25, 0.5, 0.75])
@pytest.mark.parametrize("n", [2, 3])
def test_from_two_sites_on_the_clusters_are_exact_at_vmax_1(n, p):
    """At vmax = 1 the stationary state is a Markov chain of the occupations (the 2-cluster measure),
    so every n >= 2 has the exact flow [1 - sqrt(1 - 4(1-p) rho (1-rho))]/2 as its fixed point."""
    for rho in RHOS:
        st = cluster_flow(rho, 1, p, n, tol=1e-12)
        assert st.converged and abs(st.flow - exact_flow_vmax1(rho, p)) < 1e-9, (rho, st)


@pytest.mark.parametrize("vmax", [1, 3])
def test_one_site_is_the_site_oriented_mean_field(vmax):
    """n = 1, the product measure: at vmax = 1 a vehicle moves iff the cell ahead is empty (1 - rho)
    and it does not brake (1 - p): J = (1 - p) rho (1 - rho) after one map.  At any vmax the map
    conserves the vehicles (the occupied share stays rho) and p = 1 leaves every vehicle at rest."""
    for rho in RHOS:
        assert cluster_flow(rho, 1, 0.3, 1).flow == pytest.approx(0.7 * rho * (1 - rho), abs=1e-15)
        for n in (1, 2):
            st = cluster_flow(rho, vmax, 0.3, n)
            assert abs(st.density() - rho) < 1e-12 and abs(st.P.sum() - 1) < 1e-12
            assert cluster_flow(rho, vmax, 1.0, n).flow == 0.0


def test_the_exact_vmax_1_flow_is_the_simulation_s():
    """The closed form against the ring (L = 5000, 8 seeds): within 4σ of the seeds' mean."""
    for rho, p in ((0.2, 0.25), (0.5, 0.5), (0.7, 0.1)):
        fs = np.array([r.flow for r in nsos.simulate_batch(Params(5000, rho, 1, p, 0.0, 6000, 1000),
                                                           range(8), threads=1)])
        se = fs.std(ddof=1) / math.sqrt(len(fs))
        assert abs(fs.mean() - exact_flow_vmax1(rho, p)) < 4 * se + 1e-12, (rho, p, fs.mean(), se)


def test_at_vmax_2_the_deviation_from_the_simulation_shrinks_with_n():
    """Schreckenberg et al. (1995): at vmax = 2 larger clusters approach the simulations.  Here
    |f_n − f_sim| falls with n = 1, 2, 3 at rho = 0.2, 0.3, 0.5 (p = 0.25), and n = 3 and 4 are
    within 0.01 (not monotonic beyond: at rho = 0.3 n = 4 overshoots by 1e-3, docs/theory.md)."""
    for rho in (0.2, 0.3, 0.5):
        fs = np.array([r.flow for r in nsos.simulate_batch(Params(2000, rho, 2, 0.25, 0.0, 6000, 2000),
                                                           range(8), threads=1)])
        dev = [abs(cluster_flow(rho, 2, 0.25, n).flow - fs.mean()) for n in (1, 2, 3, 4)]
        assert dev[0] > dev[1] > dev[2] and max(dev[2:]) < 0.01, (rho, dev)


def test_at_p_0_the_fixed_point_is_the_random_start_s_where_the_map_converges():
    """p = 0 (docs/theory.md, "p → 0"): from the random start the 2-cluster map at vmax = 1 reaches
    min(rho, 1 − rho), the deterministic model's flow from a random start, away from rho = 1/2;
    at rho = 1/2 it slows down as the model's relaxation does and stops unconverged."""
    for rho in (0.2, 0.3, 0.7):
        st = cluster_flow(rho, 1, 0.0, 2, tol=1e-12)
        assert st.converged and abs(st.flow - min(rho, 1 - rho)) < 1e-9
    st = cluster_flow(0.5, 1, 0.0, 2, max_iter=2000)
    assert not st.converged and st.iterations == 2000 and abs(st.flow - 0.5) < 1e-3


@pytest.mark.parametrize("args,needle", [((0.3, 5, 0.25, 0), "n=0"), ((0.3, 0, 0.25, 1), "vmax=0"),
                                         ((0.3, 5, 1.5, 1), "p=1.5"), ((0.0, 5, 0.25, 1), "rho=0.0"),
                                         ((0.3, 5, 0.25, 4), "n=4 is too large at vmax=5")])
def test_bad_input_is_named(args, needle, tmp_path, capsys):
    with pytest.raises(ParameterError, match=needle):
        cluster_flow(*args)
    rho, vmax, p, n = args
    out = tmp_path / "c.csv"
    argv = ["cluster", "--rho", str(rho), "--vmax", str(vmax), "--p", str(p), "--n", str(n), "--out", str(out)]
    assert cli.main(argv) == 2 and not out.exists() and needle in capsys.readouterr().err


def test_the_cli_writes_one_row_per_cluster_size_and_density(tmp_path):
    import pandas as pd

    out = tmp_path / "c.csv"
    assert cli.main(["cluster", "--vmax", "1", "--p", "0.5", "--n", "1,2", "--rho", "0.2,0.5", "--out", str(out)]) == 0
    df = pd.read_csv(out)
    assert list(df.columns) == ["rho", "vmax", "p", "q", "rule", "n", "flow", "iterations", "error", "converged"]
    assert len(df) == 4 and df["converged"].all()
    two = df[df["n"] == 2]
    assert np.allclose(two["flow"], [exact_flow_vmax1(r, 0.5) for r in two["rho"]], atol=1e-9)


def test_the_study_compares_each_curve_and_names_a_bad_config():
    """study.curves takes the NS curves of Figs. 3 and 4 from the config; study.compare on a made-up
    curve finds its largest deviation, leaves unconverged points out and names them."""
    import pandas as pd

    from nsos.point import config as nsconfig
    from nsos.studies.theory import study

    cfg = nsconfig.load("config/ci.yaml", base="")
    got = study.curves(cfg)
    assert len(got) == 16 and (5, 0.25, 1.0) in got and (1, 0.0, 0.25) in got and (3, 0.25, 0.0) in got
    cur = pd.DataFrame({"vmax": 2, "p": 0.25, "q": 0.0, "n": 1, "rho": [0.1, 0.2, 0.3], "flow_sim": [0.2, 0.3, 0.4],
                        "flow_se": [0.01, 0.0, 0.02], "flow_theory": [0.19, 0.25, 0.9],
                        "converged": [True, True, False], "iterations": 5, "error": 0.0,
                        "flow_L": [0.21, 0.3, 0.4], "flow_L_se": [0.005, 0.0, 0.01]})
    row = study.compare(cur).iloc[0]
    assert row.max_z_ring == pytest.approx(4.0)  # against the ring alone: |0.19 - 0.21| / 0.005
    assert (row.points, row.unconverged, row.at_rho) == (2, 1, 0.2)
    assert row.max_abs_dev == pytest.approx(0.05) and row.mean_dev == pytest.approx(-0.03) and row.max_z == pytest.approx(1.0)
    tc = {"n": [1, 3, 4], "n_overtaking": [1, 2, 3]}
    assert study.sizes(5, 0.0, tc) == [1, 3] and study.sizes(5, 0.5, tc) == [1, 2]  # too large: skipped
    ok = {"n": [1], "n_overtaking": [1], "tol": 1e-10, "max_iter": 10, "L_extrapolate": 200}
    for bad, needle in (({**ok, "n": [0]}, "theory.n="), ({**ok, "n_overtaking": []}, "theory.n_overtaking="),
                        ({**ok, "tol": 0}, "theory.tol=0"), ({**ok, "max_iter": 2.5}, "theory.max_iter=2.5"),
                        ({**ok, "L_extrapolate": 5}, "theory.L_extrapolate=5")):
        with pytest.raises(ParameterError, match=re.escape(needle)):
            study.check(bad)


def test_the_nsos_map_at_q_0_is_the_ns_map_and_conserves_the_vehicles():
    """nsos_cluster_flow at q = 0 gives the NS map's flows (to 1e-12: the same sums in another
    order), and at q > 0 the closed boundary keeps the occupied share at rho (n = 1: to 1e-8 at
    q <= 0.5; at q = 1, where platoons of failed overtakers reach past the window, to 1e-4)."""
    from nsos.studies.theory import ns_cluster_flow, nsos_cluster_flow

    for vmax, n in ((2, 2), (5, 1), (5, 2)):
        for rho in (0.1, 0.5):
            assert abs(nsos_cluster_flow(rho, vmax, 0.25, 0.0, n).flow - ns_cluster_flow(rho, vmax, 0.25, n).flow) < 1e-12
    for q in (0.25, 0.5, 1.0):
        st = cluster_flow(0.5, 5, 0.25, 1, q=q)
        assert st.converged and abs(st.density() - 0.5) < (1e-8 if q <= 0.5 else 1e-4) and st.q == q
        far = cluster_flow(0.5, 5, 0.25, 1, q=q, reach=15)  # the window's reach, 10 -> 15 cells
        assert abs(far.flow - st.flow) < 1e-3, (q, far.flow, st.flow)


def test_the_nsos_map_raises_the_jammed_flow_as_the_simulation_does():
    """At rho = 0.5 (jammed), vmax = 5, p = 0.25: the simulated NSOS flow at q = 0.25, 0.5 lies above
    the NS flow, and the n = 1 map's lies above the NS mean field's by at least 80 % of the
    simulated rise; at q = 0.25 the deviation from the simulation shrinks from n = 1 to n = 2
    (docs/theory.md)."""
    ns_sim = np.array([r.flow for r in nsos.simulate_batch(Params(1000, 0.5, 5, 0.25, 0.0, 4000, 1000),
                                                           range(8), threads=1)])
    ns_th = cluster_flow(0.5, 5, 0.25, 1).flow
    for q in (0.25, 0.5):
        sim = np.array([r.flow for r in nsos.simulate_batch(Params(1000, 0.5, 5, 0.25, q, 4000, 1000),
                                                            range(8), threads=1)])
        th = cluster_flow(0.5, 5, 0.25, 1, q=q).flow
        assert sim.mean() > ns_sim.mean() + 0.02 and th - ns_th > 0.8 * (sim.mean() - ns_sim.mean()), (q, th, sim.mean())
        if q == 0.25:
            two = cluster_flow(0.5, 5, 0.25, 2, q=q)
            assert two.converged and abs(two.flow - sim.mean()) < abs(th - sim.mean()), (two.flow, th, sim.mean())


def _synthetic(peaks_sim, peaks_th, rise_sim, rise_th):
    """Made-up curves at vmax = 5: triangles peaking at peaks[(p, q)], q > 0 lifted by rise above the peak."""
    import pandas as pd

    rows = []
    for (p, q), ps in peaks_sim.items():
        for rho in np.round(np.arange(0.05, 0.96, 0.05), 2):
            def tri(peak, lift):
                return (rho / peak if rho <= peak else (1 - rho) / (1 - peak)) * 0.5 + (lift if q > 0 and rho > 0.3 else 0)
            rows.append({"vmax": 5, "p": p, "q": q, "n": 1, "rho": rho, "flow_sim": tri(ps, rise_sim), "flow_se": 1e-3,
                         "flow_theory": tri(peaks_th[(p, q)], rise_th), "converged": True, "iterations": 1, "error": 0.0})
    return pd.DataFrame(rows)


def test_the_theory_claims_verdicts_on_made_up_curves():
    """T2: peaks that move with p only give "reproduced"; moving with q in the theory only, "partly".
    T1: a rise of 20σ in both gives "reproduced", a theory falling where the simulation rises "not
    reproduced"; the ablation row at rho = 0.5 is the map's own (passing alone a part of the rise)."""
    from nsos.studies.theory import study

    fixed = {(0.0, 0.0): 0.15, (0.0, 0.5): 0.15, (0.25, 0.0): 0.25, (0.25, 0.5): 0.25}
    moving = {(0.0, 0.0): 0.15, (0.0, 0.5): 0.45, (0.25, 0.0): 0.25, (0.25, 0.5): 0.55}
    assert study.transition_verdict(_synthetic(fixed, fixed, 0.02, 0.02), 5)["verdict"] == "reproduced"
    assert study.transition_verdict(_synthetic(fixed, moving, 0.02, 0.02), 5)["verdict"] == "partly"
    up = study.rise_verdict(_synthetic(fixed, fixed, 0.02, 0.02), 5, "headway")
    assert up["verdict"] == "reproduced" and all(r["agree"] == 1.0 for r in up["curves"])
    assert study.rise_verdict(_synthetic(fixed, fixed, 0.02, -0.02), 5, "headway")["verdict"] == "not reproduced"
    t = {(r["p"], r["q"]): r for r in up["terms"]}
    assert 0 < t[(0.25, 0.5)]["passing"] < t[(0.25, 0.5)]["rise"]


def test_the_extrapolation_in_1_over_L_is_exact_for_a_1_over_L_bias():
    """f(L) = f_inf + a / L on two rings gives f_inf back, and σ combines the rings' σ with the
    weights L1 / (L1 - L2) and L2 / (L1 - L2) (1000 and 200: 5/4 and 1/4)."""
    from nsos.studies.theory.study import extrapolate

    f, s = extrapolate(0.3 + 0.14 / 1000, 0.004, 1000, 0.3 + 0.14 / 200, 0.008, 200)
    assert f == pytest.approx(0.3, abs=1e-15) and s == pytest.approx(math.hypot(1.25 * 0.004, 0.25 * 0.008))


def test_a_small_ring_in_another_state_is_not_extrapolated():
    """Where the two rings' flows differ by more than SAME_STATE (5 %) of the main ring's, the main ring
    stands alone (its σ); within it the 1/L extrapolation.  p = 0, q = 1, rho = 0.98 of the main run:
    4.9 on 1000 cells (the rigid platoon), 1.96 on 200."""
    from nsos.studies.theory.study import SAME_STATE, infinite_ring

    f, s, same = infinite_ring([4.9, 0.3 + 0.14 / 1000, 1.0], [0.0, 0.004, 0.01], 1000,
                               [1.96, 0.3 + 0.14 / 200, 1.0 + 1.001 * SAME_STATE], [0.0, 0.008, 0.01], 200)
    assert list(same) == [False, True, False]
    assert f[0] == 4.9 and s[0] == 0.0 and f[2] == 1.0 and s[2] == 0.01
    assert f[1] == pytest.approx(0.3, abs=1e-15) and s[1] == pytest.approx(math.hypot(1.25 * 0.004, 0.25 * 0.008))


def test_an_exact_value_s_rounding_gives_no_z():
    """A deterministic run's seeds agree up to rounding (σ ~ 1e-17): no z there, as for σ = 0; the
    points where the main ring stands alone are counted."""
    import pandas as pd

    from nsos.studies.theory import study

    cur = pd.DataFrame({"vmax": 5, "p": 0.0, "q": 1.0, "n": 1, "rho": [0.5, 0.98], "flow_sim": [0.5, 4.9],
                        "flow_se": [1e-17, 0.0], "flow_theory": [0.5 + 1e-10, 4.0], "converged": True,
                        "iterations": 5, "error": 0.0, "flow_L": [0.5, 4.9], "flow_L_se": [0.0, 0.0],
                        "extrapolated": [True, False]})
    row = study.compare(cur).iloc[0]
    assert math.isnan(row.max_z) and math.isnan(row.max_z_ring) and row.ring_only == 1


def test_the_exact_vmax1_flow_against_the_extrapolated_ring():
    """vmax = 1, p = 0.25: the 2-cluster flow is exact for the infinite ring (Schadschneider &
    Schreckenberg).  A finite ring lies above it by about 0.14 / L (docs/theory.md); the extrapolation
    from 1000 and 200 cells (32 seeds, 4000 sampled steps) agrees with it within 4σ at every density."""
    import pandas as pd

    from nsos.studies.theory import study
    from nsos.studies.theory.cluster import exact_flow_vmax1

    rhos = np.array([0.2, 0.36, 0.5, 0.7])
    f1, s1 = study.ring_flows(1, 0.25, 0.0, "headway", rhos, 1000, 32, 5000, 1000)
    table = pd.DataFrame({"L": 1000, "vmax": 1, "p": 0.25, "q": 0.0, "steps": 5000, "discard": 1000, "rho": rhos,
                          "n_seeds": 32, "flow_mean": f1, "flow_se": s1})
    tc = {"n": [2], "n_overtaking": [1], "tol": 1e-12, "max_iter": 3000, "L_extrapolate": 200}
    cur = study.run_curve({study.FIGURES[3]: table}, 1, 0.25, 0.0, tc, "headway")
    exact = np.array([exact_flow_vmax1(r, 0.25) for r in rhos])
    assert np.allclose(cur["flow_theory"], exact, atol=1e-9)
    z = (cur["flow_sim"] - exact) / cur["flow_se"]
    assert (np.abs(z) < 4).all(), z.to_numpy()
    with pytest.raises(ParameterError, match="theory.L_extrapolate=1000"):
        study.run_curve({study.FIGURES[3]: table}, 1, 0.25, 0.0, {**tc, "L_extrapolate": 1000}, "headway")
    with pytest.raises(ParameterError, match="rho=0.36 is not N/L"):
        study.run_curve({study.FIGURES[3]: table}, 1, 0.25, 0.0, {**tc, "L_extrapolate": 210}, "headway")
