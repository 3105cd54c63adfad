// Float spacing of a part far from the origin (see float_spacing.h).
#include "mesher/core/float_spacing.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace plaster {

namespace {
// The floats' spacing at the farthest coordinate of `points` when all are floats and it is over
// 1e-4 of their bounding box's diagonal, else 0.
double coarse_float_spacing(const std::vector<Vec3>& points) {
  if (points.empty()) return 0;
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    for (int a = 0; a < 3; ++a)
      if (static_cast<double>(static_cast<float>(p[a])) != p[a]) return 0;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const float at = static_cast<float>(std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()));
  const double spacing = std::nextafter(at, std::numeric_limits<float>::infinity()) - at;
  return spacing > 1e-4 * (hi - lo).norm() ? spacing : 0;
}
}  // namespace

std::string coarse_float_hint(const std::vector<Vec3>& points) {
  const double spacing = coarse_float_spacing(points);
  if (spacing == 0) return "";
  return fmt::format("; its coordinates are floats (as binary STL stores them), {:.3g} apart that far from the "
                     "origin: export the part nearer the origin, or in a format with more digits",
                     spacing);
}

}  // namespace plaster
