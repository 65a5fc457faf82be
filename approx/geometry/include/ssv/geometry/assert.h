#pragma once
/// \file
/// SSV_ASSERT: checks an internal invariant (never user input — that returns a Result).
/// Enabled in every build type; a failure prints the condition and location and aborts.

#include <cstdio>
#include <cstdlib>

namespace ssv::detail {
[[noreturn]] inline void assertFail(const char* cond, const char* file, int line) {
  std::fprintf(stderr, "SSV_ASSERT failed: %s at %s:%d\n", cond, file, line);
  std::abort();
}
}  // namespace ssv::detail

#define SSV_ASSERT(cond) \
  ((cond) ? static_cast<void>(0) : ::ssv::detail::assertFail(#cond, __FILE__, __LINE__))
