// Points written for messages (see point_text.h).
#include "mesher/core/point_text.h"

#include <fmt/format.h>

namespace plaster {

std::string point_text(const Vec3& p, int digits) {
  return fmt::format("({:.{}g}, {:.{}g}, {:.{}g})", p.x(), digits, p.y(), digits, p.z(), digits);
}

}  // namespace plaster
