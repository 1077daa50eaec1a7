"""kin's H5MD read by h5py and by MDAnalysis's H5MD reader, with the same positions."""
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
    import h5py
except ImportError as e:
    print(f"SKIP: {e}; 'make deps' installs python3-h5py")
    sys.exit(77)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from kin_checks import check, finish, tools  # noqa: E402


with tempfile.TemporaryDirectory() as tmp:
    rng = np.random.default_rng(3)
    n, frames = 50, 4
    lines = []
    positions, velocities = [], []
    for k in range(frames):
        # Inside the cell (kin wraps positions into it): fractional coordinates through its edges.
        pos = rng.uniform(0, 1, (n, 3)) @ np.array([[10.0, 0, 0], [1.0, 9.0, 0], [0, 0, 8.0]])
        vel = rng.normal(size=(n, 3))
        positions.append(pos)
        velocities.append(vel)
        lines.append(f"{n}\n")
        lines.append(f'Lattice="10 0 0 1 9 0 0 0 8" Properties=id:I:1:pos:R:3:velo:R:3 '
                     f'Time={0.5 * k!r} Timestep={10 * k} pressure={1.0 + k!r}\n')
        for i in range(n):
            lines.append(f"{i + 1} " + " ".join(repr(v) for v in pos[i]) + " "
                         + " ".join(repr(v) for v in vel[i]) + "\n")
    src = os.path.join(tmp, "a.xyz")
    with open(src, "w") as f:
        f.writelines(lines)
    h5 = os.path.join(tmp, "a.h5")
    subprocess.run([f"{tools}/kin-convert", src, h5], check=True)

    with h5py.File(h5, "r") as f:
        check(list(f["h5md"].attrs["version"]) == [1, 1], "h5md version")
        g = f["particles/all"]
        check(g["box"].attrs["dimension"] == 3, "box dimension")
        check([b.decode() if isinstance(b, bytes) else b for b in g["box"].attrs["boundary"]] == ["periodic"] * 3,
              "box boundary")
        check(np.array_equal(g["position/value"][:], np.array(positions)), "h5py positions differ")
        check(np.array_equal(g["velocity/value"][:], np.array(velocities)), "h5py velocities differ")
        check(np.array_equal(g["position/step"][:], [0, 10, 20, 30]), "steps")
        # A tilted box: edges as a matrix whose rows are the edge vectors.
        check(np.array_equal(g["box/edges/value"][0], [[10, 0, 0], [1, 9, 0], [0, 0, 8]]), "edges")
        check(np.array_equal(f["observables/pressure/value"][:], [1, 2, 3, 4]), "observable")

    try:
        import MDAnalysis as mda
    except ImportError as e:
        print(f"SKIP (MDAnalysis part): {e}; 'make deps' installs python3-mdanalysis")
    else:
        u = mda.Universe.empty(n, trajectory=False)
        # kin writes no unit attributes (granular data is in the user's units).
        u.load_new(h5, format="H5MD", convert_units=False)
        check(len(u.trajectory) == frames, f"MDAnalysis sees {len(u.trajectory)} frames")
        for k, ts in enumerate(u.trajectory):
            # MDAnalysis holds coordinates in single precision.
            check(np.allclose(ts.positions, positions[k], rtol=1e-6, atol=1e-5), f"MDAnalysis positions, frame {k}")
            check(np.allclose(ts.velocities, velocities[k], rtol=1e-6, atol=1e-5), f"MDAnalysis velocities, frame {k}")
            check(ts.dimensions is not None and np.allclose(ts.dimensions[:3], [10, np.sqrt(82), 8]),
                  f"MDAnalysis box {ts.dimensions}")

finish()
