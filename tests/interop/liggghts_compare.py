"""Checks kin's reading of LIGGGHTS's VTK files against LIGGGHTS's own text dump of the same
steps (numpy only; LIGGGHTS's text is parsed here, not by kin).

  liggghts_compare.py frames KIN.xyz TXT...    every frame: positions are the text's rounded to
                                               Float32 (the VTK file's Points) and wrapped into
                                               the box along its periodic axes (LIGGGHTS leaves
                                               grains a skin outside), the rest equal
  liggghts_compare.py gradient A.xyz B.xyz     two kin-gradient outputs (id eps_s neighbours):
                                               the same neighbours, eps_s within 1e-5 of its scale
                                               (the fits amplify Float32's 6e-8 of the positions:
                                               2.4e-6 measured)
Exits 1 with a message on the first difference."""
import sys

import numpy as np

from kin_frames import fail, kin_frames


def liggghts_frame(path):
    """LIGGGHTS's text dump of one step: the step, its rows (id type x y z vx vy vz wx wy wz r) and
    its box (lo, length and periodicity per axis; an orthogonal box)."""
    with open(path) as f:
        lines = f.read().split("\n")
    step = int(lines[lines.index("ITEM: TIMESTEP") + 1])
    at = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    n = int(lines[lines.index("ITEM: NUMBER OF ATOMS") + 1])
    bounds = next(k for k, line in enumerate(lines) if line.startswith("ITEM: BOX BOUNDS"))
    flags = lines[bounds].split()[3:6]
    box = [(float(lines[bounds + 1 + a].split()[0]), float(lines[bounds + 1 + a].split()[1]), flags[a] == "pp")
           for a in range(3)]
    return step, np.array([line.split() for line in lines[at + 1:at + 1 + n]], dtype=float), box



def frames(kin_path, text_paths):
    kin = kin_frames(kin_path)
    texts = sorted((liggghts_frame(p) for p in text_paths), key=lambda t: t[0])
    if len(kin) != len(texts):
        fail(f"{len(kin)} frames from the VTK files, {len(texts)} text dumps")
    wrapped = 0
    for (header, rows), (step, text, box) in zip(kin, texts):
        if f"Timestep={step}" not in header:
            fail(f"frame of step {step}: kin's header is {header[:200]}")
        rows = rows[np.argsort(rows[:, 0])]  # id x y z vx vy vz radius
        if not np.array_equal(rows[:, 0], text[:, 0]):
            fail(f"step {step}: the ids differ")
        positions = text[:, 2:5].astype(np.float32).astype(np.float64)
        for a, (lo, hi, periodic) in enumerate(box):
            if periodic:
                images = np.floor((positions[:, a] - lo) / (hi - lo))
                wrapped += int(np.count_nonzero(images))
                positions[:, a] -= images * (hi - lo)
        if not np.array_equal(rows[:, 1:4], positions):
            k = np.argwhere(rows[:, 1:4] != positions)[0]
            fail(f"step {step}, grain {int(text[k[0], 0])}: position {rows[k[0], 1 + k[1]]!r}, LIGGGHTS's "
                 f"{text[k[0], 2 + k[1]]!r} as Float32 {positions[k[0], k[1]]!r}")
        if not np.array_equal(rows[:, 4:7], text[:, 5:8]) or not np.array_equal(rows[:, 7], text[:, 11]):
            fail(f"step {step}: velocities or radii differ from LIGGGHTS's text")
    print(f"{len(kin)} frames of {len(kin[0][1])} grains equal LIGGGHTS's text ({wrapped} positions wrapped)")


def gradient(a_path, b_path):
    a, b = kin_frames(a_path), kin_frames(b_path)
    if len(a) != len(b):
        fail(f"{len(a)} frames against {len(b)}")
    for (_, x), (_, y) in zip(a, b):
        x, y = x[np.argsort(x[:, 0])], y[np.argsort(y[:, 0])]
        if not np.array_equal(x[:, 2], y[:, 2]):
            fail(f"neighbour counts differ for {int(np.sum(x[:, 2] != y[:, 2]))} grains")
        ok = np.isfinite(x[:, 1])
        if not np.array_equal(ok, np.isfinite(y[:, 1])):
            fail("eps_s is NaN for different grains")
        scale = np.max(np.abs(y[ok, 1]))
        worst = np.max(np.abs(x[ok, 1] - y[ok, 1]))
        if not worst <= 1e-5 * scale:
            fail(f"eps_s differs by {worst!r} (its scale {scale!r})")
    print(f"{len(a)} frames: the same neighbours, eps_s within 1e-5 of its scale")


if __name__ == "__main__":
    {"frames": lambda: frames(sys.argv[2], sys.argv[3:]),
     "gradient": lambda: gradient(sys.argv[2], sys.argv[3])}[sys.argv[1]]()
