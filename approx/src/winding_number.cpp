#include "ssv/approx/winding_number.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <utility>

#include "half_edges.h"
#include "ssv/geometry/assert.h"

namespace ssv::approx {

namespace {

constexpr double kInvFourPi = 0.25 / 3.14159265358979323846;
constexpr int kLeafSize = 8;

}  // namespace

double triangleSolidAngle(const Vec3& a0, const Vec3& b0, const Vec3& c0, const Vec3& q) {
  const Vec3 a = a0 - q, b = b0 - q, c = c0 - q;
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double det = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
  if (det == 0.0 && den == 0.0) return 0.0;  // q on the triangle's plane and edge: no angle
  return 2.0 * std::atan2(det, den);
}

namespace {

/// Nodes of FastWindingNumber's tree over n triangles: a range of more than kLeafSize is split
/// at n/2 into two subtrees, so the count depends on n only. Memoised in `memo` (a handful of
/// sizes per level).
int windingTreeNodeCount(int n, std::map<int, int>& memo) {
  if (n <= kLeafSize) return 1;
  const auto it = memo.find(n);
  if (it != memo.end()) return it->second;
  const int count = 1 + windingTreeNodeCount(n / 2, memo) + windingTreeNodeCount(n - n / 2, memo);
  memo.emplace(n, count);
  return count;
}

/// Ranges at least this long build their two subtrees as two parallel tasks.
constexpr int kWindingParallelRange = 16384;

}  // namespace

/// The state of one build: the triangles' centroids (permuted with tris_), the partitions'
/// permutation (a node uses its own range only) and the subtree node counts.
struct FastWindingNumber::BuildState {
  std::vector<Vec3> centroids;
  std::vector<int> order;
  std::map<int, int> nodeCounts;  ///< subtree node count per range length > kLeafSize
};

FastWindingNumber::FastWindingNumber(const TriangleMesh& mesh, double beta) : beta_(beta) {
  SSV_ASSERT(beta > 0.0);
  const int T = mesh.numTriangles();
  tris_.reserve(std::size_t(T));
  BuildState state;
  state.centroids.reserve(std::size_t(T));
  for (int t = 0; t < T; ++t) {
    const auto& f = mesh.triangles[std::size_t(t)];
    const Tri tri{mesh.vertices[std::size_t(f[0])], mesh.vertices[std::size_t(f[1])],
                  mesh.vertices[std::size_t(f[2])]};
    if (!(tri.a.allFinite() && tri.b.allFinite() && tri.c.allFinite())) continue;
    if ((tri.b - tri.a).cross(tri.c - tri.a).squaredNorm() == 0.0) continue;  // no solid angle
    tris_.push_back(tri);
    state.centroids.push_back((tri.a + tri.b + tri.c) / 3.0);
  }
  if (tris_.empty()) return;
  const int n = int(tris_.size());
  state.order.resize(std::size_t(n));
  nodes_.resize(std::size_t(windingTreeNodeCount(n, state.nodeCounts)));
  build(0, 0, n, state);
}

// Node `id` (its subtree's nodes in pre-order from id: the left subtree from id + 1, the right
// after it) over [begin, end): its moments, then for more than kLeafSize triangles a median
// split along the longest axis of the centroids' box (ties by the position in the range, so the
// tree is deterministic) and the two subtrees, in parallel for long ranges (disjoint ranges
// and node ids: the same tree for any thread count).
void FastWindingNumber::build(int id, int begin, int end, BuildState& state) {
  std::vector<Vec3>& centroids = state.centroids;
  Vec3 sumAc = Vec3::Zero(), areaNormal = Vec3::Zero();
  double area = 0.0;
  Aabb box;
  for (int t = begin; t < end; ++t) {
    const Tri& tri = tris_[std::size_t(t)];
    const Vec3 n2 = (tri.b - tri.a).cross(tri.c - tri.a);
    const double a = 0.5 * n2.norm();
    areaNormal += 0.5 * n2;
    sumAc += a * centroids[std::size_t(t)];
    area += a;
    box.extend(centroids[std::size_t(t)]);
  }
  const Vec3 center = area > 0.0 ? Vec3(sumAc / area) : box.center();
  double r2 = 0.0;
  // second = Σ (½ cross) (centroid − center)ᵀ, accumulated entrywise in registers (column j, row
  // i: s[i + 3j], the same products and sums as the matrix expression).
  double s[9] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int t = begin; t < end; ++t) {
    const Tri& tri = tris_[std::size_t(t)];
    const Vec3 n = 0.5 * (tri.b - tri.a).cross(tri.c - tri.a);
    const Vec3 dc = centroids[std::size_t(t)] - center;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) s[i + 3 * j] += n[i] * dc[j];
    r2 = std::max({r2, (tri.a - center).squaredNorm(), (tri.b - center).squaredNorm(),
                   (tri.c - center).squaredNorm()});
  }
  Mat3 second;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) second(i, j) = s[i + 3 * j];
  Node& node = nodes_[std::size_t(id)];
  const double radius = std::sqrt(r2);
  node =
      Node{center, beta_ * beta_ * radius * radius, begin, end, -1, -1, second.trace(), areaNormal,
           second};
  if (end - begin <= kLeafSize) return;
  int axis = 0;
  box.extent().maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  int* order = state.order.data();
  std::iota(order + begin, order + end, begin);
  std::nth_element(order + begin, order + mid, order + end, [&](int x, int y) {
    const double cx = centroids[std::size_t(x)][axis], cy = centroids[std::size_t(y)][axis];
    return cx < cy || (cx == cy && x < y);
  });
  // Apply the permutation in place, cycle by cycle (order[k]: the position whose triangle
  // moves to k; a placed position is marked ~source).
  for (int k = begin; k < end; ++k) {
    if (order[k] < 0) continue;
    const Tri firstTri = tris_[std::size_t(k)];
    const Vec3 firstCentroid = centroids[std::size_t(k)];
    for (int dst = k;;) {
      const int src = order[dst];
      order[dst] = ~src;
      if (src == k) {
        tris_[std::size_t(dst)] = firstTri;
        centroids[std::size_t(dst)] = firstCentroid;
        break;
      }
      tris_[std::size_t(dst)] = tris_[std::size_t(src)];
      centroids[std::size_t(dst)] = centroids[std::size_t(src)];
      dst = src;
    }
  }
  const int left = id + 1;
  // Every subtree size was counted before the build (read only here, from parallel tasks).
  const int right = left + (mid - begin <= kLeafSize ? 1 : state.nodeCounts.at(mid - begin));
  node.left = left;
  node.right = right;
  if (end - begin >= kWindingParallelRange) {
    tbb::parallel_invoke([&] { build(left, begin, mid, state); },
                         [&] { build(right, mid, end, state); });
  } else {
    build(left, begin, mid, state);
    build(right, mid, end, state);
  }
}

double FastWindingNumber::at(const Vec3& q) const {
  if (nodes_.empty() || !q.allFinite()) return 0.0;
  double sum = 0.0;  // in units of 4π
  std::array<int, 128> stack;
  int top = 0;
  stack[std::size_t(top++)] = 0;
  while (top > 0) {
    const Node& n = nodes_[std::size_t(stack[std::size_t(--top)])];
    const Vec3 d = n.center - q;
    const double dist2 = d.squaredNorm();
    if (dist2 > n.farRadius2) {
      // Σ a_t n_t · ∇G(c_t − q), ∇G(x) = x / 4π|x|³, Taylor-expanded about the node centre:
      // N·∇G(d) + Σ_ij C_ij ∂_j∇_iG(d), the Hessian being (I − 3 d̂d̂ᵀ) / 4π|d|³.
      const double inv3 = 1.0 / (dist2 * std::sqrt(dist2));
      const double hess = n.trace - 3.0 * d.dot(n.second * d) / dist2;
      sum += kInvFourPi * inv3 * (n.areaNormal.dot(d) + hess);
    } else if (n.left < 0) {
      for (int t = n.begin; t < n.end; ++t) {
        const Tri& tri = tris_[std::size_t(t)];
        sum += kInvFourPi * triangleSolidAngle(tri.a, tri.b, tri.c, q);
      }
    } else {
      SSV_ASSERT(top + 2 <= int(stack.size()));
      stack[std::size_t(top++)] = n.right;
      stack[std::size_t(top++)] = n.left;
    }
  }
  return sum;
}

double FastWindingNumber::exact(const Vec3& q) const {
  if (!q.allFinite()) return 0.0;
  double sum = 0.0;
  for (const Tri& tri : tris_) sum += triangleSolidAngle(tri.a, tri.b, tri.c, q);
  return kInvFourPi * sum;
}

bool isClosedConsistent(const TriangleMesh& mesh) {
  for (const auto& f : mesh.triangles)
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) return false;
  // Half-edges grouped by undirected edge (sortedHalfEdges' canonical order): closed and
  // consistent when every group is one traversal in each direction.
  const std::vector<detail::HalfEdge> he = detail::sortedHalfEdges(mesh);
  for (std::size_t i = 0; i < he.size(); i += 2) {
    if (i + 1 >= he.size() || he[i + 1].lo != he[i].lo || he[i + 1].hi != he[i].hi ||
        he[i + 1].forward == he[i].forward)
      return false;
    if (i + 2 < he.size() && he[i + 2].lo == he[i].lo && he[i + 2].hi == he[i].hi) return false;
  }
  return true;
}

}  // namespace ssv::approx
