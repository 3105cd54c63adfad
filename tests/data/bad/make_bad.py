#!/usr/bin/env python3
"""Writes the small hand-made defective surfaces in this folder (one defect each)."""


def off(name, points, faces):
    with open(name, "w") as f:
        f.write(f"OFF\n{len(points)} {len(faces)} 0\n")
        f.writelines(" ".join(map(str, p)) + "\n" for p in points)
        f.writelines(f"{len(q)} " + " ".join(map(str, q)) + "\n" for q in faces)


tet_points = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
tet = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]  # outward


def shifted(faces, k):
    return [tuple(v + k for v in f) for f in faces]


off("tet.off", tet_points, tet)
off("open.off", tet_points, tet[:3])
off("misoriented.off", tet_points, tet[:3] + [(1, 3, 2)])  # repairable: one face reversed
# The 6-vertex real projective plane: closed and manifold, but no face orientation is consistent.
off("nonorientable.off", [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0.2, 0), (0, -1, 0.3), (0.2, 0, -1)],
    [(0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5), (0, 5, 1), (1, 2, 4), (2, 3, 5), (3, 4, 1), (4, 5, 2), (5, 1, 3)])
off("inside_out.off", tet_points, [f[::-1] for f in tet])
off("degenerate_face.off", tet_points, tet + [(0, 0, 1)])
# Every face with its own copies of the vertices, as raw exports do.
off("duplicate_vertices.off", [tet_points[v] for f in tet for v in f],
    [(3 * i, 3 * i + 1, 3 * i + 2) for i in range(4)])
# A second tetrahedron (0, 1, 4, 5) below the first shares the edge 0–1.
edge_points = tet_points + [(0, -1, 0), (0, 0, -1)]
off("nonmanifold_edge.off", edge_points, tet + [(0, 4, 1), (0, 1, 5), (0, 5, 4), (1, 4, 5)])
# A mirrored tetrahedron touching the first only at vertex 0.
vertex_points = tet_points + [(-1, 0, 0), (0, -1, 0), (0, 0, -1)]
off("nonmanifold_vertex.off", vertex_points, tet + [(0, 4, 5), (0, 6, 4), (0, 5, 6), (4, 6, 5)])
with open("garbage.stl", "w") as f:
    f.write("solid x\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 zero\n")
with open("wrong_counts.off", "w") as f:
    f.write("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n3 0 2 1\n")
with open("huge_count.off", "w") as f:
    f.write("OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
with open("empty.stl", "w") as f:
    pass
with open("nofaces.off", "w") as f:
    f.write("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
with open("nan.off", "w") as f:
    f.write("OFF\n4 4 0\n0 0 0\nnan 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
# Binary STL whose header promises 100 triangles but holds one.
import struct
with open("truncated.stl", "wb") as f:
    f.write(b"binary stl, truncated".ljust(80, b" "))
    f.write(struct.pack("<I", 100))
    f.write(struct.pack("<12fH", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0))
# Far from unit scale: the mesher must be scale-free.
off("tet_1e12.off", [tuple(1e12 * c for c in p) for p in tet_points], tet)
off("tet_1e-12.off", [tuple(1e-12 * c for c in p) for p in tet_points], tet)
# Beyond what its arithmetic keeps (io/surface_io.cpp, check_scale): refused, not crashed on.
off("tet_1e20.off", [tuple(1e20 * c for c in p) for p in tet_points], tet)
off("tet_1e-20.off", [tuple(1e-20 * c for c in p) for p in tet_points], tet)
off("tet_far.off", [(p[0] + 1e11, p[1], p[2]) for p in tet_points], tet)
# The edge 1–2 split at its midpoint (4) on one side only, the gap filled by a face of zero area,
# as exporters fill T-junctions: repairable.
off("t_junction.off", tet_points + [(0.5, 0.5, 0)], tet[:3] + [(1, 4, 3), (4, 2, 3), (1, 2, 4)])
# Four points on a line joined as a tetrahedron: every face has zero area.
off("collinear.off", [(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)], tet)
# A face written twice, the second time the other way round: repairable.
off("duplicate_face.off", tet_points, tet + [tet[1][::-1]])
# Two tetrahedra in contact, each with its own copy of their common face (0, 1, 2): a copy goes,
# and the face's edges are still shared by three faces.
off("shared_face.off", tet_points + [(0, 0, -1)], tet + [(0, 1, 2), (0, 4, 1), (0, 2, 4), (1, 4, 2)])
# Two overlapping octahedra as one file: a self-intersecting surface.
octa = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
octa_faces = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
off("overlapping.off", octa + [(x + 0.8, y, z) for x, y, z in octa], octa_faces + shifted(octa_faces, 6))
