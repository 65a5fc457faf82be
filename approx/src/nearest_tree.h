#pragma once
// Internal (not installed): exact nearest-point queries over a fixed point set with a warm
// start, for the inner loop of the fit's objective (fit.cpp), where the same stratified sample
// point moves only a little from one objective evaluation to the next.
//
// The squared distance is computed exactly as nanoflann's L2_Simple_Adaptor does it
// (((qx−px)² + (qy−py)²) + (qz−pz)², in double, no fused operations), and the search returns
// the minimum of those values over all points: a subtree is skipped only when the squared
// distance from the query to its box, computed the same way from the clamped coordinate gaps,
// is ≥ the best so far. Since rounding is monotonic, that box bound is ≤ the computed squared
// distance of every point in the box, so nothing that could lower the minimum is skipped. The
// returned value therefore does not depend on the tree's shape, the traversal order or the
// hint; only the index of an equidistant point may differ (callers use the index only as the
// next query's hint).
//
// Layout: a binary tree whose nodes hold the boxes of both children (structure of arrays, so
// one SSE2 step bounds both), leaves of ≤ 48 (SSE2) or 96 (AVX2) points stored as coordinate arrays
// padded to a multiple of four with +∞ (their distance is +∞ and never the minimum), so a leaf is
// scanned two (SSE2) or four (AVX2, where the CPU has it: the same IEEE operations per point,
// hence the same bits) points at a time. A set of at most 64 leaves (the fit's thousand
// vertices make about 16) is queried flat: the squared distances to all leaf boxes four at a
// time, the hint's leaf first, then every leaf whose box is nearer than the best so far; larger
// sets walk the tree from the hint's cell.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "ssv/geometry/assert.h"
#include "ssv/geometry/types.h"

namespace ssv::approx::detail {

class NearestTree {
 public:
  NearestTree() = default;
  /// `allowAvx2` = false keeps to the SSE2 scan (tests compare both).
  explicit NearestTree(const std::vector<Vec3>& points, bool allowAvx2 = true) {
#if defined(__x86_64__)
    avx2_ = allowAvx2 && hasAvx2();
#else
    (void)allowAvx2;
#endif
    const int n = int(points.size());
    count_ = n;
    if (n == 0) return;
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[std::size_t(i)] = i;
    leaf_ = avx2_ ? 96 : 48;
    nodes_.reserve(std::size_t(n / leaf_ + 2));
    nodes_.push_back(emptyNode());
    Box cell;
    for (int a = 0; a < 3; ++a) {
      cell.lo[a] = -std::numeric_limits<double>::infinity();
      cell.hi[a] = std::numeric_limits<double>::infinity();
    }
    cells_.push_back({cell, -1});
    if (n <= leaf_) {
      setChild(nodes_[0], 0, boxOf(points, order, 0, n), makeLeaf(points, order, 0, n, 0));
    } else {
      build(points, order, 0, n, 0);
    }
    flat_ = int(leafFirst_.size()) <= kMaxFlatLeaves;
    for (int a = 0; a < 3; ++a)  // padding boxes: empty, at +inf distance
      while (leafLo_[a].size() % 4 != 0) {
        leafLo_[a].push_back(std::numeric_limits<double>::infinity());
        leafHi_[a].push_back(-std::numeric_limits<double>::infinity());
      }
  }

  bool empty() const { return count_ == 0; }
  int size() const { return count_; }
  /// The point stored in `slot` (a slot nearestSquared returned; padding slots are +∞).
  Vec3 slotPoint(int slot) const {
    SSV_ASSERT(slot >= 0 && slot < int(x_.size()));
    return Vec3(x_[std::size_t(slot)], y_[std::size_t(slot)], z_[std::size_t(slot)]);
  }

  /// Minimum squared distance from q to the points (+inf when empty). `*slot` (in/out): on
  /// entry a slot (≥ 0, from an earlier query) whose point seeds the bound, or −1; on exit the
  /// slot of a nearest point.
  double nearestSquared(const Vec3& q, int* slot) const {
    double best = std::numeric_limits<double>::infinity();
    if (count_ == 0) return best;
    if (flat_) return nearestFlat(q, slot);
    const double qx = q.x(), qy = q.y(), qz = q.z();
    int bestSlot = -1;
    std::int32_t ref = 0;  // where the search starts: the root, or with a hint, see below
    if (*slot >= 0 && *slot < int(x_.size())) {
      bestSlot = *slot;
      best = dist2(qx, qy, qz, bestSlot);
      // Start at the lowest ancestor of the hint's leaf whose cell (the region its splits
      // bound) holds the ball of radius √best around q with room to spare: every point outside
      // it is farther than √best, so its computed squared distance exceeds best.
      const double t = best * (1.0 + 1e-9);
      std::int32_t a = nodeOfSlot_[std::size_t(bestSlot)];
      while (a > 0) {
        const Box& c = cells_[std::size_t(a)].cell;
        const double gl[3] = {qx - c.lo[0], qy - c.lo[1], qz - c.lo[2]};
        const double gh[3] = {c.hi[0] - qx, c.hi[1] - qy, c.hi[2] - qz};
        bool inside = true;
        for (int k = 0; k < 3; ++k)
          inside = inside && gl[k] > 0.0 && gl[k] * gl[k] > t && gh[k] > 0.0 && gh[k] * gh[k] > t;
        if (inside) break;
        a = cells_[std::size_t(a)].parent;
      }
      ref = std::max<std::int32_t>(a, 0);
    }
#if defined(__SSE2__)
    const __m128d vx = _mm_set1_pd(qx), vy = _mm_set1_pd(qy), vz = _mm_set1_pd(qz);
#endif
    struct Entry {
      std::int32_t ref;
      double d2;
    };
    Entry stack[64];
    int top = 0;
    for (;;) {
      if (ref >= 0) {
        const Node& nd = nodes_[std::size_t(ref)];
        double d[2];
#if defined(__SSE2__)
        {
          const __m128d zero = _mm_setzero_pd();
          auto gap = [zero](const double* lo, const double* hi, __m128d v) {
            return _mm_max_pd(
                _mm_max_pd(_mm_sub_pd(_mm_loadu_pd(lo), v), _mm_sub_pd(v, _mm_loadu_pd(hi))), zero);
          };
          const __m128d gx = gap(nd.lo[0], nd.hi[0], vx);
          const __m128d gy = gap(nd.lo[1], nd.hi[1], vy);
          const __m128d gz = gap(nd.lo[2], nd.hi[2], vz);
          __m128d r = _mm_mul_pd(gx, gx);
          r = _mm_add_pd(r, _mm_mul_pd(gy, gy));
          r = _mm_add_pd(r, _mm_mul_pd(gz, gz));
          _mm_storeu_pd(d, r);
        }
#else
        for (int k = 0; k < 2; ++k) {
          const double gx = std::max(std::max(nd.lo[0][k] - qx, qx - nd.hi[0][k]), 0.0);
          const double gy = std::max(std::max(nd.lo[1][k] - qy, qy - nd.hi[1][k]), 0.0);
          const double gz = std::max(std::max(nd.lo[2][k] - qz, qz - nd.hi[2][k]), 0.0);
          double r = gx * gx;
          r += gy * gy;
          r += gz * gz;
          d[k] = r;
        }
#endif
        // Visit the nearer child next, keep the farther one for later.
        const int nearK = d[1] < d[0] ? 1 : 0;
        const double dn = d[nearK], df = d[1 - nearK];
        if (dn < best) {
          if (df < best) stack[top++] = {nd.child[1 - nearK], df};
          ref = nd.child[nearK];
          continue;
        }
      } else {
        const std::int32_t code = ~ref;
        scanLeaf(code >> kCountBits, code & ((1 << kCountBits) - 1), qx, qy, qz, &best, &bestSlot);
      }
      // Next: the most recently deferred subtree that can still hold a nearer point.
      for (;;) {
        if (top == 0) {
          *slot = bestSlot;
          return best;
        }
        const Entry e = stack[--top];
        if (e.d2 < best) {
          ref = e.ref;
          break;
        }
      }
    }
  }

 private:
  // Few leaves: the squared distances to all leaf boxes at once (the same expressions as the
  // tree's box bounds), the hint's leaf (or the nearest box) scanned first, then every leaf
  // whose box is nearer than the best so far.
  double nearestFlat(const Vec3& q, int* slot) const {
    const double qx = q.x(), qy = q.y(), qz = q.z();
    const int L = int(leafFirst_.size());
    double bd[kMaxFlatLeaves + 4];
    leafBoxDistances(qx, qy, qz, bd);
    double best = std::numeric_limits<double>::infinity();
    int bestSlot = -1, first = 0;
    if (*slot >= 0 && *slot < int(x_.size())) {
      bestSlot = *slot;
      best = dist2(qx, qy, qz, bestSlot);
      first = leafOfSlot_[std::size_t(bestSlot)];
    } else {
      for (int l = 1; l < L; ++l)
        if (bd[l] < bd[first]) first = l;
    }
    scanLeaf(leafFirst_[std::size_t(first)], leafCount_[std::size_t(first)], qx, qy, qz, &best,
             &bestSlot);
    for (int l = 0; l < L; ++l)
      if (l != first && bd[l] < best)
        scanLeaf(leafFirst_[std::size_t(l)], leafCount_[std::size_t(l)], qx, qy, qz, &best,
                 &bestSlot);
    *slot = bestSlot;
    return best;
  }

  void leafBoxDistances(double qx, double qy, double qz, double* bd) const {
    const int Lp = int(leafLo_[0].size());
#if defined(__x86_64__)
    if (avx2_) {
      boxDistancesAvx2(leafLo_[0].data(), leafLo_[1].data(), leafLo_[2].data(), leafHi_[0].data(),
                       leafHi_[1].data(), leafHi_[2].data(), Lp, qx, qy, qz, bd);
      return;
    }
#endif
    for (int l = 0; l < Lp; ++l) {
      const std::size_t i = std::size_t(l);
      const double gx = std::max(std::max(leafLo_[0][i] - qx, qx - leafHi_[0][i]), 0.0);
      const double gy = std::max(std::max(leafLo_[1][i] - qy, qy - leafHi_[1][i]), 0.0);
      const double gz = std::max(std::max(leafLo_[2][i] - qz, qz - leafHi_[2][i]), 0.0);
      double r = gx * gx;
      r += gy * gy;
      r += gz * gz;
      bd[l] = r;
    }
  }

  // Scans the leaf of `cnt` points from slot `first`: where one is nearer than *best, lowers
  // *best to its squared distance and sets *bestSlot to the first such point.
  void scanLeaf(int first, int cnt, double qx, double qy, double qz, double* best,
                int* bestSlot) const {
    const double *x = &x_[std::size_t(first)], *y = &y_[std::size_t(first)],
                 *z = &z_[std::size_t(first)];
#if defined(__x86_64__)
    if (avx2_) {
      const double m = leafMinAvx2(x, y, z, cnt, qx, qy, qz, *best);
      if (m < *best) {
        *best = m;
        *bestSlot = first + leafFindAvx2(x, y, z, cnt, qx, qy, qz, m);
      }
      return;
    }
#endif
    double m = *best;
#if defined(__SSE2__)
    const __m128d vx = _mm_set1_pd(qx), vy = _mm_set1_pd(qy), vz = _mm_set1_pd(qz);
    __m128d vm = _mm_set1_pd(m);
    for (int s = 0; s < cnt; s += 2) {
      const __m128d dx = _mm_sub_pd(vx, _mm_loadu_pd(x + s));
      const __m128d dy = _mm_sub_pd(vy, _mm_loadu_pd(y + s));
      const __m128d dz = _mm_sub_pd(vz, _mm_loadu_pd(z + s));
      __m128d r = _mm_mul_pd(dx, dx);
      r = _mm_add_pd(r, _mm_mul_pd(dy, dy));
      r = _mm_add_pd(r, _mm_mul_pd(dz, dz));
      vm = _mm_min_pd(vm, r);
    }
    double mm[2];
    _mm_storeu_pd(mm, vm);
    m = std::min(mm[0], mm[1]);
#else
    for (int s = first; s < first + cnt; ++s) m = std::min(m, dist2(qx, qy, qz, s));
#endif
    if (m < *best) {
      *best = m;
      for (int s = first; s < first + cnt; ++s)
        if (dist2(qx, qy, qz, s) == m) {
          *bestSlot = s;
          break;
        }
    }
  }

#if defined(__x86_64__)
  static bool hasAvx2() {
    static const bool has = __builtin_cpu_supports("avx2");
    return has;
  }
  // Squared distances of the points s … s+3 to (vx, vy, vz), the SSE2 scan's IEEE operations
  // four at a time (so the same bits).
  __attribute__((target("avx2"), always_inline)) static inline __m256d squared4(
      const double* x, const double* y, const double* z, int s, __m256d vx, __m256d vy,
      __m256d vz) {
    const __m256d dx = _mm256_sub_pd(vx, _mm256_loadu_pd(x + s));
    const __m256d dy = _mm256_sub_pd(vy, _mm256_loadu_pd(y + s));
    const __m256d dz = _mm256_sub_pd(vz, _mm256_loadu_pd(z + s));
    __m256d r = _mm256_mul_pd(dx, dx);
    r = _mm256_add_pd(r, _mm256_mul_pd(dy, dy));
    return _mm256_add_pd(r, _mm256_mul_pd(dz, dz));
  }
  // min(best, the `cnt` points' squared distances to q).
  __attribute__((target("avx2"))) static double leafMinAvx2(const double* x, const double* y,
                                                            const double* z, int cnt, double qx,
                                                            double qy, double qz, double best) {
    const __m256d vx = _mm256_set1_pd(qx), vy = _mm256_set1_pd(qy), vz = _mm256_set1_pd(qz);
    __m256d vm = _mm256_set1_pd(best);
    for (int s = 0; s < cnt; s += 4) vm = _mm256_min_pd(vm, squared4(x, y, z, s, vx, vy, vz));
    double mm[4];
    _mm256_storeu_pd(mm, vm);
    return std::min(std::min(mm[0], mm[1]), std::min(mm[2], mm[3]));
  }
  // Squared distances from q to `count` boxes (a multiple of four), four at a time.
  __attribute__((target("avx2"))) static void boxDistancesAvx2(const double* lx, const double* ly,
                                                               const double* lz, const double* hx,
                                                               const double* hy, const double* hz,
                                                               int count, double qx, double qy,
                                                               double qz, double* out) {
    const __m256d vx = _mm256_set1_pd(qx), vy = _mm256_set1_pd(qy), vz = _mm256_set1_pd(qz);
    const __m256d zero = _mm256_setzero_pd();
    for (int l = 0; l < count; l += 4) {
      const __m256d gx = _mm256_max_pd(_mm256_max_pd(_mm256_sub_pd(_mm256_loadu_pd(lx + l), vx),
                                                     _mm256_sub_pd(vx, _mm256_loadu_pd(hx + l))),
                                       zero);
      const __m256d gy = _mm256_max_pd(_mm256_max_pd(_mm256_sub_pd(_mm256_loadu_pd(ly + l), vy),
                                                     _mm256_sub_pd(vy, _mm256_loadu_pd(hy + l))),
                                       zero);
      const __m256d gz = _mm256_max_pd(_mm256_max_pd(_mm256_sub_pd(_mm256_loadu_pd(lz + l), vz),
                                                     _mm256_sub_pd(vz, _mm256_loadu_pd(hz + l))),
                                       zero);
      __m256d r = _mm256_mul_pd(gx, gx);
      r = _mm256_add_pd(r, _mm256_mul_pd(gy, gy));
      r = _mm256_add_pd(r, _mm256_mul_pd(gz, gz));
      _mm256_storeu_pd(out + l, r);
    }
  }
  // The first of the `cnt` points whose squared distance is `m` (one exists).
  __attribute__((target("avx2"))) static int leafFindAvx2(const double* x, const double* y,
                                                          const double* z, int cnt, double qx,
                                                          double qy, double qz, double m) {
    const __m256d vx = _mm256_set1_pd(qx), vy = _mm256_set1_pd(qy), vz = _mm256_set1_pd(qz);
    const __m256d vm = _mm256_set1_pd(m);
    for (int s = 0; s < cnt; s += 4) {
      const __m256d r = squared4(x, y, z, s, vx, vy, vz);
      if (const int hit = _mm256_movemask_pd(_mm256_cmp_pd(r, vm, _CMP_EQ_OQ)))
        return s + __builtin_ctz(unsigned(hit));
    }
    SSV_ASSERT(false);
    return 0;
  }
#endif
  static constexpr int kCountBits = 7;  // a leaf reference packs (first slot, count)
  struct Box {
    double lo[3], hi[3];
  };
  /// Boxes of the two children (structure of arrays) and their references: ≥ 0 a node, < 0 a
  /// leaf ~(first << kCountBits | count) over the padded point arrays.
  struct Node {
    double lo[3][2];
    double hi[3][2];
    std::int32_t child[2];
  };

  static Node emptyNode() {
    Node nd;
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 2; ++k) {
        nd.lo[a][k] = std::numeric_limits<double>::infinity();
        nd.hi[a][k] = -std::numeric_limits<double>::infinity();
      }
    nd.child[0] = nd.child[1] = ~std::int32_t(0);  // an empty leaf (never visited)
    return nd;
  }
  static void setChild(Node& nd, int k, const Box& b, std::int32_t ref) {
    for (int a = 0; a < 3; ++a) {
      nd.lo[a][k] = b.lo[a];
      nd.hi[a][k] = b.hi[a];
    }
    nd.child[k] = ref;
  }

  double dist2(double qx, double qy, double qz, int s) const {
    const double dx = qx - x_[std::size_t(s)];
    const double dy = qy - y_[std::size_t(s)];
    const double dz = qz - z_[std::size_t(s)];
    double r = dx * dx;
    r += dy * dy;
    r += dz * dz;
    return r;
  }

  static Box boxOf(const std::vector<Vec3>& pts, const std::vector<int>& order, int begin,
                   int end) {
    Box b;
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = std::numeric_limits<double>::infinity();
      b.hi[a] = -std::numeric_limits<double>::infinity();
    }
    for (int s = begin; s < end; ++s) {
      const Vec3& p = pts[std::size_t(order[std::size_t(s)])];
      for (int a = 0; a < 3; ++a) {
        b.lo[a] = std::min(b.lo[a], p[a]);
        b.hi[a] = std::max(b.hi[a], p[a]);
      }
    }
    return b;
  }

  // Appends the points order[begin, end) as one leaf (padded to an even count); its reference.
  std::int32_t makeLeaf(const std::vector<Vec3>& pts, const std::vector<int>& order, int begin,
                        int end, int node) {
    const int first = int(x_.size());
    const Box lb = boxOf(pts, order, begin, end);
    for (int a = 0; a < 3; ++a) {
      leafLo_[a].push_back(lb.lo[a]);
      leafHi_[a].push_back(lb.hi[a]);
    }
    const int leaf = int(leafFirst_.size());
    leafFirst_.push_back(first);
    leafCount_.push_back(end - begin);
    for (int s = begin; s < end; ++s) {
      const Vec3& p = pts[std::size_t(order[std::size_t(s)])];
      x_.push_back(p.x());
      y_.push_back(p.y());
      z_.push_back(p.z());
      nodeOfSlot_.push_back(node);
      leafOfSlot_.push_back(leaf);
    }
    for (int pad = end - begin; pad % 4 != 0; ++pad) {
      x_.push_back(std::numeric_limits<double>::infinity());
      y_.push_back(std::numeric_limits<double>::infinity());
      z_.push_back(std::numeric_limits<double>::infinity());
      nodeOfSlot_.push_back(node);
      leafOfSlot_.push_back(leaf);
    }
    SSV_ASSERT(first < (1 << (30 - kCountBits)));
    SSV_ASSERT(end - begin < (1 << kCountBits));
    return ~std::int32_t((first << kCountBits) | (end - begin));
  }

  // Fills node `self` with the two halves of order[begin, end) (end − begin > leaf_).
  void build(const std::vector<Vec3>& pts, std::vector<int>& order, int begin, int end, int self) {
    const Box b = boxOf(pts, order, begin, end);
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (b.hi[a] - b.lo[a] > b.hi[axis] - b.lo[axis]) axis = a;
    const int mid = begin + (end - begin) / 2;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                     [&](int u, int v) {
                       const double cu = pts[std::size_t(u)][axis], cv = pts[std::size_t(v)][axis];
                       return cu < cv || (cu == cv && u < v);
                     });
    // Left points have coordinate ≤ split, right ones ≥ split (the median goes right).
    const double split = pts[std::size_t(order[std::size_t(mid)])][axis];
    const int range[2][2] = {{begin, mid}, {mid, end}};
    for (int k = 0; k < 2; ++k) {
      const int b0 = range[k][0], b1 = range[k][1];
      const Box cb = boxOf(pts, order, b0, b1);
      if (b1 - b0 <= leaf_) {
        setChild(nodes_[std::size_t(self)], k, cb, makeLeaf(pts, order, b0, b1, self));
      } else {
        const int child = int(nodes_.size());
        nodes_.push_back(emptyNode());
        Box cell = cells_[std::size_t(self)].cell;
        (k == 0 ? cell.hi : cell.lo)[axis] = split;
        cells_.push_back({cell, self});
        setChild(nodes_[std::size_t(self)], k, cb, std::int32_t(child));
        build(pts, order, b0, b1, child);
      }
    }
  }

  struct Cell {
    Box cell;    ///< the node's region: the half-spaces of its ancestors' splits
    int parent;  ///< −1 for the root
  };
  int count_ = 0;
  bool avx2_ = false;  ///< scan leaves with AVX2
  // Points per leaf, 96 with AVX2 and 48 without: the traversal, not the leaf scan, is the cost, so
  // leaves are large (the distances are the same for any size; docs/results.md, "Implementation
  // measurements").
  int leaf_ = 48;
  std::vector<Node> nodes_;        ///< nodes_[0] is the root
  std::vector<Cell> cells_;        ///< per node
  std::vector<int> nodeOfSlot_;    ///< per point slot: the node holding its leaf
  std::vector<double> x_, y_, z_;  ///< leaf points in tree order, each leaf padded to even size
  // The leaves in tree order: first slot, point count, boxes (structure of arrays, padded to a
  // multiple of four with empty boxes); per slot its leaf. With at most kMaxFlatLeaves leaves
  // the queries scan the boxes instead of walking the tree (flat_).
  static constexpr int kMaxFlatLeaves = 64;
  bool flat_ = false;
  std::vector<int> leafFirst_, leafCount_, leafOfSlot_;
  std::vector<double> leafLo_[3], leafHi_[3];
};

}  // namespace ssv::approx::detail
