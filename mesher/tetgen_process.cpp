// TetGen in a child process with a deadline (see tetgen_process.h).
#include "mesher/tetgen_process.h"

#include "mesher/core/error.h"

#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <tetgen.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <new>
#include <optional>
#include <vector>

namespace plaster::mesher {

namespace {
// TetGen's error codes (tetgen.h, terminatetetgen) as messages.
std::string tetgen_reason(int code) {
  switch (code) {
    case 1: return "out of memory";
    case 2: return "internal error";
    case 3: return "the front self-intersects";
    case 4: return "a very small input feature size (front faces nearly touching)";
    case 5: return "two very close input facets";
    case 10: return "an input error";
    default: return fmt::format("error code {}", code);
  }
}

// A job's sizes, then its switches, points, triangles and holes.
struct Job {
  std::uint64_t switches = 0, points = 0, triangles = 0, holes = 0;
};
// A reply's TetGen error code (0: none) and sizes, then its points and tets.
struct Reply {
  std::int32_t code = 0;
  std::int64_t points = 0, tets = 0;
};

bool send_all(int fd, const void* data, std::size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::send(fd, p, bytes, MSG_NOSIGNAL);  // a dead peer is an error here, not SIGPIPE
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    bytes -= static_cast<std::size_t>(n);
  }
  return true;
}

using Clock = std::chrono::steady_clock;

// Receives `bytes` from `fd` until `deadline` (none: wait as long as it takes): false at end of
// file (the peer is gone) or past the deadline, with `late` telling which.
bool receive_all(int fd, void* data, std::size_t bytes, std::optional<Clock::time_point> deadline, bool& late) {
  char* p = static_cast<char*>(data);
  while (bytes > 0) {
    int wait = -1;
    if (deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
      if (left <= 0) return !(late = true);
      wait = static_cast<int>(std::min<long long>(left, 1 << 30));
    }
    pollfd ready{fd, POLLIN, 0};
    const int polled = ::poll(&ready, 1, wait);
    if (polled < 0 && errno == EINTR) continue;
    if (polled == 0) return !(late = true);
    const ssize_t n = ::recv(fd, p, bytes, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    bytes -= static_cast<std::size_t>(n);
  }
  return true;
}

// TetGen on `in` with `switches`, its result sent down `fd`; false if it could not be sent.
bool tetrahedralize_to(int fd, const TetGenInput& in, const std::string& switches) {
  Reply reply;
  tetgenio io, result;
  try {
    io.firstnumber = 0;
    io.numberofpoints = static_cast<int>(in.points.size());
    io.pointlist = new REAL[3 * in.points.size()];
    for (std::size_t i = 0; i < in.points.size(); ++i)
      for (int a = 0; a < 3; ++a) io.pointlist[3 * i + a] = in.points[i](a);
    io.numberoffacets = static_cast<int>(in.triangles.size());
    io.facetlist = new tetgenio::facet[in.triangles.size()];
    for (std::size_t t = 0; t < in.triangles.size(); ++t) {
      tetgenio::facet& f = io.facetlist[t];
      f.numberofpolygons = 1;
      f.polygonlist = new tetgenio::polygon[1];
      f.numberofholes = 0;
      f.holelist = nullptr;
      f.polygonlist[0].numberofvertices = 3;
      f.polygonlist[0].vertexlist = new int[3];
      for (int k = 0; k < 3; ++k) f.polygonlist[0].vertexlist[k] = in.triangles[t][k];
    }
    if (!in.holes.empty()) {
      io.numberofholes = static_cast<int>(in.holes.size());
      io.holelist = new REAL[3 * in.holes.size()];
      for (std::size_t i = 0; i < in.holes.size(); ++i)
        for (int a = 0; a < 3; ++a) io.holelist[3 * i + a] = in.holes[i](a);
    }
    std::vector<char> line(switches.begin(), switches.end());
    line.push_back('\0');
    tetrahedralize(line.data(), &io, &result);
    reply.points = result.numberofpoints;
    reply.tets = result.numberoftetrahedra;
  } catch (int code) {
    reply.code = code;
  } catch (const std::bad_alloc&) {
    reply.code = 1;
  }
  if (!send_all(fd, &reply, sizeof reply)) return false;
  if (reply.code != 0) return true;
  std::vector<int> corners(4 * static_cast<std::size_t>(reply.tets));  // in one send, not one per tet
  for (std::size_t t = 0; t < corners.size() / 4; ++t)
    for (int k = 0; k < 4; ++k) corners[4 * t + k] = result.tetrahedronlist[result.numberofcorners * t + k];
  return send_all(fd, result.pointlist, sizeof(REAL) * 3 * static_cast<std::size_t>(reply.points)) &&
         send_all(fd, corners.data(), sizeof(int) * corners.size());
}

// The child's loop: a job in, TetGen's reply out, until the parent closes its end. Never returns
// (_exit: no destructors or atexit handlers, which are the parent's).
[[noreturn]] void serve(int fd) {
  bool late = false;
  for (Job job; receive_all(fd, &job, sizeof job, {}, late);) {
    std::string switches(job.switches, '\0');
    TetGenInput in;
    in.points.resize(job.points);
    in.triangles.resize(job.triangles);
    in.holes.resize(job.holes);
    if (!receive_all(fd, switches.data(), switches.size(), {}, late) ||
        !receive_all(fd, in.points.data(), sizeof(Vec3) * in.points.size(), {}, late) ||
        !receive_all(fd, in.triangles.data(), sizeof(int) * 3 * in.triangles.size(), {}, late) ||
        !receive_all(fd, in.holes.data(), sizeof(Vec3) * in.holes.size(), {}, late) ||
        !tetrahedralize_to(fd, in, switches))
      break;
  }
  ::_exit(0);
}

// The child process TetGen runs in, and the parent's end of the socket to it.
struct TetGenChild {
  pid_t pid = -1;
  int fd = -1;
};
TetGenChild& tetgen_child() {
  static TetGenChild child;
  return child;
}

// Ends the child (killed when it is busy past a deadline) and reaps it; returns its wait status.
int stop(TetGenChild& child, bool kill) {
  ::close(child.fd);  // an idle child reads end of file and exits
  if (kill) ::kill(child.pid, SIGKILL);
  int status = 0;
  while (::waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
  }
  child = {};
  return status;
}
}  // namespace

void start_tetgen_process() {
  TetGenChild& child = tetgen_child();
  if (child.pid > 0) return;
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw Failure(fmt::format("cannot start TetGen's process: no socket ({})", std::strerror(errno)));
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw Failure(fmt::format("cannot start TetGen's process: {}", std::strerror(errno)));
  }
  if (pid == 0) {
    // Killed with its parent: a parent stopped by a signal (`timeout`, SIGKILL) would otherwise
    // leave TetGen looping on an orphan, as a killed test left it on the bar's front.
    if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(1);
    ::close(fds[0]);
    serve(fds[1]);
  }
  ::close(fds[1]);
  child = {pid, fds[0]};
}

TetGenOutput run_tetgen(const TetGenInput& in, const std::string& switches, double seconds, const std::string& name) {
  start_tetgen_process();
  TetGenChild& child = tetgen_child();
  const std::string failed = fmt::format("{}: TetGen could not fill the void: ", name);
  const Job job{switches.size(), in.points.size(), in.triangles.size(), in.holes.size()};
  const bool sent = send_all(child.fd, &job, sizeof job) && send_all(child.fd, switches.data(), switches.size()) &&
                    send_all(child.fd, in.points.data(), sizeof(Vec3) * in.points.size()) &&
                    send_all(child.fd, in.triangles.data(), sizeof(int) * 3 * in.triangles.size()) &&
                    send_all(child.fd, in.holes.data(), sizeof(Vec3) * in.holes.size());
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  bool late = false;
  Reply reply;
  TetGenOutput out;
  bool complete = sent && receive_all(child.fd, &reply, sizeof reply, deadline, late);
  if (complete && reply.code == 0) {
    out.points.resize(static_cast<std::size_t>(reply.points));
    out.tets.resize(static_cast<std::size_t>(reply.tets));
    complete = receive_all(child.fd, out.points.data(), sizeof(Vec3) * out.points.size(), deadline, late) &&
               receive_all(child.fd, out.tets.data(), sizeof(int) * 4 * out.tets.size(), deadline, late);
  }
  if (complete) {
    if (reply.code != 0) throw MeshingFailure(failed + tetgen_reason(reply.code));
    return out;
  }
  // The child is stuck or gone: it is stopped, and the next fill starts another.
  const int status = stop(child, late);
  if (late)
    throw MeshingFailure(failed + fmt::format("it had not finished after {:.0f} s (its boundary recovery can loop on "
                                              "a front with nearly flat, nearly touching faces), so it was stopped",
                                              seconds));
  if (WIFSIGNALED(status))
    throw MeshingFailure(failed + fmt::format("it stopped on signal {} ({}){}", WTERMSIG(status),
                                              strsignal(WTERMSIG(status)),
                                              WTERMSIG(status) == SIGABRT ? ", one of its own assertions" : ""));
  throw MeshingFailure(failed +
                       fmt::format("its process ended with exit status {} and no result", WEXITSTATUS(status)));
}

}  // namespace plaster::mesher
