"""The public API takes the point as one value (nsos.Params) plus what is not the point (seeds,
densities, readings, threads): its signatures, its refusals and the workflow's round trip of a
curve's point."""

import inspect
import types
from dataclasses import replace

import pytest

import nsos
from nsos import Params, ParameterError
from nsos.planning.plan import Curve

#: every entry point that runs a point, and the name of its point argument
ENTRY_POINTS = {"simulate": "P", "simulate_batch": "P", "simulate_readings": "P", "curve_frame": "P",
                "record": "P", "detect": "P", "detect_seeds": "P", "simulate_open": "P", "run_points": "points"}


@pytest.mark.parametrize("name", sorted(ENTRY_POINTS))
def test_each_entry_point_takes_the_point_and_at_most_six_more(name):
    params = list(inspect.signature(getattr(nsos, name)).parameters)
    assert params[0] == ENTRY_POINTS[name]
    assert len(params) - 1 <= 6, params
    assert not set(params) & {"L", "rho", "vmax", "p", "q", "steps", "discard", "rule", "model"}, params


def test_the_modules_are_not_shadowed_by_their_functions():
    import nsos.runs.detectors
    import nsos.runs.simulation

    assert isinstance(nsos.runs.simulation, types.ModuleType) and isinstance(nsos.runs.detectors, types.ModuleType)
    assert nsos.simulate is nsos.runs.simulation.simulate and nsos.detect is nsos.runs.detectors.detect
    assert callable(nsos.simulate) and not isinstance(nsos.simulate, types.ModuleType)


P = Params(100, 0.2, 5, 0.25, 0.5, 60, 20)


@pytest.mark.parametrize("call", [
    lambda: nsos.simulate({"L": 100}, 0), lambda: nsos.simulate_batch((100, 0.2), [0]),
    lambda: nsos.record("P", 0), lambda: nsos.detect(None, 0, [0]), lambda: nsos.simulate_open(3, 0),
    lambda: nsos.run_points([P, "P"], [0])])
def test_a_point_that_is_not_a_params_is_named(call):
    with pytest.raises(ParameterError, match=r"is invalid: the point must be an nsos.Params"):
        call()


def test_a_ring_runner_refuses_the_open_road_and_the_detectors_refuse_what_they_do_not_run():
    O = nsos.open_point(100, 5, 0.25, 0.5, 0.6, 0.7, 60, 20)
    for run in (lambda: nsos.simulate(O, 0), lambda: nsos.simulate_batch(O, [0]), lambda: nsos.record(O, 0)):
        with pytest.raises(ParameterError, match="boundary='open'"):
            run()
    with pytest.raises(ParameterError, match="boundary='open'"):
        nsos.detect(O, 0, [10])
    with pytest.raises(ParameterError, match="model='twolane' is invalid for detectors"):
        nsos.detect(replace(P, model="twolane", q=0.0), 0, [10])
    with pytest.raises(ParameterError, match="rmax=3 is invalid for detectors"):
        nsos.detect(replace(P, rmax=3), 0, [10])


def test_a_sweep_is_the_point_at_each_density_and_checks_each():
    batch = nsos.simulate_batch(P, range(3), rhos=[0.1, 0.3])
    assert [(r.params.rho, r.seed) for r in batch] == [(0.1, 0), (0.1, 1), (0.1, 2), (0.3, 0), (0.3, 1), (0.3, 2)]
    assert all(r.params == replace(P, rho=r.params.rho) for r in batch)
    assert [r.row() for r in batch[3:]] == [nsos.simulate(replace(P, rho=0.3), s).row() for s in range(3)]
    with pytest.raises(ParameterError, match="rho=1.5 is invalid"):
        nsos.simulate_batch(P, [0], rhos=[0.1, 1.5])
    with pytest.raises(ParameterError, match=r"rhos=\[\] is invalid"):
        nsos.simulate_batch(P, [0], rhos=[])
    with pytest.raises(ParameterError, match="a batch is one density sweep"):
        nsos.run_points([P, replace(P, q=0.25)], [0])


def test_record_follows_the_model():
    assert isinstance(nsos.record(P, 1), nsos.Record)
    two = nsos.record(replace(P, rho=0.6, model="twolane"), 1)
    assert isinstance(two, nsos.TwoLaneRecord) and two.x.shape == (P.steps + 1, 60)


def test_every_curve_of_the_workflow_holds_the_point_its_job_rebuilds():
    """workflow/scripts/simulate.py rebuilds each job's point from its params (Curve.job_point and
    the block's densities); the point is the curve's own, under every variant of config.yaml."""
    from nsos.point import config as nsconfig
    from nsos.pipeline.workflow import Workflow

    wf = Workflow(nsconfig.load("config.yaml"))
    curves = [c for plan in wf.plans.values() for c in plan.curves.values()]
    assert {c.variant for c in curves} >= {"headway", "gap", "ns-failure", "twolane"}
    for c in curves:
        assert isinstance(c.point, Params) and c.point.rho == c.rhos[0]
        job = dict(c.job_point())
        assert job.pop("g_every") == c.g_every
        assert Params(rho=c.rhos[0], **job) == c.point, c.id


def test_a_curve_under_a_variant_takes_its_reading_model_and_parameters():
    c = Curve(Params(1000, 0.1, 5, 0.25, 0.25, 2000, 1000), "g", (0.1, 0.2))
    assert c.under("gap", {}).point.rule == "gap" and c.under("twolane", {}).point.model == "twolane"
    v = c.under("vdr", {})
    assert v.point.p0 == 0.75 and v.declared == (("p0", 0.75),) and v.id == c.id + "_p00.75_vdr"
    ns = replace(c, point=replace(c.point, q=0.0)).under("gap", {})
    assert ns.variant == "headway" and ns.point.rule == "headway"  # q = 0: the NS model's shared curve
