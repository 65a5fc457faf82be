#pragma once
// Internal (not installed): the region adjacency sets shared by the medial-axis region merging
// (region_merging.cpp) and the surface merging by fitted error (medial_segmentation.cpp).
#include <cstddef>
#include <set>
#include <vector>

namespace ssv::approx::detail {

/// After region `b` merged into `a`: b's neighbours become a's, and b has none.
inline void mergeAdjacency(std::vector<std::set<int>>& adj, int a, int b) {
  for (int x : adj[std::size_t(b)]) {
    adj[std::size_t(x)].erase(b);
    if (x != a) {
      adj[std::size_t(x)].insert(a);
      adj[std::size_t(a)].insert(x);
    }
  }
  adj[std::size_t(b)].clear();
  adj[std::size_t(a)].erase(b);
}

}  // namespace ssv::approx::detail
