// Face uses and boundary faces of a hex mesh (see hex_faces.h).
#include "mesher/core/hex_faces.h"

#include "mesher/core/hex_element.h"

#include <algorithm>

namespace plaster {

std::vector<FaceUse> sorted_face_uses(const HexMesh& mesh) {
  // Bucketed by the face's smallest node (a counting sort: hex order within a bucket), then each
  // bucket of a few uses sorted by key: a comparison sort of all 6·|hexes| uses took 0.16 s on a
  // 124k-hex mesh (0.06 s so), and the pipeline sorts the final mesh's faces three times.
  const auto smallest = [&](const Hex& h, int f) {
    const auto& q = kHexFaces[f];
    return std::min({h[q[0]], h[q[1]], h[q[2]], h[q[3]]});
  };
  int largest = -1;
  for (const Hex& h : mesh.hexes) largest = std::max(largest, *std::max_element(h.begin(), h.end()));
  std::vector<std::size_t> start(static_cast<std::size_t>(largest) + 2, 0);
  for (const Hex& h : mesh.hexes)
    for (int f = 0; f < 6; ++f) ++start[smallest(h, f) + 1];
  for (std::size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  std::vector<FaceUse> uses(6 * mesh.hexes.size());
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t c = 0; c < mesh.hexes.size(); ++c) {
    const Hex& h = mesh.hexes[c];
    for (int f = 0; f < 6; ++f) {
      const auto& q = kHexFaces[f];
      FaceUse& u = uses[fill[smallest(h, f)]++];
      u = {{}, {h[q[0]], h[q[1]], h[q[2]], h[q[3]]}, static_cast<int>(c), f};
      u.key = u.oriented;
      std::sort(u.key.begin(), u.key.end());
    }
  }
  for (std::size_t v = 0; v + 1 < start.size(); ++v)
    std::sort(uses.begin() + static_cast<std::ptrdiff_t>(start[v]), uses.begin() + static_cast<std::ptrdiff_t>(start[v + 1]),
              [](const FaceUse& a, const FaceUse& b) { return a.key != b.key ? a.key < b.key : a.hex < b.hex; });
  return uses;
}

std::vector<FaceUse> boundary_faces(const HexMesh& mesh) {
  const std::vector<FaceUse> uses = sorted_face_uses(mesh);
  std::vector<FaceUse> boundary;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j == i + 1) boundary.push_back(uses[i]);
    i = j;
  }
  return boundary;
}

}  // namespace plaster
