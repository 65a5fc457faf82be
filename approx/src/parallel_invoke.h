#pragma once
// Internal (not installed): independent steps side by side, on parallelRows' workers.
#include <functional>

namespace ssv::approx::detail {

/// Runs `a` and `b`, side by side when `threads` gives two workers (then as parallelRows' two
/// rows, in the same arena rules), else `a` then `b`. Each must write only state it owns; the
/// first exception is rethrown to the caller.
void parallelInvoke(int threads, const std::function<void()>& a, const std::function<void()>& b);

/// Whether a task may run in the background of the calling thread's arena within `threads`:
/// two workers or more asked for, and the arena has no more workers than that.
bool mayRunBeside(int threads);

}  // namespace ssv::approx::detail
