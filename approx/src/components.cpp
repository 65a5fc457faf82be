// Connected components of a triangle mesh through shared edges, and label compaction.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "half_edges.h"
#include "ssv/approx/approximate.h"
#include "ssv/geometry/assert.h"
#include "union_find.h"

namespace ssv::approx {

std::vector<int> connectedComponents(const TriangleMesh& mesh, int* count) {
  const int n = mesh.numTriangles();
  // Half-edges sorted by (min, max, triangle) (sortedHalfEdges: a counting sort): triangles
  // sharing an edge are adjacent in the list; degenerate edges (min = max) join nothing.
  const std::vector<detail::HalfEdge> edges = detail::sortedHalfEdges(mesh);
  std::vector<int> parent(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) parent[static_cast<std::size_t>(t)] = t;
  for (std::size_t i = 1; i < edges.size(); ++i) {
    const detail::HalfEdge &e = edges[i], &prev = edges[i - 1];
    if (e.lo != e.hi && e.lo == prev.lo && e.hi == prev.hi) {
      const int ra = findRoot(parent, e.tri);
      const int rb = findRoot(parent, prev.tri);
      if (ra != rb) parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
  }
  std::vector<int> labels(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) labels[static_cast<std::size_t>(t)] = findRoot(parent, t);
  const int c = compactLabels(labels);
  if (count) *count = c;
  return labels;
}

int compactLabels(std::vector<int>& labels) {
  // Labels may be arbitrary non-negative ints (user files).
  int most = -1;
  for (int l : labels) {
    SSV_ASSERT(l >= 0);
    most = std::max(most, l);
  }
  // Ids in order of first appearance: through a table indexed by label when the labels are
  // small (the pipeline's are below the triangle count), else through the sorted labels.
  if (std::size_t(most) <= 4 * labels.size() + 1024) {
    std::vector<int> id(std::size_t(most) + 1, -1);
    int next = 0;
    for (int& l : labels) {
      int& k = id[std::size_t(l)];
      if (k < 0) k = next++;
      l = k;
    }
    return next;
  }
  std::vector<int> sorted = labels;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  std::vector<int> id(sorted.size(), -1);
  int next = 0;
  for (int& l : labels) {
    const auto k = static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), l) -
                                            sorted.begin());
    if (id[k] < 0) id[k] = next++;
    l = id[k];
  }
  return next;
}

}  // namespace ssv::approx
