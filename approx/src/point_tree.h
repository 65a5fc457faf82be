#pragma once
// Internal (not installed): a nanoflann k-d tree over a point set for nearest-neighbour queries.
// Build is deterministic (no randomness); ties between equidistant points may resolve to either
// index, but the returned distance is unique, which is all the error terms use.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include <nanoflann.hpp>

#include "ssv/geometry/types.h"

namespace ssv::approx::detail {

class PointTree {
 public:
  PointTree() = default;
  explicit PointTree(std::vector<Vec3> points)
      : cloud_(std::make_unique<Cloud>(Cloud{std::move(points)})) {
    // The index keeps a reference to *cloud_, which lives on the heap so moves stay valid.
    if (!cloud_->pts.empty()) {
      index_ = std::make_unique<Index>(3, *cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    }
  }
  PointTree(const PointTree&) = delete;
  PointTree& operator=(const PointTree&) = delete;
  PointTree(PointTree&&) = default;
  PointTree& operator=(PointTree&&) = default;

  bool empty() const { return !cloud_ || cloud_->pts.empty(); }
  int size() const { return cloud_ ? static_cast<int>(cloud_->pts.size()) : 0; }
  const Vec3& point(int i) const { return cloud_->pts[static_cast<std::size_t>(i)]; }

  /// Squared distance to the nearest point (+inf when empty); *index receives its index.
  double nearestSquared(const Vec3& q, int* index = nullptr) const {
    if (!index_) return std::numeric_limits<double>::infinity();
    std::uint32_t i = 0;
    double d2 = 0.0;
    const double qp[3] = {q.x(), q.y(), q.z()};
    index_->knnSearch(qp, 1, &i, &d2);
    if (index) *index = static_cast<int>(i);
    return d2;
  }
  double nearest(const Vec3& q, int* index = nullptr) const {
    return std::sqrt(nearestSquared(q, index));
  }
  /// Index of the nearest point, −1 when empty.
  int nearestIndex(const Vec3& q) const {
    int i = -1;
    nearestSquared(q, &i);
    return i;
  }
  /// Indices of the points within `radius`, ascending by index (deterministic).
  std::vector<int> within(const Vec3& q, double radius) const {
    std::vector<int> out;
    if (!index_) return out;
    std::vector<std::pair<std::uint32_t, double>> matches;
    const double qp[3] = {q.x(), q.y(), q.z()};
    nanoflann::SearchParams params;
    params.sorted = false;
    index_->radiusSearch(qp, radius * radius, matches, params);
    out.reserve(matches.size());
    for (const auto& m : matches) out.push_back(static_cast<int>(m.first));
    std::sort(out.begin(), out.end());
    return out;
  }
  /// The k nearest points (fewer if the set is smaller), nearest first, into idx[0..k) and their
  /// squared distances into d2[0..k) (caller's arrays, no allocation); returns how many.
  int kNearest(const Vec3& q, int k, std::uint32_t* idx, double* d2) const {
    if (!index_ || k <= 0) return 0;
    const double qp[3] = {q.x(), q.y(), q.z()};
    return int(index_->knnSearch(qp, static_cast<std::size_t>(k), idx, d2));
  }
  /// Indices of the k nearest points (fewer if the set is smaller), nearest first.
  std::vector<int> kNearest(const Vec3& q, int k) const {
    std::vector<int> out;
    if (!index_ || k <= 0) return out;
    std::vector<std::uint32_t> idx(static_cast<std::size_t>(k));
    std::vector<double> d2(static_cast<std::size_t>(k));
    const int n = kNearest(q, k, idx.data(), d2.data());
    out.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) out.push_back(static_cast<int>(idx[static_cast<std::size_t>(i)]));
    return out;
  }

 private:
  struct Cloud {
    std::vector<Vec3> pts;
    std::size_t kdtree_get_point_count() const { return pts.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<int>(d)]; }
    template <class B>
    bool kdtree_get_bbox(B&) const {
      return false;
    }
  };
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                    Cloud, 3, std::uint32_t>;
  std::unique_ptr<Cloud> cloud_;
  std::unique_ptr<Index> index_;
};

}  // namespace ssv::approx::detail
