// Atomic output: write to a temporary sibling file, then rename it over the target.
#pragma once

#include <filesystem>
#include <functional>

namespace plaster::io {

/// Calls write(tmp) with a temporary path in the same directory as `target`, then renames tmp to
/// target. If write throws, or the rename fails, the temporary is removed and the error
/// propagates: a failure never leaves a partial or stale file at `target`.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

}  // namespace plaster::io
