"""Frames in Python: views of the frame's memory, frames made from numpy, every format read and
written, errors with the tools' messages."""
import os

import numpy as np
import pytest

import kin
from conftest import data, tool, tool_error


def test_a_column_is_a_view_of_the_frames_memory(flow2d, tmp_path):
    frame = next(kin.read(flow2d))
    vx = frame["vx"]
    assert np.shares_memory(vx, frame["vx"])
    vx[:] = 7.0
    assert (frame["vx"] == 7.0).all()
    kin.write(tmp_path / "f.kinf", frame)
    assert (next(kin.read(str(tmp_path / "f.kinf")))["vx"] == 7.0).all()


def test_a_view_outlives_its_frame_and_stays_valid_as_columns_are_added(flow2d):
    frame = next(kin.read(flow2d))
    x = frame["x"]
    expected = x.copy()
    for k in range(20):
        frame.add_column(f"c{k}", np.arange(len(frame), dtype=float))
    del frame
    assert (x == expected).all()


def test_integer_columns_are_integer_views_and_text_columns_lists(flow2d):
    frame = next(kin.read(flow2d))
    ids = frame["id"]
    assert ids.dtype == np.int64 and np.shares_memory(ids, frame["id"])
    frame["label"] = ["g%d" % i for i in range(len(frame))]
    assert frame["label"][:2] == ["g0", "g1"]


def test_a_frame_made_from_numpy_is_analysed_as_the_same_frame_read_from_a_file(flow2d):
    read = next(kin.read(flow2d))
    made = kin.Frame(np.column_stack([read["x"], read["y"]]), velocities=np.column_stack([read["vx"], read["vy"]]),
                     radii=read["radius"], ids=read["id"], box=read.box, step=read.step,
                     metadata=read.metadata)
    for f in (read, made):
        kin.gradient(kin.nonaffine(f))
    for column in ("dvx", "dvy", "Lxx", "Lxy", "Lyx", "Lyy", "eps_s", "w", "eps_v"):
        assert np.array_equal(read[column], made[column], equal_nan=True), column
    assert made.source == ("", -1)


def test_an_affine_velocity_field_gives_its_own_gradient(tmp_path):
    rng = np.random.default_rng(1)
    n = 400
    positions = rng.uniform(0, 20, size=(n, 2))
    L = np.array([[0.3, -1.2], [0.7, -0.4]])
    frame = kin.Frame(positions, velocities=positions @ L.T, radii=np.full(n, 0.5),
                      box=kin.Box([20, 20], periodic=(False, False)))
    kin.gradient(frame, cutoff=3.0)
    for (a, b), name in np.ndenumerate(np.array([["Lxx", "Lxy"], ["Lyx", "Lyy"]])):
        assert np.allclose(frame[name], L[a, b], rtol=0, atol=1e-12), name


@pytest.mark.parametrize("extension", ["dump", "xyz", "h5", "pvd", "kinf", "dump.gz"])
def test_every_format_is_written_and_read_back(flow3d, tmp_path, extension):
    frames = list(kin.read(flow3d))
    path = str(tmp_path / f"f.{extension}")
    assert kin.write(path, frames) == 3
    back = list(kin.read(path))
    assert len(back) == 3
    for a, b in zip(frames, back):
        for c in a.columns:
            assert np.array_equal(a[c], b[c]), (extension, c)
        assert a.box == b.box and a.step == b.step


@pytest.mark.parametrize("extension", ["dump", "xyz", "pvd", "kinf"])
def test_written_files_are_the_tools_byte_for_byte(flow2d, tmp_path, extension):
    for who in ("py", "cli"):
        (tmp_path / who).mkdir()
    kin.write(str(tmp_path / "py" / f"f.{extension}"), kin.read(flow2d))
    tool("kin-convert", flow2d, tmp_path / "cli" / f"f.{extension}")
    files = sorted(os.listdir(tmp_path / "cli"))
    assert sorted(os.listdir(tmp_path / "py")) == files and files
    for name in files:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_globs_series_frames_and_shards_select_as_the_tools_do(flow2d, tmp_path):
    frames = list(kin.read(flow2d))
    for k, f in enumerate(frames):
        kin.write(str(tmp_path / f"dump.{[200, 1000, 30][k]}.txt"), f, format="lammps")
    series = list(kin.read(str(tmp_path / "dump.*.txt")))
    # (In the order of the numbers in the names, 30, 200, 1000, not of the text.)
    assert [f.step for f in series] == [frames[2].step, frames[0].step, frames[1].step]
    assert [f.step for f in kin.read(flow2d, frames=slice(1, None))] == [f.step for f in frames[1:]]
    assert [f.step for f in kin.read(flow2d, frames=2)] == [frames[2].step]
    assert [f.step for f in kin.read(flow2d, shard=(2, 2))] == [frames[1].step]


def test_a_box_given_replaces_the_files(flow2d):
    # (The file's grains lie in x from -3.5 to 12, y from 8 to 25: the boxes given hold them.)
    frame = next(kin.read(flow2d, box="-5:15,0:30", periodic="x"))
    assert list(frame.box.lengths[:2]) == [20, 30] and frame.box.periodic[:2] == (True, False)
    box = kin.Box([30, 40], lo=[-10, 0], periodic=(True, True))
    assert next(kin.read(flow2d, box=box)).box.lengths[1] == 40
    # One that does not is refused, naming a grain outside it.
    with pytest.raises(kin.Error, match="outside the box given"):
        next(kin.read(flow2d, box="12,20"))


def test_a_missing_file_is_an_oserror_with_the_tools_message(tmp_path):
    missing = str(tmp_path / "missing.xyz")
    with pytest.raises(OSError) as e:
        next(kin.read(missing))
    assert isinstance(e.value, kin.Error)
    assert str(e.value) == tool_error("kin-info", missing)


def test_a_malformed_file_is_a_value_error_naming_its_line(flow2d, tmp_path):
    lines = open(flow2d).read().splitlines(keepends=True)
    lines[5] = lines[5].replace(" ", " x", 1)
    bad = tmp_path / "bad.xyz"
    bad.write_text("".join(lines))
    with pytest.raises(ValueError) as e:
        list(kin.read(str(bad)))
    assert str(e.value) == tool_error("kin-convert", bad, tmp_path / "out.xyz")
    assert "bad.xyz:6" in str(e.value)


def test_an_analysis_error_is_a_kin_error_with_the_tools_message(flow2d):
    frame = next(kin.read(flow2d))
    with pytest.raises(kin.Error) as e:
        kin.gradient(frame, cutoff=-1.0)
    assert isinstance(e.value, kin.UsageError)
    pdf = kin.Pdf("nothing")
    with pytest.raises(kin.Error) as e:
        pdf.add(next(kin.read(flow2d)))
    assert str(e.value) == tool_error("kin-pdf", "-c", "nothing", flow2d)


def test_the_read_only_formats_read_as_the_tools_read_them(flow2d, tmp_path):
    # MercuryDPM's .data (format 8 of a 2D run: x y vx vy r angle omega_z species), and a kin table.
    data = tmp_path / "run.data"
    data.write_text("2 0.5 -1 0 9 5 \n1.25 2.5 0.1 -0.2 0.5 0.3 0.75 0\n7 4.5 -0.3 0.4 0.45 1.2 -2 1\n"
                    "2 1 -1 0 9 5 \n1.5 2.25 0.2 -0.1 0.5 0.4 0.5 0\n6.5 4 -0.2 0.3 0.45 1.3 -1.5 1\n")
    (tmp_path / "pairs.tsv").write_bytes(tool("kin-pairs", "-q", "--cutoff", "1.1", flow2d))
    for path in (data, tmp_path / "pairs.tsv"):
        tool("kin-convert", "-q", path, tmp_path / "cli.kinf")
        mine, theirs = list(kin.read(str(path))), list(kin.read(str(tmp_path / "cli.kinf")))
        assert len(mine) == len(theirs) > 0
        for a, b in zip(mine, theirs):
            assert a == b
            assert a.time == b.time or (np.isnan(a.time) and np.isnan(b.time))
    frame = next(kin.read(str(data)))
    assert frame.dim == 2 and frame.time == 0.5 and list(frame["x"]) == [1.25, 7.0]


def test_a_reader_counts_its_frames_while_one_is_read_ahead(flow2d):
    reader = kin.read(flow2d)
    first = next(reader)
    assert reader.count() == 3 and reader.paths == [flow2d]
    rest = list(reader)
    assert [f.step for f in [first] + rest] == [f.step for f in kin.read(flow2d, prefetch=False)]


def test_h5md_is_read_in_kins_reader_process_beside_the_module(flow2d, tmp_path, monkeypatch):
    # The module finds kin-h5md-reader beside itself (build tree and install alike); frames read
    # ahead on the module's thread while another reader is open.
    monkeypatch.delenv("KIN_H5MD_READER", raising=False)
    monkeypatch.setenv("PATH", "/usr/bin:/bin")
    assert os.access(os.path.join(os.path.dirname(kin._kin.__file__), "kin-h5md-reader"), os.X_OK)
    path = tmp_path / "a.h5"
    tool("kin-convert", "-q", flow2d, path)
    frames, again = list(kin.read(str(path))), kin.read(str(path), frames=slice(1, None))
    assert [f.step for f in frames] == [f.step for f in kin.read(flow2d)]
    assert frames[1] == next(again)
    monkeypatch.setenv("KIN_H5MD_READER", "in-process")
    assert frames == list(kin.read(str(path)))


def test_a_crash_of_the_h5md_reader_process_is_a_kin_error_with_the_tools_message(tmp_path, flow2d, monkeypatch):
    path = tmp_path / "a.h5"
    tool("kin-convert", "-q", flow2d, path)
    crash = tmp_path / "crash.sh"
    crash.write_text("#!/bin/sh\nkill -SEGV $$\n")
    crash.chmod(0o755)
    monkeypatch.setenv("KIN_H5MD_READER", str(crash))
    with pytest.raises(kin.Error) as e:
        next(kin.read(str(path)))
    assert str(e.value) == tool_error("kin-info", path) == f"{path}: libhdf5 crashed opening it (signal 11: SIGSEGV)"
