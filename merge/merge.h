// Energy-based merge of hexahedra (Yogev, Shapiro & Antonsson 2010): face choice by the centre-line
// signal, the best of 24 node pairings by strain energy, then CG on the merged node positions.
#pragma once

#include "merge/conjugate_gradient.h"
#include "merge/strain_energy.h"
#include "mesher/core/hex_mesh.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace plaster::merge {

/// How the faces to merge were chosen.
enum class FaceChoice {
  signal,           ///< the paper's centre-line signal
  closest_centres,  ///< centres nearly coincide (or the inverse map failed): closest face centres
  all_face_pairs,   ///< no pairing of the chosen faces was valid: best of all 36 × 24 candidates
};
const char* to_string(FaceChoice c);

/// The face of each cell to merge (indices into kHexFaces).
struct FacePair {
  int face_a = -1, face_b = -1;
  FaceChoice choice = FaceChoice::signal;
};

/// Step 1 (paper §3): B = O + ε(O' − O) mapped to local coordinates of each cell; the face is the
/// sign of its largest component. Falls back to the closest pair of face centres when
/// |O' − O| < 1e-3 of the cells' size or the map fails (choice = closest_centres).
FacePair choose_faces(const HexPoints& a, const HexPoints& b);

/// The 24 bijections between the 4 nodes of two faces: node kHexFaces[face_b][p[i]] of cell b is
/// merged with node kHexFaces[face_a][i] of cell a.
const std::array<std::array<int, 4>, 24>& face_pairings();

/// Bit p set when pairing p of `faces` leaves every corner Jacobian of both cells positive with
/// the merged nodes at the pair means (the corner half of step 2's validity test, 8 pairings per
/// SIMD pass; equal to corners_positive on each merged cell).
std::uint32_t pairings_with_positive_corners(const HexPoints& a, const HexPoints& b,
                                             const FacePair& faces);

/// How to optimise.
struct MergeOptions {
  double c1 = 1.0;                   ///< material constant of W (scales U; does not change the result)
  bool finite_difference_gradient = false;  ///< central differences instead of the analytic gradient
  CgOptions cg;                      ///< initial_step is scaled by the cells' size
};

enum class MergeStatus {
  merged,             ///< two valid hexes sharing 4 nodes
  invalid_input,      ///< a cell was invalid before merging
  no_valid_pairing,   ///< every pairing left a cell invalid (all 24 at MAX ENERGY)
};
const char* to_string(MergeStatus s);

/// Everything a merge did, for the front, the CLI's JSON and the benchmark.
struct PairMerge {
  MergeStatus status = MergeStatus::invalid_input;
  FacePair faces;
  int pairing = -1;                        ///< index into face_pairings()
  std::array<double, 24> pairing_energies{};  ///< U at the pair means; kMaxEnergy when invalid
  CgResult cg;                             ///< energy history, iterations, status
  HexPoints merged_a, merged_b;            ///< the two cells after merging
  std::array<Vec3, 4> merged_nodes;        ///< positions of the shared nodes, in face_a order
};

/// Merges two valid hexes (steps 1–3 of the paper). On success merged_a and merged_b share exactly
/// the 4 merged_nodes and both have every corner and Gauss-point Jacobian positive. When all 24
/// pairings of the signalled faces are invalid (deeply intersecting cells), every face pair is
/// tried and the least-energy valid candidate is taken (faces.choice = all_face_pairs).
PairMerge merge_hex_pair(const HexPoints& a, const HexPoints& b, const MergeOptions& options = {});

/// Lower-level entry for merges inside a mesh: moves `free_nodes` of `points` to minimise
/// Σ_c U(cell c) over `cells`, each cell measured against its own reference shape
/// `references[c]` (so a node merged from several cells has several references), with the gradient
/// of a node summed over every cell touching it (paper eq. 41). Cells that touch no free node
/// only cost time. Never accepts a step that makes a cell invalid. The start must be feasible.
CgResult optimise_nodes(std::span<Vec3> points, std::span<const Hex> cells,
                        std::span<const ReferenceCell> references, std::span<const int> free_nodes,
                        const MergeOptions& options = {});

}  // namespace plaster::merge
