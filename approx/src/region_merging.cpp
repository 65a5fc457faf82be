#include <algorithm>
#include <queue>
#include <set>
#include <tuple>

#include "region_adjacency.h"
#include "ssv/approx/region_growing.h"
#include "ssv/geometry/assert.h"

namespace ssv::approx {

int mergeRegions(const MedialAxis& ma, double diagonal, const RegionGrowingOptions& options,
                 std::vector<int>& region) {
  SSV_ASSERT(int(region.size()) == ma.size());
  int L = 0;
  for (int r : region) L = std::max(L, r + 1);
  std::vector<std::vector<int>> members(static_cast<std::size_t>(L));
  std::vector<RegionMoments> moments(static_cast<std::size_t>(L));
  for (int p = 0; p < ma.size(); ++p) {
    const int r = region[std::size_t(p)];
    SSV_ASSERT(r >= 0);
    members[std::size_t(r)].push_back(p);
    moments[std::size_t(r)].add(ma.points[std::size_t(p)], ma.radius[std::size_t(p)]);
  }
  std::vector<std::set<int>> adj(static_cast<std::size_t>(L));
  for (int p = 0; p < ma.size(); ++p)
    for (int q : ma.neighbors[std::size_t(p)]) {
      const int a = region[std::size_t(p)], b = region[std::size_t(q)];
      if (a != b) adj[std::size_t(a)].insert(b);
    }

  const double allowance = options.cellAllowance * ma.grid.cellSize;
  const double eps = options.epsilon * diagonal + allowance;
  const double bet = options.beta * diagonal + allowance;
  std::vector<int> version(static_cast<std::size_t>(L), 0);
  std::vector<bool> alive(static_cast<std::size_t>(L), true);
  using Entry = std::tuple<double, int, int, int, int>;  // cost, a, b, version a, version b
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::vector<int> unionPoints;
  auto evaluate = [&](int a, int b) {
    if (a > b) std::swap(a, b);
    RegionMoments m = moments[std::size_t(a)];
    m.add(moments[std::size_t(b)]);
    const double r1 = m.planeRms() / eps;
    const double r3 = m.ballError() / bet;
    if (r1 >= 1.0 || r3 >= 1.0) return;
    unionPoints = members[std::size_t(a)];
    unionPoints.insert(unionPoints.end(), members[std::size_t(b)].begin(),
                       members[std::size_t(b)].end());
    const double r2 = uncoveredFraction(ma, unionPoints, options.rasterCell) / options.alpha;
    if (r2 >= 1.0) return;
    heap.emplace(std::max({r1, r2, r3}), a, b, version[std::size_t(a)], version[std::size_t(b)]);
  };
  for (int a = 0; a < L; ++a)
    for (int b : adj[std::size_t(a)])
      if (a < b) evaluate(a, b);

  while (!heap.empty()) {
    const auto [cost, a, b, va, vb] = heap.top();
    heap.pop();
    (void)cost;
    if (!alive[std::size_t(a)] || !alive[std::size_t(b)] || version[std::size_t(a)] != va ||
        version[std::size_t(b)] != vb)
      continue;
    // Merge b into a (a < b).
    auto& ma_ = members[std::size_t(a)];
    ma_.insert(ma_.end(), members[std::size_t(b)].begin(), members[std::size_t(b)].end());
    members[std::size_t(b)].clear();
    moments[std::size_t(a)].add(moments[std::size_t(b)]);
    alive[std::size_t(b)] = false;
    ++version[std::size_t(a)];
    detail::mergeAdjacency(adj, a, b);
    for (int p : ma_) region[std::size_t(p)] = a;
    for (int c : adj[std::size_t(a)]) evaluate(a, c);
  }

  // Relabel in order of first medial point.
  std::vector<int> relabel(static_cast<std::size_t>(L), -1);
  int count = 0;
  for (int& r : region) {
    if (relabel[std::size_t(r)] < 0) relabel[std::size_t(r)] = count++;
    r = relabel[std::size_t(r)];
  }
  return count;
}

}  // namespace ssv::approx
