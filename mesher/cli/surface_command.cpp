// `plaster surface IN -o OUT`: the prepared surface the mesher starts from (or its quad front).
#include "front/feature_angles.h"
#include "front/feature_curves.h"
#include "front/prepare_surface.h"
#include "front/quad_front.h"
#include "io/file_names.h"
#include "io/hex_mesh_io.h"
#include "io/surface_io.h"
#include "mesher/cli/commands.h"
#include "mesher/core/error.h"

#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>

namespace plaster::cli {

namespace {
void write_polygon_surface(const std::string& path, const SurfaceMesh& mesh) {
  if (io::lower_extension(path) != ".vtu") return io::write_surface(path, mesh);
  std::vector<Vec3> points;
  for (auto v : mesh.vertices()) points.push_back(to_vec3(mesh.point(v)));
  std::vector<std::vector<int>> polygons;
  for (auto f : mesh.faces()) {
    polygons.emplace_back();
    for (auto v : mesh.fv_range(f)) polygons.back().push_back(v.idx());
  }
  io::write_polygons_vtu(path, points, polygons);
}
}  // namespace

void add_surface_options(CLI::App& sub, front::SurfaceOptions& options) {
  sub.add_option("--size", options.size,
                 "target edge length h (default: the median input edge, but at least 1/60 and at "
                 "most 1/10 of the bounding-box diagonal, and at most the median wall thickness of a "
                 "thin part; "
                 "plaster mesh retries a default too coarse for the part smaller, and one whose "
                 "mesh stays under 0.3 minimum scaled Jacobian, where the part's features allow "
                 "more, at 0.7 and 0.49 of it)")
      ->check(positive_number());
  sub.add_option("--feature-angle", options.feature_angle,
                 "dihedral angle in degrees above which an edge is kept as a sharp feature (default 40)")
      ->check(CLI::Range(0.0, 180.0));
}

Action add_surface_command(CLI::App& app) {
  struct Options {
    std::string input, output;
    front::SurfaceOptions surface;
    bool quads = false, quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "surface",
      "Check, orient and remesh a closed surface (STL, OFF, OBJ, PLY) the way `plaster mesh` "
      "does, and write it: triangles of edge length ~h with sharp feature curves kept, or with "
      "--quads the starting quad front (each triangle split into 3 quads). Quad input is "
      "triangulated first.");
  sub->add_option("IN", o->input, "closed surface")->required();
  sub->add_option("-o,--output", o->output, "prepared surface (.off .stl .obj .ply .vtu)")
      ->required()
      ->check(writable_file());
  add_surface_options(*sub, o->surface);
  sub->add_option("--iterations", o->surface.iterations, "remeshing iterations")->check(CLI::Range(0, 100));
  sub->add_flag("--quads", o->quads, "write the quad front instead of the triangles (not .stl)");
  sub->add_flag("-q,--quiet", o->quiet, "no summary on stderr");
  return [o] {
    io::SurfaceReadReport read;
    const SurfaceMesh input = io::read_surface(o->input, &read);
    const front::PreparedSurface s = front::prepare_surface(input, o->surface, o->input);
    if (!o->quiet) {
      for (const auto& w : read.warnings) fmt::print(stderr, "plaster: warning: {}\n", w);
      for (const auto& w : s.warnings) fmt::print(stderr, "plaster: warning: {}\n", w);
    }
    if (o->quads) {
      if (io::lower_extension(o->output) == ".stl") throw InputError(fmt::format("{}: STL cannot hold quads; use .off .obj .ply .vtu", o->output));
      write_polygon_surface(o->output, front::quad_surface(front::split_into_quads(s.mesh)));
    } else {
      write_polygon_surface(o->output, s.mesh);
    }
    if (!o->quiet) {
      std::size_t features = 0;
      for (char f : s.feature_edge) features += f;
      fmt::print(stderr, "{}: {} triangles, {} vertices, h = {:.4g}, {} feature edges, {} components", o->output,
                 s.mesh.n_faces(), s.mesh.n_vertices(), s.size, features, s.components);
      // What a mesh of it can reach, as plaster mesh reports it.
      const front::FeatureCurves curves(input, o->surface.feature_angle);
      if (const double ceiling = front::scaled_jacobian_ceiling(front::sharpest_followed_features(s, curves));
          ceiling < 1)
        fmt::print(stderr, "; a hex mesh following its feature curves has a minimum scaled Jacobian of at most {:.3f}",
                   ceiling);
      fmt::print(stderr, "\n");
    }
    return 0;
  };
}

}  // namespace plaster::cli
