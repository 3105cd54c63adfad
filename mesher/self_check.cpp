// The mesher's self-check (see self_check.h).
#include "mesher/self_check.h"

#include "mesher/core/hex_element.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

namespace plaster::mesher {

SelfCheck check_mesh(const HexMesh& mesh) {
  SelfCheck r;
  const auto fail = [&](std::string reason) {
    r.ok = false;
    r.reason = std::move(reason);
    return r;
  };
  // Face (sorted node ids) → the oriented faces (as seen from each hex) that use it.
  std::map<std::array<int, 4>, std::vector<std::array<int, 4>>> faces;
  for (std::size_t c = 0; c < mesh.hexes.size(); ++c) {
    const Hex& h = mesh.hexes[c];
    if (std::set<int>(h.begin(), h.end()).size() != 8)
      return fail(fmt::format("hex {} repeats a node", c));
    for (int v : h)
      if (v < 0 || v >= static_cast<int>(mesh.points.size()))
        return fail(fmt::format("hex {} refers to missing node {}", c, v));
    const HexPoints x = hex_points(mesh, c);
    for (int k = 0; k < 8; ++k)
      if (!(corner_jacobian(x, k).determinant() > 0))
        return fail(fmt::format("hex {} has a non-positive corner Jacobian at node {} ({:.6g}, {:.6g}, {:.6g})",
                                c, h[k], x(0, k), x(1, k), x(2, k)));
    r.volume += hex_volume(x);
    for (const auto& f : kHexFaces) {
      const std::array<int, 4> oriented = {h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
      std::array<int, 4> sorted = oriented;
      std::sort(sorted.begin(), sorted.end());
      faces[sorted].push_back(oriented);
    }
  }
  // An oriented quad and its reverse as the same cyclic sequence read backwards.
  const auto opposite = [](const std::array<int, 4>& a, const std::array<int, 4>& b) {
    for (int s = 0; s < 4; ++s) {
      bool match = true;
      for (int i = 0; i < 4; ++i) match &= a[i] == b[(s - i + 4) % 4];
      if (match) return true;
    }
    return false;
  };
  std::map<std::pair<int, int>, int> boundary_edges;  // directed edge → count
  for (const auto& [key, uses] : faces) {
    if (uses.size() > 2)
      return fail(fmt::format("a face is shared by {} hexes (nodes {} {} {} {})", uses.size(),
                              key[0], key[1], key[2], key[3]));
    if (uses.size() == 2) {
      if (!opposite(uses[0], uses[1]))
        return fail(fmt::format("an interior face is not seen oppositely by its two hexes (nodes {} {} {} {})",
                                key[0], key[1], key[2], key[3]));
      ++r.interior_faces;
    } else {
      ++r.boundary_faces;
      const auto& q = uses[0];
      for (int i = 0; i < 4; ++i) ++boundary_edges[{q[i], q[(i + 1) % 4]}];
    }
  }
  for (const auto& [edge, count] : boundary_edges)
    if (count != 1 || !boundary_edges.count({edge.second, edge.first}))
      return fail(fmt::format("the boundary is not a closed surface at the edge between nodes {} and {}",
                              edge.first, edge.second));
  return r;
}

}  // namespace plaster::mesher
