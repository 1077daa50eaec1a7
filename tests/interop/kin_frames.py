"""Reading kin's extended XYZ in the interoperability tests (numpy only), and failing them."""
import sys

import numpy as np


def kin_frames(path):
    """The frames of kin's extended XYZ: a list of (comment line, rows as a float array)."""
    frames = []
    with open(path) as f:
        while True:
            count = f.readline()
            if not count:
                return frames
            header = f.readline()
            rows = np.array([f.readline().split() for _ in range(int(count))], dtype=float)
            frames.append((header, rows))


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)
