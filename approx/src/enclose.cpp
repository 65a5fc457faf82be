// Enclosing fits: radii grown until the union covers every mesh triangle. See enclose.h.
#include "ssv/approx/enclose.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "ssv/geometry/assert.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"

namespace ssv::approx {
namespace {

/// The radius SSV s needs to hold the points `pts` (their largest core distance).
double radiusToHold(const SSV& s, const Vec3* pts, int n) {
  double r = 0.0;
  for (int i = 0; i < n; ++i) r = std::max(r, distanceToCore(s, pts[i]));
  return r;
}

SSV withRadiusOf(SSV s, double r) {
  std::visit([&](auto& v) { v.radius = r; }, s);
  return s;
}

/// The pieces encloseTriangle settled (each held whole by at least one SSV) and the SSVs grown.
struct EnclosePieces {
  std::vector<std::array<Vec3, 3>> pieces;
  std::vector<char> grown;
};

/// Shrinks each SSV's radius, largest volume first, to the least that still holds every piece
/// no other SSV holds (at least min(its radius, floor)): coverage is kept exactly, and growth
/// made redundant by later growth is taken back.
void shrinkRadii(const EnclosePieces& work, double margin, double floor, std::vector<SSV>* ssvs) {
  const std::size_t m = ssvs->size(), n = work.pieces.size();
  std::vector<char> holds(n * m, 0);
  std::vector<int> count(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j)
      if (radiusToHold((*ssvs)[j], work.pieces[i].data(), 3) <= radiusOf((*ssvs)[j])) {
        holds[i * m + j] = 1;
        ++count[i];
      }
  std::vector<std::size_t> order(m);
  for (std::size_t j = 0; j < m; ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return ssvVolume((*ssvs)[x]) > ssvVolume((*ssvs)[y]);
  });
  for (std::size_t j : order) {
    SSV& s = (*ssvs)[j];
    double need = std::min(radiusOf(s), floor);
    for (std::size_t i = 0; i < n; ++i)
      if (holds[i * m + j] && count[i] == 1)
        need = std::max(need, radiusToHold(s, work.pieces[i].data(), 3) + margin);
    if (need >= radiusOf(s)) continue;
    s = withRadiusOf(s, need);
    for (std::size_t i = 0; i < n; ++i)
      if (holds[i * m + j] && radiusToHold(s, work.pieces[i].data(), 3) > need) {
        holds[i * m + j] = 0;
        --count[i];
        SSV_ASSERT(count[i] >= 1);
      }
  }
}

/// Covers the triangle (a, b, c): kept when one SSV holds its corners, split while larger
/// than splitEdge (and above maxDepth), else the SSV whose radius grows over it for the
/// smallest volume increase is grown.
void encloseTriangle(const Vec3& a, const Vec3& b, const Vec3& c, int depth, double splitEdge,
                     const EncloseOptions& o, double margin, EncloseResult* res,
                     EnclosePieces* work) {
  const Vec3 pts[3] = {a, b, c};
  std::vector<SSV>& s = res->ssvs;
  for (const SSV& v : s)
    if (radiusToHold(v, pts, 3) <= radiusOf(v)) {
      work->pieces.push_back({a, b, c});
      return;
    }
  const double edge = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  if (depth < o.maxDepth && edge > splitEdge) {
    const Vec3 ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
    encloseTriangle(a, ab, ca, depth + 1, splitEdge, o, margin, res, work);
    encloseTriangle(ab, b, bc, depth + 1, splitEdge, o, margin, res, work);
    encloseTriangle(ca, bc, c, depth + 1, splitEdge, o, margin, res, work);
    encloseTriangle(ab, bc, ca, depth + 1, splitEdge, o, margin, res, work);
    return;
  }
  std::size_t best = 0;
  double bestCost = std::numeric_limits<double>::infinity(), bestRadius = 0.0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double r = radiusToHold(s[j], pts, 3) + margin;
    const double cost = ssvVolume(withRadiusOf(s[j], r)) - ssvVolume(s[j]);
    if (cost < bestCost) {
      bestCost = cost;
      best = j;
      bestRadius = r;
    }
  }
  res->volumeAdded += bestCost;
  s[best] = withRadiusOf(s[best], bestRadius);
  work->grown[best] = 1;
  work->pieces.push_back({a, b, c});
}

/// max(0, min_j sd_j(x)) over each triangle's corners, edge midpoints and centroid.
double worstUncoveredPoint(const TriangleMesh& mesh, const std::vector<SSV>& ssvs) {
  double worst = 0.0;
  for (const auto& tri : mesh.triangles) {
    const Vec3 &a = mesh.vertices[std::size_t(tri[0])], &b = mesh.vertices[std::size_t(tri[1])],
               &c = mesh.vertices[std::size_t(tri[2])];
    for (const Vec3& x : {a, b, c, Vec3(0.5 * (a + b)), Vec3(0.5 * (b + c)), Vec3(0.5 * (c + a)),
                          Vec3((a + b + c) / 3.0)}) {
      double best = std::numeric_limits<double>::infinity();
      for (const SSV& s : ssvs) best = std::min(best, signedDistance(s, x));
      worst = std::max(worst, best);
    }
  }
  return worst;
}

}  // namespace

EncloseResult encloseMesh(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                          const EncloseOptions& options) {
  SSV_ASSERT(!ssvs.empty());
  EncloseResult res;
  res.ssvs = ssvs;
  const double diag = mesh.bounds().diagonal();
  EnclosePieces work;
  work.grown.assign(ssvs.size(), 0);
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const auto& tri = mesh.triangles[std::size_t(t)];
    encloseTriangle(mesh.vertices[std::size_t(tri[0])], mesh.vertices[std::size_t(tri[1])],
                    mesh.vertices[std::size_t(tri[2])], 0, options.splitEdge * diag, options,
                    options.margin * diag, &res, &work);
  }
  shrinkRadii(work, options.margin * diag, 1e-3 * diag, &res.ssvs);
  for (std::size_t j = 0; j < ssvs.size(); ++j)
    res.grown += radiusOf(res.ssvs[j]) > radiusOf(ssvs[j]) ? 1 : 0;
  res.worstUncovered = worstUncoveredPoint(mesh, res.ssvs);
  return res;
}

}  // namespace ssv::approx
