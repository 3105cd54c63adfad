// merge_bench: the paper's timing experiment — random pairs of distorted hexes (nearby, touching,
// intersecting), each merge timed end to end; prints JSON and writes a time histogram (Fig. 4).
#include "merge/merge.h"
#include "mesher/core/quality.h"
#include "tests/support/random_hex.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numeric>
#include <random>

using namespace plaster;

namespace {
using Clock = std::chrono::steady_clock;

struct Sample {
  double microseconds;
  bool valid, converged;
  int iterations, evaluations;
};

// Both cells valid and sharing exactly the 4 merged nodes, checked from the output positions.
bool merge_is_valid(const merge::PairMerge& m) {
  if (m.status != merge::MergeStatus::merged) return false;
  if (hex_is_inverted(m.merged_a) || hex_is_inverted(m.merged_b)) return false;
  int shared = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) shared += m.merged_a.col(i) == m.merged_b.col(j);
  return shared == 4;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * v.size()));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

// Log-spaced histogram of times, as CSV (bin_low_us, bin_high_us, count) and as an SVG bar chart.
void write_histogram(const std::vector<double>& us, const std::string& csv, const std::string& svg) {
  const double lo = 0.5, hi = 1e5;
  const int bins = 40;
  std::vector<int> counts(bins, 0);
  for (double t : us) {
    const int b = static_cast<int>(std::floor(bins * std::log(t / lo) / std::log(hi / lo)));
    ++counts[std::clamp(b, 0, bins - 1)];
  }
  const auto edge = [&](int b) { return lo * std::pow(hi / lo, double(b) / bins); };
  std::ofstream c(csv);
  c << "bin_low_us,bin_high_us,count\n";
  for (int b = 0; b < bins; ++b) c << fmt::format("{:.4g},{:.4g},{}\n", edge(b), edge(b + 1), counts[b]);
  const int width = 800, height = 400, margin = 50;
  const int top = *std::max_element(counts.begin(), counts.end());
  std::ofstream s(svg);
  s << fmt::format("<svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}' font-family='sans-serif' font-size='12'>\n", width, height);
  s << fmt::format("<text x='{}' y='20'>merge time per pair (µs, log scale), {} pairs</text>\n", margin, us.size());
  const double bar = double(width - 2 * margin) / bins;
  for (int b = 0; b < bins; ++b) {
    const double h = top ? double(counts[b]) / top * (height - 2 * margin) : 0;
    s << fmt::format("<rect x='{:.1f}' y='{:.1f}' width='{:.1f}' height='{:.1f}' fill='steelblue'/>\n",
                     margin + b * bar, height - margin - h, bar - 1, h);
  }
  for (double t : {1.0, 10.0, 100.0, 1000.0, 10000.0}) {
    const double x = margin + (width - 2 * margin) * std::log(t / lo) / std::log(hi / lo);
    s << fmt::format("<text x='{:.1f}' y='{}' text-anchor='middle'>{}</text>\n", x, height - margin + 15, t);
  }
  s << "</svg>\n";
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Times the energy merge on random hex pairs (the paper's 13,486-pair experiment)"};
  int pairs = 13486, fd_pairs = 1000;
  unsigned seed = 1;
  bool json = false;
  std::string histogram = "merge_times";
  app.add_option("--pairs", pairs, "number of random pairs");
  app.add_option("--seed", seed, "random seed");
  app.add_option("--fd-pairs", fd_pairs, "pairs also run with a finite-difference gradient");
  app.add_option("--histogram", histogram, "prefix of the histogram files (.csv, .svg)");
  app.add_flag("--json", json, "print JSON (the default output)");
  CLI11_PARSE(app, argc, argv);

  std::mt19937 rng(seed);
  std::vector<std::pair<HexPoints, HexPoints>> inputs;
  inputs.reserve(pairs);
  for (int i = 0; i < pairs; ++i) inputs.push_back(test::random_hex_pair(rng, static_cast<test::Placement>(i % 3)));

  std::vector<Sample> samples;
  samples.reserve(pairs);
  for (const auto& [a, b] : inputs) {
    const auto start = Clock::now();
    const merge::PairMerge m = merge::merge_hex_pair(a, b);
    const auto stop = Clock::now();
    samples.push_back({std::chrono::duration<double, std::micro>(stop - start).count(),
                       merge_is_valid(m), merge::converged(m.cg.status), m.cg.iterations, m.cg.evaluations});
  }

  // The same CG with a finite-difference gradient on the first fd_pairs pairs, timed in this run.
  fd_pairs = std::min(fd_pairs, pairs);
  merge::MergeOptions fd;
  fd.finite_difference_gradient = true;
  double fd_time = 0, analytic_time = 0;
  for (int i = 0; i < fd_pairs; ++i) {
    auto start = Clock::now();
    merge::merge_hex_pair(inputs[i].first, inputs[i].second, fd);
    fd_time += std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    analytic_time += samples[i].microseconds;
  }

  std::vector<double> us;
  double valid = 0, converged = 0, iterations = 0, evaluations = 0;
  for (const Sample& s : samples) {
    us.push_back(s.microseconds);
    valid += s.valid, converged += s.converged, iterations += s.iterations;
    evaluations += s.evaluations;
  }
  write_histogram(us, histogram + ".csv", histogram + ".svg");
  const nlohmann::json out = {
      {"pairs", pairs},
      {"seed", seed},
      {"valid_fraction", valid / pairs},
      {"converged_fraction", converged / pairs},
      {"median_us", percentile(us, 50)},
      {"mean_us", std::accumulate(us.begin(), us.end(), 0.0) / pairs},
      {"p99_us", percentile(us, 99)},
      {"max_us", *std::max_element(us.begin(), us.end())},
      {"mean_cg_iterations", iterations / pairs},
      {"mean_energy_evaluations", evaluations / pairs},
      {"fd_over_analytic", fd_pairs ? fd_time / analytic_time : 0.0},
      {"fd_pairs", fd_pairs},
      {"histogram", {histogram + ".csv", histogram + ".svg"}},
  };
  fmt::print("{}\n", out.dump(2));
  return 0;
}
