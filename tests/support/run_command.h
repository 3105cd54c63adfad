// Test helper: run a shell command, capturing exit code, stdout and stderr.
#pragma once

#include <filesystem>
#include <string>

namespace plaster::test {

struct CommandResult {
  int exit_code = -1;  ///< the process's exit status, or -1 if it did not exit normally
  std::string out, err;
};

/// Runs `command` through /bin/sh; stdin is /dev/null.
CommandResult run_command(const std::string& command);

/// The path of a built executable, e.g. bin("plaster").
std::string bin(const std::string& name);

/// A path in this test process's scratch folder under the temp dir (created on first use, removed
/// when the process exits unless PLASTER_KEEP_TEST_FILES is set).
std::filesystem::path scratch(const std::string& name);

/// The whole content of the file at `p` (empty if it cannot be read).
std::string file_text(const std::filesystem::path& p);

/// How often `needle` occurs in `text`.
std::size_t count_substrings(const std::string& text, const std::string& needle);

/// A path under the source tree, e.g. source("models/cube.stl").
std::string source(const std::string& relative);

}  // namespace plaster::test
