"""nsos.sources: the package modules a module imports, read from the source, counted by hand on
small modules; the closure the workflow hashes (tests/test_workflow_logic.py checks the reruns)."""

import pytest

from nsos import sources


def test_the_imports_of_small_modules_counted_by_hand():
    assert sources.imports("nsos.readings") == frozenset()  # only __future__
    # from .detection / .kernels import lanes (a subpackage) / .params / .variants / .simulation
    assert sources.imports("nsos.detectors") == {"nsos.detection", "nsos.kernels.lanes", "nsos.params",
                                                 "nsos.variants", "nsos.simulation"}
    # a package's __init__: from .layout import lane_type, from .run import ... (level 1 inside the package)
    assert sources.imports("nsos.kernels.lanes") == {"nsos.kernels.lanes.layout", "nsos.kernels.lanes.run"}


def test_relative_imports_of_every_level_and_imports_inside_functions():
    # nsos.studies.followup.study: from ..detectors import detect_seeds (level 2, out of the subpackage)
    assert "nsos.detectors" in sources.imports("nsos.studies.followup.study")
    # nsos.tables imports nsos.simulation inside spacetime(): it runs when that table is made
    assert "nsos.simulation" in sources.imports("nsos.tables")
    # "from . import kernels": the package itself, with its __init__
    assert "nsos.kernels" in sources.imports("nsos.simulation")


def test_the_closure_follows_imports_and_stops_where_told():
    full = sources.closure(["nsos.detectors"])
    assert {"nsos.kernels.lanes.run", "nsos.kernels.decisions", "nsos.vector_width", "nsos.readings"} <= set(full)
    cut = sources.closure(["nsos.detectors"], stop=("nsos.kernels",))
    assert not any(m.startswith("nsos.kernels") for m in cut) and "nsos.simulation" in cut
    assert "nsos" not in full  # a parent package's __init__ is not a dependency of its modules
    assert sources.files(["nsos.readings"]) == ("readings.py",)
    assert "kernels/lanes/__init__.py" in sources.files(["nsos.kernels.lanes"])


def test_an_unknown_module_is_named():
    with pytest.raises(ValueError, match="module='nsos.nothing' is invalid"):
        sources.imports("nsos.nothing")
