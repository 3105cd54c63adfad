// SurfaceMesh: the OpenMesh halfedge surface (double precision) passed between stages.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <array>
#include <vector>

namespace plaster {

struct SurfaceTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
/// Triangles and quads (OFF can hold both); halfedge connectivity from OpenMesh.
using SurfaceMesh = OpenMesh::PolyMesh_ArrayKernelT<SurfaceTraits>;

/// An OpenMesh point as a mesh point.
inline Vec3 to_vec3(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }

/// `triangles` (ids into `points`) as a surface mesh holding only the points they use, numbered in
/// the order the triangles first reach them.
SurfaceMesh triangle_surface(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles);

}  // namespace plaster
