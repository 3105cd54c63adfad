// Atomic output by write-then-rename (see atomic_file.h).
#include "io/atomic_file.h"

#include "mesher/core/error.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace plaster::io {

void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& tmp)>& write) {
  namespace fs = std::filesystem;
  // Same directory, so the rename is atomic on one filesystem; the pid keeps parallel runs apart.
  // The temporary keeps the target's extension because some writers choose the format by it.
  fs::path tmp = target;
  tmp.replace_filename(fmt::format(".{}.{}.tmp{}", target.stem().string(), getpid(),
                                   target.extension().string()));
  try {
    write(tmp);
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) throw OutputError(fmt::format("cannot rename {} to {}: {}", tmp.string(), target.string(), ec.message()));
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

void write_stream_atomically(const std::filesystem::path& target, const std::function<void(std::ostream& out)>& write) {
  write_atomically(target, [&](const std::filesystem::path& tmp) {
    const auto failed = [&] {
      return OutputError(fmt::format("cannot write {}: {}", target.string(), errno ? std::strerror(errno) : "write failed"));
    };
    errno = 0;
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw failed();
    write(out);
    out.close();
    if (out.fail()) throw failed();
  });
}

}  // namespace plaster::io
