// The k-means baseline segmentation: Lloyd's k-means of the mesh vertices
// with k-means++ seeding (Arthur & Vassilvitskii 2007), triangles to the cluster nearest their
// centroid. Deterministic: ssv::Rng (xoshiro256** seeded by splitmix64), fixed iteration order.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "ssv/approx/approximate.h"
#include "ssv/geometry/random.h"

namespace ssv::approx {
namespace {

int nearestCenter(const Vec3& p, const std::vector<Vec3>& centers, double* d2Out = nullptr) {
  int best = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < centers.size(); ++c) {
    const double d = (p - centers[c]).squaredNorm();
    if (d < bestD) {
      bestD = d;
      best = static_cast<int>(c);
    }
  }
  if (d2Out) *d2Out = bestD;
  return best;
}

/// nearestCenter(p, centers) for a point whose previous centre is `a`: a centre c with
/// apart[a·k + c] = |c − a| > 2·|p − a| + slack is farther from p than a, and is not evaluated.
int kMeansNearestPruned(const Vec3& p, const std::vector<Vec3>& centers, int a,
                        const std::vector<double>& apart, double slack) {
  const std::size_t k = centers.size();
  const double reach = 2.0 * (p - centers[std::size_t(a)]).norm() + slack;
  const double* row = &apart[std::size_t(a) * k];
  int best = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < k; ++c) {
    if (row[c] > reach) continue;
    const double d = (p - centers[c]).squaredNorm();
    if (d < bestD) {
      bestD = d;
      best = static_cast<int>(c);
    }
  }
  return best;
}

}  // namespace

std::vector<int> kMeansRegions(const TriangleMesh& mesh, int clusters, std::uint64_t seed,
                               int maxIterations) {
  std::vector<int> labels(mesh.triangles.size(), 0);
  if (mesh.triangles.empty() || clusters <= 1) return labels;

  // Vertices used by a triangle, in index order.
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const auto& f : mesh.triangles) {
    for (int v : f) used[static_cast<std::size_t>(v)] = 1;
  }
  std::vector<Vec3> pts;
  for (std::size_t v = 0; v < used.size(); ++v) {
    if (used[v]) pts.push_back(mesh.vertices[v]);
  }
  const int k = std::min<int>(clusters, static_cast<int>(pts.size()));

  // k-means++ seeding: first centre uniform, then proportional to D².
  Rng rng(seed);
  std::vector<Vec3> centers;
  centers.reserve(static_cast<std::size_t>(k));
  centers.push_back(pts[static_cast<std::size_t>(rng.below(pts.size()))]);
  std::vector<double> d2(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) d2[i] = (pts[i] - centers[0]).squaredNorm();
  while (static_cast<int>(centers.size()) < k) {
    double total = 0.0;
    for (double d : d2) total += d;
    std::size_t pick = 0;
    if (total > 0.0) {
      const double target = rng.uniform() * total;
      double acc = 0.0;
      pick = pts.size() - 1;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        acc += d2[i];
        if (acc > target && d2[i] > 0.0) {
          pick = i;
          break;
        }
      }
    } else {
      break;  // all points coincide with centres: fewer distinct clusters
    }
    centers.push_back(pts[pick]);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      d2[i] = std::min(d2[i], (pts[i] - centers.back()).squaredNorm());
    }
  }

  // Lloyd iterations until assignments stop changing. From the second on, a point's centre
  // c is skipped when |c − a| exceeds twice its distance to its previous centre a by more than
  // `slack` (far above the rounding): c is then farther than a (triangle inequality), so it
  // can neither be the nearest nor tie with it, and the pick is nearestCenter's.
  Aabb box;
  for (const Vec3& p : pts) box.extend(p);
  const double slack = 1e-9 * std::max(box.diagonal(), 1e-300);
  const std::size_t kc = centers.size();
  std::vector<double> apart(kc * kc);
  std::vector<int> assign(pts.size(), -1);
  for (int it = 0; it < maxIterations; ++it) {
    bool changed = false;
    for (std::size_t a = 0; a < kc; ++a)
      for (std::size_t c = 0; c < kc; ++c) apart[a * kc + c] = (centers[a] - centers[c]).norm();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const int c = it == 0 ? nearestCenter(pts[i], centers)
                            : kMeansNearestPruned(pts[i], centers, assign[i], apart, slack);
      if (c != assign[i]) {
        assign[i] = c;
        changed = true;
      }
    }
    if (!changed) break;
    std::vector<Vec3> sum(centers.size(), Vec3::Zero());
    std::vector<int> cnt(centers.size(), 0);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      sum[static_cast<std::size_t>(assign[i])] += pts[i];
      ++cnt[static_cast<std::size_t>(assign[i])];
    }
    for (std::size_t c = 0; c < centers.size(); ++c) {
      if (cnt[c] > 0) centers[c] = sum[c] / cnt[c];  // an empty cluster keeps its centre
    }
  }

  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    labels[t] = nearestCenter(mesh.triangleCentroid(static_cast<int>(t)), centers);
  }
  compactLabels(labels);
  return labels;
}

}  // namespace ssv::approx
