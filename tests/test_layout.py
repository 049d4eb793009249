"""The job layout (nsos.planning.plan.Plan.blocks): seed blocks split into density runs, then smaller seed
blocks, when plan_cores asks for it; every (seed, density) of a curve in exactly one job."""

import math

import pytest

from nsos.point import config as nsconfig
from nsos import Params
from nsos.planning import costmodel, plan
from nsos.pipeline import estimate
from nsos.drawing.figures import FIGURES


def _plan(cores, path="config.yaml", **over):
    cfg = nsconfig.load(path, base="", overrides={"plan_cores": cores, **over})
    return plan.build(cfg, FIGURES)


def _tiles_exactly(pl, cid):
    c = pl.curves[cid]
    cells = []
    for b in pl.blocks(cid):
        lo, hi = b.rhos or (0, len(c.rhos) - 1)
        cells += [(s, i) for s in range(b.seeds[0], b.seeds[1] + 1) for i in range(lo, hi + 1)]
    return sorted(cells) == [(s, i) for s in range(c.seeds) for i in range(len(c.rhos))]


@pytest.mark.parametrize("cores", [1, 2, 8, 64, 1000])
def test_every_seed_and_density_runs_exactly_once(cores):
    pl = _plan(cores)
    assert all(_tiles_exactly(pl, cid) for cid in pl.curves)
    assert pl.jobs() == len(pl.job_list()) == len({(i, b.name) for i, b in pl.job_list()})


def test_two_cores_keep_one_job_per_seed_block():
    pl = _plan(2)
    assert all(pl.blocks(i) == [plan.Block(s) for s in pl.seed_blocks(i)] for i in pl.curves)


def test_more_cores_split_the_longest_curves_below_the_cap():
    pl = _plan(64)
    cap = pl.job_cap_s()
    total = sum(costmodel.curve_cost_s(c) for c in pl.curves.values())
    assert cap == pytest.approx(total / 64)
    for cid, c in pl.curves.items():
        blocks = pl.blocks(cid)
        for b in blocks:
            one_density = plan.Block(b.seeds, (0, 0))
            # a job is only longer than the cap when it is a single density that cannot be split, or
            # when one more job would leave the curve's jobs shorter than min_job_s on average
            assert (costmodel.job_cost_s(c, b) <= cap or len(b.densities(c)) == 1
                    or costmodel.job_cost_s(c, one_density) > cap
                    or costmodel.curve_cost_s(c) / (len(blocks) + 1) < pl.min_job_s)
    longest = max(costmodel.job_cost_s(pl.curves[i], b) for i, b in pl.job_list())
    # the floor bounds a job below 2 min_job_s: a curve of 2 min_job_s or more is split in two
    assert longest <= max(cap, 2 * pl.min_job_s) * 1.0001


def test_a_single_long_density_is_split_into_seed_blocks_of_whole_vectors():
    c = plan.Curve(Params(20000, 1 / 6, 5, 0.0, 0.0, 100000, 50000), "x", (1 / 6,), seeds=100)
    pl = plan.Plan({"seeds": 100, "seeds_per_job": 100, "plan_cores": 8, "min_job_s": 0}, cap_s=costmodel.curve_cost_s(c) / 3)
    pl.curves[c.id] = c
    blocks = pl.blocks(c.id)
    assert [b.seeds for b in blocks] == [(0, 47), (48, 95), (96, 99)]  # ceil(100/3) = 34 -> 48 lanes
    assert _tiles_exactly(pl, c.id)


def test_block_names_round_trip():
    for b in (plan.Block((0, 99)), plan.Block((100, 199), (3, 17)), plan.Block((7, 7), (0, 0))):
        assert plan.parse_block(b.name) == b
    assert plan.Block((0, 99)).name == "0000-0099" and plan.Block((0, 9), (2, 5)).name == "0000-0009_r002-005"


def test_schedule_is_longest_first():
    assert costmodel.schedule([5, 4, 3, 3, 3], 2) == 10  # LPT: 5+3 | 4+3+3 (the optimum 5+4 | 3+3+3 is 9)
    assert costmodel.schedule([10], 64) == 10
    assert costmodel.schedule([1] * 128, 64) == 2


def test_the_prediction_has_a_critical_path_that_shrinks_with_cores():
    walls = []
    for cores in (2, 8, 64):
        pl = _plan(cores)
        costs = [costmodel.job_cost_s(pl.curves[i], b) + costmodel.JOB_OVERHEAD_S for i, b in pl.job_list()]
        p = estimate.prediction(costs, cores)
        assert p["wall_s"] >= p["critical_s"] - 1e-9 or math.isclose(p["wall_s"], p["critical_s"])
        assert p["wall_s"] >= p["work_s"] / cores - 1e-9
        walls.append(p["wall_s"])
    assert walls[0] > walls[1] > walls[2]
