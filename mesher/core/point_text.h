// A point written for a message: "(x, y, z)".
#pragma once

#include "mesher/core/hex_mesh.h"

#include <string>

namespace plaster {

/// "(x, y, z)" with each coordinate in `digits` significant digits (printf's %g), for messages
/// and reports that say where something is.
std::string point_text(const Vec3& p, int digits = 6);

}  // namespace plaster
