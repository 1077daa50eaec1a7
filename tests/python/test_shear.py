"""kin.shear runs kin-shear's simulation: the same frames, bit for bit."""
import numpy as np

import kin
from conftest import tool

RUN = dict(inertial=0.05, grains=150, length=12, preshear=0.2, strain=0.3, every=0.1, seed=4)


def test_kin_shear_from_python_gives_the_tools_frames_bit_for_bit(tmp_path):
    options = [f"--{k}={v}" for k, v in RUN.items()]
    tool("kin-shear", "-q", *options, "-o", tmp_path / "run.kinf")
    theirs = list(kin.read(str(tmp_path / "run.kinf")))
    run = kin.shear(**RUN)
    assert len(run) == 3
    mine = list(run)
    assert len(mine) == len(theirs) == 3
    for a, b in zip(mine, theirs):
        assert a == b
        assert a.box == b.box and a.metadata == b.metadata and a.time == b.time


def test_a_run_written_from_python_is_the_tools_file(tmp_path):
    options = [f"--{k}={v}" for k, v in RUN.items()]
    tool("kin-shear", "-q", *options, "-o", tmp_path / "cli.xyz")
    kin.write(str(tmp_path / "py.xyz"), kin.shear(**RUN))
    assert (tmp_path / "py.xyz").read_bytes() == (tmp_path / "cli.xyz").read_bytes()


def test_the_shear_flow_is_at_the_rate_its_inertial_number_gives():
    frame = list(kin.shear(**RUN))[-1]
    # d = rho = P = 1: gdot = I / t_i = I.
    assert frame.box.shear_rate == RUN["inertial"]
    assert frame.metadata["inertial_number"] == RUN["inertial"]
    assert np.isfinite(frame["vx"]).all() and len(frame) == RUN["grains"]
