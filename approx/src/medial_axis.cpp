#include "ssv/approx/medial_axis.h"
#include "large_buffer.h"
#include "ssv/approx/parallel.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ssv::approx {

namespace {

inline double cosAngle(const Vec3& u, const Vec3& v) {
  const double nn = std::sqrt(u.squaredNorm() * v.squaredNorm());
  if (!(nn > 0.0)) return 1.0;  // degenerate: treat as no separation
  return std::clamp(u.dot(v) / nn, -1.0, 1.0);
}

}  // namespace

std::vector<double> separationAngles(const DistanceField& field, int threads) {
  const GridSpec& g = field.grid;
  const int n = field.interiorCount();
  std::vector<double> out = detail::largeVector<double>(std::size_t(n), 0.0);
  const int rows = g.ny * g.nz;
  // Per interior cell its vector to the closest point and that vector's squared norm, computed
  // once (the same expressions on the same values as per neighbour before, so the same bits):
  // every cell is the neighbour of up to 26 others.
  std::vector<Vec3> toClosest = detail::largeVector<Vec3>(std::size_t(n), Vec3::Zero());
  std::vector<double> toClosestSq = detail::largeVector<double>(std::size_t(n), 0.0);
  parallelRows(rows, threads, [&](int row) {
    const int j = row % g.ny, k = row / g.ny;
    for (int i = 0; i < g.nx; ++i) {
      const int c = field.at(i, j, k);
      if (c < 0) continue;
      const Vec3 u = field.closestPoint[std::size_t(c)] - g.center(i, j, k);
      toClosest[std::size_t(c)] = u;
      toClosestSq[std::size_t(c)] = u.squaredNorm();
    }
  });
  // cosAngle(u, v) from u·v and the squared norms.
  const auto cosOf = [](double dot, double uu, double vv) {
    const double nn = std::sqrt(uu * vv);
    if (!(nn > 0.0)) return 1.0;
    return std::clamp(dot / nn, -1.0, 1.0);
  };
  parallelRows(rows, threads, [&](int row) {
    const int j = row % g.ny, k = row / g.ny;
    for (int i = 0; i < g.nx; ++i) {
      const int c = field.at(i, j, k);
      if (c < 0) continue;
      const Vec3 xc = g.center(i, j, k);
      const Vec3 uc = toClosest[std::size_t(c)];
      const double ucSq = toClosestSq[std::size_t(c)];
      double bestCos = 1.0;  // min over neighbours of max(cos1, cos2)
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            if (di == 0 && dj == 0 && dk == 0) continue;
            const int nb = field.at(i + di, j + dj, k + dk);
            if (nb < 0) continue;
            // c2 ≈ 1 next to a smooth surface: test it first, it prunes most pairs.
            const double c2 =
                cosOf(uc.dot(toClosest[std::size_t(nb)]), ucSq, toClosestSq[std::size_t(nb)]);
            if (c2 >= bestCos) continue;
            const double c1 = cosAngle(uc, field.closestPoint[std::size_t(nb)] - xc);
            bestCos = std::min(bestCos, std::max(c1, c2));
          }
      out[std::size_t(c)] = std::acos(bestCos) * 180.0 / std::numbers::pi;
    }
  });
  return out;
}

MedialAxis computeMedialAxis(const DistanceField& field, const MedialAxisOptions& options) {
  MedialAxis ma;
  ma.grid = field.grid;
  const std::vector<double> sep = separationAngles(field, options.threads);
  const int n = field.interiorCount();
  std::vector<std::int32_t> medialOf(std::size_t(n), -1);
  for (int c = 0; c < n; ++c) {
    if (sep[std::size_t(c)] >= options.separationAngleDeg) {
      medialOf[std::size_t(c)] = std::int32_t(ma.points.size());
      int i, j, k;
      field.grid.coords(field.cell[std::size_t(c)], &i, &j, &k);
      ma.points.push_back(field.grid.center(i, j, k));
      ma.radius.push_back(field.distance[std::size_t(c)]);
      ma.closestPoint.push_back(field.closestPoint[std::size_t(c)]);
      ma.closestTriangle.push_back(field.closestTriangle[std::size_t(c)]);
      ma.separationDeg.push_back(sep[std::size_t(c)]);
      ma.cell.push_back(field.cell[std::size_t(c)]);
    }
  }
  ma.neighbors.assign(ma.points.size(), {});
  parallelRanges(int(ma.points.size()), 2048, options.threads, [&](int, int begin, int end) {
    for (int m = begin; m < end; ++m) {
      int i, j, k;
      field.grid.coords(ma.cell[std::size_t(m)], &i, &j, &k);
      std::vector<int>& nb = ma.neighbors[std::size_t(m)];
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            if (di == 0 && dj == 0 && dk == 0) continue;
            const int c = field.at(i + di, j + dj, k + dk);
            if (c < 0 || medialOf[std::size_t(c)] < 0) continue;
            nb.push_back(medialOf[std::size_t(c)]);
          }
      std::sort(nb.begin(), nb.end());
    }
  });
  return ma;
}

}  // namespace ssv::approx
