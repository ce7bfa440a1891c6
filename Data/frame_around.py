#!/usr/bin/env python3
"""Prints the box `mimesh render --frame` takes for a close-up around a named base vertex:

    python3 Data/frame_around.py BASE.json NAME [INPUT] [FRACTION]

NAME is a base vertex's name in BASE.json (for example tail_tip), INPUT the input whose
position of it is the centre (default 0), FRACTION the box's half-size as a fraction of that
input's bounding-box diagonal (default 0.12). Reads the input's .off file (the inputs BASE.json
names, relative to its directory); prints XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX."""
import json
import math
import pathlib
import sys


def off_points(path):
    words = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            words.extend(line)
            if len(words) > 4 and words[0].upper().endswith("OFF"):
                n = int(words[1])
                if len(words) >= 4 + 3 * n:
                    break
    n = int(words[1])
    values = list(map(float, words[4:4 + 3 * n]))
    return [values[3 * i:3 * i + 3] for i in range(n)]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    base = pathlib.Path(sys.argv[1])
    name = sys.argv[2]
    k = int(sys.argv[3]) if len(sys.argv) > 3 else 0
    fraction = float(sys.argv[4]) if len(sys.argv) > 4 else 0.12
    data = json.loads(base.read_text())
    ids = [v["ids"][k] for v in data["vertices"] if isinstance(v, dict) and v.get("name") == name]
    if not ids:
        sys.exit(f"{base}: no base vertex named '{name}'")
    points = off_points(base.parent / data["inputs"][k])
    lo = [min(p[i] for p in points) for i in range(3)]
    hi = [max(p[i] for p in points) for i in range(3)]
    r = fraction * math.dist(lo, hi)
    c = points[ids[0]]
    print(",".join(f"{c[i // 2] + (r if i % 2 else -r):.6g}" for i in range(6)))


main()
