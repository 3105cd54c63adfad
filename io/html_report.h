// A self-contained HTML quality report (inline SVG histograms, tables; nothing loaded from the net).
#pragma once

#include "mesher/core/hex_mesh.h"
#include "mesher/core/quality.h"

#include <string>
#include <utility>
#include <vector>

namespace plaster::io {

/// Writes one HTML page: the summary table, SVG histograms of the per-hex scaled Jacobian and of
/// the corner condition numbers, the `worst` hexes (lowest scaled Jacobian first) with ids,
/// values and centroids, and optional (stage, seconds) rows. Atomic like every output.
void write_html_report(const std::string& path, const std::string& title, const HexMesh& mesh,
                       const QualitySummary& summary, const HexQualityArrays& arrays, std::size_t worst,
                       const std::vector<std::pair<std::string, double>>& seconds = {});

}  // namespace plaster::io
