// Face uses and boundary faces of a hex mesh (see hex_faces.h).
#include "mesher/core/hex_faces.h"

#include "mesher/core/hex_element.h"

#include <algorithm>

namespace plaster {

std::vector<FaceUse> sorted_face_uses(const HexMesh& mesh) {
  std::vector<FaceUse> uses;
  uses.reserve(6 * mesh.hexes.size());
  for (std::size_t c = 0; c < mesh.hexes.size(); ++c) {
    const Hex& h = mesh.hexes[c];
    for (int f = 0; f < 6; ++f) {
      const auto& q = kHexFaces[f];
      FaceUse u{{}, {h[q[0]], h[q[1]], h[q[2]], h[q[3]]}, static_cast<int>(c), f};
      u.key = u.oriented;
      std::sort(u.key.begin(), u.key.end());
      uses.push_back(u);
    }
  }
  std::sort(uses.begin(), uses.end(), [](const FaceUse& a, const FaceUse& b) {
    return a.key != b.key ? a.key < b.key : a.hex < b.hex;
  });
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
