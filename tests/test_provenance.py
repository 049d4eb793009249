"""License, citation, version, provenance stamps, and every figure rendered from the published tables."""

import fcntl
import json
import os
import pty
import shutil
import struct
import subprocess
import sys
import termios
from pathlib import Path

import jsonschema
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest
import yaml

import nsos
from nsos.drawing import figures, plotting
from nsos.point import provenance
from nsos.pipeline import render

REPO = Path(__file__).resolve().parents[1]
PUBLISHED = REPO / "docs" / "results"
NSOS = [sys.executable, "-m", "nsos.cli"]


def test_citation_validates_against_the_cff_schema():
    cff = yaml.safe_load((REPO / "CITATION.cff").read_text())
    schema = json.loads((REPO / "tests/data/citation-cff-1.2.0.schema.json").read_text())
    jsonschema.validate(cff, schema)
    assert cff["version"] == nsos.__version__ and cff["license"] == "BSD-3-Clause"
    ref = cff["references"][0]
    assert ref["doi"] == nsos.point.paper.DOI and ref["year"] == 2016


def test_license_is_bsd_3_clause_with_the_projects_name():
    text = (REPO / "LICENSE").read_text()
    assert text.startswith("BSD 3-Clause License\n\nCopyright (c) 2026, the nsos developers\n")
    for clause in ("1. Redistributions of source code must retain", "2. Redistributions in binary form must reproduce",
                   "3. Neither the name of the copyright holder nor the names of its", "EVEN IF ADVISED OF THE "
                   "POSSIBILITY OF SUCH DAMAGE."):
        assert clause in text


def test_version_option():
    r = subprocess.run(NSOS + ["--version"], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == f"nsos {nsos.__version__}"


RECORD = {"commit": "0123abc", "dirty": True, "versions": {"nsos": "x", "numba": "y", "numpy": "z", "snakemake": "w"},
          "config_sha256": "ab" * 32, "config": {}}


def _draw(tmp_path, name, record, y=(3, 4)):
    fig, ax = plt.subplots()
    ax.plot([1, 2], list(y))
    pdf, png = tmp_path / f"{name}.pdf", tmp_path / f"{name}.png"
    plotting.save(fig, pdf, png, record)
    return pdf, png


def test_stamp_is_in_the_metadata_and_stripped_by_one_helper(tmp_path):
    plain = _draw(tmp_path, "plain", None)
    stamped = _draw(tmp_path, "stamped", RECORD)
    other = _draw(tmp_path, "other", RECORD, y=(4, 3))
    text = provenance.png_text(stamped[1].read_bytes())
    assert text[provenance.PNG_KEY] == provenance.stamp(RECORD) and "0123abc (dirty)" in text[provenance.PNG_KEY]
    assert provenance.stamp(RECORD).encode() in stamped[0].read_bytes().replace(b"\\(", b"(").replace(b"\\)", b")")
    for a, b in zip(plain, stamped):
        assert a.read_bytes() != b.read_bytes() and provenance.same_output(a, b)
    for a, b in zip(stamped, other):
        assert not provenance.same_output(a, b)


def test_report_carries_the_stamp_in_its_first_lines(tmp_path):
    from nsos import report

    cfg = yaml.safe_load((REPO / "config/ci.yaml").read_text())
    sub = report.report_config(cfg)
    with_stamp = report.markdown([], sub, RECORD)
    assert with_stamp.splitlines()[2].startswith("Provenance: commit 0123abc (dirty)")
    a, b = tmp_path / "a.md", tmp_path / "b.md"
    a.write_text(with_stamp)
    b.write_text(report.markdown([], sub))
    assert provenance.same_output(a, b) and a.read_text() != b.read_text()


def test_every_provenance_line_of_a_report_is_stripped(tmp_path):
    """The study reports (vdr, theory) state their provenance on REPORT_PREFIX lines too, anywhere
    in the file: two runs of other commits compare equal, a changed number does not."""
    from nsos.studies.theory import study

    body = "# title\n\n{}\n\n| a |\n| --- |\n| {} |\n\n{}\n"
    stamp = lambda c: provenance.REPORT_PREFIX + provenance.stamp({**RECORD, "commit": c})  # noqa: E731
    a, b, c = tmp_path / "a.md", tmp_path / "b.md", tmp_path / "c.md"
    a.write_text(body.format(stamp("0123abc"), 1, stamp("0123abc")))
    b.write_text(body.format(stamp("4567def"), 1, stamp("89abcde")))
    c.write_text(body.format(stamp("0123abc"), 2, stamp("0123abc")))
    assert provenance.same_output(a, b) and not provenance.same_output(a, c)
    tail = study.markdown(pd.DataFrame(columns=["vmax"]), {"tol": 1e-10, "max_iter": 5, "L_extrapolate": 200}, RECORD,
                          RECORD)
    assert tail.splitlines()[-1].startswith(provenance.REPORT_PREFIX + "the simulated tables: nsos")


def test_collect_records_the_run():
    rec = provenance.collect({"L": 10})
    assert set(rec) == {"commit", "dirty", "versions", "config_sha256", "config"}
    assert rec["versions"]["nsos"] == nsos.__version__ and rec["config"] == {"L": 10}
    assert rec["config_sha256"] == provenance.config_hash({"L": 10}) != provenance.config_hash({"L": 11})
    assert provenance.git_state(Path("/")) == ("unknown", False)


#: the figures drawn from fits through numpy's LAPACK (Figs. 9, 12, 14: results/analysis/), whose kernels
#: OpenBLAS picks by CPU: on another instruction set they differ in the last digits and the PNGs in a few
#: dozen pixels (docs/model.md, "Across machines"); every other figure is compared byte for byte
FITTED = (9, 12, 14)
FIT_PIXELS = 100


def _differing_pixels(a: Path, b: Path) -> int:
    import matplotlib.image as mpimg

    x, y = mpimg.imread(a), mpimg.imread(b)
    return int((np.abs(x - y).max(axis=-1) > 0).sum()) if x.shape == y.shape else x.size


@pytest.mark.skipif(not (PUBLISHED / "tables" / "provenance.json").exists(), reason="no published tables")
def test_figures_from_the_published_tables_match_the_committed_ones(tmp_path):
    out = tmp_path / "paper_figures"
    files = render.from_tables(PUBLISHED, out, tmp_path / "reproduction.md")
    assert len(files) == 2 * len(figures.FIGURES) + 2
    for f in figures.FIGURES:
        png = Path(f.outputs()["png"]).name
        if f.number in FITTED:
            assert _differing_pixels(out / png, REPO / "docs/figures" / png) <= FIT_PIXELS, png
        else:
            assert (out / png).read_bytes() == (REPO / "docs/figures" / png).read_bytes(), png
    assert (tmp_path / "reproduction.md").read_text() == (REPO / "docs/reproduction.md").read_text()
    assert (tmp_path / "claims.json").read_text() == (REPO / "docs/claims.json").read_text()
    # a hand-edited table changes its figure
    src = tmp_path / "edited"
    shutil.copytree(PUBLISHED, src)
    fig8 = figures.figure(8)
    t = src / Path(fig8.table_path).relative_to("results")
    d = pd.read_csv(t)
    d["success_rate_mean"] *= 0.5
    d.to_csv(t, index=False)
    render.from_tables(src, tmp_path / "edited_figs", tmp_path / "r.md", numbers=[8])
    png = Path(fig8.outputs()["png"]).name
    assert (tmp_path / "edited_figs" / png).read_bytes() != (REPO / "docs/figures" / png).read_bytes()


def test_render_names_a_missing_source():
    r = subprocess.run(NSOS + ["render", "--from", "no/such/folder"], capture_output=True, text=True)
    assert r.returncode == 2 and "source='no/such/folder'" in r.stderr


def test_simulate_into_a_closed_pipe_exits_quietly():
    cmd = " ".join(NSOS) + " simulate --L 400 --rho 0.05:0.5:0.05 --seeds 0-49 --steps 400 --out - | head -n 2"
    r = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], capture_output=True, text=True)
    assert r.returncode == 0 and r.stderr == "" and len(r.stdout.splitlines()) == 2


def test_progress_bar_only_on_a_terminal_and_same_results():
    args = NSOS + ["simulate", "--L", "1000", "--rho", "0.2:0.35:0.05", "--q", "0.25", "--seeds", "0-99",
                   "--steps", "2000", "--out", "-"]
    plain = subprocess.run(args, capture_output=True, text=True)
    assert plain.returncode == 0 and plain.stderr == ""
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))  # a terminal 100 columns wide
    tty = subprocess.run(args, stdout=subprocess.PIPE, stderr=slave, text=True,
                         env={**os.environ, "NSOS_PROGRESS_DELAY": "0"})
    os.close(slave)
    shown = b""
    try:
        while chunk := os.read(master, 65536):
            shown += chunk
    except OSError:  # the terminal closed
        pass
    os.close(master)
    assert tty.returncode == 0 and tty.stdout == plain.stdout
    assert b"nsos simulate: densities" in shown


def test_published_study_files_map_to_the_run():
    from nsos.point import paths

    from nsos.studies import STUDIES

    studies = tuple(STUDIES)
    assert paths.run_path("docs/followup/cc.png") is None  # without the registry's names
    assert paths.run_path("docs/followup/cc.png", studies) == "paper_figures/followup/cc.png"
    assert paths.run_path("docs/followup/followup.md", studies) == "results/followup/followup.md"
    assert paths.run_path("docs/followup/followup.json", studies) == "results/followup/followup.json"
    assert paths.run_path("docs/theory/fig03_theory.png", studies) == "paper_figures/theory/fig03_theory.png"
    assert paths.run_path("docs/theory/theory.csv", studies) == "results/theory/theory.csv"
