// The mesher's self-check (see self_check.h).
#include "mesher/self_check.h"

#include "mesher/core/hex_element.h"
#include "mesher/core/hex_faces.h"
#include "mesher/core/point_text.h"
#include "mesher/core/quality.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace plaster::mesher {

SelfCheck check_mesh(const HexMesh& mesh) {
  SelfCheck r;
  const auto fail = [&](std::string reason) {
    r.ok = false;
    r.reason = std::move(reason);
    return r;
  };
  if (mesh.hexes.empty()) return fail("the mesh has no hexes");
  for (std::size_t c = 0; c < mesh.hexes.size(); ++c) {
    const Hex& h = mesh.hexes[c];
    Hex sorted = h;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      return fail(fmt::format("hex {} repeats a node", c));
    for (int v : h)
      if (v < 0 || v >= static_cast<int>(mesh.points.size()))
        return fail(fmt::format("hex {} refers to missing node {}", c, v));
    const HexPoints x = hex_points(mesh, c);
    for (int k = 0; k < 8; ++k) {
      const Mat3 a = corner_jacobian(x, k);
      if (!(a.determinant() > 0))
        return fail(fmt::format("hex {} has a non-positive corner Jacobian at node {} {}", c, h[k],
                                point_text(x.col(k))));
      if (const double sj = corner_scaled_jacobian(a); !(sj >= kMinCornerScaledJacobian))
        return fail(fmt::format("hex {} has a flat corner (scaled Jacobian {:.3g}, below {}) at node {} "
                                "{}",
                                c, sj, kMinCornerScaledJacobian, h[k], point_text(x.col(k))));
    }
    r.volume += hex_volume(x);
  }
  const std::vector<FaceUse> uses = sorted_face_uses(mesh);
  // An oriented quad and its reverse as the same cyclic sequence read backwards.
  const auto opposite = [](const std::array<int, 4>& a, const std::array<int, 4>& b) {
    for (int s = 0; s < 4; ++s) {
      bool match = true;
      for (int i = 0; i < 4; ++i) match &= a[i] == b[(s - i + 4) % 4];
      if (match) return true;
    }
    return false;
  };
  std::vector<std::pair<int, int>> boundary_edges;  // directed edges of the boundary quads
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    const auto& key = uses[i].key;
    if (j - i > 2)
      return fail(fmt::format("a face is shared by {} hexes (nodes {} {} {} {})", j - i, key[0], key[1], key[2], key[3]));
    if (j - i == 2) {
      if (!opposite(uses[i].oriented, uses[i + 1].oriented))
        return fail(fmt::format("an interior face is not seen oppositely by its two hexes (nodes {} {} {} {})",
                                key[0], key[1], key[2], key[3]));
      ++r.interior_faces;
    } else {
      ++r.boundary_faces;
      const auto& q = uses[i].oriented;
      for (int k = 0; k < 4; ++k) boundary_edges.emplace_back(q[k], q[(k + 1) % 4]);
    }
    i = j;
  }
  // Closed and consistently oriented: each directed boundary edge once, and its reverse once.
  std::sort(boundary_edges.begin(), boundary_edges.end());
  for (std::size_t i = 0; i < boundary_edges.size(); ++i) {
    const auto& e = boundary_edges[i];
    const bool repeated = i + 1 < boundary_edges.size() && boundary_edges[i + 1] == e;
    if (repeated || !std::binary_search(boundary_edges.begin(), boundary_edges.end(), std::make_pair(e.second, e.first)))
      return fail(fmt::format("the boundary is not a closed surface at the edge between nodes {} and {}",
                              e.first, e.second));
  }
  const std::vector<char> used = points_in_hexes(mesh);
  if (const auto it = std::find(used.begin(), used.end(), 0); it != used.end()) {
    const std::size_t v = it - used.begin();
    return fail(fmt::format("node {} {} belongs to no hex", v, point_text(mesh.points[v])));
  }
  return r;
}

}  // namespace plaster::mesher
