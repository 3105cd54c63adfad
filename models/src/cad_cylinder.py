#!/usr/bin/env python3
"""Writes a CAD-style STL of a cylinder (radius 5, height 12, 48 facets): caps as triangle fans and
sides as 2 long triangles per facet, i.e. the slivers a CAD export produces. ASCII STL.
Usage: cad_cylinder.py OUT.stl [RADIUS HEIGHT] (e.g. 0.5 100 for a shaft of long needles)."""
import math
import sys

n, r, h = 48, 5.0, 12.0
if len(sys.argv) == 4:
    r, h = float(sys.argv[2]), float(sys.argv[3])
ring = [(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n)) for k in range(n)]
tris = []
for k in range(n):
    (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % n]
    tris.append(((0, 0, 0), (x1, y1, 0), (x0, y0, 0)))   # bottom cap, outward −z
    tris.append(((0, 0, h), (x0, y0, h), (x1, y1, h)))   # top cap, outward +z
    tris.append(((x0, y0, 0), (x1, y1, 0), (x1, y1, h)))  # side
    tris.append(((x0, y0, 0), (x1, y1, h), (x0, y0, h)))
with open(sys.argv[1], "w") as f:
    f.write("solid cad_cylinder\n")
    for a, b, c in tris:
        u = [b[i] - a[i] for i in range(3)]
        v = [c[i] - a[i] for i in range(3)]
        nrm = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        length = math.sqrt(sum(x * x for x in nrm))
        f.write("facet normal %r %r %r\n outer loop\n" % tuple(x / length for x in nrm))
        for p in (a, b, c):
            f.write("  vertex %r %r %r\n" % p)
        f.write(" endloop\nendfacet\n")
    f.write("endsolid cad_cylinder\n")
