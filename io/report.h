// Quality summaries as JSON and as a plain-text table, for `plaster quality` and reports.
#pragma once

#include "mesher/core/quality.h"

#include <nlohmann/json.hpp>

#include <string>

namespace plaster::io {

/// The summary as a JSON object with the keys hexes, nodes, inverted, inverted_corners,
/// min/mean/p01/p05/p25/median_scaled_jacobian, mean/max_corner_condition, volume, and
/// histogram{scaled_jacobian, corner_condition}{edges, counts} (an infinite edge is "inf").
nlohmann::json quality_json(const QualitySummary& summary);

/// A few aligned lines for a terminal.
std::string quality_text(const QualitySummary& summary);

/// Two summaries side by side, one row per number, for a terminal.
std::string quality_comparison_text(const std::string& name_a, const QualitySummary& a,
                                    const std::string& name_b, const QualitySummary& b);

}  // namespace plaster::io
