"""Extended XYZ interoperability with ASE: ASE's files are read by kin, kin's by ASE."""
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
    import ase
    import ase.io
except ImportError as e:
    print(f"SKIP: {e}; 'make deps' installs python3-ase")
    sys.exit(77)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from kin_checks import check, finish, tools  # noqa: E402


with tempfile.TemporaryDirectory() as tmp:
    rng = np.random.default_rng(7)
    cell = [[10.0, 0.0, 0.0], [2.5, 8.0, 0.0], [0.5, -1.0, 6.0]]
    frames = []
    for k in range(3):
        # (Inside the cell: kin wraps positions into it, as the next check shows.)
        atoms = ase.Atoms("Ar" * 20, scaled_positions=rng.uniform(0, 1, (20, 3)), cell=cell, pbc=True)
        atoms.set_velocities(rng.normal(size=(20, 3)))
        atoms.info["pressure"] = 1.5 + k
        frames.append(atoms)
    ase_file = os.path.join(tmp, "ase.xyz")
    ase.io.write(ase_file, frames, format="extxyz")

    # ASE -> kin (LAMMPS dump and back to extxyz) -> ASE: same numbers, bit for bit.
    dump = os.path.join(tmp, "k.dump")
    subprocess.run([f"{tools}/kin-convert", ase_file, dump], check=True)
    info = subprocess.run([f"{tools}/kin-info", ase_file], check=True, capture_output=True, text=True).stdout
    check("frames: 3" in info and "particles: 20" in info, f"kin-info of ASE's file: {info}")
    check("meta pressure: 1.5" in info, "ASE's info key lost")
    ours = os.path.join(tmp, "kin.xyz")
    subprocess.run([f"{tools}/kin-convert", ase_file, ours], check=True)
    back = ase.io.read(ours, index=":", format="extxyz")
    check(len(back) == 3, f"ASE read {len(back)} frames of kin's file")
    # ASE writes fixed-point numbers: compare with what ASE reads from its own file.
    written = ase.io.read(ase_file, index=":", format="extxyz")
    for k, (a, b) in enumerate(zip(written, back)):
        check(np.array_equal(a.get_positions(), b.get_positions()), f"positions differ in frame {k}")
        check(np.array_equal(a.cell.array, b.cell.array), f"cell differs in frame {k}: {b.cell.array}")
        check(list(b.pbc) == [True, True, True], f"pbc {b.pbc}")
        check(np.array_equal(a.arrays["momenta"], b.arrays["momenta"]), f"momenta differ in frame {k}")
        check(b.info.get("pressure") == 1.5 + k, f"info {b.info}")

    # Positions outside a periodic cell come back wrapped into it (issue 34, item 6), as ASE's own
    # wrap puts them (to round-off: ASE goes through fractional coordinates, kin moves by edges).
    outside = ase.Atoms("Ar" * 20, positions=rng.uniform(-8, 16, (20, 3)), cell=cell, pbc=True)
    outside_file = os.path.join(tmp, "outside.xyz")
    ase.io.write(outside_file, outside, format="extxyz")
    subprocess.run([f"{tools}/kin-convert", "-q", outside_file, ours], check=True)
    wrapped = ase.io.read(outside_file, format="extxyz")
    moved = np.any(wrapped.get_scaled_positions(wrap=False) >= 1) or np.any(wrapped.get_scaled_positions(wrap=False) < 0)
    wrapped.wrap()
    check(moved, "the test's atoms are all inside the cell")
    check(np.allclose(ase.io.read(ours, format="extxyz").get_positions(), wrapped.get_positions(), rtol=0, atol=1e-12),
          "positions outside the cell are not wrapped as ASE wraps them")

    # A 2D kin frame from a LAMMPS-style dump: ASE sees z = 0 and the triclinic cell.
    text = ("ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS xy xz yz pp pp pp\n"
            "0 11 1\n0 8 0\n-0.5 0.5 0\nITEM: ATOMS id type x y vx vy\n1 1 0.1 0.2 3 4\n2 1 5 6 7 8\n")
    with open(os.path.join(tmp, "a.dump"), "w") as f:
        f.write(text)
    out = os.path.join(tmp, "a.xyz")
    subprocess.run([f"{tools}/kin-convert", os.path.join(tmp, "a.dump"), out], check=True)
    a = ase.io.read(out, format="extxyz")
    check(np.array_equal(a.get_positions(), [[0.1, 0.2, 0.0], [5.0, 6.0, 0.0]]), f"2D positions {a.get_positions()}")
    check(np.array_equal(a.cell.array, [[10, 0, 0], [1, 8, 0], [0, 0, 1]]), f"2D cell {a.cell.array}")
    check(a.info.get("dimension") == 2 and a.info.get("Timestep") == 5, f"info {a.info}")

    # Issue 22, item 22: a 2D system as ASE writes it (z = 0, pbc="T T F", no dimension=) is read
    # as 2D with a note: its gradients are those of an affine field, not NaN ("near singular").
    side = 12
    grid = np.array([[i + 0.5 + 0.25 * (j % 2), j * 0.9 + 0.45, 0.0] for j in range(side) for i in range(side)])
    gdot = 0.3
    flat = ase.Atoms("Ar" * len(grid), positions=grid, cell=[side, side * 0.9, 1.0], pbc=[True, True, False])
    # As "velo" (ASE writes set_velocities as momenta, which kin does not read as velocities).
    flat.set_array("velo", np.column_stack([gdot * (grid[:, 1] - side * 0.45), np.zeros(len(grid)),
                                            np.zeros(len(grid))]))
    flat.set_array("radius", np.full(len(grid), 0.5))
    flat_file = os.path.join(tmp, "flat.xyz")
    ase.io.write(flat_file, flat, format="extxyz")
    with open(flat_file) as f:
        check("dimension" not in f.readlines()[1], "ASE wrote dimension=")
    result = subprocess.run([f"{tools}/kin-gradient", "--gdot", str(gdot), flat_file, "--cutoff", "1.5"],
                            capture_output=True, text=True)
    check(result.returncode == 0, f"kin-gradient of ASE's 2D file: {result.stderr}")
    check("read as 2D" in result.stderr, f"no note of the 2D reading: {result.stderr}")
    check("NaN: 0 with too few neighbours, 0 near singular" in result.stderr, f"NaN gradients: {result.stderr}")
    lines = result.stdout.splitlines()
    props = lines[1].split("Properties=")[1].split()[0].split(":")
    index, at = {}, 0
    for k in range(0, len(props), 3):
        for c in range(int(props[k + 2])):
            index[props[k] if int(props[k + 2]) == 1 else f"{props[k]}{c}"] = at
            at += 1
    check("Lxy" in index, f"no Lxy column (read as 3D?): {props}")
    if "Lxy" in index:
        lxy = np.array([float(line.split()[index["Lxy"]]) for line in lines[2:]])
        check(np.allclose(lxy, gdot, atol=1e-12), f"Lxy of the affine field: {lxy[:4]}, expected {gdot}")
    result = subprocess.run([f"{tools}/kin-info", "--dim", "3", flat_file], capture_output=True, text=True)
    check("dimension: 3" in result.stdout, f"--dim 3 does not keep 3D: {result.stdout}")

finish()
