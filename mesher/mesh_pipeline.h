// The whole mesher: surface → layers → void fill → optimisation → self-check, one call.
#pragma once

#include "front/feature_angles.h"
#include "front/layers.h"
#include "front/prepare_surface.h"
#include "mesher/core/hex_mesh.h"
#include "mesher/core/optimise.h"
#include "mesher/self_check.h"
#include "mesher/void_fill.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace plaster::mesher {

struct MeshOptions {
  front::SurfaceOptions surface;
  front::LayerOptions layers;
  TetQuality core;  ///< TetGen's quality bounds for the core's tets (see fill_void)
  /// The optimiser lifts corners towards 0.35, a margin over issue 6's minimum scaled Jacobian
  /// 0.3 that costs little: unseen parts whose minimum ended at the target 0.3 end at 0.34–0.35
  /// with a mean lower by 0.001 (median; at most 0.012).
  OptimiseOptions optimise{.worst_target = 0.35};
  /// Passes raising the corners still below the optimiser's worst_target once more, just before
  /// its descent (after what decides between layer counts, see mesh_surface): where the first
  /// passes stalled, more of them go on lifting the minimum (a propeller 0.198 → 0.224, a bent
  /// pipe 0.231 → 0.246, gmsh's boolean demo 0.291 → 0.300) ...
  int last_worst_sweeps = 16;
  /// ... making no corner's κ larger than this there (OptimiseOptions::worst_max_kappa): without
  /// a bound, where details below h leave tiny edges, they shrank them further and the descent
  /// could not repair it (a CAD chair's mean κ 4.97 → 6.08; with 30, 5.25; with 10 the minimum
  /// gains were mostly lost).
  double last_worst_max_kappa = 30;
  /// With the layer count automatic, one and two layers fewer are tried where the minimum scaled
  /// Jacobian after the optimiser's first phases is below this (see mesh_surface): issue 6's
  /// 0.3, not the optimiser's target: a layer fewer costs mean quality for the minimum, and tried
  /// below 0.35 it cost models/cone.stl at h 0.4 0.020 of its mean and the dumbbell 0.018, for
  /// at most 0.005 of minimum.
  double fewer_layers_below = 0.3;
  bool shell_only = false;  ///< stop after the layers (no core, no optimisation)
  /// Refuse (InputError) when the mesh would exceed this many hexes: estimated right after the
  /// surface stage from the enclosed volume and h, and checked again after the core.
  std::size_t max_hexes = 20'000'000;
};

struct StageSeconds {
  std::string stage;
  double seconds;
};

/// The mesh and what every stage did.
struct MeshResult {
  HexMesh mesh;
  std::vector<int> region;              ///< per hex: its layer (1 = at the surface), 0 = core
  std::vector<std::size_t> hexes_per_layer;
  std::string layer_stop_reason;
  std::size_t layer_collisions = 0;     ///< overlapping hex pairs in the layer that stopped the front
  /// (layer count, min scaled Jacobian after the optimiser's first two phases) of each mesh made
  /// with fewer layers than the front reached, the first entry the full count; empty when none
  /// was tried (see mesh_surface)
  std::vector<std::pair<std::size_t, double>> layer_trials;
  /// A mesh made again another way (see mesh_surface): with a remedy (`remedy`, what it changed,
  /// at the size kept) or at another size without --size (`remedy` empty). Its size, its mesh's
  /// minimum scaled Jacobian (NaN: no valid mesh that way, or one over the hex cap), its seconds
  /// (a finer size's with its remedies), why it was not kept or what is off in the one kept
  /// (empty if neither), and whether its mesh is the one kept.
  struct Trial {
    std::string remedy;
    double size = 0, min_scaled_jacobian = 0, seconds = 0;
    std::string outcome;
    bool kept = false;
  };
  std::vector<Trial> remedy_trials;  ///< in the order tried; empty when none was
  std::vector<Trial> size_trials;    ///< in the order tried; empty when only one size was
  std::size_t surface_triangles = 0, surface_features = 0;
  std::size_t close_curve_edges = 0;    ///< front::PreparedSurface::close_curve_edges
  std::size_t sliver_triangles = 0;     ///< front::PreparedSurface::sliver_triangles
  std::vector<Vec3> short_curve_points;  ///< front::PreparedSurface::short_curve_points
  /// front::scaled_jacobian_ceiling of the features a mesh would follow with those short curves
  /// treated as smooth (what that remedy can reach at most)
  double ceiling_without_short_curves = 1;
  /// The sharpest edge and corner, and the narrowest corner cone, of the prepared surface's sharp
  /// edges along the input's feature curves, which the mesh follows: its minimum scaled Jacobian
  /// is at most front::scaled_jacobian_ceiling of them.
  front::SharpestFeatures sharpest;
  double size = 0;                      ///< the h used
  VoidFill core;
  OptimiseResult optimisation;
  double condition_before_optimising = 0;  ///< mean corner κ of the assembled mesh, before the optimiser
  SelfCheck check;
  double boundary_distance = 0;         ///< two-sided distance, mesh boundary ↔ input surface
  double input_volume = 0;              ///< volume enclosed by the input surface
  double bounding_diagonal = 0;         ///< of the input
  std::vector<StageSeconds> seconds;
  std::vector<std::string> warnings;
};

/// (mesh volume − input volume) / input volume, 0 for an input without volume.
double volume_error(const MeshResult& r);

/// Meshes a closed surface. Every stage's failure throws: InputError for defects of the input,
/// a MeshingFailure when no valid mesh came out at this h — SizeTooCoarse for a detail below it
/// (the remeshed surface self-intersects, or the mesh boundary is farther than max(0.5% of the
/// diagonal, 0.3 h) from the input), SelfCheckFailed, or TetGen's refusal — and
/// std::runtime_error for internal errors; a mesh that fails the self-check is never returned. Without a
/// size (options.surface.size = 0) a too coarse default (a failure above, a volume more than 1%
/// off the input's, or a boundary more than 0.5% of the diagonal from it) is retried smaller up to
/// four times, with a warning saying which size was used. With the layer count automatic and the
/// mesh's minimum scaled Jacobian below options.fewer_layers_below, the mesh is also made with
/// one and two layers fewer, not fewer than one (thin cores between close fronts), keeping one
/// whose minimum is 0.01 higher or reaches that bound (two fewer than the mesh kept so far: 0.05
/// higher) — and down to none where the mesh would fail its check (a corner still inverted or
/// flat after the optimiser's first phases). A mesh
/// whose minimum is under 0.25 (the size kept, once) is made again with each remedy its surface
/// allows — the curves of strips narrower than 0.3 h between feature curves (chamfers, edge
/// breaks) treated as smooth, the feature curves shorter than h treated as smooth where one is
/// within h of the worst hex and the curves left allow 0.05 more, the surface remeshed finer
/// around its slivers unless the mesh is within 0.05 of what the feature curves allow
/// (MeshResult::sharpest), and last, with the layers automatic and the best so far still under
/// 0.25, that one without layers — and the best kept if its minimum is 0.05 higher, it is
/// no less accurate and has at most 4× the hexes (with a warning). Without a size given, a mesh
/// of at most 250k hexes still under 0.3 (issue 6's goal) after that, where its features allow
/// 0.05 more, is made
/// once more at 0.7 of its size (with the same remedies; at 0.49 where that mesh is refused and
/// outside the accuracy limits, or kept and still under 0.3, and of at most 250k hexes, each
/// step within 4× the hexes of the one before) and kept under the same rule (0.49's against
/// 0.7's where that was kept). A surface whose features allow less than 0.3 gets a
/// warning naming the sharpest.
/// `progress(stage, fraction)` is called as each stage starts (fraction 0) and, in the stages that
/// iterate (optimise), as they go with the fraction of the stage done.
using Progress = std::function<void(const std::string& stage, double fraction)>;
MeshResult mesh_surface(const SurfaceMesh& input, const MeshOptions& options, const std::string& name,
                        const Progress& progress = {});

}  // namespace plaster::mesher
