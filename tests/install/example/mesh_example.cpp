// Meshes a closed surface with the installed plaster libraries and writes the hexes as .vtu.
// Usage: mesh_example IN.stl OUT.vtu SIZE; prints "hexes min_scaled_jacobian".
#include "io/hex_mesh_io.h"
#include "io/surface_io.h"
#include "mesher/core/quality.h"
#include "mesher/mesh_pipeline.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  plaster::mesher::MeshOptions options;
  options.surface.size = std::atof(argv[3]);
  const plaster::mesher::MeshResult r =
      plaster::mesher::mesh_surface(plaster::io::read_surface(argv[1]), options, argv[1]);
  plaster::io::write_hex_mesh(argv[2], r.mesh);
  const plaster::QualitySummary q = plaster::summarize_quality(r.mesh);
  std::printf("%zu %.6f\n", q.hexes, q.min_scaled_jacobian);
}
