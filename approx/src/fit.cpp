// Fitting one SSV to a surface region (Kim et al. §3.1). Method documented in fit.h.
#include "ssv/approx/fit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "nearest_tree.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/closest_point.h"

namespace ssv::approx {
namespace {

constexpr double kPi = std::numbers::pi;

struct Pca {
  Vec3 mean = Vec3::Zero();
  Mat3 axes = Mat3::Identity();  // columns u1, u2, u3 (decreasing variance)
  Vec3 variance = Vec3::Zero();  // descending
};

// Flips `v` so that its component of largest magnitude is positive (first one on ties).
Vec3 canonicalSign(const Vec3& v) {
  int k = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(v[i]) > std::abs(v[k])) k = i;
  }
  return v[k] < 0.0 ? Vec3(-v) : v;
}

Pca pcaFromMoments(const Vec3& mean, const Mat3& cov) {
  Pca p;
  p.mean = mean;
  Eigen::SelfAdjointEigenSolver<Mat3> es(cov);
  // Eigen returns ascending eigenvalues.
  const Vec3 ev = es.eigenvalues();
  const Mat3 V = es.eigenvectors();
  const Vec3 u1 = canonicalSign(V.col(2).normalized());
  Vec3 u2 = V.col(1) - V.col(1).dot(u1) * u1;
  u2 = canonicalSign(u2.normalized());
  const Vec3 u3 = u1.cross(u2).normalized();
  p.axes.col(0) = u1;
  p.axes.col(1) = u2;
  p.axes.col(2) = u3;
  p.variance = Vec3(std::max(ev[2], 0.0), std::max(ev[1], 0.0), std::max(ev[0], 0.0));
  return p;
}

// Area-weighted PCA: moments of the uniform distribution on the region's triangles.
// ∫_T x dA = A·c, ∫_T x xᵀ dA = A/12 · (a aᵀ + b bᵀ + c cᵀ + 9 m mᵀ), m = centroid.
Pca regionPca(const TriangleMesh& mesh, const std::vector<int>& tris,
              const std::vector<Vec3>& points) {
  double area = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (int t : tris) {
    const auto& f = mesh.triangles[static_cast<std::size_t>(t)];
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(f[0])];
    const Vec3& b = mesh.vertices[static_cast<std::size_t>(f[1])];
    const Vec3& c = mesh.vertices[static_cast<std::size_t>(f[2])];
    const double A = 0.5 * (b - a).cross(c - a).norm();
    const Vec3 m = (a + b + c) / 3.0;
    area += A;
    first += A * m;
    second += (A / 12.0) *
              (a * a.transpose() + b * b.transpose() + c * c.transpose() + 9.0 * m * m.transpose());
  }
  if (area > 0.0 && std::isfinite(area)) {
    const Vec3 mean = first / area;
    Mat3 cov = second / area - mean * mean.transpose();
    cov = 0.5 * (cov + cov.transpose()).eval();
    return pcaFromMoments(mean, cov);
  }
  // Zero-area region: PCA of the vertices.
  Vec3 mean = Vec3::Zero();
  for (const Vec3& v : points) mean += v;
  if (!points.empty()) mean /= static_cast<double>(points.size());
  Mat3 cov = Mat3::Zero();
  for (const Vec3& v : points) cov += (v - mean) * (v - mean).transpose();
  if (!points.empty()) cov /= static_cast<double>(points.size());
  return pcaFromMoments(mean, cov);
}

// Fixed Fibonacci-sphere directions (deterministic, independent of the SSV).
const std::vector<Vec3>& fibonacciDirections() {
  static const std::vector<Vec3> dirs = [] {
    constexpr int kCount = 96;
    std::vector<Vec3> d;
    d.reserve(kCount);
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < kCount; ++i) {
      const double z = 1.0 - (2.0 * i + 1.0) / kCount;
      const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = golden * i;
      d.emplace_back(rho * std::cos(phi), rho * std::sin(phi), z);
    }
    return d;
  }();
  return dirs;
}

/// The line part of stratifiedSamples: kRings × kAround on the cylinder, the end caps' halves
/// of the sphere directions.
void lineSamples(const LineSSV& l, double r, double sphereW, const Mat3& U, std::vector<Vec3>& pts,
                 std::vector<double>& w) {
  const auto& dirs = fibonacciDirections();
  const Vec3 ax = l.b - l.a;
  const double L = ax.norm();
  const Vec3 u = L > 0.0 ? Vec3(ax / L) : Vec3(U.col(0));
  const Vec3 e1 = U.col(1);
  const Vec3 e2 = U.col(2);
  constexpr int kRings = 8;
  constexpr int kAround = 12;
  // cos/sin of φ_j = 2π(j + ½)/kAround, computed once (the same values every call).
  static const std::array<std::array<double, 2>, kAround> around = [] {
    std::array<std::array<double, 2>, kAround> t{};
    for (int j = 0; j < kAround; ++j) {
      const double phi = 2.0 * kPi * (j + 0.5) / kAround;
      t[std::size_t(j)] = {std::cos(phi), std::sin(phi)};
    }
    return t;
  }();
  const double cw = 2.0 * kPi * r * L / (kRings * kAround);
  for (int i = 0; i < kRings; ++i) {
    const Vec3 c = l.a + ((i + 0.5) / kRings) * ax;
    for (int j = 0; j < kAround; ++j) {
      const auto& cs = around[std::size_t(j)];
      pts.push_back(c + r * (cs[0] * e1 + cs[1] * e2));
      w.push_back(cw);
    }
  }
  for (const Vec3& d : dirs) {
    pts.push_back((d.dot(u) < 0.0 ? l.a : l.b) + r * d);
    w.push_back(sphereW);
  }
}

/// The rectangle part of stratifiedSamples: kGrid² on each face, kAlong × kAngles on each of
/// the four half cylinders, the corner sphere directions.
void rectSamples(const RectSSV& q, double r, double sphereW, const Mat3& U, std::vector<Vec3>& pts,
                 std::vector<double>& w) {
  const auto& dirs = fibonacciDirections();
  const Vec3 a0 = U.col(0);
  const Vec3 a1 = U.col(1);
  const Vec3 n = U.col(2);
  const double w0 = q.edge0.norm();
  const double w1 = q.edge1.norm();
  constexpr int kGrid = 6;
  const double fw = w0 * w1 / (kGrid * kGrid);
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const Vec3 c = q.origin + ((i + 0.5) / kGrid) * q.edge0 + ((j + 0.5) / kGrid) * q.edge1;
      pts.push_back(c + r * n);
      w.push_back(fw);
      pts.push_back(c - r * n);
      w.push_back(fw);
    }
  }
  // Four half cylinders: (start, edge vector, outward direction).
  const std::array<std::array<Vec3, 3>, 4> edges = {{
      {q.origin, q.edge0, Vec3(-a1)},
      {Vec3(q.origin + q.edge1), q.edge0, a1},
      {q.origin, q.edge1, Vec3(-a0)},
      {Vec3(q.origin + q.edge0), q.edge1, a0},
  }};
  constexpr int kAlong = 6;
  constexpr int kAngles = 5;
  // cos/sin of θ_j = −π/2 + π(j + ½)/kAngles, computed once.
  static const std::array<std::array<double, 2>, kAngles> angles = [] {
    std::array<std::array<double, 2>, kAngles> t{};
    for (int j = 0; j < kAngles; ++j) {
      const double th = -0.5 * kPi + kPi * (j + 0.5) / kAngles;
      t[std::size_t(j)] = {std::cos(th), std::sin(th)};
    }
    return t;
  }();
  for (const auto& e : edges) {
    const double len = e[1].norm();
    const double ew = len * kPi * r / (kAlong * kAngles);
    for (int i = 0; i < kAlong; ++i) {
      const Vec3 c = e[0] + ((i + 0.5) / kAlong) * e[1];
      for (int j = 0; j < kAngles; ++j) {
        const auto& cs = angles[std::size_t(j)];
        pts.push_back(c + r * (cs[0] * e[2] + cs[1] * n));
        w.push_back(ew);
      }
    }
  }
  for (const Vec3& d : dirs) {
    const Vec3 corner = q.origin + (d.dot(a0) >= 0.0 ? q.edge0 : Vec3::Zero().eval()) +
                        (d.dot(a1) >= 0.0 ? q.edge1 : Vec3::Zero().eval());
    pts.push_back(corner + r * d);
    w.push_back(sphereW);
  }
}

// A deterministic stratified sample of the SSV surface with area weights (Σw = area), a
// continuous function of the core for fixed axes. `U` gives the frame: LSS axis ∥ u1 (cross
// section spanned by u2, u3), RSS edges ∥ u1, u2 and normal u3.
void stratifiedSamples(const SSV& s, const Mat3& U, std::vector<Vec3>& pts,
                       std::vector<double>& w) {
  pts.clear();
  w.clear();
  const auto& dirs = fibonacciDirections();
  const double r = radiusOf(s);
  const double sphereW = 4.0 * kPi * r * r / static_cast<double>(dirs.size());
  switch (kindOf(s)) {
    case SSVKind::kPoint: {
      const Vec3& c = std::get<PointSSV>(s).center;
      for (const Vec3& d : dirs) {
        pts.push_back(c + r * d);
        w.push_back(sphereW);
      }
      break;
    }
    case SSVKind::kLine:
      lineSamples(std::get<LineSSV>(s), r, sphereW, U, pts, w);
      break;
    case SSVKind::kRect:
      rectSamples(std::get<RectSSV>(s), r, sphereW, U, pts, w);
      break;
  }
}

int parameterCount(SSVKind k) {
  switch (k) {
    case SSVKind::kPoint:
      return 3;
    case SSVKind::kLine:
      return 4;
    case SSVKind::kRect:
      return 5;
  }
  return 0;
}

using Params = Eigen::Matrix<double, 5, 1>;

// The core (radius 0) for parameters `p` in the PCA frame (see fit.h, step 3).
SSV makeCore(SSVKind kind, const Params& p, const Vec3& mean, const Mat3& U) {
  switch (kind) {
    case SSVKind::kPoint:
      return PointSSV{mean + U * Vec3(p[0], p[1], p[2]), 0.0};
    case SSVKind::kLine: {
      const double t0 = std::min(p[0], p[1]);
      const double t1 = std::max(p[0], p[1]);
      return LineSSV{mean + U * Vec3(t0, p[2], p[3]), mean + U * Vec3(t1, p[2], p[3]), 0.0};
    }
    case SSVKind::kRect: {
      const double s0 = std::min(p[0], p[1]);
      const double s1 = std::max(p[0], p[1]);
      const double t0 = std::min(p[2], p[3]);
      const double t1 = std::max(p[2], p[3]);
      RectSSV r;
      r.origin = mean + U * Vec3(s0, t0, p[4]);
      r.edge0 = (s1 - s0) * U.col(0);
      r.edge1 = (t1 - t0) * U.col(1);
      r.radius = 0.0;
      return r;
    }
  }
  return PointSSV{};
}

void setRadius(SSV& s, double r) {
  std::visit([r](auto& v) { v.radius = r; }, s);
}

struct Objective {
  const std::vector<Vec3>* points = nullptr;  // vertices used in the loop
  const detail::NearestTree* tree = nullptr;  // all region vertices
  Vec3 mean = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
  SSVKind kind = SSVKind::kPoint;
  // Box constraint on the parameters (medial prior: the core stays inside the box of the
  // region's medial points); unbounded by default.
  Params lower = Params::Constant(-std::numeric_limits<double>::infinity());
  Params upper = Params::Constant(std::numeric_limits<double>::infinity());
  int evaluations = 0;

  Params clamp(const Params& p) const { return p.cwiseMax(lower).cwiseMin(upper); }
  std::vector<double> d;
  std::vector<Vec3> spts;
  std::vector<double> sw;
  std::vector<int> hint;  // per sample: slot of its nearest vertex in the last evaluation

  // J = ½(ε₁ + ε₂) with the radius from eq. (1). `out` (optional) receives the SSV.
  double operator()(const Params& p, SSV* out = nullptr, double* eps1 = nullptr) {
    ++evaluations;
    SSV s = makeCore(kind, clamp(p), mean, axes);
    const auto& P = *points;
    d.resize(P.size());
    double sum = 0.0;
    // distanceToCore(s, P[i]) with the core's constants hoisted out of the loop: the same
    // expressions (closest_point.cpp) on the same values, so the same bits.
    switch (kindOf(s)) {
      case SSVKind::kPoint: {
        const Vec3 c = std::get<PointSSV>(s).center;
        for (std::size_t i = 0; i < P.size(); ++i) {
          d[i] = (P[i] - c).norm();
          sum += d[i];
        }
        break;
      }
      case SSVKind::kLine: {
        const auto& l = std::get<LineSSV>(s);
        const Vec3 a = l.a;
        const Vec3 dv = l.b - l.a;
        const double dd = dv.squaredNorm();
        for (std::size_t i = 0; i < P.size(); ++i) {
          const Vec3& x = P[i];
          double t = 0.0;
          if (dd > 0.0) t = std::clamp((x - a).dot(dv) / dd, 0.0, 1.0);
          const Vec3 c = a + t * dv;
          d[i] = (x - c).norm();
          sum += d[i];
        }
        break;
      }
      case SSVKind::kRect: {
        const auto& q = std::get<RectSSV>(s);
        const Vec3 o = q.origin, e0 = q.edge0, e1 = q.edge1;
        const double l0 = e0.squaredNorm();
        const double l1 = e1.squaredNorm();
        for (std::size_t i = 0; i < P.size(); ++i) {
          const Vec3& x = P[i];
          const Vec3 r = x - o;
          const double u = l0 > 0.0 ? std::clamp(r.dot(e0) / l0, 0.0, 1.0) : 0.0;
          const double v = l1 > 0.0 ? std::clamp(r.dot(e1) / l1, 0.0, 1.0) : 0.0;
          const Vec3 c = o + u * e0 + v * e1;
          d[i] = (x - c).norm();
          sum += d[i];
        }
        break;
      }
    }
    const double r = P.empty() ? 0.0 : sum / static_cast<double>(P.size());
    double e1 = 0.0;
    for (double di : d) e1 += std::abs(di - r);
    if (!P.empty()) e1 /= static_cast<double>(P.size());
    setRadius(s, r);
    stratifiedSamples(s, axes, spts, sw);
    if (hint.size() != spts.size()) hint.assign(spts.size(), -1);
    double wsum = 0.0;
    double e2 = 0.0;
    for (std::size_t k = 0; k < spts.size(); ++k) {
      if (sw[k] <= 0.0) continue;
      // Warm start: the nearest vertex of this sample in the previous evaluation bounds the
      // search (the sample moves little between evaluations); the distance is the exact
      // minimum either way (nearest_tree.h).
      e2 += sw[k] * std::sqrt(tree->nearestSquared(spts[k], &hint[k]));
      wsum += sw[k];
    }
    e2 = wsum > 0.0 ? e2 / wsum : 0.0;
    if (out) *out = s;
    if (eps1) *eps1 = e1;
    return 0.5 * (e1 + e2);
  }
};

// Nelder–Mead (Lagarias et al. 1998 coefficients 1, 2, ½, ½) on the first `n` parameters.
// Deterministic. Restarts twice from the best vertex; stops at `maxEvals` or when the simplex
// values agree to `ftol`.
Params nelderMead(Objective& f, Params x0, const Params& step, int n, int maxEvals, double ftol) {
  Params best = x0;
  double bestF = f(x0);
  for (int restart = 0; restart < 3 && f.evaluations < maxEvals; ++restart) {
    const double scale = restart == 0 ? 1.0 : 0.5;
    std::vector<Params> xs(static_cast<std::size_t>(n + 1), best);
    std::vector<double> fs(static_cast<std::size_t>(n + 1), bestF);
    for (int i = 0; i < n; ++i) {
      xs[static_cast<std::size_t>(i + 1)][i] += scale * step[i];
      fs[static_cast<std::size_t>(i + 1)] = f(xs[static_cast<std::size_t>(i + 1)]);
    }
    std::vector<int> order(static_cast<std::size_t>(n + 1));
    while (f.evaluations < maxEvals) {
      for (int i = 0; i <= n; ++i) order[static_cast<std::size_t>(i)] = i;
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return fs[static_cast<std::size_t>(a)] < fs[static_cast<std::size_t>(b)];
      });
      const auto lo = static_cast<std::size_t>(order.front());
      const auto hi = static_cast<std::size_t>(order.back());
      const auto nh = static_cast<std::size_t>(order[static_cast<std::size_t>(n - 1)]);
      if (fs[hi] - fs[lo] <= ftol) break;
      Params centroid = Params::Zero();
      for (int i = 0; i <= n; ++i) {
        if (static_cast<std::size_t>(i) != hi) centroid += xs[static_cast<std::size_t>(i)];
      }
      centroid /= static_cast<double>(n);
      const Params xr = centroid + (centroid - xs[hi]);
      const double fr = f(xr);
      if (fr < fs[lo]) {
        const Params xe = centroid + 2.0 * (centroid - xs[hi]);
        const double fe = f(xe);
        if (fe < fr) {
          xs[hi] = xe;
          fs[hi] = fe;
        } else {
          xs[hi] = xr;
          fs[hi] = fr;
        }
      } else if (fr < fs[nh]) {
        xs[hi] = xr;
        fs[hi] = fr;
      } else {
        const bool outside = fr < fs[hi];
        const Params xc = outside ? Params(centroid + 0.5 * (xr - centroid))
                                  : Params(centroid + 0.5 * (xs[hi] - centroid));
        const double fc = f(xc);
        if (fc < (outside ? fr : fs[hi])) {
          xs[hi] = xc;
          fs[hi] = fc;
        } else {
          for (int i = 0; i <= n; ++i) {
            const auto ii = static_cast<std::size_t>(i);
            if (ii == lo) continue;
            xs[ii] = xs[lo] + 0.5 * (xs[ii] - xs[lo]);
            fs[ii] = f(xs[ii]);
          }
        }
      }
    }
    for (int i = 0; i <= n; ++i) {
      if (fs[static_cast<std::size_t>(i)] < bestF) {
        bestF = fs[static_cast<std::size_t>(i)];
        best = xs[static_cast<std::size_t>(i)];
      }
    }
  }
  return best;
}

struct Candidate {
  SSV ssv;
  double objective = 0.0;
};

}  // namespace

SSVKind chooseKindByPCA(const Vec3& sigma, double rho, double band, bool* ambiguous) {
  const double s1 = sigma[0];
  const double s2 = sigma[1];
  const double s3 = sigma[2];
  auto ratio = [](double small, double large) { return large > 0.0 ? small / large : 1.0; };
  const double a = ratio(s2, s1);  // 1 ~ 2
  const double b = ratio(s3, s2);  // 2 ~ 3
  const double c = ratio(s3, s1);  // 1 ~ 3
  if (ambiguous) {
    const double hiBand = std::min(1.0, rho / band);
    auto near = [&](double x) { return x >= rho * band && x <= hiBand; };
    *ambiguous = near(a) || near(b) || near(c);
  }
  const bool simA = a >= rho;
  const bool simB = b >= rho;
  if (c >= rho) return SSVKind::kPoint;
  if (!simA && simB) return SSVKind::kLine;
  if (simA && simB) return a > b ? SSVKind::kRect : SSVKind::kLine;
  return SSVKind::kRect;
}

double fitRadius(const SSV& core, const std::vector<Vec3>& points) {
  if (points.empty()) return 0.0;
  double sum = 0.0;
  for (const Vec3& p : points) sum += distanceToCore(core, p);
  return sum / static_cast<double>(points.size());
}

namespace {

// Weighted PCA of the medial centres (weight = ball radius, so that the thick part of a region,
// which holds most of its volume, sets the axes).
Pca medialPca(const MedialBalls& m) {
  double wsum = 0.0;
  Vec3 mean = Vec3::Zero();
  for (std::size_t i = 0; i < m.centers.size(); ++i) {
    const double w = std::max(m.radii[i], 1e-300);
    wsum += w;
    mean += w * m.centers[i];
  }
  mean /= wsum;
  Mat3 cov = Mat3::Zero();
  for (std::size_t i = 0; i < m.centers.size(); ++i) {
    const double w = std::max(m.radii[i], 1e-300);
    const Vec3 d = m.centers[i] - mean;
    cov += w * d * d.transpose();
  }
  cov /= wsum;
  cov = 0.5 * (cov + cov.transpose()).eval();
  return pcaFromMoments(mean, cov);
}

}  // namespace

bool fitComparesMedial(const MedialBalls& medial, const FitOptions& options) {
  return options.useMedial && !medial.centers.empty() && std::isfinite(options.medialTolerance);
}

FitResult chooseMedialFit(FitResult withPrior, FitResult without, const FitOptions& options) {
  withPrior.evaluations += without.evaluations;
  without.evaluations = withPrior.evaluations;
  // A surface fit much thinner than the medial one is a shell on the region's surface (e.g. a
  // flat RSS on one face of a block): eq. (1) and ε then favour it, but it holds no volume.
  if (radiusOf(without.ssv) < options.medialMinRadiusRatio * radiusOf(withPrior.ssv))
    return withPrior;
  return withPrior.objective <= (1.0 + options.medialTolerance) * without.objective ? withPrior
                                                                                    : without;
}

FitResult fitSSV(const TriangleMesh& mesh, const std::vector<int>& regionIn,
                 const FitOptions& options) {
  return fitSSV(mesh, regionIn, MedialBalls{}, options);
}

namespace {

/// The region's distinct vertices in index order; an empty region means every triangle.
std::vector<Vec3> regionPoints(const TriangleMesh& mesh, const std::vector<int>& regionIn,
                               std::vector<int>* region) {
  *region = regionIn;
  if (region->empty()) {
    region->resize(mesh.triangles.size());
    for (std::size_t t = 0; t < region->size(); ++t) (*region)[t] = static_cast<int>(t);
  }
  std::vector<Vec3> points;
  const std::size_t V = mesh.vertices.size();
  if (16 * 3 * region->size() >= V) {
    // A region touching a good share of the vertices: marks, then the marked in index order.
    std::vector<char> seen(V, 0);
    for (int t : *region) {
      SSV_ASSERT(t >= 0 && t < mesh.numTriangles());
      for (int v : mesh.triangles[static_cast<std::size_t>(t)])
        seen[static_cast<std::size_t>(v)] = 1;
    }
    for (std::size_t v = 0; v < V; ++v)
      if (seen[v]) points.push_back(mesh.vertices[v]);
    return points;
  }
  std::vector<int> vids;
  vids.reserve(region->size() * 3);
  for (int t : *region) {
    SSV_ASSERT(t >= 0 && t < mesh.numTriangles());
    for (int v : mesh.triangles[static_cast<std::size_t>(t)]) vids.push_back(v);
  }
  std::sort(vids.begin(), vids.end());
  vids.erase(std::unique(vids.begin(), vids.end()), vids.end());
  points.reserve(vids.size());
  for (int v : vids) points.push_back(mesh.vertices[static_cast<std::size_t>(v)]);
  return points;
}

/// The box of the medial centres in the PCA frame and their mean radius (zero without balls).
struct MedialBox {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  double meanRadius = 0.0;
};

MedialBox medialBox(const MedialBalls& medial, const Pca& pca) {
  MedialBox m;
  m.lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  m.hi = -m.lo;
  for (std::size_t i = 0; i < medial.centers.size(); ++i) {
    const Vec3 q = pca.axes.transpose() * (medial.centers[i] - pca.mean);
    m.lo = m.lo.cwiseMin(q);
    m.hi = m.hi.cwiseMax(q);
    m.meanRadius += medial.radii[i];
  }
  m.meanRadius /= static_cast<double>(medial.centers.size());
  return m;
}

/// The region's vertices in the PCA frame: bounds, mean distance from the u1 axis (rPerp),
/// mean |offset| along u3 (halfThick) and the largest extent (scale).
struct FrameBounds {
  Vec3 lo, hi;
  double rPerp = 0.0, halfThick = 0.0, scale = 0.0;
};

FrameBounds frameBounds(const std::vector<Vec3>& points, const Pca& pca) {
  FrameBounds b;
  b.lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  b.hi = -b.lo;
  for (const Vec3& v : points) {
    const Vec3 q = pca.axes.transpose() * (v - pca.mean);
    b.lo = b.lo.cwiseMin(q);
    b.hi = b.hi.cwiseMax(q);
    b.rPerp += std::hypot(q[1], q[2]);
    b.halfThick += std::abs(q[2]);
  }
  b.rPerp /= static_cast<double>(points.size());
  b.halfThick /= static_cast<double>(points.size());
  b.scale = std::max({b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]});
  return b;
}

/// Every maxCount-th point (floor(i·size/maxCount)), or all of them when there are few.
std::vector<Vec3> strided(const std::vector<Vec3>& all, int maxCount) {
  std::vector<Vec3> out;
  if (static_cast<int>(all.size()) <= maxCount) return all;
  const double stride = static_cast<double>(all.size()) / maxCount;
  out.reserve(static_cast<std::size_t>(maxCount));
  for (int i = 0; i < maxCount; ++i) {
    out.push_back(all[static_cast<std::size_t>(std::floor(i * stride))]);
  }
  return out;
}

/// The Nelder–Mead start of one kind: start point, initial steps and box constraints.
struct Start {
  Params x0 = Params::Zero();
  Params step = Params::Zero();
  Params lower = Params::Constant(-std::numeric_limits<double>::infinity());
  Params upper = Params::Constant(std::numeric_limits<double>::infinity());
};

/// Medial prior (Kim et al. §4: the region is a piece of the medial axis, i.e. of the SSV's
/// core): the core starts on the medial points' extent and is kept inside their box. The
/// core's offsets across the region (PSS centre, LSS axis offsets, RSS normal offset) stay
/// within medialCoreBand weighted standard deviations of the medial centres: the medial sheets
/// of a block reach its convex edges, and a core slid there hugs one face.
Start medialStart(SSVKind kind, const MedialBox& box, const Pca& pca, double band, double minStep) {
  Start st;
  Params& x0 = st.x0;
  Params& step = st.step;
  Params& lower = st.lower;
  Params& upper = st.upper;
  const Vec3& mlo = box.lo;
  const Vec3& mhi = box.hi;
  const Vec3 mid = 0.5 * (mlo + mhi);
  Vec3 blo = mlo, bhi = mhi;
  if (band > 0.0) {
    for (int k = 0; k < 3; ++k) {
      const double sd = std::sqrt(pca.variance[k]);
      blo[k] = std::max(mlo[k], -band * sd);
      bhi[k] = std::min(mhi[k], band * sd);
    }
  }
  const Vec3 bmid = mid.cwiseMax(blo).cwiseMin(bhi);
  switch (kind) {
    case SSVKind::kPoint:
      x0.head<3>() = bmid;
      lower.head<3>() = blo;
      upper.head<3>() = bhi;
      step.head<3>() = ((bhi - blo) * 0.25).cwiseMax(minStep);
      break;
    case SSVKind::kLine:
      // Not banded: the LSS of a ring (the tori50 torus) settle where the medial box lets
      // them, and a 50-high stack of rings is sensitive to millimetres of that fit (banded,
      // every tested seed of tori50 fell over).
      x0 << mlo[0], mhi[0], mid[1], mid[2], 0.0;
      lower << mlo[0], mlo[0], mlo[1], mlo[2], 0.0;
      upper << mhi[0], mhi[0], mhi[1], mhi[2], 0.0;
      step[0] = step[1] = std::max(0.1 * (mhi[0] - mlo[0]), minStep);
      step[2] = std::max(0.25 * (mhi[1] - mlo[1]), minStep);
      step[3] = std::max(0.25 * (mhi[2] - mlo[2]), minStep);
      break;
    case SSVKind::kRect:
      x0 << mlo[0], mhi[0], mlo[1], mhi[1], bmid[2];
      lower << mlo[0], mlo[0], mlo[1], mlo[1], blo[2];
      upper << mhi[0], mhi[0], mhi[1], mhi[1], bhi[2];
      step[0] = step[1] = std::max(0.1 * (mhi[0] - mlo[0]), minStep);
      step[2] = step[3] = std::max(0.1 * (mhi[1] - mlo[1]), minStep);
      step[4] = std::max(0.25 * (bhi[2] - blo[2]), minStep);
      break;
  }
  return st;
}

/// Without a prior: the core inset from the vertices' bounds by the expected radius.
Start surfaceStart(SSVKind kind, const FrameBounds& b, const Vec3& sigma, double minStep) {
  auto shrink = [](double l, double h, double by, double* a, double* c) {
    *a = l + by;
    *c = h - by;
    if (*a > *c) *a = *c = 0.5 * (l + h);
  };
  Start st;
  Params& x0 = st.x0;
  Params& step = st.step;
  const Vec3& lo = b.lo;
  const Vec3& hi = b.hi;
  const double rPerp = b.rPerp, halfThick = b.halfThick;
  switch (kind) {
    case SSVKind::kPoint:
      step.head<3>().setConstant(std::max(0.1 * sigma[0], minStep));
      break;
    case SSVKind::kLine:
      shrink(lo[0], hi[0], rPerp, &x0[0], &x0[1]);
      step[0] = step[1] = std::max(0.1 * (hi[0] - lo[0]), minStep);
      step[2] = step[3] = std::max(0.1 * rPerp, minStep);
      break;
    case SSVKind::kRect:
      shrink(lo[0], hi[0], halfThick, &x0[0], &x0[1]);
      shrink(lo[1], hi[1], halfThick, &x0[2], &x0[3]);
      step[0] = step[1] = std::max(0.1 * (hi[0] - lo[0]), minStep);
      step[2] = step[3] = std::max(0.1 * (hi[1] - lo[1]), minStep);
      step[4] = std::max(0.1 * halfThick, minStep);
      break;
  }
  return st;
}

/// The kinds to fit: forced, all three when the PCA is ambiguous (tryAllWhenAmbiguous), else
/// the PCA's. Sets result's pcaKind and ambiguous.
std::vector<SSVKind> candidateKinds(const Vec3& sigma, const FitOptions& options,
                                    FitResult* result) {
  bool ambiguous = false;
  result->pcaKind =
      chooseKindByPCA(sigma, options.similarityRatio, options.ambiguityBand, &ambiguous);
  if (options.forceKind >= 0 && options.forceKind < kSSVKindCount)
    return {static_cast<SSVKind>(options.forceKind)};
  if (ambiguous && options.tryAllWhenAmbiguous) {
    result->ambiguous = true;
    return {SSVKind::kPoint, SSVKind::kLine, SSVKind::kRect};
  }
  return {result->pcaKind};
}

/// Selection: simpler first; a more complex type must improve J by the margin (a narrow
/// rectangle, short edge below the radius, against a capsule — a bent tube — by
/// rectOverLineMargin).
std::size_t selectCandidate(const std::vector<Candidate>& candidates, const FitOptions& options) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < candidates.size(); ++i) {
    bool rectOverLine = false;
    if (kindOf(candidates[i].ssv) == SSVKind::kRect &&
        kindOf(candidates[best].ssv) == SSVKind::kLine) {
      const auto& q = std::get<RectSSV>(candidates[i].ssv);
      rectOverLine = std::min(q.edge0.norm(), q.edge1.norm()) < q.radius;
    }
    const double margin = rectOverLine ? options.rectOverLineMargin : options.complexityMargin;
    if (candidates[i].objective < (1.0 - margin) * candidates[best].objective) best = i;
  }
  return best;
}

}  // namespace

FitResult fitSSV(const TriangleMesh& mesh, const std::vector<int>& regionIn,
                 const MedialBalls& medial, const FitOptions& options) {
  SSV_ASSERT(medial.centers.size() == medial.radii.size());
  if (fitComparesMedial(medial, options)) {
    // Both fits; the medial one is kept unless its J exceeds the surface fit's by more than
    // the tolerance (then the region's medial points do not describe its surface well).
    FitOptions inner = options;
    inner.medialTolerance = std::numeric_limits<double>::infinity();
    return chooseMedialFit(fitSSV(mesh, regionIn, medial, inner),
                           fitSSV(mesh, regionIn, MedialBalls{}, inner), options);
  }
  std::vector<int> region;
  const std::vector<Vec3> points = regionPoints(mesh, regionIn, &region);
  FitResult result;
  if (points.empty()) {
    result.ssv = PointSSV{};
    return result;
  }
  const bool useMedial = options.useMedial && !medial.centers.empty();
  const Pca surfacePca = regionPca(mesh, region, points);
  const Pca pca = useMedial ? medialPca(medial) : surfacePca;
  result.eigenvalues = surfacePca.variance;
  result.axes = pca.axes;
  result.mean = surfacePca.mean;
  result.medialPrior = useMedial;
  const MedialBox mbox = useMedial ? medialBox(medial, pca) : MedialBox{};
  // Lengths that decide the type: the surface PCA's standard deviations, or with the medial
  // prior the extents of the shape the balls sweep (medial extent + ball diameter, expressed
  // as the standard deviation of a uniform segment of that length so the same ratio applies).
  const Vec3 sigma =
      useMedial
          ? Vec3(((mbox.hi - mbox.lo).array() + 2.0 * mbox.meanRadius).matrix() / std::sqrt(12.0))
          : Vec3(surfacePca.variance.cwiseSqrt());
  const std::vector<SSVKind> kinds = candidateKinds(sigma, options, &result);
  const FrameBounds bounds = frameBounds(points, pca);
  // Loop subset (strided) and the tree over the region vertices (strided too for huge regions).
  const std::vector<Vec3> loopPts = strided(points, std::max(16, options.maxObjectiveVertices));
  const detail::NearestTree tree(strided(points, std::max(16, options.maxTreeVertices)));
  std::vector<Candidate> candidates;
  for (SSVKind kind : kinds) {
    const double minStep = std::max(1e-3 * bounds.scale, 1e-12);
    const Start st = useMedial ? medialStart(kind, mbox, pca, options.medialCoreBand, minStep)
                               : surfaceStart(kind, bounds, sigma, minStep);
    Objective f;
    f.points = &loopPts;
    f.tree = &tree;
    f.mean = pca.mean;
    f.axes = pca.axes;
    f.kind = kind;
    f.lower = st.lower;
    f.upper = st.upper;
    Params x = st.x0;
    if (options.optimizeExtent && bounds.scale > 0.0) {
      const double ftol = 1e-7 * bounds.scale;
      x = nelderMead(f, st.x0, st.step, parameterCount(kind), std::max(1, options.maxEvaluations),
                     ftol);
    }
    Candidate c;
    c.objective = f(x, &c.ssv);
    result.evaluations += f.evaluations;
    candidates.push_back(std::move(c));
  }
  const std::size_t best = selectCandidate(candidates, options);
  SSV s = candidates[best].ssv;
  // Final radius by eq. (1) over all region vertices, and ε₁ over all of them.
  const double r = fitRadius(s, points);
  setRadius(s, r);
  double e1 = 0.0;
  for (const Vec3& v : points) e1 += std::abs(distanceToCore(s, v) - r);
  e1 /= static_cast<double>(points.size());
  result.ssv = s;
  result.epsilon1 = e1;
  result.objective = candidates[best].objective;
  return result;
}

}  // namespace ssv::approx
