// The mesher's self-check (see self_check.h).
#include "mesher/self_check.h"

#include "mesher/core/hex_element.h"
#include "mesher/core/hex_faces.h"
#include "mesher/core/point_text.h"
#include "mesher/core/quality.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace plaster::mesher {

namespace {
// What is wrong with hex c on its own (repeated or missing nodes, a corner not positive or too
// flat), or nothing.
std::optional<std::string> hex_defect(const HexMesh& mesh, std::size_t c) {
  const Hex& h = mesh.hexes[c];
  Hex sorted = h;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return fmt::format("hex {} repeats a node", c);
  for (int v : h)
    if (v < 0 || v >= static_cast<int>(mesh.points.size()))
      return fmt::format("hex {} refers to missing node {}", c, v);
  const HexPoints x = hex_points(mesh, c);
  for (int k = 0; k < 8; ++k) {
    const Mat3 a = corner_jacobian(x, k);
    if (!(a.determinant() > 0))
      return fmt::format("hex {} has a non-positive corner Jacobian at node {} {}", c, h[k], point_text(x.col(k)));
    if (const double sj = corner_scaled_jacobian(a); !(sj >= kMinCornerScaledJacobian))
      return fmt::format("hex {} has a flat corner (scaled Jacobian {:.3g}, below {}) at node {} {}", c, sj,
                         kMinCornerScaledJacobian, h[k], point_text(x.col(k)));
  }
  return std::nullopt;
}
}  // namespace

SelfCheck check_mesh(const HexMesh& mesh) {
  SelfCheck r;
  const auto fail = [&](std::string reason) {
    r.ok = false;
    r.reason = std::move(reason);
    return r;
  };
  if (mesh.hexes.empty()) return fail("the mesh has no hexes");
  // The hexes in parallel: each one's defect, if any, and its volume; the first defective hex is
  // reported and the volumes are added in order, so the result does not depend on the threads.
  const auto count = static_cast<std::ptrdiff_t>(mesh.hexes.size());
  std::vector<double> volumes(mesh.hexes.size());
  std::ptrdiff_t first_defective = count;
#pragma omp parallel for reduction(min : first_defective) schedule(static) if (count > 4096)
  for (std::ptrdiff_t c = 0; c < count; ++c)
    if (hex_defect(mesh, static_cast<std::size_t>(c)))
      first_defective = std::min(first_defective, c);
    else
      volumes[static_cast<std::size_t>(c)] = hex_volume(hex_points(mesh, static_cast<std::size_t>(c)));
  if (first_defective < count) return fail(*hex_defect(mesh, static_cast<std::size_t>(first_defective)));
  for (double v : volumes) r.volume += v;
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
      r.boundary.push_back(uses[i]);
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
