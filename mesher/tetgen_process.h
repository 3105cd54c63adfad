// TetGen in a child process with a deadline: a front whose boundary recovery never ends, or that trips one of
// TetGen's assertions (which abort), is an error naming that, not a hang or a crash of plaster.
#pragma once

#include "mesher/core/hex_mesh.h"

#include <array>
#include <string>
#include <vector>

namespace plaster::mesher {

/// A piecewise linear complex for TetGen: triangles over points, and a point inside each cavity.
struct TetGenInput {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  std::vector<Vec3> holes;
};

/// What TetGen made: its points (the input's first, in their order) and tetrahedra.
struct TetGenOutput {
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;
};

/// Starts the child process run_tetgen sends its work to, unless it runs already. Call it early
/// (`plaster mesh` does, before it reads its input): after a fork every page the parent had then
/// costs it a fault at its next write, about 10 µs each in a virtual machine. A child forked for
/// each of the cone's three fills took 0.23 s more of its 1.70 s; one forked at the start 0.07 s.
/// run_tetgen starts it if it has to.
void start_tetgen_process();

/// Runs TetGen's tetrahedralize with `switches` on `in` in that child process, which sends the
/// result back through a socket. Throws MeshingFailure "{name}: TetGen could not fill the void:
/// …" with TetGen's reason when it reports an error, with the signal when the child stops on one
/// (TetGen's assertions abort), and when it has not finished after `seconds` (it is then
/// killed; the next call starts another). The child's memory is its own, whatever TetGen does.
/// One child serves one call at a time: not for concurrent calls.
TetGenOutput run_tetgen(const TetGenInput& in, const std::string& switches, double seconds, const std::string& name);

}  // namespace plaster::mesher
