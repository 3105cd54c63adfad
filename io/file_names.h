// File-name helpers shared by the readers and writers.
#pragma once

#include <filesystem>
#include <string>

namespace plaster::io {

/// The extension with its dot, in lower case (".STL" → ".stl"): formats are chosen by it.
std::string lower_extension(const std::filesystem::path& path);

/// Throws InputError naming the defect unless `path` is a non-empty regular file: no such file,
/// a directory, or an empty file.
void check_input_file(const std::filesystem::path& path);

}  // namespace plaster::io
