// computeError's union error against an independent brute-force implementation on real CGAL
// meshes: its own area-uniform sampler of each SSV's surface, its own exposure test against the
// other SSVs, the distance to every mesh triangle. Skipped when data/meshes is missing
// (examples/scripts/setup.sh unpacks it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cgal_mesh.h"
#include "ssv/approx/approximate.h"
#include "ssv/approx/error.h"

namespace ssv::approx {
namespace {

/// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/// The distance of a point to the nearest of all triangles of a mesh; a triangle whose
/// bounding sphere is farther than the best so far is skipped (it cannot be nearer).
class MeshDistance {
 public:
  explicit MeshDistance(const TriangleMesh& mesh) : mesh_(mesh) {
    for (const auto& t : mesh.triangles) {
      const Vec3& a = mesh.vertices[std::size_t(t[0])];
      const Vec3 c =
          (a + mesh.vertices[std::size_t(t[1])] + mesh.vertices[std::size_t(t[2])]) / 3.0;
      double r = 0.0;
      for (int v : t) r = std::max(r, (mesh.vertices[std::size_t(v)] - c).norm());
      centre_.push_back(c);
      radius_.push_back(r);
    }
  }
  double operator()(const Vec3& p) {
    double best = std::sqrt(squared(last_, p));
    for (std::size_t t = 0; t < centre_.size(); ++t) {
      if ((p - centre_[t]).norm() - radius_[t] >= best) continue;
      const double d = std::sqrt(squared(t, p));
      if (d < best) best = d, last_ = t;
    }
    return best;
  }

 private:
  double squared(std::size_t t, const Vec3& p) const {
    const auto& f = mesh_.triangles[t];
    return (p - closestOnTriangle(p, mesh_.vertices[std::size_t(f[0])],
                                  mesh_.vertices[std::size_t(f[1])],
                                  mesh_.vertices[std::size_t(f[2])]))
        .squaredNorm();
  }
  const TriangleMesh& mesh_;
  std::vector<Vec3> centre_;
  std::vector<double> radius_;
  std::size_t last_ = 0;
};

/// The closest point of an SSV's core to p (the rectangle's edges are perpendicular, so the
/// clamped coordinates give it).
Vec3 closestOnCore(const SSV& s, const Vec3& p) {
  if (const auto* pt = std::get_if<PointSSV>(&s)) return pt->center;
  if (const auto* l = std::get_if<LineSSV>(&s)) {
    const Vec3 d = l->b - l->a;
    const double t =
        d.squaredNorm() > 0 ? std::clamp((p - l->a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return l->a + t * d;
  }
  const RectSSV& r = std::get<RectSSV>(s);
  const Vec3 q = p - r.origin;
  const double s0 = std::clamp(q.dot(r.edge0) / r.edge0.squaredNorm(), 0.0, 1.0);
  const double s1 = std::clamp(q.dot(r.edge1) / r.edge1.squaredNorm(), 0.0, 1.0);
  return r.origin + s0 * r.edge0 + s1 * r.edge1;
}

double radius(const SSV& s) {
  return std::visit([](const auto& x) { return x.radius; }, s);
}

struct Sample {
  Vec3 point, normal;
};

/// The SSV's surface area and an area-uniform sampler of it.
class SurfaceSampler {
 public:
  explicit SurfaceSampler(const SSV& s) : s_(s), r_(radius(s)) {
    const double sphere = 4.0 * kPi * r_ * r_;
    if (const auto* l = std::get_if<LineSSV>(&s)) {
      side_ = 2.0 * kPi * r_ * (l->b - l->a).norm();
    } else if (const auto* q = std::get_if<RectSSV>(&s)) {
      const double a = q->edge0.norm(), b = q->edge1.norm();
      faces_ = 2.0 * a * b;
      side_ = kPi * r_ * 2.0 * (a + b);
    }
    area_ = sphere + side_ + faces_;
  }
  double area() const { return area_; }

  Sample draw(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double pick = u01(rng) * area_;
    if (const auto* p = std::get_if<PointSSV>(&s_)) return onSphere(p->center, rng);
    if (const auto* l = std::get_if<LineSSV>(&s_)) {
      const Vec3 d = l->b - l->a;
      if (pick >= side_) {
        const Sample cap = onSphere(Vec3::Zero(), rng);
        const Vec3 end = cap.normal.dot(d) >= 0 ? l->b : l->a;
        return {end + cap.point, cap.normal};
      }
      const Vec3 axis = d.normalized();
      const Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
      const double th = 2.0 * kPi * u01(rng);
      const Vec3 n = std::cos(th) * e1 + std::sin(th) * e2;
      return {l->a + u01(rng) * d + r_ * n, n};
    }
    const RectSSV& q = std::get<RectSSV>(s_);
    const Vec3 n = q.edge0.cross(q.edge1).normalized();
    if (pick < faces_) {
      const Vec3 side = u01(rng) < 0.5 ? n : Vec3(-n);
      return {q.origin + u01(rng) * q.edge0 + u01(rng) * q.edge1 + r_ * side, side};
    }
    if (pick < faces_ + side_) return onRectSide(q, n, rng);
    const Sample c = onSphere(Vec3::Zero(), rng);
    const Vec3 corner = q.origin + (c.normal.dot(q.edge0) > 0 ? q.edge0 : Vec3::Zero()) +
                        (c.normal.dot(q.edge1) > 0 ? q.edge1 : Vec3::Zero());
    return {corner + c.point, c.normal};
  }

 private:
  Sample onSphere(const Vec3& c, std::mt19937_64& rng) const {
    std::normal_distribution<double> g;
    Vec3 n(g(rng), g(rng), g(rng));
    while (n.norm() < 1e-12) n = Vec3(g(rng), g(rng), g(rng));
    n.normalize();
    return {c + r_ * n, n};
  }

  /// A point on one of the four half-cylinders along the rectangle's edges (by length).
  Sample onRectSide(const RectSSV& q, const Vec3& n, std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double a = q.edge0.norm(), b = q.edge1.norm();
    const double t = u01(rng) * 2.0 * (a + b);
    const Vec3 e0 = q.edge0 / a, e1 = q.edge1 / b;
    Vec3 start, along, out;
    if (t < a) {
      start = q.origin, along = q.edge0, out = -e1;
    } else if (t < 2 * a) {
      start = q.origin + q.edge1, along = q.edge0, out = e1;
    } else if (t < 2 * a + b) {
      start = q.origin, along = q.edge1, out = -e0;
    } else {
      start = q.origin + q.edge0, along = q.edge1, out = e0;
    }
    const double phi = kPi * (u01(rng) - 0.5);
    const Vec3 dir = std::cos(phi) * out + std::sin(phi) * n;
    return {start + u01(rng) * along + r_ * dir, dir};
  }

  SSV s_;
  double r_ = 0.0, side_ = 0.0, faces_ = 0.0, area_ = 0.0;
};

/// Whether sample `x` of SSV j is on the union's surface: strictly inside no other SSV; on
/// another's surface only where the two face the same way (then counted for the lower index).
bool exposed(const std::vector<SSV>& ssvs, std::size_t j, const Sample& x, double tol) {
  for (std::size_t k = 0; k < ssvs.size(); ++k) {
    if (k == j) continue;
    const Vec3 c = closestOnCore(ssvs[k], x.point);
    const double sd = (x.point - c).norm() - radius(ssvs[k]);
    if (sd < -tol) return false;
    if (sd > tol) continue;
    const double dot = (x.point - c).dot(x.normal);
    if (dot < 0.0 || (dot > 0.0 && k < j)) return false;
  }
  return true;
}

struct Reference {
  double meshToSsv = 0.0, ssvToMesh = 0.0;
  int samples = 0;
};

/// `draws` area-uniform points of the SSVs' surfaces (an SSV picked by area), those on the
/// union's surface kept; their mean distance to the mesh, and the mean |min_k sd_k| of the
/// used vertices.
Reference bruteForce(const TriangleMesh& mesh, const std::vector<SSV>& ssvs, int draws) {
  std::vector<SurfaceSampler> samplers;
  std::vector<double> cumulative;
  double total = 0.0;
  for (const SSV& s : ssvs) {
    samplers.emplace_back(s);
    cumulative.push_back(total += samplers.back().area());
  }
  const double tol = 1e-9 * mesh.bounds().diagonal();
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Reference ref;
  MeshDistance distanceToMesh(mesh);
  double sum = 0.0;
  for (int i = 0; i < draws; ++i) {
    const double a = u01(rng) * total;
    const std::size_t j =
        std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), a) - cumulative.begin());
    const Sample x = samplers[std::min(j, ssvs.size() - 1)].draw(rng);
    if (!exposed(ssvs, std::min(j, ssvs.size() - 1), x, tol)) continue;
    sum += distanceToMesh(x.point);
    ++ref.samples;
  }
  ref.ssvToMesh = ref.samples > 0 ? sum / ref.samples : 0.0;
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles)
    for (int v : t) used[std::size_t(v)] = 1;
  double vsum = 0.0;
  int vcount = 0;
  for (std::size_t v = 0; v < used.size(); ++v) {
    if (!used[v]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (const SSV& s : ssvs)
      best = std::min(best,
                      (mesh.vertices[v] - closestOnCore(s, mesh.vertices[v])).norm() - radius(s));
    vsum += std::abs(best);
    ++vcount;
  }
  ref.meshToSsv = vsum / std::max(1, vcount);
  return ref;
}

// Organic and machined meshes of up to 8,000 triangles (the brute force is quadratic), the
// default method (medial on the organic ones, slabs, sections or edits on the machined ones).
TEST(UnionErrorReference, MatchesBruteForceOnCgalMeshes) {
  const std::string dir = test::cgalMeshDir();
  const char* files[] = {"elephant.off",    "femur.off",  "dino.off",   "hand.off",
                         "cactus.off",      "blobby.off", "anchor.off", "couplingdown.off",
                         "cube-meshed.off", "handle.off", "spool.off",  "pinion.off"};
  int ran = 0;
  for (const char* file : files) {
#ifdef SSV_SANITIZED
    if (std::string(file) != "anchor.off") continue;
#endif
    const std::optional<TriangleMesh> mesh = test::preparedCgalMesh(file);
    if (!mesh) continue;
    const Result<ApproximateResult> r = approximate(*mesh, {});
    ASSERT_TRUE(r.ok()) << file << ": " << r.error();
    ASSERT_TRUE(r->error.unionError.has_value());
    ++ran;
    const UnionError& u = *r->error.unionError;
    const Reference ref = bruteForce(*mesh, r->ssvs, 100000);
    const double diag = r->error.bboxDiagonal;
    std::printf(
        "%s: %zu SSVs, ssv->mesh %.4f %% (brute force %.4f %%, %d samples; toolkit %lld), "
        "mesh->ssv %.4f %% (%.4f %%)\n",
        file, r->ssvs.size(), 100 * u.ssvToMesh / diag, 100 * ref.ssvToMesh / diag, ref.samples,
        static_cast<long long>(u.samples), 100 * u.meshToSsv / diag, 100 * ref.meshToSsv / diag);
    EXPECT_NEAR(u.ssvToMesh, ref.ssvToMesh, 0.03 * ref.ssvToMesh) << file;
    EXPECT_NEAR(u.meshToSsv, ref.meshToSsv, 1e-9 * diag) << file;
    const double eps = 0.5 * (ref.ssvToMesh + ref.meshToSsv);
    EXPECT_NEAR(u.epsilon, eps, 0.03 * eps) << file;
    EXPECT_GT(u.samples, 1000) << file;
  }
  if (ran == 0) GTEST_SKIP() << "no meshes in " << dir;
}

}  // namespace
}  // namespace ssv::approx
