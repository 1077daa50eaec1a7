#!/usr/bin/env python3
"""same_table.py A B: exit 0 when two kin tables agree, 1 (with the first difference) otherwise.

The '# inputs=' and '# part=' lines are ignored (a merged table names its parts, and its part
record holds a run of frames per part where the whole run's holds one: tests/tools/kin_merge_test.sh
checks that the whole run then merges with neither). Every other line must have
the same words; integers (no '.', 'e', 'inf' or 'nan' on either side) must be equal, reals to 1e-12
relative, which is the promise kin-merge makes for sums added in another order. Reals that
come from a cancellation (a mean of zero-mean values, ~1e-18) are compared to 1e-14 absolute.
"""
import re
import sys

SPLIT = re.compile(r"([\t=,: ])")


def words(path):
    with open(path) as f:
        return [line.rstrip("\n") for line in f if not line.startswith(("# inputs=", "# part="))]


def is_integer(w):
    return re.fullmatch(r"[+-]?[0-9]+", w) is not None


def as_real(w):
    try:
        return float(w)
    except ValueError:
        return None


def same_word(a, b):
    if a == b:
        return True
    if is_integer(a) and is_integer(b):
        return False  # counts are exact (a real that sums to 11 may print as 11 on one side)
    x, y = as_real(a), as_real(b)
    if x is None or y is None:
        return False
    return abs(x - y) <= 1e-12 * max(abs(x), abs(y)) + 1e-14


def main():
    a, b = words(sys.argv[1]), words(sys.argv[2])
    if len(a) != len(b):
        print(f"{sys.argv[1]}: {len(a)} lines, {sys.argv[2]}: {len(b)}")
        return 1
    for n, (la, lb) in enumerate(zip(a, b), 1):
        wa, wb = SPLIT.split(la), SPLIT.split(lb)
        if len(wa) != len(wb) or not all(same_word(x, y) for x, y in zip(wa, wb)):
            print(f"line {n}: '{la}' vs '{lb}'")
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
