// SurfaceMesh: the OpenMesh halfedge surface (double precision) passed between stages.
#pragma once

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

namespace plaster {

struct SurfaceTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
/// Triangles and quads (OFF can hold both); halfedge connectivity from OpenMesh.
using SurfaceMesh = OpenMesh::PolyMesh_ArrayKernelT<SurfaceTraits>;

}  // namespace plaster
