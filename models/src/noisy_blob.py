#!/usr/bin/env python3
"""Writes a binary STL of a scan-like organic blob: an icosphere (20·4^LEVEL triangles) of radius
50 with smooth lobes and a random radial noise of NOISE·50 per vertex (seeded, so the file is the
same every run). With NOISE about a quarter of the edge length, one edge in ten bends past 40°,
as on a raw scan. Usage: noisy_blob.py LEVEL NOISE OUT.stl"""
import math
import random
import struct
import sys

level, noise, out = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
t = (1 + 5 ** 0.5) / 2
verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
         (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
         (6, 2, 10), (8, 6, 7), (9, 8, 1)]


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


verts = [unit(v) for v in verts]
for _ in range(level):
    mids, refined = {}, []

    def mid(a, b):
        key = (min(a, b), max(a, b))
        if key not in mids:
            verts.append(unit(tuple(verts[a][i] + verts[b][i] for i in range(3))))
            mids[key] = len(verts) - 1
        return mids[key]

    for a, b, c in faces:
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        refined += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
    faces = refined

rng = random.Random(3)
points = []
for x, y, z in verts:
    r = 1 + 0.25 * math.sin(3 * x) * math.cos(2 * y) + 0.15 * math.sin(5 * z + 1) + noise * rng.gauss(0, 1)
    points.append((50 * r * x, 50 * r * y, 50 * r * z))

with open(out, "wb") as f:
    f.write(b"noisy_blob".ljust(80, b" "))
    f.write(struct.pack("<I", len(faces)))
    for a, b, c in faces:
        p, q, s = points[a], points[b], points[c]
        u = [q[i] - p[i] for i in range(3)]
        v = [s[i] - p[i] for i in range(3)]
        n = unit((u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]))
        f.write(struct.pack("<12fH", *n, *p, *q, *s, 0))
