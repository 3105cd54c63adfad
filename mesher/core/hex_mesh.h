// HexMesh: the flat, plain all-hex mesh every stage passes along.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace plaster {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
/// Eight node ids in VTK order: 0-1-2-3 is a face whose right-hand normal points to 4-5-6-7,
/// and node 4+i sits above node i.
using Hex = std::array<int, 8>;
/// The eight node positions of one hex as columns, in VTK order.
using HexPoints = Eigen::Matrix<double, 3, 8>;

/// Points and hexahedra; per-node and per-cell attributes live in parallel vectors elsewhere.
struct HexMesh {
  std::vector<Vec3> points;
  std::vector<Hex> hexes;
};

/// The node positions of hex `c` of `mesh`.
inline HexPoints hex_points(const HexMesh& mesh, std::size_t c) {
  HexPoints x;
  for (int i = 0; i < 8; ++i) x.col(i) = mesh.points[mesh.hexes[c][i]];
  return x;
}

/// Per point of `mesh`, 1 if some hex uses it (node ids must be in range).
inline std::vector<char> points_in_hexes(const HexMesh& mesh) {
  std::vector<char> used(mesh.points.size(), 0);
  for (const Hex& h : mesh.hexes)
    for (int v : h) used[v] = 1;
  return used;
}

}  // namespace plaster
