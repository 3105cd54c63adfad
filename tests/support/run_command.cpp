// Test helper: run a shell command (see run_command.h).
#include "tests/support/run_command.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace plaster::test {

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CommandResult run_command(const std::string& command) {
  namespace fs = std::filesystem;
  static int counter = 0;
  const fs::path base = fs::temp_directory_path() /
                        ("plaster-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  const std::string out = base.string() + ".out", err = base.string() + ".err";
  const int status = std::system((command + " </dev/null >" + out + " 2>" + err).c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = file_text(out);
  r.err = file_text(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

std::string bin(const std::string& name) { return std::string(PLASTER_BIN_DIR) + "/" + name; }

std::filesystem::path scratch(const std::string& name) {
  // One folder per test process, removed when the process exits: ctest runs every test in its
  // own process, and the folders (meshes of a few MB each) had piled up to gigabytes in /tmp.
  // PLASTER_KEEP_TEST_FILES=1 keeps them for a look at a failing test's output.
  struct Folder {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("plaster-test-" + std::to_string(getpid()));
    ~Folder() {
      std::error_code ignored;
      if (!std::getenv("PLASTER_KEEP_TEST_FILES")) std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  std::filesystem::create_directories(folder.path);
  return folder.path / name;
}

std::size_t count_substrings(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

std::string source(const std::string& relative) {
  return std::string(PLASTER_SOURCE_DIR) + "/" + relative;
}

}  // namespace plaster::test
