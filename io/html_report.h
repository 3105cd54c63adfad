// A self-contained HTML quality report (inline SVG histograms, tables; nothing loaded from the net).
#pragma once

#include "mesher/core/hex_mesh.h"
#include "mesher/core/quality.h"

#include <string>
#include <utility>
#include <vector>

namespace plaster::io {

/// A table for the page: a heading, the column names and the rows' cells (plain text).
struct HtmlTable {
  std::string heading;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

/// Writes one HTML page: the summary table, the `warnings` (a list, where there are any), SVG
/// histograms of the per-hex scaled Jacobian and of the corner condition numbers, the `worst`
/// hexes (lowest scaled Jacobian first) with ids, values and centroids, optional (stage,
/// seconds) rows, and the `tables`. Atomic like every output.
void write_html_report(const std::string& path, const std::string& title, const HexMesh& mesh,
                       const QualitySummary& summary, const HexQualityArrays& arrays, std::size_t worst,
                       const std::vector<std::pair<std::string, double>>& seconds = {},
                       const std::vector<std::string>& warnings = {}, const std::vector<HtmlTable>& tables = {});

}  // namespace plaster::io
