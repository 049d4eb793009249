"""nsos.point.sources: the package modules a module imports, read from the source, counted by hand on
small modules; the closure the workflow hashes (tests/test_workflow_logic.py checks the reruns)."""

import pytest

from nsos.point import sources


def test_the_imports_of_small_modules_counted_by_hand():
    assert sources.imports("nsos.point.readings") == frozenset()  # only __future__
    # from .detection / .kernels import lanes (a subpackage) / .params / .variants / .simulation
    assert sources.imports("nsos.runs.detectors") == {"nsos.runs.detection", "nsos.kernels.lanes", "nsos.point.params",
                                                 "nsos.point.variants", "nsos.runs.simulation"}
    # a package's __init__: from .layout import lane_type, from .run import ... (level 1 inside the package)
    assert sources.imports("nsos.kernels.lanes") == {"nsos.kernels.lanes.layout", "nsos.kernels.lanes.run"}


def test_relative_imports_of_every_level_and_imports_inside_functions():
    # nsos.studies.followup.study: from ..detectors import detect_seeds (level 2, out of the subpackage)
    assert "nsos.runs.detectors" in sources.imports("nsos.studies.followup.study")
    # nsos.analysis.tables imports nsos.runs.simulation inside spacetime(): it runs when that table is made
    assert "nsos.runs.simulation" in sources.imports("nsos.analysis.tables")
    # "from . import kernels": the package itself, with its __init__
    assert "nsos.kernels" in sources.imports("nsos.runs.simulation")


def test_the_closure_follows_imports_and_stops_where_told():
    full = sources.closure(["nsos.runs.detectors"])
    assert {"nsos.kernels.lanes.run", "nsos.kernels.decisions", "nsos.point.vector_width", "nsos.point.readings"} <= set(full)
    cut = sources.closure(["nsos.runs.detectors"], stop=("nsos.kernels",))
    assert not any(m.startswith("nsos.kernels") for m in cut) and "nsos.runs.simulation" in cut
    assert "nsos" not in full  # a parent package's __init__ is not a dependency of its modules
    assert sources.files(["nsos.point.readings"]) == ("point/readings.py",)
    assert "kernels/lanes/__init__.py" in sources.files(["nsos.kernels.lanes"])


def test_an_unknown_module_is_named():
    with pytest.raises(ValueError, match="module='nsos.nothing' is invalid"):
        sources.imports("nsos.nothing")
