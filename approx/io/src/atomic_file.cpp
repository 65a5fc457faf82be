#include "ssv/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace ssv::io {

Status writeFileAtomic(const std::string& path, std::string_view bytes) {
  // pid + a per-process counter: concurrent writers (processes or threads) never share a temp.
  static std::atomic<unsigned> counter{0};
  const std::string tmp =
      path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) {
    return Status::failure(path + ": cannot write (" + std::strerror(errno) +
                           "); check that the folder exists and is writable");
  }
  const bool wrote = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const bool flushed = std::fflush(f) == 0;
  const int closeErr = std::fclose(f);
  if (!wrote || !flushed || closeErr != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    return Status::failure(path + ": write failed (" + reason + ")");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    return Status::failure(path + ": cannot replace file (" + reason + ")");
  }
  return {};
}

Result<std::string> readFile(const std::string& path) {
  using R = Result<std::string>;
  // O_NONBLOCK: opening a fifo must not wait for a writer (it is then refused as not regular).
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return R::failure(path + ": cannot open (" + std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const bool dir = S_ISDIR(st.st_mode);
    ::close(fd);
    return R::failure(path + (dir ? ": is a directory, not a file"
                                  : ": is not a regular file (a device, fifo or socket)"));
  }
  if (st.st_size > static_cast<off_t>(INT32_MAX)) {
    ::close(fd);
    return R::failure(path + ": is larger than 2 GiB, which is not supported");
  }
  std::string data;
  if (st.st_size > 0) data.reserve(static_cast<size_t>(st.st_size));
  char buf[1 << 16];
  ssize_t n = 0;
  while ((n = ::read(fd, buf, sizeof buf)) > 0 && data.size() <= static_cast<size_t>(INT32_MAX)) {
    data.append(buf, static_cast<size_t>(n));
  }
  const std::string reason = n < 0 ? std::strerror(errno) : "";
  ::close(fd);
  if (n < 0) return R::failure(path + ": read error (" + reason + ")");
  return data;
}

}  // namespace ssv::io
