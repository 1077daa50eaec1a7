"""Baseline: read every frame of an extended XYZ file with ASE."""
import sys

import ase.io

count = 0
for atoms in ase.io.iread(sys.argv[1], format="extxyz"):
    count += len(atoms)
print(count)
