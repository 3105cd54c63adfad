// The plastering front: hex layers advanced inward from the quad front, with its patch structure.
#pragma once

#include "front/prepare_surface.h"
#include "mesher/core/hex_mesh.h"
#include "mesher/core/quality.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace plaster::front {

class FeatureCurves;

/// The front between layers: triangle patches over node ids of the growing mesh. Each patch has
/// 3 corner nodes, the mid node of each edge k→k+1 and a centre node; its 3 quads are
/// (corner k, mid k, centre, mid k−1). The front is a closed, outward-oriented 2-manifold.
struct Front {
  std::vector<std::array<int, 3>> corners;
  std::vector<std::array<int, 3>> mids;
  std::vector<int> centres;
  std::vector<std::array<char, 3>> feature;  ///< edge k→k+1 of the patch lies on a sharp feature
};

struct LayerOptions {
  int max_layers = -1;           ///< −1: automatic (until a stop condition), else at most this many
  int automatic_limit = 12;      ///< cap of the automatic mode
  double thickness_ratio = 0.4;  ///< layer thickness / local front edge length
  /// A layer with a worse hex is not added (the front stops). 0.1 lets layers form along sharp
  /// features, where they are still better than the tet-split core that would replace them.
  double min_scaled_jacobian = 0.1;
  /// Automatic mode: a layer whose mean scaled Jacobian is below this is not added. Layers
  /// degrade as a front closes in (a torus's tube shrinks); below ~0.6 a layer is no better than
  /// the tet-split core (mean ≈ 0.56) and only squeezes it.
  double min_mean_scaled_jacobian = 0.6;
  /// The first layer replaces the tet-split hexes that would otherwise meet the surface (their
  /// mean scaled Jacobian 0.53–0.63 on five CAD parts), not a part of the core, and its worst
  /// corners are raised by the final optimiser, which also slides the surface nodes: it is kept
  /// when no corner is flatter than the self-check allows (the optimiser never lowers a minimum)
  /// and its mean is at least 0.5. A CAD fillet part (gmsh's fillet2 demo) went from no layers,
  /// min SJ 0.208 and mean 0.576 to 4 layers, 0.292 and 0.680.
  double first_min_scaled_jacobian = kMinCornerScaledJacobian;
  double first_min_mean_scaled_jacobian = 0.5;
  bool smooth_layers = true;     ///< optimise each new layer's nodes (older nodes fixed) before judging it
};

/// Hex layers and the inner front they leave.
struct Layers {
  HexMesh mesh;                    ///< points: surface nodes first, then each layer's nodes
  std::vector<int> hex_layer;      ///< per hex: its layer, 1 = at the surface
  std::vector<std::size_t> hexes_per_layer;
  /// fronts[k]: the front after k layers (fronts[0]: the surface's); the last is the innermost.
  std::vector<Front> fronts;
  std::size_t surface_nodes = 0;   ///< points [0, surface_nodes) lie on the prepared surface
  std::vector<char> on_feature;    ///< per surface node: 1 on a sharp feature curve (corner or mid)
  std::string stop_reason;         ///< why no further layer was added
  std::size_t collisions = 0;      ///< overlapping hex pairs (CollisionTrees) in the layer that stopped the front
  /// Where the layer that stopped the front would have crossed a front or overlapped a hex (the
  /// place its stop reason names), if that is why it stopped.
  std::optional<Vec3> fronts_meet_near;
};

/// The first k layers of `layers` (k ≤ its layer count): the mesh as if the front had stopped
/// after layer k. Exact, because a layer never moves the nodes of the layers before it.
Layers first_layers(const Layers& layers, std::size_t k);

/// Builds the front of a prepared surface: the triangle-split quads with patch structure,
/// corner nodes numbered like the surface's vertices. With `input` (closest points on the input
/// surface), the mid and centre nodes are moved onto it, so the boundary quads follow a curved
/// input more closely than the flat triangles they split (half the chord error, a quarter of the
/// volume loss).
Front make_front(const PreparedSurface& surface, std::vector<Vec3>& points,
                 const SurfaceProjector* input = nullptr);

/// Offsets every front node inward: direction from the angle-weighted normals of the front
/// sectors around each corner (sectors separated by feature edges; with several sectors d solves
/// n_s·d = 1 in the least-squares sense, so the layer stays parallel to every face), thickness
/// thickness_ratio × the local edge length smoothed over neighbours, a harmonic tangential shift
/// that spreads the squeeze next to sharp edges over whole faces (feature curve nodes slide along
/// their curve, corners stay), then mids and centres at the new edge midpoints and centroids. Appends the
/// new nodes to `points` and returns the new front and one hex per front quad (VTK order, the
/// old front as bottom face).
Front advance_layer(const Front& front, std::vector<Vec3>& points, std::vector<Hex>& hexes,
                    const LayerOptions& options);

/// The front's corner triangles as a surface mesh over `points` (for intersection tests and
/// the void fill).
SurfaceMesh front_surface(const Front& front, const std::vector<Vec3>& points);

/// The front's quads (corner k, mid of edge k→k+1, centre, mid of edge k−1→k of each patch),
/// each as two triangles over `points`: the surface the mesh's boundary faces take from it.
SurfaceMesh front_quad_surface(const Front& front, const std::vector<Vec3>& points);

/// The sharpest angle, in degrees, at which two of the front's triangles around corner `node`
/// meet: 180° minus the largest angle between their normals (180 on a flat patch, 90 at a cube's
/// edge, 0 where two faces lie back to back).
double sharpest_face_angle(const Front& front, const std::vector<Vec3>& points, int node);

/// Advances layers while each new layer is valid: all its hexes positive with min scaled
/// Jacobian ≥ options.min_scaled_jacobian (and, automatic mode, mean ≥ min_mean_scaled_jacobian;
/// the first layer: the first_ thresholds), none overlapping an older hex it shares no node with,
/// its front free of self-intersections and not touching the previous front. Each layer's new
/// nodes are smoothed (older nodes fixed) before it is judged; for the first, with `input` and
/// `curves` (the input's feature curves), the surface nodes slide too, as the final optimiser
/// moves them (see slide_on_input); the smoothed mid and centre nodes may lie off the edges and
/// triangles of their corners (front_surface, what the void fill gives TetGen, is the corners'
/// triangles). Starts from the surface's front `outer` over `points`, as
/// make_front(surface, points, input) built them.
Layers plaster_layers(const PreparedSurface& surface, Front outer, std::vector<Vec3> points, const LayerOptions& options,
                      const SurfaceProjector* input = nullptr, const FeatureCurves* curves = nullptr);

}  // namespace plaster::front
