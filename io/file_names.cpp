// File-name helpers (see file_names.h).
#include "io/file_names.h"

#include <algorithm>
#include <cctype>

namespace plaster::io {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace plaster::io
