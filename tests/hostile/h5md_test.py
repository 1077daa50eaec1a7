"""Hostile H5MD files, made with h5py from one kin wrote (issue 15, items 2, 6, 8, 12): elements
sampled at other steps are matched by step, not by row; a particle count the machine cannot hold
is refused before it is allocated; non-finite positions and boxes are refused; an id of -1 among
present particles is refused rather than dropping the particles after it.
Usage: h5md_test.py TOOLS_DIR"""
import os
import shutil
import sys
import tempfile

try:
    import numpy as np
    import h5py
except ImportError as e:
    print(f"SKIP: {e}; 'make deps' installs python3-h5py")
    sys.exit(77)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from kin_checks import check, finish, run  # noqa: E402
here = os.path.dirname(os.path.abspath(__file__))


def expect_error(result, message, status=1):
    check(result.returncode == status, f"exit {result.returncode}, expected {status}: {result.stderr}")
    check(result.stderr.strip() == message, f"stderr '{result.stderr.strip()}', expected '{message}'")


with tempfile.TemporaryDirectory() as tmp:
    os.chdir(tmp)
    shutil.copy(os.path.join(here, "..", "golden", "inputs", "flow2d.xyz"), "s.xyz")
    assert run("kin-convert", "--frames", "0:2", "s.xyz", "good.h5").returncode == 0

    # 8. The velocity sampled at steps [0, 50] where the positions are at [0, 100]: frame 1 has
    # no velocity (the row of step 50 is not step 100's).
    shutil.copy("good.h5", "steps.h5")
    with h5py.File("steps.h5", "r+") as f:
        step = f["particles/all/velocity/step"]
        first = int(step[0])
        step[1] = first + 50
    result = run("kin-convert", "steps.h5", "-")
    expect_error(result, f"kin-convert: error: steps.h5: frame 1: element velocity has no data for step "
                 f"{int(h5py.File('good.h5')['particles/all/position/step'][1])} (its steps are not the position's)")
    # Sampled at every other step of the positions: matched by step, the others refused.
    result = run("kin-convert", "--frames", "0", "--columns", "id,vx", "steps.h5", "-")
    check(result.returncode == 0, f"frame 0 of steps.h5: {result.stderr}")

    # 12. A file of a few kB that says it holds 10^9 particles.
    with h5py.File("huge.h5", "w") as f:
        f.create_group("h5md").attrs["version"] = np.array([1, 1])
        box = f.create_group("particles/all/box")
        box.attrs["dimension"] = 2
        box.attrs["boundary"] = np.array([b"periodic", b"periodic"])
        box.create_dataset("edges", data=np.array([10.0, 10.0]))
        pos = f.create_group("particles/all/position")
        pos.create_dataset("value", shape=(1, 10**9, 2), dtype="f8", chunks=(1, 1024, 2))
        pos.create_dataset("step", data=np.array([0]))
        pos.create_dataset("time", data=np.array([0.0]))
    check(os.path.getsize("huge.h5") < 100000, "the test file is not small")
    result = run("kin-info", "huge.h5")
    check(result.returncode == 1, f"huge.h5: exit {result.returncode}")
    check("huge.h5: frame 0 of 1000000000 particles needs 32 GB, more than this machine's" in result.stderr,
          f"huge.h5: {result.stderr}")

    # 6. A NaN position and an infinite box edge.
    shutil.copy("good.h5", "nan.h5")
    with h5py.File("nan.h5", "r+") as f:
        value = f["particles/all/position/value"]
        value[1, 7, 0] = np.nan
    expect_error(run("kin-convert", "nan.h5", "-"),
                 "kin-convert: error: nan.h5: frame 1: particle 7 has position x = nan: positions must be finite "
                 "numbers")
    shutil.copy("good.h5", "inf.h5")
    with h5py.File("inf.h5", "r+") as f:
        edges = f["particles/all/box/edges/value"]
        e = edges[0]
        e[1, 0] = np.inf
        edges[0] = e
    expect_error(run("kin-convert", "inf.h5", "-"), "kin-convert: error: inf.h5: frame 0: box is not finite")

    # 2. An id of -1 among present particles: refused, not read as the end of the frame.
    shutil.copy("good.h5", "ids.h5")
    with h5py.File("ids.h5", "r+") as f:
        ids = f["particles/all/id/value"]
        row = ids[0]
        row[5] = -1
        ids[0] = row
    expect_error(run("kin-convert", "ids.h5", "-"),
                 "kin-convert: error: ids.h5: frame 0: particle 5 has id -1, which marks an absent particle, "
                 "among present ones")

    # Issue 22, item 10: ids for 150 particles a frame beside positions for 200.
    shutil.copy("good.h5", "narrow.h5")
    with h5py.File("narrow.h5", "r+") as f:
        ids = f["particles/all/id/value"][:, :150]
        del f["particles/all/id/value"]
        f["particles/all/id"].create_dataset("value", data=ids)
    expect_error(run("kin-convert", "narrow.h5", "-"),
                 "kin-convert: error: narrow.h5: id holds 150 particles a frame, position 200")

    # Item 11: no box/edges: a non-periodic box around the points, with a note, not a unit box.
    shutil.copy("good.h5", "noedges.h5")
    with h5py.File("noedges.h5", "r+") as f:
        del f["particles/all/box/edges"]
        x = f["particles/all/position/value"][0, :, 0]
    result = run("kin-convert", "--frames", "0", "noedges.h5", "-")
    check(result.returncode == 0, f"noedges.h5: {result.stderr}")
    check("noedges.h5: no box/edges in the file: a non-periodic box around the points" in result.stderr,
          f"noedges.h5 said: {result.stderr}")
    header = result.stdout.split("\n")[1]
    check('pbc="F F ' in header, f"noedges.h5 is periodic: {header}")
    lattice = header.split('Lattice="')[1].split('"')[0].split()
    check(float(lattice[0]) == float(x.max() - x.min()), f"noedges.h5: box length {lattice[0]}, points span "
          f"{x.max() - x.min()}")

    # Item 34: integer positions are numbers, not "column 'x' is integer, not real".
    shutil.copy("good.h5", "intpos.h5")
    with h5py.File("intpos.h5", "r+") as f:
        pos = np.rint(f["particles/all/position/value"][:]).astype("i8")
        del f["particles/all/position/value"]
        f["particles/all/position"].create_dataset("value", data=pos)
    result = run("kin-pdf", "-c", "x", "intpos.h5")
    check(result.returncode == 0, f"integer positions: {result.stderr}")

finish()
