"""examples/python run for real: the Dask example on a LocalCluster of 2 worker processes, and the
notebook, executed headless, whose tables must be the tools' on the same run."""
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

import kin
from conftest import HERE, tool, without_version_lines

EXAMPLES = os.path.join(HERE, "..", "..", "examples", "python")



def frames_in_part(record):
    """The frames a part record holds (DESIGN.md): runs FIRST:LAST:STRIDE [witnesses] joined by ' | '."""
    total = 0
    for run in record.split(" | "):
        first, last, stride = (int(v) for v in run.split(" ")[0].split(":"))
        total += (last - first) // stride + 1
    return total

def assert_tables_equal_to_round_off(merged, whole):
    """Counts exactly, sums and what comes of them to round-off (a merge adds the parts' sums in
    another order than one pass does), the frames held exactly."""
    assert list(merged.columns) == list(whole.columns)
    for c in merged.columns:
        if merged[c].dtype.kind in "iO":
            assert (merged[c] == whole[c]).all(), c
        else:
            assert np.allclose(merged[c], whole[c], rtol=1e-12, atol=1e-15, equal_nan=True), c
    assert merged.attrs.keys() == whole.attrs.keys()
    for key, value in merged.attrs.items():
        if key == "part":  # (a run of frames a part: the same frames, in other runs)
            assert frames_in_part(value) == frames_in_part(whole.attrs[key])
        elif isinstance(value, float):
            assert value == pytest.approx(whole.attrs[key], rel=1e-12, abs=1e-15), key
        else:
            assert value == whole.attrs[key], key


def test_the_dask_example_merges_its_shards_into_the_unsplit_tables(tmp_path):
    run = str(tmp_path / "run.xyz")
    kin.write(run, kin.shear(inertial=0.1, grains=300, length=16, preshear=0.5, strain=1.5, every=0.25))
    out = tmp_path / "out"
    subprocess.run([sys.executable, os.path.join(EXAMPLES, "dask_shards.py"), run, str(out), "--shards", "3",
                    "--workers", "2"], check=True, timeout=600)
    for name in ("pdf", "rev", "corr"):
        merged, whole = kin.read_table(out / f"{name}.tsv"), kin.read_table(out / f"whole_{name}.tsv")
        assert frames_in_part(merged.attrs["part"]) == frames_in_part(whole.attrs["part"])  # every frame, once
        assert_tables_equal_to_round_off(merged, whole)
    # And the unsplit tables are the tools' on the same run.
    tool("kin-nonaffine", "-q", run, "-o", tmp_path / "na.kinf")
    tool("kin-gradient", "-q", tmp_path / "na.kinf", "-o", tmp_path / "g.kinf")
    cli = tool("kin-pdf", "-c", "dvy,eps_s", "--bins", "40", "--range", "-4:4", tmp_path / "g.kinf").decode()
    strip = lambda t: "".join(l for l in without_version_lines(t).splitlines(True) if not l.startswith("# part="))
    assert strip((out / "whole_pdf.tsv").read_text()) == strip(cli)


def test_the_notebook_runs_and_its_tables_are_the_tools(tmp_path):
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    shutil.copy(os.path.join(EXAMPLES, "paper.ipynb"), tmp_path)
    notebook = nbformat.read(str(tmp_path / "paper.ipynb"), as_version=4)
    os.environ["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"
    # The kernel runs in the notebook's folder: it finds kin where this process found it.
    package_dir = os.path.dirname(os.path.dirname(os.path.abspath(kin.__file__)))
    os.environ["PYTHONPATH"] = os.pathsep.join([package_dir, os.environ.get("PYTHONPATH", "")])
    nbclient.NotebookClient(notebook, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    printed = "".join(o.get("text", "") for c in notebook.cells for o in c.get("outputs", []))
    tool("kin-nonaffine", "-q", "run.kinf", "-o", "na.kinf", cwd=tmp_path)
    tool("kin-gradient", "-q", "na.kinf", "-o", "g.kinf", cwd=tmp_path)
    strip = lambda t: "".join(l for l in without_version_lines(t).splitlines(True) if not l.startswith("# part="))
    pdf = tool("kin-pdf", "-c", "eps_s", "--bins", "30", "--fits", "g.kinf", cwd=tmp_path).decode()
    rev = tool("kin-rev", "-c", "eps_s", "--widths", "2:8:1", "g.kinf", cwd=tmp_path).decode()
    assert strip((tmp_path / "pdf.tsv").read_text()) == strip(pdf)
    assert strip((tmp_path / "rev.tsv").read_text()) == strip(rev)
    cli = kin.read_table(tmp_path / "pdf.tsv").attrs
    assert f"kurtosis {cli['eps_s.kurtosis']!r}" in printed
    assert (tmp_path / "paper.png").stat().st_size > 10000
