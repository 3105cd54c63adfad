// Error types that decide the CLI's exit code: bad input (2) versus internal failure (1).
#pragma once

#include <stdexcept>
#include <string>

namespace plaster {

/// The user's input is unusable (missing, garbage, not closed, ...). The message names the file
/// and the defect; the CLI exits with code 2 and writes nothing.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace plaster
