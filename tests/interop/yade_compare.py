"""Checks kin's frames of YADE's VTK files against YADE's own state exported as text by the
run's script (numpy only; the export is parsed here, not by kin).

  yade_compare.py frames KIN.xyz EXPORT...   every frame: each position is YADE's plus whole
                                             cell vectors, inside kin's box; each velocity is
                                             YADE's plus velGrad times that shift (VTKRecorder
                                             writes it at the wrapped position); radii equal
  yade_compare.py shear KIN.xyz GDOT         the mean eps_s and |w| are GDOT/2 within three
                                             standard errors (a homogeneous simple shear)
Exits 1 with a message on the first difference."""
import re
import sys

import numpy as np

from kin_frames import fail, kin_frames


def export(path):
    with open(path) as f:
        iteration, dt, gdot = f.readline().split()
        h = np.array(f.readline().split(), dtype=float).reshape(3, 3)
        rows = np.array([line.split() for line in f], dtype=float)
    return int(iteration), h, float(gdot), rows



def lattice(header):
    m = re.search(r'Lattice="([^"]*)" Origin="([^"]*)"', header)
    return np.array(m.group(1).split(), dtype=float).reshape(3, 3), np.array(m.group(2).split(), dtype=float)


def frames(kin_path, export_paths):
    kin = kin_frames(kin_path)
    exports = sorted((export(p) for p in export_paths), key=lambda e: e[0])
    if len(kin) != len(exports):
        fail(f"{len(kin)} frames from the VTK files, {len(exports)} exports")
    for (header, rows), (iteration, h, gdot, raw) in zip(kin, exports):
        if f"Timestep={iteration}" not in header:
            fail(f"iteration {iteration}: kin's header is {header[:200]}")
        rows = rows[np.argsort(rows[:, 0])]  # id x y z vx vy vz radius
        raw = raw[np.argsort(raw[:, 0])]
        if not np.array_equal(rows[:, 0], raw[:, 0]):
            fail(f"iteration {iteration}: the ids differ")
        shift = rows[:, 1:4] - raw[:, 1:4]
        cells = np.linalg.solve(h, shift.T).T  # in YADE's cell vectors (hSize's columns)
        if not np.all(np.abs(cells - np.round(cells)) < 1e-5):
            fail(f"iteration {iteration}: a position is not YADE's plus whole cell vectors "
                 f"(off by {np.max(np.abs(cells - np.round(cells)))!r} of a cell)")
        edges, origin = lattice(header)  # rows: a, b, c
        inside = np.linalg.solve(edges.T, (rows[:, 1:4] - origin).T).T
        if not np.all((inside > -1e-6) & (inside < 1 + 1e-6)):
            fail(f"iteration {iteration}: a position outside kin's box")
        velgrad = np.zeros((3, 3))
        velgrad[0, 1] = gdot
        expected = raw[:, 4:7] + shift @ velgrad.T
        if not np.all(np.abs(rows[:, 4:7] - expected) < 1e-5):
            fail(f"iteration {iteration}: velocities differ from YADE's by "
                 f"{np.max(np.abs(rows[:, 4:7] - expected))!r}")
        if not np.array_equal(rows[:, 7], raw[:, 7]):
            fail(f"iteration {iteration}: radii differ")
    print(f"{len(kin)} frames of {len(kin[0][1])} spheres are YADE's, wrapped into kin's box")


def shear(kin_path, gdot):
    values = np.concatenate([rows for _, rows in kin_frames(kin_path)])  # id eps_s w
    values = values[np.isfinite(values[:, 1])]
    for k, name in ((1, "eps_s"), (2, "|w|")):
        v = np.abs(values[:, k])
        mean, error = v.mean(), v.std(ddof=1) / np.sqrt(len(v))
        if not abs(mean - gdot / 2) < 3 * error + 1e-12:
            fail(f"mean {name} {mean!r} +- {error!r}, gdot/2 = {gdot / 2!r}")
        print(f"mean {name} {mean:.6g} +- {error:.2g} (gdot/2 = {gdot / 2})")


if __name__ == "__main__":
    {"frames": lambda: frames(sys.argv[2], sys.argv[3:]),
     "shear": lambda: shear(sys.argv[2], float(sys.argv[3]))}[sys.argv[1]]()
