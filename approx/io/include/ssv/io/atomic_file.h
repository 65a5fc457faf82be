#pragma once
/// \file
/// Atomic output: write to "<path>.tmp.<pid>.<n>" in the same folder, then rename over `path`, so a
/// failed or interrupted run never leaves a partial output file.

#include <string>
#include <string_view>

#include "ssv/geometry/result.h"

namespace ssv::io {

/// Writes `bytes` to `path` atomically. Error message names the path and the OS reason.
Status writeFileAtomic(const std::string& path, std::string_view bytes);

/// Reads a whole regular file (a folder, device, fifo or socket is refused without blocking).
/// Error message names the path and the OS reason.
Result<std::string> readFile(const std::string& path);

}  // namespace ssv::io
