#include "ssv/approx/region_growing.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <unordered_set>

#include "ssv/geometry/assert.h"

namespace ssv::approx {

void RegionMoments::add(const Vec3& x, double r) {
  if (n == 0.0) origin = x;
  const Vec3 y = x - origin;
  n += 1.0;
  sum += y;
  sumOuter += y * y.transpose();
  sumR += r;
  sumR2 += r * r;
}

void RegionMoments::add(const RegionMoments& o) {
  if (o.n == 0.0) return;
  if (n == 0.0) {
    *this = o;
    return;
  }
  const Vec3 d = o.origin - origin;
  sumOuter += o.sumOuter + o.sum * d.transpose() + d * o.sum.transpose() + o.n * d * d.transpose();
  sum += o.sum + o.n * d;
  n += o.n;
  sumR += o.sumR;
  sumR2 += o.sumR2;
}

Vec3 RegionMoments::mean() const { return n > 0.0 ? Vec3(origin + sum / n) : origin; }

Mat3 RegionMoments::covariance() const {
  if (n <= 0.0) return Mat3::Zero();
  const Vec3 m = sum / n;
  Mat3 c = sumOuter / n - m * m.transpose();
  return 0.5 * (c + c.transpose());
}

void RegionMoments::principalAxes(Vec3* values, Mat3* vectors) const {
  Eigen::SelfAdjointEigenSolver<Mat3> es;
  es.computeDirect(covariance());
  const Vec3 ev = es.eigenvalues();  // ascending
  const Mat3 V = es.eigenvectors();
  for (int a = 0; a < 3; ++a) {
    (*values)[a] = std::max(0.0, ev[2 - a]);
    vectors->col(a) = V.col(2 - a);
  }
}

double RegionMoments::planeRms() const {
  if (n < 3.0) return 0.0;
  Vec3 values;
  Mat3 vectors;
  principalAxes(&values, &vectors);
  return std::sqrt(values[2]);
}

double RegionMoments::ballError() const {
  if (n <= 0.0) return 0.0;
  const double mr = sumR / n;
  const double var = std::max(0.0, sumR2 / n - mr * mr);
  return planeRms() + std::sqrt(var);
}

namespace {

/// Covered-area raster of a region's projection in a fixed frame.
struct Raster {
  Vec3 center = Vec3::Zero(), e1 = Vec3::UnitX(), e2 = Vec3::UnitY();
  double cell = 1.0;
  double minU = 0, maxU = 0, minV = 0, maxV = 0;
  bool empty = true;
  std::unordered_set<std::int64_t> keys;

  static std::int64_t keyOf(double u, double v, double cell) {
    const std::int64_t a = std::int64_t(std::floor(u / cell));
    const std::int64_t b = std::int64_t(std::floor(v / cell));
    return (a << 32) ^ (b & 0xffffffffLL);
  }
  void reset(const Vec3& c, const Vec3& a, const Vec3& b, double s) {
    center = c;
    e1 = a;
    e2 = b;
    cell = s;
    keys.clear();
    empty = true;
  }
  void project(const Vec3& x, double* u, double* v) const {
    const Vec3 d = x - center;
    *u = e1.dot(d);
    *v = e2.dot(d);
  }
  void add(const Vec3& x) {
    double u, v;
    project(x, &u, &v);
    if (empty) {
      minU = maxU = u;
      minV = maxV = v;
      empty = false;
    } else {
      minU = std::min(minU, u);
      maxU = std::max(maxU, u);
      minV = std::min(minV, v);
      maxV = std::max(maxV, v);
    }
    keys.insert(keyOf(u, v, cell));
  }
  /// A_r if `x` were added.
  double uncoveredWith(const Vec3& x) const {
    double u, v;
    project(x, &u, &v);
    double a0 = minU, a1 = maxU, b0 = minV, b1 = maxV;
    if (empty) {
      a0 = a1 = u;
      b0 = b1 = v;
    } else {
      a0 = std::min(a0, u);
      a1 = std::max(a1, u);
      b0 = std::min(b0, v);
      b1 = std::max(b1, v);
    }
    const double covered =
        double(keys.size() + (keys.count(keyOf(u, v, cell)) ? 0 : 1)) * cell * cell;
    const double area = (a1 - a0 + cell) * (b1 - b0 + cell);
    return std::clamp(1.0 - covered / area, 0.0, 1.0);
  }
  double uncovered() const {
    if (empty) return 0.0;
    const double area = (maxU - minU + cell) * (maxV - minV + cell);
    return std::clamp(1.0 - double(keys.size()) * cell * cell / area, 0.0, 1.0);
  }
};

}  // namespace

double uncoveredFraction(const MedialAxis& ma, const std::vector<int>& points, double rasterCell) {
  if (points.empty()) return 0.0;
  RegionMoments m;
  for (int p : points) m.add(ma.points[std::size_t(p)], ma.radius[std::size_t(p)]);
  Vec3 values;
  Mat3 vectors;
  m.principalAxes(&values, &vectors);
  Raster r;
  r.reset(m.mean(), vectors.col(0), vectors.col(1), rasterCell * ma.grid.cellSize);
  for (int p : points) r.add(ma.points[std::size_t(p)]);
  return r.uncovered();
}

RegionMeasures measureRegion(const MedialAxis& ma, const std::vector<int>& points,
                             double rasterCell) {
  RegionMoments m;
  for (int p : points) m.add(ma.points[std::size_t(p)], ma.radius[std::size_t(p)]);
  RegionMeasures out;
  out.planeRms = m.planeRms();
  out.ballError = m.ballError();
  out.uncovered = uncoveredFraction(ma, points, rasterCell);
  return out;
}

RegionGrowingResult growRegions(const MedialAxis& ma, double diagonal,
                                const RegionGrowingOptions& options) {
  RegionGrowingResult res;
  const int n = ma.size();
  res.region.assign(std::size_t(n), -1);
  if (n == 0) return res;
  const double allowance = options.cellAllowance * ma.grid.cellSize;
  const double eps = options.epsilon * diagonal + allowance;
  const double gam = options.gamma * diagonal;
  const double bet = options.beta * diagonal + allowance;
  const double alpha = options.alpha;
  const double cell = options.rasterCell * ma.grid.cellSize;
  const double cosRebuild = std::cos(15.0 * 3.14159265358979323846 / 180.0);

  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return ma.radius[std::size_t(a)] > ma.radius[std::size_t(b)];
  });

  std::vector<int> queuedBy(static_cast<std::size_t>(n), -1);
  std::vector<int> members;
  std::deque<int> queue;
  Raster raster;
  int label = 0;
  for (int seed : order) {
    if (res.region[std::size_t(seed)] != -1) continue;
    const int R = label++;
    RegionMoments M;
    M.add(ma.points[std::size_t(seed)], ma.radius[std::size_t(seed)]);
    res.region[std::size_t(seed)] = R;
    members.assign(1, seed);
    raster.reset(ma.points[std::size_t(seed)], Vec3::UnitX(), Vec3::UnitY(), cell);
    raster.add(ma.points[std::size_t(seed)]);
    std::size_t rasterBuiltAt = 1;
    queue.clear();
    auto pushNeighbors = [&](int p) {
      for (int q : ma.neighbors[std::size_t(p)]) {
        if (res.region[std::size_t(q)] == -1 && queuedBy[std::size_t(q)] != R) {
          queuedBy[std::size_t(q)] = R;
          queue.push_back(q);
        }
      }
    };
    pushNeighbors(seed);
    while (!queue.empty()) {
      const int x = queue.front();
      queue.pop_front();
      queuedBy[std::size_t(x)] = -1;
      if (res.region[std::size_t(x)] != -1) continue;
      const Vec3& px = ma.points[std::size_t(x)];
      RegionMoments M2 = M;
      M2.add(px, ma.radius[std::size_t(x)]);
      Vec3 values;
      Mat3 axes;
      M2.principalAxes(&values, &axes);
      const Vec3 mu = M2.mean();
      const double rms = M2.n >= 3.0 ? std::sqrt(values[2]) : 0.0;
      if (rms >= eps) continue;
      const double dist = M2.n >= 3.0 ? std::abs(axes.col(2).dot(px - mu)) : 0.0;
      if (dist >= gam) continue;
      const double mr = M2.sumR / M2.n;
      const double me = rms + std::sqrt(std::max(0.0, M2.sumR2 / M2.n - mr * mr));
      if (me >= bet) continue;
      // A_r in the raster's frame; re-project when the frame turned or the region doubled.
      if (members.size() >= 2 * rasterBuiltAt || std::abs(axes.col(0).dot(raster.e1)) < cosRebuild) {
        raster.reset(mu, axes.col(0), axes.col(1), cell);
        for (int m : members) raster.add(ma.points[std::size_t(m)]);
        rasterBuiltAt = members.size();
      }
      if (raster.uncoveredWith(px) >= alpha) continue;
      M = M2;
      res.region[std::size_t(x)] = R;
      members.push_back(x);
      raster.add(px);
      pushNeighbors(x);
    }
  }
  res.regionCount = label;
  res.grownCount = label;
  if (options.merge) res.regionCount = mergeRegions(ma, diagonal, options, res.region);
  return res;
}

}  // namespace ssv::approx
