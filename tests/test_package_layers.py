"""The folders show the layers: every subpackage of nsos is one layer of pyproject.toml's first
import-linter contract (which lint-imports enforces), the package holds no module beside them but
the front ends and the version, and the README's map of the code names each subpackage."""

from pathlib import Path

import tomllib

REPO = Path(__file__).resolve().parents[1]
PACKAGE = REPO / "src/nsos"


def _contract_layers() -> list[str]:
    doc = tomllib.loads((REPO / "pyproject.toml").read_text())
    return doc["tool"]["importlinter"]["contracts"][0]["layers"]


def test_every_subpackage_is_a_layer_of_the_contract():
    subpackages = {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").is_file()}
    layers = [name.removeprefix("nsos.") for name in _contract_layers()]
    assert subpackages == set(layers) - {"__main__", "cli", "_version"}
    assert all("|" not in layer and "." not in layer for layer in layers)


def test_beside_the_subpackages_only_the_front_ends_and_the_version():
    modules = {p.stem for p in PACKAGE.glob("*.py")}
    assert modules == {"__init__", "__main__", "cli", "_version"}


def test_the_readme_map_names_each_subpackage_in_the_contracts_order():
    text = (REPO / "README.md").read_text()
    start = text.index("## Layout")
    block = text[start:text.index("```", text.index("```", start) + 3)]
    order = [name.removeprefix("nsos.") for name in _contract_layers()
             if name.removeprefix("nsos.") not in ("__main__", "cli", "_version")]
    where = [block.index(f"  {name}/ ") for name in order]
    assert where == sorted(where)
