// Error types that decide the CLI's exit code: bad input (2) versus a failure (1).
#pragma once

#include <stdexcept>
#include <string>

namespace plaster {

/// The user's input is unusable (missing, garbage, not closed, ...). The message names the file
/// and the defect; the CLI exits with code 2 and writes nothing.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The input is fine but the work could not be done: the CLI exits with code 1 and the reason.
struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// No valid mesh came out at this h; `plaster mesh` without --size retries at a smaller h first.
struct MeshingFailure : Failure {
  using Failure::Failure;
};

/// h is too coarse for a detail of the input (a thin wall the remeshed surface crosses, a curve
/// the mesh boundary cannot follow within tolerance).
struct SizeTooCoarse : MeshingFailure {
  using MeshingFailure::MeshingFailure;
};

/// The mesh failed its own check (an inverted corner, a non-conforming face): it is not written.
/// In practice this happens where h is coarse for a detail.
struct SelfCheckFailed : MeshingFailure {
  using MeshingFailure::MeshingFailure;
};

/// An output could not be written after the work (disk full, the directory gone): nothing is left
/// at the target (see io::write_atomically).
struct OutputError : Failure {
  using Failure::Failure;
};

}  // namespace plaster
