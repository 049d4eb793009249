"""The workflow's logic (nsos.pipeline.workflow.Workflow) without Snakemake: the merged plans of the readings,
each job's files and params, the layout check, signatures, priorities, targets; and the layout's
floor (nsos.planning.plan never splits a curve into jobs below the config's min_job_s on average)."""

import re
from pathlib import Path

import pytest

from nsos.point import config as nsconfig
from nsos.planning import costmodel, plan
from nsos import kernels
from nsos.point import paths, sources
from nsos.drawing.figures import FIGURES, figure
from nsos.pipeline.workflow import CORE_SOURCES, Workflow


def _cfg(path="config/ci.yaml", **over):
    return nsconfig.load(path, base="", overrides=over)


@pytest.fixture(scope="module")
def wf():
    return Workflow(_cfg())


def test_the_readings_have_their_plans_and_share_the_ns_curves(wf):
    assert list(wf.plans) == ["", "variants/gap/", "variants/ns-failure/", "variants/twolane/", "variants/vdr/"]
    assert wf.fused == ["gap", "ns-failure"]  # the readings; vdr sets p0, its points are its own
    vdr = wf.plans["variants/vdr/"]
    assert vdr.curves and all(i.endswith("_p00.75_vdr") and c.job_point()["p0"] == 0.75 for i, c in vdr.curves.items())
    main, gap = wf.plans[""], wf.plans["variants/gap/"]
    assert {i for i in gap.curves if i in main.curves} == {i for i, c in main.curves.items() if c.q == 0}
    assert set(wf.curves.curves) == set().union(*(pl.curves for pl in wf.plans.values()))
    assert all(gap.curves[i].rule == "gap" for i in gap.curves if gap.curves[i].q > 0)


def test_every_file_a_table_needs_is_a_job_of_the_merged_layout(wf):
    jobs = {(cid, b) for cid in wf.curves.curves for b in wf.curves.block_names(cid)}
    for variant in wf.plans:
        for f in wf.simulated_figures(wf.reading(variant)):
            if f.source != "sim":
                continue
            for path in wf.sim_files(f.name, variant):
                m = re.fullmatch(r"results/sim/(\S+)/seeds(\S+)\.csv", path)
                assert m and (m.group(1), m.group(2)) in jobs, path


def test_a_jobs_point_holds_its_curve_and_the_densities_of_its_block(wf):
    cid = wf.plans[""].figure_curves[3][0]
    c = wf.curves.curves[cid]
    block = wf.curves.block_names(cid)[0]
    pt = wf.point(cid, block)
    assert (pt["L"], pt["vmax"], pt["p"], pt["q"], pt["rule"]) == (c.L, c.vmax, c.p, c.q, "headway")
    assert pt["rhos"] == list(c.rhos)
    assert wf.seeds("0004-0007") == [4, 5, 6, 7]


def test_a_several_readings_job_simulates_the_base_curve_under_each_reading(wf):
    base = next(i for i in wf.plans[""].curves if wf.plans[""].curves[i].q > 0)
    block = wf.curves.block_names(base)[0]
    pt = wf.fused_point(base, block)
    assert pt["rules"] == ["gap", "ns-failure"] and pt["q"] == wf.curves.curves[base].q
    assert [c.id for c in wf.fused_curves(base)] == [base + "_gap", base + "_nsfailure"]
    assert wf.fused_outputs() == ["results/sim/{curve}_gap/seeds{block}.csv",
                                  "results/sim/{curve}_nsfailure/seeds{block}.csv"]
    assert wf.runtime_min(base, block, fused=True) == 2 * wf.runtime_min(base, block)


def test_readings_with_different_layouts_are_refused():
    w = Workflow(_cfg())
    gap = w.plans["variants/gap/"]
    gap._blocks = {i: [plan.Block((0, 7))] for i in gap.curves}  # one job per curve; the others have two
    with pytest.raises(nsconfig.ConfigError, match="different job layouts"):
        w.check_layouts()


def test_the_signature_follows_the_physics_not_the_layout():
    base = Workflow(_cfg()).simulations_signature()
    assert Workflow(_cfg(seeds_per_job=8, plan_cores=16)).simulations_signature() == base
    assert Workflow(_cfg(seeds=9)).simulations_signature() != base
    assert Workflow(_cfg(L=220)).simulations_signature() != base
    fig02 = {**_cfg()["figures"]["fig02"], "seed": 2}
    assert Workflow(_cfg(figures={"fig02": fig02})).simulations_signature() != base


def _kernel_closure(*entry: str) -> set[str]:
    """The files of src/nsos/kernels that the modules ``entry`` import, themselves included (their
    relative imports, followed, into the lanes' package too: what a model's simulations execute)."""
    import ast

    root = Path(kernels.__file__).parent
    seen, todo = set(), list(entry)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        here = Path(name).parent
        for node in ast.walk(ast.parse((root / name).read_text())):
            if isinstance(node, ast.ImportFrom) and node.level >= 1 and node.module:
                base = here
                for _ in range(node.level - 1):
                    base = base.parent
                target = base / node.module.replace(".", "/")
                package = target / "__init__.py"
                todo.append(str(package if (root / package).exists() else target.with_suffix(".py")))
    return seen


def test_each_models_sources_are_the_kernels_it_executes():
    """A model's source hash covers exactly the kernel files its entry modules import, so an edit of
    any other kernel file reruns none of its simulations (nsos.point.variants.Model.kernels, followed by
    nsos.point.sources; checked here by a walk of the kernels' relative imports of its own)."""
    from nsos.pipeline.workflow import model_sources

    def kernel_files(model):
        return {f.removeprefix("kernels/") for f in model_sources(model) if f.startswith("kernels/")}

    assert kernel_files("nsos") == _kernel_closure("__init__.py", "lanes/__init__.py", "rules.py")
    assert kernel_files("twolane") == _kernel_closure("twolane.py")


def test_the_hashes_cover_the_sources_that_define_the_results(wf):
    assert {"kernels/rules.py", "kernels/lanes/run.py", "kernels/decisions.py", "point/vector_width.py"} <= set(CORE_SOURCES)
    assert {"point/readings.py", "point/variants.py", "point/params.py", "runs/simulation.py", "runs/observables.py"} <= set(CORE_SOURCES)
    assert "kernels/twolane.py" not in CORE_SOURCES
    assert len({wf.core_hash, wf.table_hash, wf.report_hash, wf.plot_hash(figure(3))}) == 4
    assert wf.plot_hash(figure(3)) != wf.plot_hash(figure(4))


def test_longer_jobs_come_first(wf):
    main = wf.plans[""]
    jobs = [(costmodel.job_cost_s(main.curves[i], b), wf.priority(i, b.name)) for i, b in main.job_list()]
    longest = max(jobs)
    assert longest[1] == max(p for _, p in jobs)
    assert all(wf.runtime_min(i, b.name) >= 5 for i, b in main.job_list())


def test_targets(wf):
    targets = wf.all_targets()
    assert paths.report() in targets and paths.claims() in targets
    assert len([t for t in targets if t.startswith("paper_figures/")]) == 2 * len(FIGURES)
    v = wf.variants.targets()
    assert v[0] == paths.VARIANTS_TABLE
    numbers = wf.config["variants"]["figures"]
    two = [n for n in numbers if n in wf.config["variants"]["twolane"]["figures"]]
    # (readings, vdr) x figures x (pdf, png), the two-lane road's figures, its comparison figure
    assert len(v) - 1 == 3 * 2 * len(numbers) + 2 * len(two) + 2
    assert f"paper_figures/variants/vdr/{figure(12).name}.png" in v
    assert f"paper_figures/variants/gap/{figure(3).name}.png" in v
    assert f"paper_figures/variants/twolane/{figure(3).name}.png" in v
    assert f"paper_figures/variants/twolane/{figure(12).name}.png" not in v  # g(r) does not apply
    assert "paper_figures/variants/twolane/twolane_compare.png" in v
    assert wf.variants.claims() == {"headway": "results/claims.json", "gap": "results/variants/gap/claims.json",
                                    "ns-failure": "results/variants/ns-failure/claims.json",
                                    "twolane": "results/variants/twolane/claims.json",
                                    "vdr": "results/variants/vdr/claims.json"}
    rx = re.compile(wf.variants.regex())
    assert rx.fullmatch("") and rx.fullmatch("variants/gap/") and not rx.fullmatch("variants/headway/")


def test_table_and_report_params_are_only_their_keys(wf):
    assert wf.table_params(figure(12).name) == {"bootstrap": 50, "correlation": {"noise_sigmas": 3, "min_points": 3},
                                                "figures": {"fig12": {"rho": 0.1666}}}
    assert "grids" not in wf.report_params()
    inputs = wf.report_inputs("variants/gap/")
    assert all(t.startswith("results/variants/gap/tables/") for t in inputs["tables"])
    assert inputs["provenance"] == paths.PROVENANCE


def test_variants_figures_must_be_drawn_from_simulations():
    cfg = _cfg()
    cfg["variants"]["figures"] = [3, 2]
    with pytest.raises(nsconfig.ConfigError, match=r"variants.figures.*\[2\]"):
        Workflow(cfg)


def test_paths_of_a_reading_round_trip():
    for r in ("headway", "gap", "ns-failure"):
        assert paths.reading(paths.variant(r)) == r
    name = figure(3).name
    assert paths.table(name) == f"results/tables/{name}.csv"
    assert paths.figure(name, "png", "variants/gap/") == f"paper_figures/variants/gap/{name}.png"
    with pytest.raises(ValueError):
        paths.reading("variants/nosuch/")


@pytest.mark.parametrize("cores", [2, 64, 1000])
def test_no_layout_splits_below_the_floor(cores):
    pl = plan.build(_cfg("config.yaml", plan_cores=cores), FIGURES)
    assert pl.job_cap_s() >= pl.min_job_s == 30
    for cid, c in pl.curves.items():
        blocks = pl.blocks(cid)
        if len(blocks) > len(pl.seed_blocks(cid)):
            mean = sum(costmodel.job_cost_s(c, b) for b in blocks) / len(blocks)
            assert mean >= pl.min_job_s * 0.999, (cid, mean)


def test_the_reduced_config_is_not_split_on_a_cluster():
    pl = plan.build(_cfg(plan_cores=64, seeds_per_job=128), FIGURES)
    assert all(pl.blocks(i) == [plan.Block(s) for s in pl.seed_blocks(i)] for i in pl.curves)


def test_the_two_lane_road_simulates_its_figures_alone_at_its_seeds(wf):
    """Only the figures of variants.twolane.figures, its q > 0 curves at variants.twolane.seeds and
    never fused with the readings; its q = 0 curves are the main run's (the NS model)."""
    two, main = wf.plans["variants/twolane/"], wf.plans[""]
    cfg = wf.config["variants"]["twolane"]
    assert set(two.figure_curves) == {n for n in cfg["figures"] if n in two.figure_curves} != set()
    assert "twolane" not in wf.fused
    for i, c in two.curves.items():
        if c.q > 0:
            assert i.endswith("_twolane") and c.variant == "twolane" and c.seeds == cfg["seeds"]
            pt = wf.point(i, two.block_names(i)[0])
            assert pt["model"] == "twolane" and pt["rule"] == "headway"
        else:
            assert i in main.curves and main.curves[i].seeds == c.seeds
    assert wf.variants.report_claims("variants/twolane/") == [1, 3, 4, 5, 6, 7, 8]
    assert wf.variants.report_claims("variants/gap/") is None
    tables = wf.report_inputs("variants/twolane/")["tables"]
    assert tables and all(t.startswith("results/variants/twolane/tables/") for t in tables)
    assert not any(figure(n).name in t for n in (9, 10, 11, 12, 13, 14) for t in tables)


def test_twolane_compare_must_be_one_of_its_figures():
    cfg = _cfg()
    cfg["variants"]["twolane"]["compare"] = 5
    cfg["variants"]["twolane"]["figures"] = [3, 7]
    with pytest.raises(nsconfig.ConfigError, match=r"variants.twolane.compare"):
        Workflow(cfg).variants.targets()


def test_each_model_reruns_on_its_own_kernel(wf, monkeypatch):
    """An edit of the ring's kernels (rules.py, the lanes) changes the ring's source hash and not the
    two-lane road's, an edit of twolane.py the reverse: each reruns only that model's simulations
    (and the warm-up that compiles it)."""

    two = next(i for i, c in wf.plans["variants/twolane/"].curves.items() if c.q > 0)
    ring = next(iter(wf.plans[""].curves))
    assert wf.code_hash(two) == wf.model_hashes["twolane"] != wf.code_hash(ring) == wf.core_hash
    assert wf.warm_flag(two) != wf.warm_flag(ring) and "twolane" in wf.warm_flag(two)
    real = sources.source_hash

    def edited(name):
        def h(names):
            return real(names) + ("*" if f"kernels/{name}" in names else "")
        return h

    for name, moved, kept in (("lanes/nsos.py", "nsos", "twolane"), ("rules.py", "nsos", "twolane"),
                              ("twolane.py", "twolane", "nsos")):
        monkeypatch.setattr(sources, "source_hash", edited(name))
        after = Workflow(wf.config)
        assert after.model_hashes[moved] != wf.model_hashes[moved], name
        assert after.model_hashes[kept] == wf.model_hashes[kept], name


def test_a_study_param_does_not_depend_on_the_key_order_of_its_file():
    """Snakemake compares params including dict key order: a study section re-dumped with sorted
    keys must give the same param (nsos.point.config.canonical), nested dicts and lists included."""
    from nsos.point import config as nsconfig

    a = {"ring": {"L": 300, "steps": 10, "series": {"q": [0.0], "p": 0.25}}, "seeds": 3, "pts": [{"y": 1, "x": 2}]}
    b = {"pts": [{"x": 2, "y": 1}], "seeds": 3, "ring": {"series": {"p": 0.25, "q": [0.0]}, "steps": 10, "L": 300}}
    assert repr(nsconfig.canonical(a)) == repr(nsconfig.canonical(b))
    assert nsconfig.canonical(a) == a and list(nsconfig.canonical(a)) == ["pts", "ring", "seeds"]


@pytest.mark.parametrize("key", ["L", "vmax", "steps", "discard"])
def test_the_schema_takes_a_points_integer_keys_from_params(key):
    """The config keys named after a point's integer fields have the type and range that
    nsos.point.params validates (nsos.point.fields.INT_RANGES): a value params refuses, the schema refuses,
    naming the key; where the workflow asks for more (L >= 10, steps >= 2) it only narrows them."""
    from nsos.point.fields import INT_RANGES

    lo, hi = INT_RANGES[key]
    prop = nsconfig.schema()["properties"][key]
    assert prop["type"] == "integer" and prop["minimum"] >= lo and prop.get("maximum") == hi
    for bad in ([hi + 1] if hi is not None else []) + [lo - 1, 2.5]:
        with pytest.raises(nsconfig.ConfigError, match=rf"config key '{key}' is invalid"):
            _cfg(**{key: bad})


def test_the_workflow_reads_the_figure_registries_without_importing_pyplot():
    """Every snakemake invocation imports nsos.pipeline.workflow (common.smk); the study figure registries it
    reads sit beside their drawing code, which imports pyplot and seaborn only when it draws."""
    import subprocess
    import sys

    code = ("import sys, nsos.pipeline.workflow; from nsos.studies.followup import plots; plots.figure('phase'); "
            "print(sorted(m for m in ('matplotlib.pyplot', 'seaborn') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def _hashes(w) -> dict:
    studies = {(name if kind == "sim" else f"{name}_{kind}"): h for name, kinds in w.studies.hashes.items()
               for kind, h in kinds.items()}
    return {"nsos": w.model_hashes["nsos"], "twolane": w.model_hashes["twolane"], "tables": w.table_hash,
            "report": w.report_hash, **studies}


def _moved(wf, monkeypatch, name) -> set:
    """The hashes that change when the package file ``name`` is edited."""
    real = sources.source_hash
    monkeypatch.setattr(sources, "source_hash", lambda names: real(names) + ("*" if name in names else ""))
    before, after = _hashes(wf), _hashes(Workflow(wf.config))
    monkeypatch.setattr(sources, "source_hash", real)
    return {k for k in before if before[k] != after[k]}


@pytest.mark.parametrize("name,moves,stays", [
    ("runs/outflow.py", {"vdr", "vdr_report", "vdr_plot"}, {"followup", "theory", "nsos", "report"}),
    ("analysis/synchronized.py", {"followup", "followup_report"}, {"vdr", "theory", "nsos", "followup_plot"}),
    ("studies/theory/cluster.py", {"theory"}, {"followup", "vdr", "nsos", "theory_plot"}),
    ("kernels/openroad.py", {"followup"}, {"vdr", "theory", "nsos", "twolane"}),
    ("point/vector_width.py", {"nsos", "twolane", "followup", "vdr", "theory"}, set()),
    ("kernels/twolane.py", {"twolane"}, {"nsos"}),
    ("studies/vdr/plots.py", {"vdr_plot"}, {"vdr", "vdr_report", "followup_plot"}),
])
def test_an_edit_reruns_the_studies_that_import_it(wf, monkeypatch, name, moves, stays):
    """Each study's simulations, report and figures hash what their entry module imports,
    transitively (nsos.point.sources): an edit of a module moves the hashes of exactly the studies that
    import it (the cases counted by hand: runs/outflow.py is the slow-to-start study's, analysis/synchronized.py
    the follow-up's, the cluster theory the theory's, the open road's kernel only the follow-up's
    simulations, point/vector_width.py, which the kernels import, everything that simulates)."""
    moved = _moved(wf, monkeypatch, name)
    assert moves <= moved and not stays & moved, moved


def test_every_hash_moves_exactly_with_the_files_its_modules_import(wf, monkeypatch):
    """No hand list: for every file of the package, the hashes an edit moves are those whose entry
    modules import it (nsos.point.sources.files), and the package's own __init__ moves none."""
    from nsos.point import sources
    from nsos.studies import STUDIES
    from nsos.pipeline.workflow import model_sources

    files = {"nsos": set(model_sources("nsos")), "twolane": set(model_sources("twolane")),
             "tables": set(sources.files(["nsos.analysis.tables"])), "report": set(sources.files(["nsos.report"]))}
    for S in STUDIES.values():
        for kind, module in S.modules.items():
            own = f"studies/{S.name}/declaration.py"  # the declaration calls the entry module
            files[S.name if kind == "sim" else f"{S.name}_{kind}"] = {*sources.files([module]), own}
    for name in sorted({f for fs in files.values() for f in fs} | {"__init__.py"}):
        assert _moved(wf, monkeypatch, name) == {k for k, fs in files.items() if name in fs}, name
