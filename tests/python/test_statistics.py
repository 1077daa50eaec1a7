"""The statistics from Python: their tables are the tools' byte for byte, they merge as kin-merge
does, pickle as their tables, and give the answers physics gives."""
import os
import pickle
import subprocess

import numpy as np
import pytest

import kin
from conftest import data, tool, tool_error, without_version_lines


@pytest.fixture
def gradients(flow2d, tmp_path):
    path = str(tmp_path / "g.xyz")
    tool("kin-gradient", "-q", flow2d, "-o", path)
    return path


@pytest.fixture
def nonaffine(flow2d, tmp_path):
    path = str(tmp_path / "na.xyz")
    tool("kin-nonaffine", "-q", flow2d, "-o", path)
    return path


def table_of(statistic, path, **read):
    for frame in kin.read(path, **read):
        statistic.add(frame)
    return statistic.table_text()


CASES = [
    ("kin-pdf", ["-c", "dvx,dvy", "--bins", "20", "--fits"], lambda: kin.Pdf(["dvx", "dvy"], bins=20, fits=True), "na"),
    ("kin-pdf", ["-c", "dvy", "--bins", "10", "--range", "-1:1"], lambda: kin.Pdf("dvy", bins=10, range=(-1, 1)), "na"),
    ("kin-pdf", ["-c", "vy,omegaz", "--bins", "12", "--units", "inertial"],
     lambda: kin.Pdf("vy,omegaz", bins=12, units="inertial"), "flow"),
    ("kin-rev", ["-c", "eps_s,w,eps_v", "--widths", "2:6:1", "--threshold", "0.9,0.95"],
     lambda: kin.Rev(["eps_s", "w", "eps_v"], widths="2:6:1", threshold=[0.9, 0.95]), "g"),
    ("kin-rev", ["-c", "eps_s", "--widths", "2,3.5,5", "--ddof", "1"], lambda: kin.Rev("eps_s", [2, 3.5, 5], ddof=1), "g"),
    ("kin-rev", ["-c", "eps_s"], lambda: kin.Rev("eps_s"), "g"),
    ("kin-rev", ["-c", "eps_s", "--cells", "tiled"], lambda: kin.Rev("eps_s", cells="tiled"), "g"),
    ("kin-corr", ["-c", "dvy", "--max", "5"], lambda: kin.Correlation("dvy", max=5), "na"),
    ("kin-corr", ["-c", "dvy"], lambda: kin.Correlation("dvy"), "na"),
    ("kin-corr", ["-c", "dvy", "--map", "--grid", "1", "--max", "5"],
     lambda: kin.Correlation("dvy", map=True, grid=1, max=5), "na"),
    ("kin-vacf", [], lambda: kin.Vacf(3, max_lag=1), "na"),
    ("kin-msd", ["--max-lag", "2", "--blocks", "1"], lambda: kin.Msd(3, max_lag=2, blocks=1), "flow"),
    ("kin-msd", ["--gdot", "auto", "--origin", "first", "--drift", "keep"],
     lambda: kin.Msd(3, gdot="auto", origin="first", drift="keep"), "flow"),
]


@pytest.mark.parametrize("cli,options,make,input", CASES, ids=[f"{c[0]} {' '.join(c[1])}" for c in CASES])
def test_a_statistics_table_is_the_tools_byte_for_byte(cli, options, make, input, flow2d, gradients, nonaffine):
    path = {"flow": flow2d, "g": gradients, "na": nonaffine}[input]
    assert table_of(make(), path) == tool(cli, "-q", *options, path).decode()


def test_zones_report_is_kin_zones(gradients, tmp_path):
    report = tool("kin-zones", "-q", "-c", "eps_s,w,eps_v", "--report", "-", "-o", tmp_path / "z.xyz", gradients)
    assert table_of(kin.Zones(["eps_s", "w", "eps_v"]), gradients) == report.decode()


def test_the_analyses_then_a_statistic_equal_the_tools_pipeline(flow2d):
    pdf = kin.Pdf(["dvy", "eps_s", "w", "eps_v"], bins=8)
    for frame in kin.read(flow2d):
        pdf.add(kin.gradient(kin.nonaffine(frame)))
    # (The tools' pipeline reads stdin, whose part record names the stream: compared without it.)
    tools = os.environ.get("KIN_TOOLS", os.path.join(os.path.dirname(__file__), "..", "..", "build", "tools"))
    pipeline = subprocess.run(f"{tools}/kin-nonaffine -q {flow2d} | {tools}/kin-gradient -q | "
                              f"{tools}/kin-pdf -c dvy,eps_s,w,eps_v --bins 8", shell=True, capture_output=True,
                              check=True).stdout.decode()
    strip = lambda t: "".join(l for l in without_version_lines(t).splitlines(True) if not l.startswith("# part="))
    assert strip(pdf.table_text()) == strip(pipeline)


def test_shards_merged_in_python_are_kin_merge_of_the_tools_shards(gradients, tmp_path):
    parts = []
    for k in (1, 2):
        rev = kin.Rev("eps_s", widths="2:6:1", split_run=True)
        table_of(rev, gradients, shard=(k, 2))
        parts.append(rev)
        (tmp_path / f"p{k}.tsv").write_bytes(
            tool("kin-rev", "-q", "-c", "eps_s", "--widths", "2:6:1", "--shard", f"{k}/2", gradients))
    merged = parts[0] + parts[1]
    assert merged.table_text(inputs="2 tables") == tool("kin-merge", tmp_path / "p1.tsv", tmp_path / "p2.tsv").decode()


def test_a_frame_twice_is_refused_in_a_merge(gradients):
    a, b = kin.Pdf("eps_s", range=(-3, 3)), kin.Pdf("eps_s", range=(-3, 3))
    table_of(a, gradients)
    table_of(b, gradients, frames=1)
    with pytest.raises(kin.Error, match="frame of step [0-9]+ .* that another part holds already"):
        a.merge(b)


def test_other_settings_are_refused_in_a_merge(gradients):
    a, b = kin.Pdf("eps_s", range=(-3, 3)), kin.Pdf("eps_s", range=(-2, 3))
    table_of(a, gradients, frames=0)
    table_of(b, gradients, frames=1)
    with pytest.raises(kin.Error, match="differs"):
        a.merge(b)


def test_a_statistic_pickles_as_its_table_empty_or_not(gradients):
    rev = kin.Rev("eps_s", widths="2:6:1")
    empty = pickle.loads(pickle.dumps(rev))
    assert type(empty) is kin.Rev
    table_of(rev, gradients)
    back = pickle.loads(pickle.dumps(rev))
    assert type(back) is kin.Rev and back.table_text() == rev.table_text()
    # An empty one sent to a worker takes frames there as if it had never left.
    assert table_of(empty, gradients) == rev.table_text()


def test_reset_empties_a_statistic_and_keeps_its_settings(gradients):
    pdf = kin.Pdf("eps_s", bins=5, range=(-2, 2))
    once = table_of(pdf, gradients)
    pdf.reset()
    assert table_of(pdf, gradients) == once


def test_a_table_is_a_dataframe_with_its_header_in_attrs(nonaffine):
    pdf = kin.Pdf("dvy", bins=20)
    table_of(pdf, nonaffine)
    t = pdf.table()
    assert list(t.columns[:4]) == ["column", "x", "pdf", "count"]
    assert t["count"].dtype == np.int64 and t["count"].sum() == t.attrs["dvy.count"] == 600
    assert t.attrs["statistic"] == "pdf" and t.attrs["bins"] == 20
    text = table_of(kin.Pdf("dvy", bins=20), nonaffine)
    path = os.path.join(os.path.dirname(nonaffine), "pdf.tsv")
    pdf.write(path)
    assert open(path).read() == text
    back = kin.read_table(path)
    assert back.equals(t) and back.attrs["dvy.std"] == t.attrs["dvy.std"]
    assert type(kin.read_statistic(path)) is kin.Pdf
    import gzip
    with open(path, "rb") as f, gzip.open(path + ".gz", "wb") as g:
        g.write(f.read())
    assert kin.read_statistic(path + ".gz").table_text() == text


def test_uncorrelated_gaussian_velocities_have_kurtosis_3_and_a_pair_std_of_sqrt_2(tmp_path):
    rng = np.random.default_rng(5)
    n, side = 40000, 200.0
    positions = rng.uniform(0, side, size=(n, 2))
    frame = kin.Frame(positions, velocities=rng.normal(0, 1.5, size=(n, 2)), radii=np.full(n, 0.5),
                      box=kin.Box([side, side]))
    grains, pairs = kin.Pdf("vx,vy", bins=50), kin.Pdf("dvx,dvy", bins=50)
    grains.add(frame)
    pairs.add(kin.pairs(frame))
    g, p = grains.table().attrs, pairs.table().attrs
    assert g["vx.kurtosis"] == pytest.approx(3, abs=0.1) and g["vy.kurtosis"] == pytest.approx(3, abs=0.1)
    assert p["dvy.std"] / g["vy.std"] == pytest.approx(np.sqrt(2), rel=0.03)
    # A frame made in Python is recorded by what it holds, as a frame read is.
    assert "# part=0:0:1 [0 t=nan n=40000 ids=0000000000000000 r=" in grains.table_text()


def test_errors_are_the_tools_messages(flow2d):
    with pytest.raises(kin.UsageError) as e:
        kin.Rev("eps_s", widths="3:1:1")
    assert "'3:1:1' is not FIRST:LAST:STEP with 0 < FIRST <= LAST, STEP > 0" in str(e.value)
    assert "'3:1:1' is not FIRST:LAST:STEP" in tool_error("kin-rev", "-c", "eps_s", "--widths", "3:1:1", flow2d)
    with pytest.raises(kin.Error) as e:
        kin.Pdf("eps_s").add(next(kin.read(flow2d)))
    assert str(e.value) == tool_error("kin-pdf", "-c", "eps_s", flow2d)
