"""Baseline: read every frame of a LAMMPS dump with MDAnalysis's LAMMPSDUMP reader."""
import sys
import warnings

warnings.filterwarnings("ignore")
import MDAnalysis as mda

path, n = sys.argv[1], int(sys.argv[2])
u = mda.Universe.empty(n, trajectory=False)
u.load_new(path, format="LAMMPSDUMP")
count = 0
for ts in u.trajectory:
    count += ts.positions.shape[0] + ts.velocities.shape[0] * 0
print(count)
