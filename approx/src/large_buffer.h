#pragma once
// Internal (not installed): storage for the pipeline's grid-sized buffers (megabytes, filled
// right after they are allocated) backed by transparent huge pages where the system has them:
// one page fault per 2 MiB instead of one per 4 KiB. The contents are those of a plain vector.
#include <cstddef>
#include <vector>

namespace ssv::approx::detail {

/// Asks the kernel to back the whole 2 MiB pages inside [p, p + bytes) with transparent huge
/// pages (Linux madvise(MADV_HUGEPAGE); nothing elsewhere, for small ranges, or when the kernel
/// declines). Advice only: call it before the memory is first written.
void adviseHugePages(const void* p, std::size_t bytes);

/// `n` copies of `value`, the storage advised for huge pages before it is filled.
template <typename T>
std::vector<T> largeVector(std::size_t n, const T& value = T()) {
  std::vector<T> v;
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
  v.assign(n, value);
  return v;
}

}  // namespace ssv::approx::detail
