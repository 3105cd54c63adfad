// The non-template parts of the Fletcher–Reeves CG (see conjugate_gradient.h).
#include "merge/conjugate_gradient.h"

namespace plaster::merge {

const char* to_string(CgStatus s) {
  switch (s) {
    case CgStatus::plateau: return "plateau";
    case CgStatus::small_gradient: return "small_gradient";
    case CgStatus::max_iterations: return "max_iterations";
    case CgStatus::line_search_failed: return "line_search_failed";
    case CgStatus::infeasible_start: return "infeasible_start";
  }
  return "unknown";
}

namespace detail {
double cubic_step(double a, double fa, double da, double b, double fb, double db) {
  const double lo = std::min(a, b), hi = std::max(a, b), w = hi - lo;
  double t = 0.5 * (a + b);
  if (feasible(fa) && feasible(fb)) {
    const double d1 = da + db - 3 * (fa - fb) / (a - b);
    const double disc = d1 * d1 - da * db;
    if (disc >= 0) {
      const double d2 = std::copysign(std::sqrt(disc), b - a);
      const double c = b - (b - a) * (db + d2 - d1) / (db - da + 2 * d2);
      if (std::isfinite(c)) t = c;
    }
  }
  return std::clamp(t, lo + 0.1 * w, hi - 0.1 * w);
}
}  // namespace detail

}  // namespace plaster::merge
