// The whole mesher (see mesh_pipeline.h).
#include "mesher/mesh_pipeline.h"

#include "front/feature_curves.h"
#include "mesher/core/error.h"
#include "mesher/core/hex_faces.h"
#include "mesher/core/point_text.h"
#include "mesher/core/quality.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace plaster::mesher {

namespace {
// Issue 6's goal for the minimum scaled Jacobian. A surface whose sharp features allow no more
// gets a warning saying which feature and where (the user's mesh will be poor there by
// geometry); a mesh below it is tried at a finer size (mesh_surface).
constexpr double kGoalMinimum = 0.3;

// The least gain of minimum scaled Jacobian that pays for the mean a remedy or two layers fewer
// cost (remedy_poor_minimum, mesh_at_size).
constexpr double kRemedyGain = 0.05;

// The size, as a share of the part's thickness where the first fronts met, that the warning for
// a part left without layers by a thin wall advises (mesh_at_size).
constexpr double kLayerRoom = 0.7;

// A hex mesh's boundary quads (its boundary face uses) as a triangle surface, each quad split
// along a diagonal.
SurfaceMesh boundary_surface(const std::vector<Vec3>& points, const std::vector<FaceUse>& boundary) {
  std::vector<std::array<int, 3>> triangles;
  for (const FaceUse& f : boundary) {
    const auto& q = f.oriented;
    triangles.push_back({q[0], q[1], q[2]});
    triangles.push_back({q[0], q[2], q[3]});
  }
  return triangle_surface(points, triangles);
}
// Removes the points no hex uses and renumbers the hexes' nodes to match.
void drop_unused_points(HexMesh& mesh) {
  const std::vector<char> used = points_in_hexes(mesh);
  std::vector<int> renumbered(mesh.points.size(), -1);
  std::size_t kept = 0;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    if (used[v]) mesh.points[kept] = mesh.points[v], renumbered[v] = static_cast<int>(kept++);
  mesh.points.resize(kept);
  for (Hex& h : mesh.hexes)
    for (int& v : h) v = renumbered[v];
}

// Refuses, before any work, a size whose mesh would exceed --max-hexes.
void refuse_over_hex_limit(const SurfaceMesh& input, const MeshOptions& options, double size,
                           const std::string& name) {
  const double estimate = front::estimated_hexes(input, size);
  if (estimate > static_cast<double>(options.max_hexes))
    throw InputError(fmt::format("{}: at size {:.4g} the mesh would have about {:.3g} hexes, more than the "
                                 "limit of {} (--max-hexes); use a larger --size",
                                 name, size, estimate, options.max_hexes));
}

// A message without the file name `name` that starts every message.
std::string unnamed(const std::string& message, const std::string& name) {
  return message.substr(std::min(message.size(), name.size() + 2));
}

// Runs `make`, which leaves its mesh with the caller, and returns why it made none (the message
// without the file name): no valid mesh (MeshingFailure) or more hexes than its bound
// (InputError); empty where it made one. For the trials, which go on past either.
template <class Make>
std::string failure_of(const Make& make, const std::string& name) {
  try {
    make();
  } catch (const MeshingFailure& e) {
    return unnamed(e.what(), name);
  } catch (const InputError& e) {
    return unnamed(e.what(), name);
  }
  return {};
}

// Wall-clock seconds from `start` to now.
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Seconds per stage, summed over a stage's runs (the core and what follows run once per layer
// count tried).
class StageClock {
 public:
  StageClock(std::vector<StageSeconds>& seconds, const Progress& progress) : seconds_(seconds), progress_(progress) {}
  /// Ends the running stage and starts `next` (none if empty); `note` is shown after its name.
  /// Starting the stage that is running goes on with it.
  void start(const std::string& next, const std::string& note = "") {
    if (running_ && running_->stage == next) return;
    const auto now = std::chrono::steady_clock::now();
    if (running_) running_->seconds += std::chrono::duration<double>(now - clock_).count();
    clock_ = now;
    running_ = nullptr;
    if (next.empty()) return;
    auto it = std::find_if(seconds_.begin(), seconds_.end(), [&](const StageSeconds& s) { return s.stage == next; });
    running_ = it != seconds_.end() ? &*it : &seconds_.emplace_back(StageSeconds{next, 0});
    if (progress_) progress_(note.empty() ? next : next + " " + note, 0.0);
  }

 private:
  std::vector<StageSeconds>& seconds_;
  const Progress& progress_;
  StageSeconds* running_ = nullptr;
  std::chrono::steady_clock::time_point clock_;
};

// How the optimiser may move the nodes of r.mesh: surface nodes slide on the input or along its
// feature curves, corners stay (see slide_on_input); the rest move freely.
struct Freedom {
  std::vector<char> mobility;
  std::function<Vec3(int, const Vec3&)> project;
};
Freedom optimiser_freedom(const MeshResult& r, const front::Layers& layers, const front::SurfaceProjector& on_input,
                          const front::FeatureCurves& curves) {
  Freedom f{std::vector<char>(r.mesh.points.size(), kFree), {}};
  f.project = front::slide_on_input(r.mesh.points, layers.on_feature, on_input, curves, r.size, f.mobility);
  if (r.core.peeled > 0) {
    // Tets left off the boundary (see fill_void): the nodes they uncovered slide on the input
    // too; the surface nodes they took along stay out of the optimiser and are dropped later.
    for (const FaceUse& face : boundary_faces(r.mesh))
      for (int v : face.key)
        if (static_cast<std::size_t>(v) >= layers.surface_nodes) f.mobility[v] = kSlides;
    const std::vector<char> used = points_in_hexes(r.mesh);
    for (std::size_t v = 0; v < layers.surface_nodes; ++v)
      if (!used[v]) f.mobility[v] = kFixed;
  }
  return f;
}

// The optimiser's sweeps before its last phase, as a share of all of them (for the progress line).
double share_before_descent(const OptimiseOptions& o) {
  const int all = o.smoothing_sweeps + o.worst_sweeps + o.condition_sweeps;
  return all > 0 ? static_cast<double>(o.smoothing_sweeps + o.worst_sweeps) / all : 0.0;
}

// A mesh from fill_and_raise, and how the optimiser may move its nodes (again in its last phase).
struct Raised {
  MeshResult mesh;
  Freedom freedom;
};

// The pipeline after the front, up to what decides between layer counts: on `layers`, into a
// copy of `r` (which has the surface stage's fields), the core and the optimiser's first two
// phases (smoothing, raising the worst corners) — its last phase never lowers the minimum
// scaled Jacobian they leave. `note` goes into the progress line.
Raised fill_and_raise(MeshResult r, const front::Layers& layers, const front::SurfaceProjector& on_input,
                          const front::FeatureCurves& curves, const MeshOptions& options, const std::string& name,
                          StageClock& clock, const Progress& progress, const std::string& note) {
  r.mesh = layers.mesh;
  r.region = layers.hex_layer;
  r.hexes_per_layer = layers.hexes_per_layer;
  r.layer_stop_reason = layers.stop_reason;
  r.layer_collisions = layers.collisions;
  if (options.shell_only) return {std::move(r), {}};
  clock.start("core", note);
  const std::size_t first_core = r.mesh.hexes.size();
  r.core = fill_void(r.mesh, layers.fronts.back(), name, options.core);
  if (r.core.steiner_points >= r.core.steiner_limit)
    r.warnings.push_back(fmt::format("{}: TetGen stopped refining the core at its limit of {} added points, short of "
                                     "its quality bounds (switches {}): the core's hexes may be poorer",
                                     name, r.core.steiner_limit, r.core.switches));
  r.region.resize(r.mesh.hexes.size(), 0);
  // Split hexes the projected surface nodes inverted or flattened get them back on their
  // triangles (the optimiser then slides them towards the input as far as validity allows).
  if (r.hexes_per_layer.empty())
    if (const std::size_t flattened = flatten_front_nodes_of_poor_hexes(r.mesh, layers.fronts.back(), first_core))
      r.warnings.push_back(fmt::format("{}: {} surface nodes left on the remeshed triangles instead of the "
                                       "input (curvature tight for size {:.4g})", name, flattened, r.size));
  if (r.mesh.hexes.size() > options.max_hexes)
    throw InputError(fmt::format("{}: the mesh has {} hexes, more than the limit of {} (--max-hexes); "
                                 "use a larger --size", name, r.mesh.hexes.size(), options.max_hexes));

  clock.start("optimise", note);
  Freedom freedom = optimiser_freedom(r, layers, on_input, curves);
  OptimiseOptions first_phases = options.optimise;
  first_phases.condition_sweeps = 0;
  const double share = share_before_descent(options.optimise);
  const std::string label = note.empty() ? "optimise" : "optimise " + note;
  r.condition_before_optimising = summarize_quality(r.mesh).mean_corner_condition;
  r.optimisation = optimise(r.mesh, freedom.mobility, first_phases, freedom.project, [&](double f) {
    if (progress) progress(label, share * f);
  });
  return {std::move(r), std::move(freedom)};
}

// How far the mesh boundary may be from the input (the self-check's tolerance): 0.5% of the
// diagonal, or 0.3 h at sizes coarse for that.
double boundary_tolerance(double diagonal, double size) { return std::max(0.005 * diagonal, 0.3 * size); }

// The rest of the pipeline on a mesh from fill_and_raise: the optimiser's last phase (Σκ²
// descent, after more passes raising the corners still below its target), then the
// self-check. Throws as mesh_surface does.
void descend_and_check(Raised& raised, const SurfaceMesh& input, const MeshOptions& options, const std::string& name,
                       StageClock& clock, const Progress& progress) {
  MeshResult& r = raised.mesh;
  if (!options.shell_only) {
    clock.start("optimise");
    const Freedom& freedom = raised.freedom;
    OptimiseOptions last_phase = options.optimise;
    last_phase.smoothing_sweeps = 0;
    last_phase.worst_sweeps =
        r.optimisation.min_scaled_jacobian_after < options.optimise.worst_target ? options.last_worst_sweeps : 0;
    last_phase.worst_max_kappa = options.last_worst_max_kappa;
    const double share = share_before_descent(options.optimise);
    const OptimiseResult descent = optimise(r.mesh, freedom.mobility, last_phase, freedom.project, [&](double f) {
      if (progress) progress("optimise", share + (1 - share) * f);
    });
    r.optimisation.min_scaled_jacobian_after = descent.min_scaled_jacobian_after;
    r.optimisation.moves += descent.moves;
    drop_unused_points(r.mesh);
  }

  clock.start("check");
  r.check = check_mesh(r.mesh);
  if (!r.check.ok) throw SelfCheckFailed(fmt::format("{}: self-check failed: {}", name, r.check.reason));
  if (!options.shell_only) {
    r.boundary_distance = front::two_sided_distance(boundary_surface(r.mesh.points, r.check.boundary), input, 0.1 * r.size);
    const double tolerance = boundary_tolerance(r.bounding_diagonal, r.size);
    if (r.boundary_distance > tolerance)
      throw SizeTooCoarse(fmt::format("{}: self-check failed: the mesh boundary is {:.4g} from the input "
                                           "surface (tolerance {:.4g}); the part has curves too tight for "
                                           "size {:.4g}: try a smaller --size",
                                           name, r.boundary_distance, tolerance, r.size));
  }
}

// How far a mesh at the default size is from the accuracy a user who did not choose h can
// expect (issue 6's goals): |volume error| ≤ 1%, boundary ≤ 0.5% of the diagonal from the input.
struct Accuracy {
  double volume = 0, distance = 0;  ///< |volume error|; boundary distance / diagonal
};
constexpr Accuracy kAccuracyLimit{0.01, 0.005};
bool within(const Accuracy& a, const Accuracy& bound) { return a.volume <= bound.volume && a.distance <= bound.distance; }

// The whole pipeline at one size. `on_input`: closest points on `input`, for the front's mid and
// centre nodes, the first layer's and the optimiser's sliding surface nodes (one AABB tree for
// every stage and every size tried); `curves`: the input's feature curves, for the optimiser's
// nodes on them. `keep_within`: the accuracy a mesh must keep to be of use (a trial's); one
// whose front is already well outside it is given up before any hex (SizeTooCoarse).
MeshResult mesh_at_size(const SurfaceMesh& input, const front::SurfaceProjector& on_input,
                        const front::FeatureCurves& curves, const MeshOptions& options, double size,
                        const std::string& name, const Progress& progress,
                        const std::optional<Accuracy>& keep_within = {}) {
  std::vector<StageSeconds> seconds;
  StageClock clock(seconds, progress);
  MeshResult base;

  clock.start("surface");
  front::SurfaceOptions surface_options = options.surface;
  surface_options.size = size;
  const front::PreparedSurface surface = front::prepare_surface(input, surface_options, name);
  base.warnings = surface.warnings;
  base.size = surface.size;
  base.surface_triangles = surface.mesh.n_faces();
  for (char f : surface.feature_edge) base.surface_features += f;
  base.close_curve_edges = surface.close_curve_edges;
  base.sliver_triangles = surface.sliver_triangles;
  base.short_curve_points = surface.short_curve_points;
  base.sharpest = front::sharpest_followed_features(surface, curves);
  if (!surface.short_curve_points.empty())
    base.ceiling_without_short_curves = front::scaled_jacobian_ceiling(
        front::sharpest_followed_features(surface, curves, surface.short_curve_points));
  if (const double ceiling = front::scaled_jacobian_ceiling(base.sharpest); ceiling < kGoalMinimum) {
    const bool edge = base.sharpest.edge.degrees <= base.sharpest.corner.degrees;
    const front::FeatureAngle& sharpest = edge ? base.sharpest.edge : base.sharpest.corner;
    // A point no angle tells of (a pencil's tip): where its cone allows less than the angles do.
    // At a wedge's 15° edge the cone of its corner spans sin 15° too, the same to 1e-15.
    const double by_angles = front::scaled_jacobian_ceiling({base.sharpest.edge, base.sharpest.corner, {}});
    if (base.sharpest.cone.scaled_jacobian < by_angles - 1e-9)
      base.warnings.push_back(fmt::format(
          "{}: its faces at the feature corner {} fit in a narrow cone: no hex mesh whose boundary follows the "
          "feature curves has a minimum scaled Jacobian above {:.3f} (the most three unit edges in that cone span)",
          name, point_text(base.sharpest.cone.at, 4), ceiling));
    else
      base.warnings.push_back(fmt::format(
          "{}: its sharpest feature {} is {:.1f}° at {}: no hex mesh whose boundary follows the feature curves has a "
          "minimum scaled Jacobian above sin {:.1f}° = {:.3f}",
          name, edge ? "edge" : "corner", sharpest.degrees, point_text(sharpest.at, 4), sharpest.degrees, ceiling));
  }
  base.input_volume = surface.volume;
  base.bounding_diagonal = front::bounding_diagonal(input);
  std::vector<Vec3> points;
  front::Front outer = front::make_front(surface, points, &on_input);
  if (!(options.surface.size > 0) || keep_within) {
    // A default size (or a trial's surface) too coarse for a detail shows on the front, before
    // any hex: the mesh's boundary faces are the front's quads, their nodes on the input, and
    // sliding keeps them there, so the mesh ends as far from the input as the front or farther
    // (front → mesh: the cone at h 0.4 0.064 → 0.071, the flange at 0.75 0.106 → 0.124, a gyroid
    // 1.178 → 1.178, OpenCASCADE's TR12J at 13.0 6.53 → 6.88). Such a size is given up here, not
    // after the whole pipeline (which took 22 s on TR12J at 13.0 before its check failed).
    const SurfaceMesh front_surface = front::front_quad_surface(outer, points);
    const double distance = front::two_sided_distance(front_surface, input, 0.1 * size);
    const double tolerance = boundary_tolerance(base.bounding_diagonal, size);
    if (distance > tolerance)
      throw SizeTooCoarse(fmt::format("{}: the front is {:.4g} from the input surface (tolerance {:.4g}) before "
                                      "any hex: the part has curves too tight for size {:.4g}",
                                      name, distance, tolerance, size));
    // The same for accuracy: where a mesh was off, its front was off too, by much the same
    // (boundary / diagonal, mesh vs front: gmsh's boolean demo 0.84/0.82%, a cooker 2.4/1.8%;
    // volume: a chamfered disc 2.0/2.3%), though near the limits the optimiser's sliding moved the
    // boundary either way by up to a third (a filleted pocket 0.58 → 0.54%, an L-bracket
    // 0.51 → 0.72%): a front 1.5× outside the bound gives a mesh outside it.
    if (keep_within && base.input_volume != 0 && base.bounding_diagonal > 0) {
      const double volume_error = front::enclosed_volume(front_surface) / base.input_volume - 1;
      const Accuracy a{std::abs(volume_error), distance / base.bounding_diagonal};
      if (!within(a, {1.5 * keep_within->volume, 1.5 * keep_within->distance}))
        throw SizeTooCoarse(fmt::format("{}: the front is {:.2g}% of the diagonal from the input and its volume {:+.2g}% "
                                        "off before any hex", name, 100 * a.distance, 100 * volume_error));
    }
  }

  clock.start("layers");
  const front::Layers layers =
      front::plaster_layers(surface, std::move(outer), std::move(points), options.layers, &on_input, &curves);
  const std::size_t built = layers.hexes_per_layer.size();
  if (options.layers.max_layers > static_cast<int>(built))
    base.warnings.push_back(fmt::format("{}: {} of the {} layers asked for (--layers) were added; layer {}: {}", name,
                                        built, options.layers.max_layers, built + 1, layers.stop_reason));
  if (options.shell_only && built == 0)
    throw MeshingFailure(fmt::format("{}: no hex layer could be added ({}); without --shell-only the core "
                                     "fills the whole part", name, layers.stop_reason));
  if (built == 0 && options.layers.max_layers < 0) {  // with --layers N the warning above says it
    // Where the first layer's fronts met in a part thinner there than h / kLayerRoom, the two
    // sides' layers may have had no room: the warning gives the thickness and kLayerRoom of it
    // as a size (a 30 × 30 × 2 slab has a layer at h 2 but none at 2.4; gmsh's tutorial 13
    // part, a wall 2.04 thick, none at 2 but one at 1.4). Where the part is thicker a collision
    // is no matter of size (a chamfered L-bracket's overlapping hexes at a chamfer).
    std::string advice;
    if (layers.fronts_meet_near)
      if (const double t = on_input.thickness_through(*layers.fronts_meet_near); kLayerRoom * t < size)
        advice = fmt::format(" (the part is {:.3g} thick there: a --size of {:.3g} or less may let a layer form)", t,
                             kLayerRoom * t);
    base.warnings.push_back(fmt::format("{}: no hex layer follows the surface, every hex is a split "
                                        "tetrahedron: {}{}", name, layers.stop_reason, advice));
  }

  Raised r = fill_and_raise(base, layers, on_input, curves, options, name, clock, progress, "");
  // Where the fronts came close, the core between them is a thin sheet or tube of tets whose
  // split hexes the optimiser cannot raise to 0.3 (a dumbbell's neck: min scaled Jacobian
  // 0.153 with 5 layers, 0.200 with 4, 0.300 with 3; CAD fillet parts 0.292 → 0.300 with one
  // layer fewer). So with the layer count automatic and the minimum below
  // options.fewer_layers_below, up to two fewer layers are tried (the layers are reused; only the
  // core and the optimiser's first phases run again), each kept if its minimum is higher by 0.01
  // or reaches that bound (a layer fewer lowers the mean: 0.012 on a CAD part whose minimum rose
  // 0.003). The first layer stays: it is what follows the surface, and dropping it traded mean
  // 0.057 for 0.016 of minimum on that part — unless the mesh would fail its check (a corner
  // still inverted or flat after the optimiser's first phases): then fewer layers are tried down
  // to none, as a mesh without layers is better than none (a 20 mm cube with a 1 × 1 × 0.3 boss
  // at h 3: the core inside its one layer left 19 split hexes inverted at the boss's foot, 11
  // after untangling, where the mesh without the layer is valid, min 0.220).
  std::optional<Raised> all_layers;  // when fewer are kept: the fallback if their mesh fails its check
  const auto reaches = [&](const Raised& m) {
    return m.mesh.optimisation.min_scaled_jacobian_after >= options.fewer_layers_below;
  };
  const auto fails_check = [](const Raised& m) {
    return !(m.mesh.optimisation.min_scaled_jacobian_after >= kMinCornerScaledJacobian);
  };
  const std::size_t fewest = fails_check(r) ? 0 : 1;
  if (!options.shell_only && options.layers.max_layers < 0 && built > fewest && !reaches(r)) {
    r.mesh.layer_trials.push_back({built, r.mesh.optimisation.min_scaled_jacobian_after});
    for (std::size_t k = built; k-- > fewest && (built - k <= 2 || fails_check(r)) && !reaches(r);) {
      std::optional<Raised> fewer;
      try {
        fewer = fill_and_raise(base, front::first_layers(layers, k), on_input, curves, options, name, clock, progress,
                               fmt::format("({} layers)", k));
      } catch (const MeshingFailure&) {
        break;  // TetGen refused this front: keep the mesh with more layers
      } catch (const InputError&) {
        break;  // over --max-hexes with this core: the same
      }
      r.mesh.layer_trials.push_back({k, fewer->mesh.optimisation.min_scaled_jacobian_after});
      const double gain = fewer->mesh.optimisation.min_scaled_jacobian_after - r.mesh.optimisation.min_scaled_jacobian_after;
      // Past a count that was not kept, two layers fewer than the mesh kept so far: that costs
      // more mean, so it needs more gain (kRemedyGain; a block filleted 2.1 h all round: 8
      // layers 0.233, 7 0.203, 6 0.312 — final minimum 0.283 → 0.344, mean 0.694 → 0.688; gmsh's
      // transfinite demo 3 layers 0.285, 2 0.289, 1 0.296 would have lost 0.021 of mean for 0.001).
      const bool skips = r.mesh.hexes_per_layer.size() - k >= 2 && !fails_check(r);
      if (!(skips ? gain >= kRemedyGain : gain >= 0.01 || (gain > 0 && reaches(*fewer)))) continue;
      fewer->mesh.layer_trials = r.mesh.layer_trials;
      if (!all_layers) all_layers = std::move(r);
      r = std::move(*fewer);
    }
    if (r.mesh.hexes_per_layer.empty())
      r.mesh.warnings.push_back(fmt::format("{}: no hex layer kept, every hex is a split tetrahedron: with {} layer{} "
                                            "the optimiser left a corner inverted or flat (scaled Jacobian {:.3g})",
                                            name, built, built == 1 ? "" : "s", r.mesh.layer_trials.front().second));
  }
  try {
    descend_and_check(r, input, options, name, clock, progress);
  } catch (const MeshingFailure&) {
    if (!all_layers) throw;
    all_layers->mesh.layer_trials = std::move(r.mesh.layer_trials);
    r = std::move(*all_layers);  // fewer layers failed the check: the mesh with all of them
    descend_and_check(r, input, options, name, clock, progress);
  }
  clock.start("");
  r.mesh.seconds = std::move(seconds);
  return std::move(r.mesh);
}
}  // namespace

double volume_error(const MeshResult& r) {
  return r.input_volume != 0 ? (r.check.volume - r.input_volume) / r.input_volume : 0.0;
}

namespace {
Accuracy accuracy(const MeshResult& r) {
  return {std::abs(volume_error(r)), r.bounding_diagonal > 0 ? r.boundary_distance / r.bounding_diagonal : 0.0};
}
constexpr Accuracy kAccuracyAim{0.008, 0.004};  // what a retry aims at, inside the limits

// `first` (from mesh_at_size) where its minimum scaled Jacobian is not poor (below
// kPoorMinimum), else the best of it and the meshes at its size with each remedy its surface
// allows, a remedy's mesh kept if its minimum is kRemedyGain higher than the best so far, it is
// no less accurate (each error within its limit or the first mesh's) and it has at most
// kRemedyHexes times the first's hexes:
// - the feature curves of strips narrower than 0.3 h treated as smooth (front::PreparedSurface::
//   close_curve_edges: chamfers, edge breaks): a 40 × 30 × 10 block with a hole, its edges
//   chamfered 0.3, at h 2.27: minimum 0.013 → 0.303. A smoothed curve lets the boundary cut
//   across its strip (by about half its width), and where strips are not the worst detail the
//   minimum moved either way when they were always smoothed (a chamfered L-bracket 0.299 →
//   0.245, a propeller 0.224 → 0.052);
// - the feature curves shorter than h treated as smooth (front::PreparedSurface::
//   short_curve_points: small steps, bosses, notches), where one is within h of the worst hex: a
//   20 mm cube with a 1 × 1 × 0.1 boss at h 5, no layer and 0.073 → 4 layers and 0.355; gmsh's
//   hybrid demo (a 0.15 h step at a circular edge) 0.155 → 0.277. Where none is that near, it
//   would cost a whole meshing for nothing (OpenCASCADE's TR12J: 177 s, the same minimum);
// - the surface remeshed finer around its slivers (front::PreparedSurface::sliver_triangles),
//   where the first mesh has a layer: a block's 0.8 chamfers at h 3.96, 0.212 → 0.350 with 2.6×
//   the hexes. Done always, it took 39% more time on 39 unseen parts and lowered as many minimums
//   as it raised (a filleted block 0.350 → 0.096: a patch's border is a jump in edge length; on
//   a cooker's body one overlapping hex pair there stopped the first layer); without a layer the
//   poor hexes are the core's, which fills the part (a chair's feet, a wedge's edge), and it
//   raised none of those. It keeps the feature curves, so not where the mesh is already within
//   kRemedyGain of what they allow (front::scaled_jacobian_ceiling): a hybrid demo's 10.8° corner
//   between two curves allows 0.188; its mesh has 0.155, and the trial's, with 1.5× the hexes, too;
// - last, where the layers were automatic and the best mesh so far has layers and is still poor:
//   that mesh again without any layer. The poor hexes are then often the first layer's own, where
//   one offset node per surface node cannot follow the surface: at an acute edge (a 40 × 20 blade
//   with a 25° knife edge, h 2: 0.125, without the layer 0.244), at concave junctions of curved
//   faces (a torus ring with a Ø5 bar 0.192 → 0.301, a screw's thread 0.228 → 0.350). It costs
//   mean quality (0.03–0.07 on those, 0.095 on the blade at h 3, 0.143 → 0.279), which is
//   why the fewer-layers trial keeps the first layer and why this waits for a poor minimum: a
//   filleted block at 0.283 would have traded 0.11 of mean for 0.065 of minimum.
// Each costs one more meshing where it runs; they run once, on the size a default-size run keeps.
constexpr double kPoorMinimum = 0.25, kRemedyHexes = 4;
// The accuracy a mesh made to replace `m` must keep: each error within its limit or m's.
Accuracy no_less_accurate_than(const MeshResult& m) {
  const Accuracy a = accuracy(m);
  return {std::max(a.volume, kAccuracyLimit.volume), std::max(a.distance, kAccuracyLimit.distance)};
}
// A trial's minimum scaled Jacobian: NaN where it made no mesh (null in the report).
double minimum_or_nan(const std::optional<MeshResult>& m) {
  return m ? m->optimisation.min_scaled_jacobian_after : std::numeric_limits<double>::quiet_NaN();
}
// Why `candidate` does not replace a mesh whose minimum is `so_far` (it must be kRemedyGain higher
// and within `bound`), or empty where it does.
std::string why_not_kept(const MeshResult& candidate, double so_far, const Accuracy& bound) {
  if (candidate.optimisation.min_scaled_jacobian_after - so_far < kRemedyGain)
    return fmt::format("its minimum is not {} above {:.3f}", kRemedyGain, so_far);
  if (const Accuracy a = accuracy(candidate); !within(a, bound))
    return fmt::format("it is less accurate: volume {:.2g}% off, boundary {:.2g}% of the diagonal off", 100 * a.volume,
                       100 * a.distance);
  return {};
}
// --max-hexes for a mesh made to replace `m`: at most kRemedyHexes times its hexes.
std::size_t replacement_hex_cap(const MeshOptions& options, const MeshResult& m) {
  return std::min(options.max_hexes, static_cast<std::size_t>(kRemedyHexes * m.mesh.hexes.size()));
}

MeshResult remedy_poor_minimum(MeshResult first, const SurfaceMesh& input, const front::SurfaceProjector& on_input,
                               const front::FeatureCurves& curves, const MeshOptions& options,
                               const std::string& name, const Progress& progress) {
  if (options.shell_only || !(first.optimisation.min_scaled_jacobian_after < kPoorMinimum)) return first;
  const auto started = std::chrono::steady_clock::now();
  const double first_min = first.optimisation.min_scaled_jacobian_after;
  // Kept only as accurate as the first, or within the limits (so its front is checked for that).
  const Accuracy bound = no_less_accurate_than(first);
  const Vec3 worst = summarize_quality(first.mesh).worst_hex_centre;
  const auto near_worst_hex = [&](const std::vector<Vec3>& points) {
    return std::any_of(points.begin(), points.end(), [&](const Vec3& p) { return (p - worst).norm() <= first.size; });
  };
  struct Remedy {
    bool applies;
    front::SurfaceOptions surface;
    std::string label, warning;
  };
  front::SurfaceOptions smooth_strips = options.surface, smooth_short = options.surface,
                        refine_slivers = options.surface;
  smooth_strips.drop_close_curves = smooth_short.drop_short_curves = refine_slivers.refine_slivers = true;
  const std::vector<Remedy> remedies{
      {!options.surface.drop_close_curves && first.close_curve_edges > 0, smooth_strips, "strips smoothed",
       fmt::format("feature curves on strips narrower than 0.3 h (chamfers, edge breaks; {} input edges) were "
                   "treated as smooth", first.close_curve_edges)},
      {!options.surface.drop_short_curves && near_worst_hex(first.short_curve_points) &&
           first.ceiling_without_short_curves - first_min >= kRemedyGain,
       smooth_short,
       "short curves smoothed",
       fmt::format("feature curves shorter than h (details below h: small steps, bosses, notches; {} input edges) "
                   "were treated as smooth", first.short_curve_points.size())},
      {!options.surface.refine_slivers && first.sliver_triangles > 0 && !first.hexes_per_layer.empty() &&
           front::scaled_jacobian_ceiling(first.sharpest) - first_min >= kRemedyGain,
       refine_slivers,
       "slivers refined",
       fmt::format("the surface was remeshed finer around its {} triangles with corners under 30° (strips or walls "
                   "narrower than h)", first.sliver_triangles)}};
  std::optional<MeshResult> best;
  MeshOptions best_options = options;  // what made `best` (or `first`)
  std::string warning;
  std::vector<MeshResult::Trial> trials;
  std::size_t best_trial = 0;
  const auto try_remedy = [&](MeshOptions trial, const std::string& label, const std::string& why) {
    trial.max_hexes = replacement_hex_cap(options, first);
    const auto trial_started = std::chrono::steady_clock::now();
    std::optional<MeshResult> second;
    const std::string failure = failure_of(
        [&] {
          second = mesh_at_size(input, on_input, curves, trial, first.size, name,
                                progress ? Progress([&](const std::string& stage, double f) {
                                  progress(fmt::format("{:<8} ({})", stage, label), f);
                                })
                                         : Progress(),
                                bound);
        },
        name);
    const double best_min = (best ? *best : first).optimisation.min_scaled_jacobian_after;
    const std::string why_not = second ? why_not_kept(*second, best_min, bound) : failure;
    trials.push_back({label, first.size, minimum_or_nan(second), seconds_since(trial_started), why_not});
    if (!second || !why_not.empty()) return;
    if (best) trials[best_trial].outcome = fmt::format("a later remedy's minimum is {} above it", kRemedyGain);
    best_trial = trials.size() - 1;
    best = std::move(second);
    best_options = trial;
    warning = why;
  };
  for (const Remedy& remedy : remedies) {
    // A remedy whose mesh reaches issue 6's goal ends them: the next would have to be kRemedyGain
    // higher still, and in three runs of the unseen parts none was (0.307 → none valid, 0.341 →
    // 0.348, 0.346 → 0.351), while on OpenCASCADE's `Top` at 1.2× its default size the slivers
    // refined after short curves smoothed (0.344, 23 s) took 230 s to make 0.136.
    if (best && best->optimisation.min_scaled_jacobian_after >= kGoalMinimum) break;
    if (!remedy.applies) continue;
    MeshOptions trial = options;
    trial.surface = remedy.surface;
    try_remedy(trial, remedy.label, remedy.warning);
  }
  // Last, on the best surface so far, the mesh without layers (the last item above).
  const MeshResult& so_far = best ? *best : first;
  if (options.layers.max_layers < 0 && !so_far.hexes_per_layer.empty() &&
      so_far.optimisation.min_scaled_jacobian_after < kPoorMinimum) {
    MeshOptions trial = best_options;
    trial.layers.max_layers = 0;
    const std::string why = "no hex layer was kept (every hex is a split tetrahedron)";
    try_remedy(trial, "no layers", warning.empty() ? why : warning + ", and " + why);
  }
  const double seconds = seconds_since(started);
  if (!best) {
    first.seconds.push_back({"remedies", seconds});
    first.remedy_trials = std::move(trials);
    return first;
  }
  trials[best_trial].kept = true;
  best->remedy_trials = std::move(trials);
  best->warnings.push_back(fmt::format("{}: {}: without that the minimum scaled Jacobian was {:.3f}", name, warning,
                                       first_min));
  // The stages' seconds are the kept mesh's; the first mesh's and the other remedy's go here.
  const auto all = [](const std::vector<StageSeconds>& stages) {
    double sum = 0;
    for (const StageSeconds& stage : stages) sum += stage.seconds;
    return sum;
  };
  best->seconds.push_back({"remedies", all(first.seconds) + seconds - all(best->seconds)});
  return std::move(*best);
}

// The size where an error modelled as c·h^p would be `aim`, from `error` at `size`; p fitted to
// the previous try's error when there is one (within 1–4), else `exponent`.
double size_for_error(double size, double error, double aim, double exponent,
                      const std::optional<std::pair<double, double>>& previous) {
  const double p = previous && previous->second > error
                       ? std::clamp(std::log(previous->second / error) / std::log(previous->first / size), 1.0, 4.0)
                       : exponent;
  return size * std::pow(aim / error, 1.0 / p);
}
}  // namespace

MeshResult mesh_surface(const SurfaceMesh& input, const MeshOptions& options, const std::string& name,
                        const Progress& progress) {
  const double first = options.surface.size > 0 ? options.surface.size : front::default_size(input);
  refuse_over_hex_limit(input, options, first, name);
  const front::SurfaceProjector on_input(input);
  const front::FeatureCurves curves(input, options.surface.feature_angle);
  if (options.surface.size > 0)
    return remedy_poor_minimum(mesh_at_size(input, on_input, curves, options, first, name, progress), input, on_input,
                               curves, options, name, progress);
  // No size given: the default, and if it is too coarse for a detail of the part (or the mesh
  // fails its check, which in practice happens where h is coarse for a detail), or the mesh is
  // less accurate than kAccuracyLimit, a smaller one, up to kRetries times within --max-hexes — a
  // user who did not choose h expects a mesh that follows the part, not advice. Four, not three:
  // near a detail the error is not monotonic in h (an OpenCASCADE microwave: 0.65% of the diagonal
  // at h 1.75, the last of three retries, 0.17% at 1.5), and the fourth, at 1.08, gave 0.15%.
  // After a failure the next size is 0.7 of the last; after an inaccurate mesh it is the size where each error
  // over its limit, modelled as c·h^p, would be at its aim (the smaller of the two; within 0.3–0.7
  // of the last): p from the last two errors when there are two, else 2.5 for the volume (chords
  // across curves lose volume as h² and more while h is near the part's thickness: a CAD-style
  // shaft went 7.0, 2.7, 1.1% at h 0.7, 0.49, 0.34, so three tries of 0.7 ended off) and 2 for the
  // distance (a chord's sagitta). A mesh that passed its check but stays inaccurate is returned
  // from the last try, with a warning.
  std::string first_reason;
  std::optional<MeshResult> valid;  // the latest mesh that passed its check
  double size = first;
  std::optional<std::pair<double, double>> last_volume, last_distance;  // (size, error) of the last inaccurate mesh
  // Seconds of every size tried and of the one `valid` is from: the others go into the report as
  // "retries" (the stages' seconds are those of the size kept).
  double tried_seconds = 0, valid_seconds = 0;
  std::vector<MeshResult::Trial> sizes;  // each size tried, for the report
  std::size_t valid_size = 0;            // the one `valid` is from
  constexpr int kRetries = 4;
  // A retry says so in the progress line, which would otherwise just start over.
  const auto retry_progress = [&progress](double at) -> Progress {
    if (!progress) return {};
    return [&progress, at](const std::string& stage, double fraction) {
      progress(fmt::format("{:<8} (retry at h {:.4g})", stage, at), fraction);
    };
  };
  for (int attempt = 0; attempt <= kRetries; ++attempt) {
    if (attempt > 0 && front::estimated_hexes(input, size) > static_cast<double>(options.max_hexes)) break;
    std::string reason;
    double next = 0.7 * size;
    const auto started = std::chrono::steady_clock::now();
    try {
      valid = mesh_at_size(input, on_input, curves, options, size, name, attempt > 0 ? retry_progress(size) : progress);
      valid_seconds = seconds_since(started);
      tried_seconds += valid_seconds;
      valid_size = sizes.size();
      sizes.push_back({"", size, valid->optimisation.min_scaled_jacobian_after, valid_seconds, ""});
      const Accuracy a = accuracy(*valid);
      const bool volume_off = a.volume > kAccuracyLimit.volume, distance_off = a.distance > kAccuracyLimit.distance;
      if (!volume_off && !distance_off) break;
      next = size;
      if (volume_off) {
        reason = fmt::format("{}: the mesh's volume is {:+.2g}% off the input's", name, 100 * volume_error(*valid));
        next = std::min(next, size_for_error(size, a.volume, kAccuracyAim.volume, 2.5, last_volume));
      }
      if (distance_off) {
        if (!volume_off)
          reason = fmt::format("{}: the mesh boundary is {:.2g}% of the diagonal from the input", name, 100 * a.distance);
        next = std::min(next, size_for_error(size, a.distance, kAccuracyAim.distance, 2.0, last_distance));
      }
      next = size * std::clamp(next / size, 0.3, 0.7);
      last_volume = {size, a.volume};
      last_distance = {size, a.distance};
      sizes.back().outcome = unnamed(reason, name);
    } catch (const MeshingFailure& e) {
      const double seconds = seconds_since(started);
      tried_seconds += seconds;
      if (!valid && attempt == kRetries)
        throw MeshingFailure(fmt::format("{} (also tried without --size: sizes {:.4g} down to {:.4g})", e.what(),
                                         first, size));
      reason = e.what();
      sizes.push_back({"", size, std::numeric_limits<double>::quiet_NaN(), seconds, unnamed(reason, name)});
    }
    if (first_reason.empty()) first_reason = unnamed(reason, name);
    size = next;
  }
  if (!valid) throw MeshingFailure(fmt::format("{}: {} (no smaller size fits in --max-hexes)", name, first_reason));
  valid = remedy_poor_minimum(std::move(*valid), input, on_input, curves, options, name, progress);
  // Below issue 6's goal (0.3) after the remedies where the features allow more: 0.7 of the size
  // (and 0.49, see below), kept under the remedies' rule (kRemedyGain higher, no less accurate).
  // It waits for less than the goal, not for a poor minimum as the remedies do (they trade mean
  // for minimum; a finer mesh does not): two unseen parts with a 9-quad fan at a vertex, 0.284 at
  // their default h 15 on a part 20 thick, reach 0.337 at 0.49 h (0.2 → 1.3 s), while the trial
  // cost two at 0.276 and 0.293 2–5 s for nothing. Details narrower than h
  // (chamfers, thin walls, a gap between holes) need a smaller h more than any remedy at this
  // one: on unseen parts, a cooker's top 0.030 → 0.294 (0.210 at 0.7 h), a pipe 0.248 → 0.348,
  // a bracket's chamfers 0.218 → 0.339, an opened microwave 0.173 → 0.350 (0.268 at 0.7 h); a
  // propeller's blades, a ring with a post and a knife edge stayed as they were (≈3× the hexes,
  // and time, where it runs).
  // Not past kFinerHexes: the finer mesh and each remedy's at its size have ≈3× the hexes, which
  // for a plate with nine Ø1 holes (472k hexes, 172 s) went past 15 minutes on two cores.
  constexpr std::size_t kFinerHexes = 250000;
  if (const double poor = valid->optimisation.min_scaled_jacobian_after;
      !options.shell_only && poor < kGoalMinimum && valid->mesh.hexes.size() <= kFinerHexes &&
      front::scaled_jacobian_ceiling(valid->sharpest) - poor >= kRemedyGain &&
      front::estimated_hexes(input, 0.7 * valid->size) <= static_cast<double>(options.max_hexes)) {
    const double at = valid->size;
    std::optional<MeshResult> finer, kept;  // the last step's mesh, refused; the finer mesh kept
    // Seconds of every step, and of the kept one: all of it, and its stages alone (its remedies
    // are in its own seconds, as the "remedies" stage).
    double spent = 0, kept_step = 0, kept_stages = 0;
    // A finer mesh refused and outside the accuracy limits is one the default size's retries
    // would have gone on from: so does the trial, once more at 0.7 of it (OpenCASCADE's sample
    // bar: 0.284 at h, 0.350 but 0.79% of the diagonal off at 0.7 h, 0.337 at 0.49 h). So
    // does a finer mesh kept but still below the goal (an opened microwave's sheet walls: 0.173
    // at h 2.48, 0.268 at 0.7 of it, 0.350 at 0.49).
    for (double smaller = 0.7 * at;; smaller *= 0.7) {
      const auto started = std::chrono::steady_clock::now();
      MeshOptions trial = options;
      trial.max_hexes = replacement_hex_cap(options, finer ? *finer : kept ? *kept : *valid);
      finer.reset();
      double stages = 0;
      const std::string failure = failure_of(
          [&] {
            MeshResult made = mesh_at_size(input, on_input, curves, trial, smaller, name, retry_progress(smaller));
            stages = seconds_since(started);
            finer = remedy_poor_minimum(std::move(made), input, on_input, curves, trial, name, retry_progress(smaller));
          },
          name);
      const double step = seconds_since(started);
      spent += step;
      // Against the coarser mesh, or the finer one kept at the step before.
      const MeshResult& to_beat = kept ? *kept : *valid;
      const std::string why_not =
          finer ? why_not_kept(*finer, to_beat.optimisation.min_scaled_jacobian_after, no_less_accurate_than(to_beat))
                : failure;
      const bool keep = finer && why_not.empty();
      sizes.push_back({"", smaller, minimum_or_nan(finer), step, why_not});
      if (keep) {
        kept = std::move(finer);
        finer.reset();
        kept_step = step, kept_stages = stages;
        std::string& replaced = sizes[valid_size].outcome;
        replaced += (replaced.empty() ? "" : "; ") + fmt::format("the mesh at {:.4g} was kept", smaller);
        valid_size = sizes.size() - 1;
      }
      const MeshResult* latest = keep ? &*kept : finer ? &*finer : nullptr;
      // The second step starts from a mesh as small as the first did (kFinerHexes).
      if (!latest ||
          (keep ? kept->optimisation.min_scaled_jacobian_after >= kGoalMinimum
                : within(accuracy(*finer), kAccuracyLimit)) ||
          smaller < 0.6 * at || latest->mesh.hexes.size() > kFinerHexes ||
          front::estimated_hexes(input, 0.7 * smaller) > static_cast<double>(options.max_hexes))
        break;
    }
    if (kept) {
      // The coarser mesh's time (its stages and its remedies) and the other steps count as retries.
      for (const StageSeconds& stage : valid->seconds)
        if (stage.stage == "remedies") tried_seconds += stage.seconds;
      tried_seconds += spent - kept_step + kept_stages;
      valid_seconds = kept_stages;
      const std::string why = fmt::format("its minimum scaled Jacobian was {:.3f}", poor);
      if (first_reason.empty()) first_reason = why;
      else
        kept->warnings.insert(kept->warnings.begin(), fmt::format("{}: at size {:.4g} {}, so {:.2g} of it was used",
                                                                  name, at, why, kept->size / at));
      valid = std::move(kept);
    } else {
      tried_seconds += spent;
    }
  }
  if (tried_seconds > valid_seconds) valid->seconds.push_back({"retries", tried_seconds - valid_seconds});
  if (sizes.size() > 1) {
    sizes[valid_size].kept = true;
    valid->size_trials = std::move(sizes);
  }
  if (valid->size != first)
    valid->warnings.insert(valid->warnings.begin(),
                           fmt::format("{}: meshed at size {:.4g}: the default size {:.4g} was too coarse ({})", name,
                                       valid->size, first, first_reason));
  const Accuracy a = accuracy(*valid);
  if (a.volume > kAccuracyLimit.volume)
    valid->warnings.push_back(fmt::format("{}: the mesh's volume is {:+.2g}% off the input's; a smaller --size "
                                          "follows its curves closer", name, 100 * volume_error(*valid)));
  if (a.distance > kAccuracyLimit.distance)
    valid->warnings.push_back(fmt::format("{}: the mesh boundary is {:.2g}% of the diagonal from the input; a "
                                          "smaller --size follows its curves closer", name, 100 * a.distance));
  return std::move(*valid);
}

}  // namespace plaster::mesher
