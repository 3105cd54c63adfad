// File-name helpers (see file_names.h).
#include "io/file_names.h"

#include "mesher/core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace plaster::io {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void check_input_file(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(fmt::format("{}: a directory, not a file", path.string()));
  if (!fs::is_regular_file(path, ec)) throw InputError(fmt::format("{}: no such file", path.string()));
  if (fs::file_size(path, ec) == 0) throw InputError(fmt::format("{}: empty file", path.string()));
}

}  // namespace plaster::io
