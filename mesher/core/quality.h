// Knupp node-Jacobian quality metrics of hexahedra, one function per metric (Verdict-compatible).
#pragma once

#include "mesher/core/hex_mesh.h"

#include <array>
#include <cstddef>
#include <vector>

namespace plaster {

/// The flattest corner a mesh may have (the self-check refuses a flatter one): a corner flatter
/// than this scaled Jacobian (angles of about half a degree) has a determinant positive but
/// within roundoff of zero (5e-15 was seen), and a condition number (over 100) useless to a solver.
inline constexpr double kMinCornerScaledJacobian = 0.01;

/// Scaled Jacobian of a corner matrix A = [a b c]: det A / (|a||b||c|) ∈ [−1, 1]; 0 when an edge
/// has zero length.
double corner_scaled_jacobian(const Mat3& a);

/// Knupp's condition number κ(A) = |A|_F |A⁻¹|_F ≥ 3 (3 = orthogonal corner with equal edges);
/// +∞ when det A ≤ 0, because an inverted corner has no meaningful shape quality.
double corner_condition_number(const Mat3& a);

/// Verdict's hex scaled Jacobian: the minimum corner scaled Jacobian over the 8 corners.
double hex_scaled_jacobian(const HexPoints& x);

/// The minimum hex_scaled_jacobian over the mesh's hexes (+∞ for none): summarize_quality's
/// min_scaled_jacobian alone, for callers that need only it (the optimiser, before and after).
double min_scaled_jacobian(const HexMesh& mesh);

/// Verdict's hex condition: max over the 8 corners of κ / 3 (1 = ideal); +∞ if a corner is inverted.
double hex_condition(const HexPoints& x);

/// True when a corner Jacobian determinant is ≤ 0 (the element is inverted or degenerate there).
bool hex_is_inverted(const HexPoints& x);

/// Per-hex quality arrays, parallel to mesh.hexes.
struct HexQualityArrays {
  std::vector<double> scaled_jacobian;  ///< hex_scaled_jacobian per cell
  std::vector<double> condition;        ///< hex_condition per cell
};
HexQualityArrays hex_quality_arrays(const HexMesh& mesh);

/// Counts over fixed bins: counts[i] covers [edges[i], edges[i+1]); the last bin is closed.
struct Histogram {
  std::vector<double> edges;
  std::vector<std::size_t> counts;
};

/// Summary of a mesh's quality, the numbers `plaster quality` reports.
struct QualitySummary {
  std::size_t hexes = 0, nodes = 0;
  std::size_t inverted = 0;          ///< hexes with at least one corner det ≤ 0
  std::size_t inverted_corners = 0;  ///< corners with det ≤ 0, over all hexes
  double min_scaled_jacobian = 0, mean_scaled_jacobian = 0;  ///< of the per-hex minimum
  std::size_t worst_hex = 0;                ///< the hex with min_scaled_jacobian (the first such)
  Vec3 worst_hex_centre = Vec3::Zero();     ///< its centroid, where to look for it
  /// Percentiles 1, 5, 25, 50 of the per-hex minimum scaled Jacobian.
  double p01_scaled_jacobian = 0, p05_scaled_jacobian = 0, p25_scaled_jacobian = 0,
         median_scaled_jacobian = 0;
  /// Mean and max corner κ over all non-inverted corners (the paper's "mesh quality", 3 = perfect).
  double mean_corner_condition = 0, max_corner_condition = 0;
  double volume = 0;  ///< Σ of hex volumes (Gauss quadrature of det J)
  Histogram scaled_jacobian_histogram;   ///< per-hex min scaled Jacobian over [−1, 1], 20 bins
  Histogram corner_condition_histogram;  ///< corner κ of non-inverted corners, bins from 3 upward
};

/// Computes every number in QualitySummary; an empty mesh gives zeros.
QualitySummary summarize_quality(const HexMesh& mesh);

}  // namespace plaster
