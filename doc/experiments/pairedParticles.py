#!/usr/bin/env python3
"""Paired particles in a case's time folders (doc/robustness.md, "The quadratic law").

For every time folder of a 2D case written in binary (writeFormat binary, 64-bit scalars), counts the
fluid particles whose nearest fluid neighbour is closer than 0.6 dx and than 0.5 dx (paired), those of
them within 1.5 dx of a side or floor of a box tank, those in tension (p < 0), and the smallest
nearest-neighbour distance over dx. Plain Python, no packages.

    doc/experiments/pairedParticles.py CASE DX [TANK_LENGTH]      (the dam break: DX 0.01, TANK_LENGTH 1.61)
"""
import math
import os
import struct
import sys


def read_field(path, components):
    data = open(path, "rb").read()
    start = data.index(b"\n", data.index(b"// * *")) + 1
    paren = data.index(b"(", start)
    n = int(data[start:paren].strip())
    return n, struct.unpack("<%dd" % (n * components), data[paren + 1:paren + 1 + 8 * n * components])


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    case, dx = sys.argv[1], float(sys.argv[2])
    length = float(sys.argv[3]) if len(sys.argv) > 3 else 1.61
    times = sorted((d for d in os.listdir(case) if d.replace(".", "").isdigit()), key=float)
    print("time in0.6dx paired(<0.5dx) nearWall inTension minNearest/dx")
    for t in times:
        fluid = os.path.join(case, t, "fluid")
        if not os.path.isdir(fluid):
            continue
        n, x = read_field(os.path.join(fluid, "positions"), 3)  # vectorField: 3 components in 2D too
        _, p = read_field(os.path.join(fluid, "p"), 1)
        points = [(x[3 * k], x[3 * k + 1]) for k in range(n)]
        cells = {}
        for k, (a, b) in enumerate(points):
            cells.setdefault((int(a // dx), int(b // dx)), []).append(k)
        within, paired, near_wall, tension, smallest = 0, 0, 0, 0, math.inf
        for k, (a, b) in enumerate(points):
            ci, cj = int(a // dx), int(b // dx)
            nearest = min((math.hypot(a - points[m][0], b - points[m][1]) / dx
                           for di in (-1, 0, 1) for dj in (-1, 0, 1)
                           for m in cells.get((ci + di, cj + dj), ()) if m != k), default=math.inf)
            smallest = min(smallest, nearest)
            if nearest < 0.6:
                within += 1
                near_wall += min(a, length - a, b) < 1.5 * dx
                tension += p[k] < 0
            paired += nearest < 0.5
        print("%s %d %d %d %d %.3f" % (t, within, paired, near_wall, tension, smallest))


if __name__ == "__main__":
    main()
