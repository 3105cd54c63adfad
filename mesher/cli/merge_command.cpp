// `plaster merge PAIR -o MERGED [--json]`: the energy merge of two hexes from the command line.
#include "io/hex_mesh_io.h"
#include "merge/merge.h"
#include "mesher/cli/commands.h"
#include "mesher/core/error.h"
#include "mesher/core/hex_element.h"
#include "mesher/core/quality.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace plaster::cli {

namespace {
nlohmann::json energy_json(double e) {
  return e == merge::kMaxEnergy ? nlohmann::json(nullptr) : nlohmann::json(e);
}

// The merged pair as a mesh: cell a's 8 nodes, then cell b's 4 unshared ones.
HexMesh merged_mesh(const merge::PairMerge& m) {
  HexMesh mesh;
  Hex a, b;
  for (int i = 0; i < 8; ++i) {
    mesh.points.push_back(m.merged_a.col(i));
    a[i] = i;
  }
  for (int j = 0; j < 8; ++j) {
    b[j] = -1;
    for (int i = 0; i < 8; ++i)
      if (m.merged_b.col(j) == m.merged_a.col(i)) b[j] = i;
    if (b[j] < 0) {
      b[j] = static_cast<int>(mesh.points.size());
      mesh.points.push_back(m.merged_b.col(j));
    }
  }
  mesh.hexes = {a, b};
  return mesh;
}
}  // namespace

Action add_merge_command(CLI::App& app) {
  struct Options {
    std::string pair, output;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "merge",
      "Merge two hexahedra by the energy method of Yogev, Shapiro & Antonsson (2010): faces by the "
      "centre-line signal, the least-energy of 24 node pairings, then conjugate-gradient "
      "optimisation of the 4 merged nodes. The output holds the two hexes sharing 4 nodes.");
  sub->add_option("PAIR", o->pair, "mesh (.vtu, .vtk) holding exactly two valid hexahedra")->required();
  sub->add_option("-o,--output", o->output, "merged pair (.vtu, .vtk)")->required()->check(writable_file());
  sub->add_flag("--json", o->json,
                "print faces, pairing, the 24 pairing energies (null = MAX ENERGY, invalid) and "
                "the CG energy history");
  return [o] {
    const io::HexMeshFile file = io::read_hex_mesh(o->pair);
    if (file.mesh.hexes.size() != 2 || !file.other_cells.empty())
      throw InputError(fmt::format("{}: needs exactly two hexahedra and nothing else, has {} "
                                   "hexahedra and {} other cells",
                                   o->pair, file.mesh.hexes.size(), file.other_cells.size()));
    const HexPoints a = hex_points(file.mesh, 0), b = hex_points(file.mesh, 1);
    for (int c = 0; c < 2; ++c)
      if (hex_is_inverted(c == 0 ? a : b))
        throw InputError(fmt::format("{}: hexahedron {} is inverted (a corner Jacobian ≤ 0)",
                                     o->pair, c));
    const merge::PairMerge m = merge::merge_hex_pair(a, b);
    if (m.status != merge::MergeStatus::merged)
      throw std::runtime_error(fmt::format("{}: merge failed: {}", o->pair, merge::to_string(m.status)));
    const HexMesh merged = merged_mesh(m);
    if (merged.points.size() != 12 || hex_is_inverted(m.merged_a) || hex_is_inverted(m.merged_b))
      throw std::runtime_error(fmt::format("{}: merge produced an invalid pair", o->pair));
    const HexQualityArrays q = hex_quality_arrays(merged);
    io::write_hex_mesh(o->output, merged,
                       {{"scaled_jacobian", q.scaled_jacobian}, {"condition", q.condition}});
    if (o->json) {
      nlohmann::json energies = nlohmann::json::array();
      for (double e : m.pairing_energies) energies.push_back(energy_json(e));
      const auto& pairing = merge::face_pairings()[m.pairing];
      const nlohmann::json j = {
          {"face_a", m.faces.face_a},
          {"face_b", m.faces.face_b},
          {"face_choice", merge::to_string(m.faces.choice)},
          {"face_a_nodes", kHexFaces[m.faces.face_a]},
          {"face_b_nodes", kHexFaces[m.faces.face_b]},
          {"pairing", m.pairing},
          {"pairing_permutation", pairing},
          {"pairing_energies", energies},
          {"cg_energy_history", m.cg.history},
          {"cg_iterations", m.cg.iterations},
          {"cg_evaluations", m.cg.evaluations},
          {"cg_status", merge::to_string(m.cg.status)},
          {"energy_initial", m.cg.history.front()},
          {"energy_final", m.cg.history.back()},
          {"scaled_jacobian", q.scaled_jacobian},
          {"output", o->output},
      };
      fmt::print("{}\n", j.dump(2));
    }
    return 0;
  };
}

}  // namespace plaster::cli
