#!/usr/bin/env python3
"""craft_kin_stream.py CASE OUT: a kin frame stream (DESIGN.md, version 1) of three frames of 60
grains whose checksums are right but whose content breaks one rule of the frame model (CASE), as a
damaged writer or another program's encoder could make it. Written from DESIGN.md's layout alone,
with the standard library: so the rules are tested past the checksum, which kin's own writer would
never let a bad frame through."""
import random
import struct
import sys
import zlib

NAN = float("nan")


def string(s):
    b = s.encode()
    return struct.pack("<I", len(b)) + b


def record(tag, payload):
    head = tag + struct.pack("<Q", len(payload))
    return head + payload + struct.pack("<I", zlib.crc32(head + payload))


def frame(case, k):
    rng = random.Random(k)
    n = 60
    dim = 3 if case == "switch" and k == 2 else 2
    lo = [0.0, 0.0, -0.5]
    lengths = [10.0, 10.0, 1.0 if dim == 2 else 10.0]
    tilts = [0.0, 0.0, 0.0]
    flags, pad, periodic, names = 0, b"\0" * 4, [1, 1, 1], None
    if case == "nan_length":
        lengths[0] = NAN
    if case == "zero_length":
        lengths[1] = 0.0
    if case == "negative_length":
        lengths[0] = -10.0
    if case == "nan_tilt":
        tilts[0] = NAN
    if case == "nan_origin":
        lo[1] = NAN
    if case == "flags":
        flags = 4
    if case == "reserved":
        pad = b"\0\1\0\0"
    if case == "periodic_2":
        periodic[0] = 2
    columns = {
        "id": ("i", list(range(1, n + 1))),
        "x": ("r", [rng.uniform(0, 10) for _ in range(n)]),
        "y": ("r", [rng.uniform(0, 10) for _ in range(n)]),
        "vx": ("r", [rng.gauss(0, 1) for _ in range(n)]),
        "vy": ("r", [rng.gauss(0, 1) for _ in range(n)]),
        "radius": ("r", [0.5] * n),
    }
    if dim == 3:
        columns["z"] = ("r", [rng.uniform(0, 10) for _ in range(n)])
        columns["vz"] = ("r", [rng.gauss(0, 1) for _ in range(n)])
    if case == "nan_position":
        columns["y"][1][7] = NAN
    order = list(columns)
    if case == "duplicate_column":
        order.append("vx")
    if case == "newline_name":
        columns["v\nx"] = columns.pop("vx")
        order = list(columns)
    payload = struct.pack("<qdIIQ", 100 * k, 0.5 * k, dim, flags, n)
    payload += struct.pack("<3d", *lo) + struct.pack("<3d", *lengths) + struct.pack("<3d", *tilts)
    payload += struct.pack("<d", 0.1) + bytes(periodic) + bytes([1]) + pad
    payload += struct.pack("<I", 1) + string("pressure") + string("1")
    payload += struct.pack("<I", len(order))
    for name in order:
        kind, values = columns[name]
        payload += string(name)
        if kind == "i":
            payload += bytes([0]) + struct.pack("<%dq" % n, *values)
        else:
            payload += bytes([1]) + struct.pack("<%dd" % n, *values)
    return record(b"FRAM", payload)


def main():
    case, out = sys.argv[1], sys.argv[2]
    stream = b"\x89KINF\r\n\x1a" + struct.pack("<II", 1, 0)
    frames = 3
    for k in range(frames):
        stream += frame(case, k)
    stream += record(b"DONE", struct.pack("<Q", frames))
    with open(out, "wb") as f:
        f.write(stream)


if __name__ == "__main__":
    main()
