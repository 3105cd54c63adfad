// Knupp node-Jacobian quality metrics of hexahedra (see quality.h).
#include "mesher/core/quality.h"

#include "mesher/core/hex_element.h"


#include <algorithm>
#include <cmath>
#include <limits>

namespace plaster {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Nearest-rank percentile of sorted values, p in [0, 100].
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0;
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * sorted.size()));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

Histogram make_histogram(std::vector<double> edges) {
  Histogram h;
  h.counts.assign(edges.size() - 1, 0);
  h.edges = std::move(edges);
  return h;
}

void add_to_histogram(Histogram& h, double v) {
  const auto it = std::upper_bound(h.edges.begin(), h.edges.end(), v);
  auto bin = static_cast<std::ptrdiff_t>(it - h.edges.begin()) - 1;
  bin = std::clamp<std::ptrdiff_t>(bin, 0, static_cast<std::ptrdiff_t>(h.counts.size()) - 1);
  ++h.counts[bin];
}
}  // namespace

double corner_scaled_jacobian(const Mat3& a) {
  const double lengths = a.col(0).norm() * a.col(1).norm() * a.col(2).norm();
  if (!(lengths > 0)) return 0;
  return std::clamp(a.determinant() / lengths, -1.0, 1.0);
}

double corner_condition_number(const Mat3& a) {
  const double det = a.determinant();
  if (!(det > 0)) return kInf;
  // |A⁻¹|_F = |adj A|_F / det A, and the adjugate's rows are cross products of A's columns.
  const double adj = std::sqrt(a.col(1).cross(a.col(2)).squaredNorm() +
                               a.col(2).cross(a.col(0)).squaredNorm() +
                               a.col(0).cross(a.col(1)).squaredNorm());
  return a.norm() * adj / det;
}

double hex_scaled_jacobian(const HexPoints& x) {
  double m = kInf;
  for (int c = 0; c < 8; ++c) m = std::min(m, corner_scaled_jacobian(corner_jacobian(x, c)));
  return m;
}

double min_scaled_jacobian(const HexMesh& mesh) {
  double m = kInf;
#pragma omp parallel for reduction(min : m) if (mesh.hexes.size() > 4096)
  for (std::size_t c = 0; c < mesh.hexes.size(); ++c) m = std::min(m, hex_scaled_jacobian(hex_points(mesh, c)));
  return m;
}

double hex_condition(const HexPoints& x) {
  double m = 0;
  for (int c = 0; c < 8; ++c) m = std::max(m, corner_condition_number(corner_jacobian(x, c)));
  return m / 3.0;
}

bool hex_is_inverted(const HexPoints& x) {
  for (int c = 0; c < 8; ++c)
    if (!(corner_jacobian(x, c).determinant() > 0)) return true;
  return false;
}

HexQualityArrays hex_quality_arrays(const HexMesh& mesh) {
  HexQualityArrays q;
  q.scaled_jacobian.resize(mesh.hexes.size());
  q.condition.resize(mesh.hexes.size());
#pragma omp parallel for if (mesh.hexes.size() > 4096)
  for (std::size_t c = 0; c < mesh.hexes.size(); ++c) {
    const HexPoints x = hex_points(mesh, c);
    q.scaled_jacobian[c] = hex_scaled_jacobian(x);
    q.condition[c] = hex_condition(x);
  }
  return q;
}

QualitySummary summarize_quality(const HexMesh& mesh) {
  QualitySummary s;
  s.hexes = mesh.hexes.size();
  s.nodes = mesh.points.size();
  s.scaled_jacobian_histogram = make_histogram(
      {-1.0, -0.9, -0.8, -0.7, -0.6, -0.5, -0.4, -0.3, -0.2, -0.1, 0.0,
       0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0});
  s.corner_condition_histogram =
      make_histogram({3.0, 3.1, 3.2, 3.3, 3.5, 3.75, 4.0, 4.5, 5.0, 6.0, 8.0, 10.0, 20.0, kInf});
  if (mesh.hexes.empty()) return s;

  // Sums per block of hexes, added up in block order: the same result on any number of threads.
  struct Block {
    double kappa_sum = 0, max_kappa = 0, volume = 0;
    std::size_t kappa_count = 0, inverted = 0, inverted_corners = 0;
    Histogram sj_histogram, kappa_histogram;
  };
  constexpr std::size_t kBlockHexes = 4096;
  const std::size_t block_count = (mesh.hexes.size() + kBlockHexes - 1) / kBlockHexes;
  std::vector<Block> blocks(block_count, {0, 0, 0, 0, 0, 0, s.scaled_jacobian_histogram, s.corner_condition_histogram});
  std::vector<double> sj(mesh.hexes.size());
#pragma omp parallel for schedule(dynamic) if (block_count > 1)
  for (std::size_t b = 0; b < block_count; ++b) {
    Block& part = blocks[b];
    for (std::size_t c = b * kBlockHexes; c < std::min(mesh.hexes.size(), (b + 1) * kBlockHexes); ++c) {
      const HexPoints x = hex_points(mesh, c);
      double min_sj = kInf;
      bool inverted = false;
      for (int k = 0; k < 8; ++k) {
        const Mat3 a = corner_jacobian(x, k);
        min_sj = std::min(min_sj, corner_scaled_jacobian(a));
        const double kappa = corner_condition_number(a);
        if (kappa == kInf) {
          inverted = true;
          ++part.inverted_corners;
          continue;
        }
        part.kappa_sum += kappa;
        ++part.kappa_count;
        part.max_kappa = std::max(part.max_kappa, kappa);
        add_to_histogram(part.kappa_histogram, kappa);
      }
      part.inverted += inverted;
      sj[c] = min_sj;
      add_to_histogram(part.sj_histogram, min_sj);
      part.volume += hex_volume(x);
    }
  }
  double kappa_sum = 0;
  std::size_t kappa_count = 0;
  for (const Block& part : blocks) {
    kappa_sum += part.kappa_sum;
    kappa_count += part.kappa_count;
    s.max_corner_condition = std::max(s.max_corner_condition, part.max_kappa);
    s.volume += part.volume;
    s.inverted += part.inverted;
    s.inverted_corners += part.inverted_corners;
    for (std::size_t i = 0; i < part.sj_histogram.counts.size(); ++i)
      s.scaled_jacobian_histogram.counts[i] += part.sj_histogram.counts[i];
    for (std::size_t i = 0; i < part.kappa_histogram.counts.size(); ++i)
      s.corner_condition_histogram.counts[i] += part.kappa_histogram.counts[i];
  }
  s.mean_corner_condition = kappa_count ? kappa_sum / kappa_count : 0;
  double sj_sum = 0;
  for (double v : sj) sj_sum += v;
  s.mean_scaled_jacobian = sj_sum / sj.size();
  s.worst_hex = static_cast<std::size_t>(std::min_element(sj.begin(), sj.end()) - sj.begin());
  s.worst_hex_centre = hex_centre(hex_points(mesh, s.worst_hex));
  std::sort(sj.begin(), sj.end());
  s.min_scaled_jacobian = sj.front();
  s.p01_scaled_jacobian = percentile(sj, 1);
  s.p05_scaled_jacobian = percentile(sj, 5);
  s.p25_scaled_jacobian = percentile(sj, 25);
  s.median_scaled_jacobian = percentile(sj, 50);
  return s;
}

}  // namespace plaster
