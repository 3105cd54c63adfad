// Test helper: do points on a surface's faces in coordinate planes have those planes' coordinates?
#pragma once

#include "mesher/core/surface_mesh.h"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace plaster::test {

/// Of `points`, those within `tolerance` of a triangle of `surface` whose three vertices share a
/// coordinate exactly (a face in a coordinate plane), and how many of them differ from that
/// coordinate at all.
struct OnCoordinatePlanes {
  std::size_t near = 0;
  std::size_t off = 0;
};
OnCoordinatePlanes on_coordinate_planes(const SurfaceMesh& surface, const std::vector<Eigen::Vector3d>& points,
                                        double tolerance);

}  // namespace plaster::test
