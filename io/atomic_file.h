// Atomic output: write to a temporary sibling file, then rename it over the target.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace plaster::io {

/// Calls write(tmp) with a temporary path in the same directory as `target`, then renames tmp to
/// target. If write throws, or the rename fails, the temporary is removed and the error
/// propagates: a failure never leaves a partial or stale file at `target`.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

/// write_atomically through a stream: write(out) fills a binary std::ofstream on the temporary,
/// which is then closed and checked, so a full disk or a file-size limit met anywhere, the last
/// flush included, is an OutputError with the system's reason instead of a short file.
void write_stream_atomically(const std::filesystem::path& target, const std::function<void(std::ostream& out)>& write);

}  // namespace plaster::io
