// The message of the exception a call throws, for tests of error messages.
#pragma once

#include <string>

namespace plaster::test {

/// What the `Error` that `run()` throws says, or "" when it throws none.
template <class Error, class Run>
std::string thrown_message(const Run& run) {
  try {
    run();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace plaster::test
