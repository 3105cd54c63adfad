// Command-line checks shared by the subcommands (see commands.h).
#include "mesher/cli/commands.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

namespace plaster::cli {

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        std::size_t used = 0;
        double v = 0;
        try {
          v = std::stod(value, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != value.size() || !std::isfinite(v) || !(v > 0))
          return fmt::format("must be a positive number, not '{}'", value);
        return {};
      },
      "POSITIVE");
}

CLI::Validator writable_file() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        namespace fs = std::filesystem;
        const fs::path path(value);
        std::error_code ec;
        if (fs::is_directory(path, ec)) return fmt::format("cannot write {}: it is a directory", value);
        const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
        if (!fs::is_directory(dir, ec)) return fmt::format("cannot write {}: no directory {}", value, dir.string());
        if (access(dir.c_str(), W_OK) != 0)
          return fmt::format("cannot write {}: directory {} is not writable", value, dir.string());
        return {};
      },
      "FILE");
}

}  // namespace plaster::cli
