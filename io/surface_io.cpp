// Surface reading and writing through OpenMesh IO (see surface_io.h).
#include "io/surface_io.h"

#include "io/atomic_file.h"
#include "mesher/core/error.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace plaster::io {

namespace {
std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void check_surface_extension(const std::filesystem::path& path) {
  static const std::set<std::string> known = {".stl", ".off", ".obj", ".ply"};
  if (!known.count(lower_extension(path)))
    throw InputError(fmt::format("{}: unsupported surface format '{}' (use .stl .off .obj .ply)",
                                 path.string(), path.extension().string()));
}

}  // namespace

SurfaceMesh read_surface(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(fmt::format("{}: no such file", path.string()));
  if (fs::file_size(path, ec) == 0) throw InputError(fmt::format("{}: empty file", path.string()));
  check_surface_extension(path);

  SurfaceMesh mesh;
  OpenMesh::IO::Options options;
  // OpenMesh logs parse problems itself; our own message below names the file and the defect.
  omerr().disable();
  omlog().disable();
  const bool ok = OpenMesh::IO::read_mesh(mesh, path.string(), options);
  omerr().enable();
  omlog().enable();
  if (!ok)
    throw InputError(fmt::format("{}: cannot parse as {} surface", path.string(),
                                 lower_extension(path).substr(1)));
  if (mesh.n_faces() == 0) throw InputError(fmt::format(
        "{}: no faces could be read (none in the file, malformed records, or all degenerate)",
        path.string()));
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(fmt::format("{}: vertex {} has a non-finite coordinate", path.string(),
                                   v.idx()));
  }
  return mesh;
}

void write_surface(const std::filesystem::path& path, const SurfaceMesh& mesh) {
  check_surface_extension(path);
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    OpenMesh::IO::Options options = OpenMesh::IO::Options::Default;
    if (lower_extension(path) == ".stl") options += OpenMesh::IO::Options::Binary;
    if (!OpenMesh::IO::write_mesh(mesh, tmp.string(), options, 17))
      throw std::runtime_error(fmt::format("cannot write surface {}", path.string()));
  });
}

}  // namespace plaster::io
