#include "ssv/io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ssv::io {

Status writeFileAtomic(const std::string& path, std::string_view bytes) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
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
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return Result<std::string>::failure(path + ": cannot open (" + std::strerror(errno) + ")");
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return Result<std::string>::failure(path + ": read error");
  return ss.str();
}

}  // namespace ssv::io
