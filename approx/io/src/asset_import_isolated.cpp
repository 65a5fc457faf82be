// The import in a forked child. The child runs the library, encodes the result (a mesh or an
// error message) into a pipe and leaves with _exit; the parent reads the pipe to its end, reaps
// the child and parses the bytes as untrusted input. A child killed by a signal, one that exits
// without a whole message, and one still running after the time limit (SIGALRM in the child)
// fail the file with one line. The child is single-threaded after fork: it touches no state of
// the parent's other threads (TBB workers) and runs no exit handlers.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "asset_import_detail.h"

namespace ssv::io::detail {

namespace {

constexpr char kMagic[8] = {'S', 'S', 'V', 'M', 'E', 'S', 'H', '1'};

void putU64(std::string& s, std::uint64_t v) { s.append(reinterpret_cast<const char*>(&v), 8); }
void putString(std::string& s, const std::string& t) {
  putU64(s, t.size());
  s += t;
}

/// A bounds-checked cursor over the child's bytes.
class Reader {
 public:
  explicit Reader(std::string_view b) : b_(b) {}
  bool u64(std::uint64_t& v) { return raw(&v, 8); }
  bool f64(double& v) { return raw(&v, 8); }
  bool string(std::string& t) {
    std::uint64_t n = 0;
    if (!u64(n) || n > b_.size() - pos_) return false;
    t.assign(b_.substr(pos_, n));
    pos_ += n;
    return true;
  }
  /// A count of items of `itemBytes` each that the remaining bytes can hold.
  bool count(std::uint64_t& n, std::uint64_t itemBytes) {
    return u64(n) && n <= (b_.size() - pos_) / itemBytes;
  }
  bool atEnd() const { return pos_ == b_.size(); }

 private:
  bool raw(void* v, size_t n) {
    if (b_.size() - pos_ < n) return false;
    std::memcpy(v, b_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  std::string_view b_;
  size_t pos_ = 0;
};

bool decodeBody(Reader& r, ImportedMesh& m) {
  std::uint64_t nv = 0, nt = 0, np = 0, nodes = 0, meshes = 0;
  MeshSourceInfo& s = m.source;
  if (!r.string(s.format) || !r.u64(nodes) || !r.u64(meshes) || !r.string(s.upAxis) ||
      !r.f64(s.unitMeters) || !r.count(nv, 24) || nv > INT32_MAX)
    return false;
  s.nodes = static_cast<int>(std::min<std::uint64_t>(nodes, INT32_MAX));
  s.meshes = static_cast<int>(std::min<std::uint64_t>(meshes, INT32_MAX));
  m.mesh.vertices.resize(nv);
  for (Vec3& p : m.mesh.vertices) {
    if (!r.f64(p.x()) || !r.f64(p.y()) || !r.f64(p.z())) return false;
  }
  if (!r.count(nt, 32) || !r.count(np, 8)) return false;
  m.mesh.triangles.resize(nt);
  s.trianglePart.resize(nt);
  s.partNames.resize(np);
  for (std::string& n : s.partNames) {
    if (!r.string(n)) return false;
  }
  for (size_t t = 0; t < nt; ++t) {
    std::uint64_t c[4];
    for (std::uint64_t& x : c) {
      if (!r.u64(x)) return false;
    }
    if (c[0] >= nv || c[1] >= nv || c[2] >= nv || c[3] >= np) return false;
    m.mesh.triangles[t] = {static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2])};
    s.trianglePart[t] = static_cast<int>(c[3]);
  }
  return r.atEnd();
}

std::string describeStatus(int status, unsigned timeoutSeconds) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGALRM)
      return "the importer took longer than " + std::to_string(timeoutSeconds) + " s";
    const char* name = sigabbrev_np(sig);
    return "the importer crashed on this file (signal " + std::to_string(sig) +
           (name != nullptr ? std::string(", SIG") + name : std::string()) + ")";
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return "the importer exited with status " + std::to_string(WEXITSTATUS(status));
  return "the importer sent no mesh";
}

[[noreturn]] void runChild(int fd, const std::string& path, unsigned timeoutSeconds) {
  if (timeoutSeconds > 0) alarm(timeoutSeconds);
  // Parsers of the library print to stdout and stderr: the caller's one-line error says it all.
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null >= 0) ::dup2(null, 1), ::dup2(null, 2);
  // Test hook: lets tests make the child die the way a crashing parser does.
  const char* crash = std::getenv("SSV_TEST_IMPORT_CRASH");
  if (crash != nullptr && path.find(crash) != std::string::npos) std::abort();
  const std::string bytes = encodeImported(importInProcess(path, {}, false));
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(3);
    done += static_cast<size_t>(n);
  }
  _exit(0);
}

}  // namespace

std::string encodeImported(const Result<ImportedMesh>& r) {
  std::string s(kMagic, sizeof kMagic);
  if (!r) {
    s += '\0';
    putString(s, r.error());
    return s;
  }
  s += '\1';
  const ImportedMesh& m = *r;
  putString(s, m.source.format);
  putU64(s, static_cast<std::uint64_t>(m.source.nodes));
  putU64(s, static_cast<std::uint64_t>(m.source.meshes));
  putString(s, m.source.upAxis);
  s.append(reinterpret_cast<const char*>(&m.source.unitMeters), 8);
  putU64(s, m.mesh.vertices.size());
  for (const Vec3& p : m.mesh.vertices) s.append(reinterpret_cast<const char*>(p.data()), 24);
  putU64(s, m.mesh.triangles.size());
  putU64(s, m.source.partNames.size());
  for (const std::string& n : m.source.partNames) putString(s, n);
  for (size_t t = 0; t < m.mesh.triangles.size(); ++t) {
    for (int c : m.mesh.triangles[t]) putU64(s, static_cast<std::uint64_t>(c));
    putU64(s, static_cast<std::uint64_t>(m.source.trianglePart[t]));
  }
  return s;
}

Result<ImportedMesh> decodeImported(std::string_view bytes, const std::string& path) {
  using R = Result<ImportedMesh>;
  const R broken = R::failure(path + ": the importer sent a malformed mesh");
  if (bytes.size() < sizeof kMagic + 1 ||
      bytes.substr(0, sizeof kMagic) != std::string_view(kMagic, sizeof kMagic))
    return broken;
  Reader r(bytes.substr(sizeof kMagic + 1));
  if (bytes[sizeof kMagic] == '\0') {
    std::string message;
    if (!r.string(message) || !r.atEnd() || message.empty()) return broken;
    return R::failure(message);
  }
  ImportedMesh m;
  if (bytes[sizeof kMagic] != '\1' || !decodeBody(r, m)) return broken;
  return m;
}

Result<ImportedMesh> importIsolated(const std::string& path, unsigned timeoutSeconds) {
  using R = Result<ImportedMesh>;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    return R::failure(path + ": cannot make a pipe (" + std::strerror(errno) + ")");
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]), ::close(fds[1]);
    return R::failure(path + ": cannot start the importer (" + std::strerror(errno) + ")");
  }
  if (pid == 0) {
    ::close(fds[0]);
    runChild(fds[1], path, timeoutSeconds);
  }
  ::close(fds[1]);
  std::string bytes;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return R::failure(path + ": " + describeStatus(status, timeoutSeconds));
  return decodeImported(bytes, path);
}

}  // namespace ssv::io::detail
