#!/usr/bin/env python3
"""Writes a dumbbell turned on a lathe: two balls (radius 8, centres ±10 on x) joined by a neck of
radius 2 with round shoulders (a smooth union of blend width 3), as a closed surface of
revolution: 48 facets around, 79 rings between the poles (denser towards them). Binary STL.
Usage: dumbbell.py OUT.stl"""
import math
import struct
import sys

R, c, neck, blend = 8.0, 10.0, 2.0, 3.0
around, along = 48, 81


def smooth_min(a, b):  # polynomial smooth minimum (a union of signed distances with round joins)
    h = max(blend - abs(a - b), 0.0) / blend
    return min(a, b) - h * h * blend / 4


def distance(x, r):  # signed distance of the profile's solid in the (x, radius) half plane
    balls = min(math.hypot(x + c, r) - R, math.hypot(x - c, r) - R)
    return smooth_min(balls, max(r - neck, abs(x) - c))


def radius(x):  # where the distance crosses 0 along the radius (bisection)
    lo, hi = 0.0, R + blend
    if distance(x, lo) >= 0:
        return 0.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if distance(x, mid) < 0 else (lo, mid)
    return lo


end = c + R
xs = [-end * math.cos(math.pi * i / (along - 1)) for i in range(along)]
points = [(xs[0], 0.0, 0.0)]
rings = []
for x in xs[1:-1]:
    r = radius(x)
    rings.append(len(points))
    points += [(x, r * math.cos(2 * math.pi * k / around), r * math.sin(2 * math.pi * k / around)) for k in range(around)]
points.append((xs[-1], 0.0, 0.0))
tris = [(0, rings[0] + (k + 1) % around, rings[0] + k) for k in range(around)]
for a, b in zip(rings, rings[1:]):
    for k in range(around):
        k1 = (k + 1) % around
        tris += [(a + k, a + k1, b + k1), (a + k, b + k1, b + k)]
tris += [(len(points) - 1, rings[-1] + k, rings[-1] + (k + 1) % around) for k in range(around)]
with open(sys.argv[1], "wb") as f:
    f.write(b"dumbbell".ljust(80, b" ") + struct.pack("<I", len(tris)))
    for t in tris:
        a, b, p = (points[i] for i in t)
        u = [b[i] - a[i] for i in range(3)]
        v = [p[i] - a[i] for i in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        length = math.sqrt(sum(x * x for x in n))
        f.write(struct.pack("<12fH", *(x / length for x in n), *a, *b, *p, 0))
