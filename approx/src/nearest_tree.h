#pragma once
// Internal (not installed): exact nearest-point queries over a fixed point set with a warm
// start, for the inner loop of the fit's objective (fit.cpp), where the same stratified sample
// point moves only a little from one objective evaluation to the next.
//
// The squared distance is computed exactly as nanoflann's L2_Simple_Adaptor does it
// (((qx−px)² + (qy−py)²) + (qz−pz)², in double), and the search returns the minimum of those
// values over all points: a node is skipped only when the squared distance from the query to
// its box, computed the same way from the clamped coordinate gaps, is ≥ the best so far. Since
// rounding is monotonic, that box bound is ≤ the computed squared distance of every point in
// the box, so nothing that could lower the minimum is skipped. The returned value therefore
// does not depend on the tree's shape, the traversal order or the hint; only the index of an
// equidistant point may differ (callers use the index only as the next query's hint).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "ssv/geometry/types.h"

namespace ssv::approx::detail {

class NearestTree {
 public:
  NearestTree() = default;
  explicit NearestTree(const std::vector<Vec3>& points) {
    const int n = int(points.size());
    if (n == 0) return;
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[std::size_t(i)] = i;
    nodes_.reserve(std::size_t(2 * (n / kLeaf + 1)));
    build(points, order, 0, n);
    x_.resize(std::size_t(n));
    y_.resize(std::size_t(n));
    z_.resize(std::size_t(n));
    for (int s = 0; s < n; ++s) {
      const Vec3& p = points[std::size_t(order[std::size_t(s)])];
      x_[std::size_t(s)] = p.x();
      y_[std::size_t(s)] = p.y();
      z_[std::size_t(s)] = p.z();
    }
  }

  bool empty() const { return x_.empty(); }
  int size() const { return int(x_.size()); }

  /// Minimum squared distance from q to the points (+inf when empty). `*slot` (in/out): on
  /// entry a slot (≥ 0, from an earlier query) whose point seeds the bound, or −1; on exit the
  /// slot of a nearest point.
  double nearestSquared(const Vec3& q, int* slot) const {
    double best = std::numeric_limits<double>::infinity();
    if (x_.empty()) return best;
    const double qx = q.x(), qy = q.y(), qz = q.z();
    int bestSlot = -1;
    if (*slot >= 0 && *slot < int(x_.size())) {
      bestSlot = *slot;
      best = dist2(qx, qy, qz, bestSlot);
    }
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& nd = nodes_[std::size_t(stack[--top])];
      if (boxDist2(nd, qx, qy, qz) >= best) continue;
      if (nd.count > 0) {
        for (int s = nd.first; s < nd.first + nd.count; ++s) {
          const double d = dist2(qx, qy, qz, s);
          if (d < best) {
            best = d;
            bestSlot = s;
          }
        }
        continue;
      }
      const Node& l = nodes_[std::size_t(nd.left)];
      const Node& r = nodes_[std::size_t(nd.right)];
      const double dl = boxDist2(l, qx, qy, qz), dr = boxDist2(r, qx, qy, qz);
      // Push the farther first so the nearer is visited first.
      if (dl <= dr) {
        if (dr < best) stack[top++] = nd.right;
        if (dl < best) stack[top++] = nd.left;
      } else {
        if (dl < best) stack[top++] = nd.left;
        if (dr < best) stack[top++] = nd.right;
      }
    }
    *slot = bestSlot;
    return best;
  }

 private:
  static constexpr int kLeaf = 16;
  struct Node {
    double lo[3], hi[3];
    int left = -1, right = -1;  // inner: children
    int first = 0, count = 0;   // leaf: slot range (count > 0)
  };

  double dist2(double qx, double qy, double qz, int s) const {
    const double dx = qx - x_[std::size_t(s)];
    const double dy = qy - y_[std::size_t(s)];
    const double dz = qz - z_[std::size_t(s)];
    double r = dx * dx;
    r += dy * dy;
    r += dz * dz;
    return r;
  }
  static double gap(double q, double lo, double hi) {
    if (q < lo) return lo - q;
    if (q > hi) return q - hi;
    return 0.0;
  }
  static double boxDist2(const Node& nd, double qx, double qy, double qz) {
    const double gx = gap(qx, nd.lo[0], nd.hi[0]);
    const double gy = gap(qy, nd.lo[1], nd.hi[1]);
    const double gz = gap(qz, nd.lo[2], nd.hi[2]);
    double r = gx * gx;
    r += gy * gy;
    r += gz * gz;
    return r;
  }

  int build(const std::vector<Vec3>& pts, std::vector<int>& order, int begin, int end) {
    const int self = int(nodes_.size());
    nodes_.push_back({});
    Node nd;
    for (int a = 0; a < 3; ++a) {
      nd.lo[a] = std::numeric_limits<double>::infinity();
      nd.hi[a] = -std::numeric_limits<double>::infinity();
    }
    for (int s = begin; s < end; ++s) {
      const Vec3& p = pts[std::size_t(order[std::size_t(s)])];
      for (int a = 0; a < 3; ++a) {
        nd.lo[a] = std::min(nd.lo[a], p[a]);
        nd.hi[a] = std::max(nd.hi[a], p[a]);
      }
    }
    if (end - begin <= kLeaf) {
      nd.first = begin;
      nd.count = end - begin;
      nodes_[std::size_t(self)] = nd;
      return self;
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (nd.hi[a] - nd.lo[a] > nd.hi[axis] - nd.lo[axis]) axis = a;
    const int mid = begin + (end - begin) / 2;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                     [&](int u, int v) {
                       const double cu = pts[std::size_t(u)][axis], cv = pts[std::size_t(v)][axis];
                       return cu < cv || (cu == cv && u < v);
                     });
    nd.left = build(pts, order, begin, mid);
    nd.right = build(pts, order, mid, end);
    nodes_[std::size_t(self)] = nd;
    return self;
  }

  std::vector<Node> nodes_;
  std::vector<double> x_, y_, z_;  ///< points in tree order
};

}  // namespace ssv::approx::detail
