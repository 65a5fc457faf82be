#pragma once
/// \file
/// Integers read from user JSON (scene files, edit scripts): nlohmann's get<int>() of a float
/// or of an integer outside int's range is undefined behaviour or wraps, so a field such as
/// "max_ssvs": 5.5e94 must be checked before it is converted.

#include <cstdint>

#include <nlohmann/json.hpp>

namespace ssv::io {

/// True when `j` is a JSON integer in [lo, hi]; then stores it in `*out`. A float (even 3.0),
/// a string or an integer outside the range gives false and leaves `*out` unchanged.
inline bool jsonIntInRange(const nlohmann::json& j, std::int64_t lo, std::int64_t hi, int* out) {
  if (j.is_number_unsigned()) {
    const std::uint64_t v = j.get<std::uint64_t>();
    if (hi < 0 || v > static_cast<std::uint64_t>(hi) || (lo > 0 && v < static_cast<std::uint64_t>(lo)))
      return false;
    *out = static_cast<int>(v);
    return true;
  }
  if (!j.is_number_integer()) return false;
  const std::int64_t v = j.get<std::int64_t>();
  if (v < lo || v > hi) return false;
  *out = static_cast<int>(v);
  return true;
}

}  // namespace ssv::io
