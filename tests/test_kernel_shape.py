"""The kernels' shape: small files and functions, and the rules in one place
(nsos.kernels.decisions; docs/extending.md, "Where the facts live")."""

import ast
import io
import re
import tokenize
from pathlib import Path

import pytest

from nsos import kernels

ROOT = Path(kernels.__file__).parent
FILES = sorted(p for p in ROOT.rglob("*.py"))


#: the functions that keep more than 12 arguments, and the measurement that says why
MANY_ARGUMENTS = {
    "_row_overtake": "called N times a step; as five tuples NSOS took 1.15-1.22x the time (paired, "
                     "benchmarks/ab_kernels.py): the caller builds the tuples at every call",
}


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_files_and_functions_are_small(path):
    """No kernel file over 450 lines, no function over 80 lines or 12 arguments (a record or a
    tuple where there are more, unless a measurement says the call costs: MANY_ARGUMENTS)."""
    text = path.read_text()
    assert text.count("\n") <= 450
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.FunctionDef):
            assert node.end_lineno - node.lineno + 1 <= 80, node.name
            assert len(node.args.args) <= 12 or node.name in MANY_ARGUMENTS, node.name


#: the lines of a rule, written out (what a kernel calls decisions for instead)
RULE_LINES = {
    "rule 1's acceleration": r"min\((I\()?\w+(\[[^]]*\])? \+ 1\)?, vmax",
    "the slow-to-start threshold": r"p0\w* if \w+(\[[^]]*\])? == 0",
    "the random braking of a velocity": r"-= .*\(\w+ > 0\)",
    "a successful overtaker's velocity": r"reach \+ 1",
}


def _code(text: str) -> str:
    """The source without its comments and strings (docstrings may state a rule)."""
    toks = [t for t in tokenize.generate_tokens(io.StringIO(text).readline)
            if t.type not in (tokenize.COMMENT, tokenize.STRING)]
    return tokenize.untokenize(toks)


@pytest.mark.parametrize("path", [p for p in FILES if p.name != "decisions.py"],
                         ids=lambda p: str(p.relative_to(ROOT)))
def test_no_kernel_writes_a_rule_of_its_own(path):
    """Every kernel calls the rules of kernels/decisions.py."""
    code = _code(path.read_text())
    for what, pattern in RULE_LINES.items():
        assert not re.search(pattern, code), f"{what} written out in {path.name}"


def test_the_patterns_find_the_rules():
    """The control: each pattern finds its rule written out (the lines the kernels had before)."""
    base = _code("vn = min(v[j] + 1, vmax)\nv1 = min(I(V[row + r] + 1), vmax)\nvn -= brake & (vn > 0)\n"
                 "v = reach + 1\nt = p0thr if v[j] == 0\n")
    assert all(re.search(p, base) for p in RULE_LINES.values())
