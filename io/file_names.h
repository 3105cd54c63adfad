// File-name helpers shared by the readers and writers.
#pragma once

#include <filesystem>
#include <string>

namespace plaster::io {

/// The extension with its dot, in lower case (".STL" → ".stl"): formats are chosen by it.
std::string lower_extension(const std::filesystem::path& path);

}  // namespace plaster::io
