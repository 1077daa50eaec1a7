"""The frames of an extended XYZ file as the hostile tests edit them: each frame's count line,
its comment line, where each property's first field is in a row, and its rows split in fields."""
import re


def frames(path):
    lines, k, out = open(path).read().split("\n"), 0, []
    while k < len(lines) and lines[k]:
        n = int(lines[k])
        names = re.search(r"Properties=(\S+)", lines[k + 1]).group(1).split(":")
        at, cols = 0, {}
        for j in range(0, len(names), 3):
            cols[names[j]] = at
            at += int(names[j + 2])
        out.append({"count": lines[k], "comment": lines[k + 1], "cols": cols,
                    "rows": [row.split() for row in lines[k + 2:k + 2 + n]]})
        k += 2 + n
    return out


def write(path, frames_):
    out = []
    for f in frames_:
        out += [f["count"], f["comment"]] + [" ".join(row) for row in f["rows"]]
    open(path, "w").write("\n".join(out) + "\n")
