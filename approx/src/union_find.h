#pragma once
// Union-find roots over a parent array (path halving), shared by the approximation's sources.
#include <cstddef>
#include <vector>

namespace ssv::approx {

/// The root of `x` in the forest `parent` (parent[r] == r at a root); halves the path on the way.
inline int findRoot(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}

}  // namespace ssv::approx
