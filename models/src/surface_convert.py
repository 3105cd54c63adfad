#!/usr/bin/env python3
"""Converts a gmsh ASCII legacy-VTK surface (triangles, quads) to OFF, OBJ or PLY (ASCII).

Usage: surface_convert.py IN.vtk OUT.{off,obj,ply}
Only the polygon cells (VTK types 5 and 9) are kept; unused points are dropped.
"""
import sys


def read_vtk_surface(path):
    tokens = open(path).read().split()
    i = tokens.index("POINTS")
    n = int(tokens[i + 1])
    values = [float(t) for t in tokens[i + 3 : i + 3 + 3 * n]]
    points = [values[3 * k : 3 * k + 3] for k in range(n)]
    i = tokens.index("CELLS")
    n_cells = int(tokens[i + 1])
    j = i + 3
    cells = []
    for _ in range(n_cells):
        m = int(tokens[j])
        cells.append([int(t) for t in tokens[j + 1 : j + 1 + m]])
        j += 1 + m
    i = tokens.index("CELL_TYPES")
    types = [int(t) for t in tokens[i + 2 : i + 2 + n_cells]]
    faces = [c for c, t in zip(cells, types) if t in (5, 9)]
    used = sorted({v for f in faces for v in f})
    new_id = {v: k for k, v in enumerate(used)}
    return [points[v] for v in used], [[new_id[v] for v in f] for f in faces]


def write(path, points, faces):
    fmt = lambda p: " ".join(repr(c) for c in p)
    with open(path, "w") as out:
        if path.endswith(".off"):
            out.write(f"OFF\n{len(points)} {len(faces)} 0\n")
            out.writelines(fmt(p) + "\n" for p in points)
            out.writelines(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in faces)
        elif path.endswith(".obj"):
            out.writelines("v " + fmt(p) + "\n" for p in points)
            out.writelines("f " + " ".join(str(v + 1) for v in f) + "\n" for f in faces)
        elif path.endswith(".ply"):
            out.write("ply\nformat ascii 1.0\n")
            out.write(f"element vertex {len(points)}\nproperty double x\nproperty double y\nproperty double z\n")
            out.write(f"element face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n")
            out.writelines(fmt(p) + "\n" for p in points)
            out.writelines(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in faces)
        else:
            sys.exit(f"unknown output format: {path}")


if __name__ == "__main__":
    write(sys.argv[2], *read_vtk_surface(sys.argv[1]))
