#include "ssv/io/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace ssv::io {

Status writeFileAtomic(const std::string& path, std::string_view bytes) {
  // pid + a per-process counter: concurrent writers (processes or threads) never share a temp.
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." +
                          std::to_string(counter.fetch_add(1));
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
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return R::failure(path + ": cannot open (" + std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(::fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
    std::fclose(f);
    return R::failure(path + ": is a directory, not a file");
  }
  std::string data;
  if (st.st_size > 0) data.reserve(static_cast<size_t>(st.st_size));
  char buf[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, n);
  const bool failed = std::ferror(f) != 0;
  const std::string reason = failed ? std::strerror(errno) : "";
  std::fclose(f);
  if (failed) return R::failure(path + ": read error (" + reason + ")");
  return data;
}

}  // namespace ssv::io
