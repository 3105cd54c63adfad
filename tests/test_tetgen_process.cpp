// TetGen in its child process: a front it loops on, or whose run trips one of its assertions, is
// an error within the deadline, and the next run works.
#include "mesher/tetgen_process.h"

#include "io/surface_io.h"
#include "mesher/core/error.h"
#include "tests/support/run_command.h"
#include "tests/support/thrown.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace plaster;

namespace {
mesher::TetGenInput tetgen_input(const SurfaceMesh& surface) {
  mesher::TetGenInput in;
  for (auto v : surface.vertices())
    in.points.emplace_back(surface.point(v)[0], surface.point(v)[1], surface.point(v)[2]);
  for (auto f : surface.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : surface.fv_range(f)) t[k++] = v.idx();
    in.triangles.push_back(t);
  }
  return in;
}

#ifdef __SANITIZE_ADDRESS__
// AddressSanitizer catches the child's segfault, reports it and exits with status 1.
const std::string kSegfault = "its process ended with exit status 1 and no result";
#else
const std::string kSegfault = "it stopped on signal 11 (Segmentation fault)";
#endif

const mesher::TetGenInput kTetrahedron{
    {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}, {}};
}  // namespace

TEST(TetGenProcess, AFrontWhoseBoundaryRecoveryLoopsIsStoppedAtTheDeadline) {
  // tests/data/tetgen_loop_front.off: in-process, TetGen was still flipping after 5 minutes.
  const mesher::TetGenInput loop = tetgen_input(io::read_surface(test::source("tests/data/tetgen_loop_front.off")));
  const auto start = std::chrono::steady_clock::now();
  const std::string message = test::thrown_message<MeshingFailure>([&] { mesher::run_tetgen(loop, "pYQ", 2, "bar"); });
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30);
  EXPECT_EQ(message.find("bar: TetGen could not fill the void: it had not finished after 2 s"), 0u) << message;
  // The stopped process is replaced.
  EXPECT_EQ(mesher::run_tetgen(kTetrahedron, "pYQ", 10, "tet").tets.size(), 1u);
}

namespace {
// Processes other than this one running this test binary with the same arguments: forks of it.
int forks_of_this_process() {
  const auto cmdline = [](const std::filesystem::path& proc) {
    std::ifstream in(proc / "cmdline", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string own = cmdline("/proc/self");
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename();
    if (pid.find_first_not_of("0123456789") == std::string::npos && pid != std::to_string(::getpid()) &&
        cmdline(entry.path()) == own)
      ++n;
  }
  return n;
}
}  // namespace

TEST(TetGenProcess, TetGenDiesWithItsParent) {
  // A plaster killed while TetGen loops (by `timeout`, or SIGKILL) must not leave it running.
  ASSERT_EQ(forks_of_this_process(), 0);
  const mesher::TetGenInput loop = tetgen_input(io::read_surface(test::source("tests/data/tetgen_loop_front.off")));
  const pid_t parent = ::fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    try {
      mesher::run_tetgen(loop, "pYQ", 600, "bar");
    } catch (...) {
    }
    ::_exit(0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // its TetGen child is looping by now
  EXPECT_EQ(forks_of_this_process(), 2);
  ::kill(parent, SIGKILL);
  ::waitpid(parent, nullptr, 0);
  int left = 2;
  for (int i = 0; i < 50 && (left = forks_of_this_process()) > 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(left, 0);
}

TEST(TetGenProcess, TetGenCrashingIsAnErrorNamingTheSignal) {
  // Debian's TetGen 1.5.0, built with its assertions, aborts on a front of four points in a plane
  // and dereferences null on an empty one or on two overlapping tetrahedra (which plaster never
  // gives it: it checks its fronts for those first). Each is an error, and the next run works.
  const mesher::TetGenInput flat{
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 1, 2}, {1, 3, 2}, {0, 2, 1}, {1, 2, 3}}, {}};
  std::string message = test::thrown_message<MeshingFailure>([&] { mesher::run_tetgen(flat, "pYQ", 60, "flat"); });
  EXPECT_EQ(message,
            "flat: TetGen could not fill the void: it stopped on signal 6 (Aborted), one of its own assertions");
  mesher::TetGenInput crossing = kTetrahedron;
  for (const Vec3& p : kTetrahedron.points) crossing.points.push_back(p + Vec3(0.3, 0.3, 0.3));
  for (const auto& t : kTetrahedron.triangles) crossing.triangles.push_back({t[0] + 4, t[1] + 4, t[2] + 4});
  for (const auto& [in, name] : {std::pair{mesher::TetGenInput{}, "empty"}, {crossing, "two"}}) {
    message = test::thrown_message<MeshingFailure>([&] { mesher::run_tetgen(in, "pYQ", 60, name); });
    EXPECT_EQ(message, std::string(name) + ": TetGen could not fill the void: " + kSegfault);
  }
  EXPECT_EQ(mesher::run_tetgen(kTetrahedron, "pYQ", 10, "tet").tets.size(), 1u);
}
