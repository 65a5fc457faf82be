// Sheets (sheets.h): triangles with no winding-number solid on either side, covered by thin
// SSVs fitted to connected pieces that are split, worst first, until each is flat and filled.
#include "ssv/approx/sheets.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "ssv/approx/approximate.h"
#include "ssv/approx/parallel.h"
#include "ssv/approx/voxelize.h"
#include "ssv/approx/winding_number.h"
#include "union_find.h"

namespace ssv::approx {

namespace {

/// Per triangle: 1 when its connected piece (through shared vertices) is wide open: the vector
/// area of its triangles, |Σ area · unit normal| (0 for a closed surface, the opening's area for
/// an open one), is at least `ratio` times their area.
std::vector<char> sheetOpenPieces(const TriangleMesh& mesh, double ratio) {
  std::vector<int> parent(mesh.vertices.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = int(i);
  for (const auto& f : mesh.triangles)
    for (int k = 1; k < 3; ++k) {
      const int a = findRoot(parent, f[0]), b = findRoot(parent, f[std::size_t(k)]);
      if (a != b) parent[std::size_t(std::max(a, b))] = std::min(a, b);
    }
  std::vector<Vec3> vectorArea(mesh.vertices.size(), Vec3::Zero());
  std::vector<double> area(mesh.vertices.size(), 0.0);
  std::vector<int> root(mesh.triangles.size());
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    root[std::size_t(t)] = findRoot(parent, mesh.triangles[std::size_t(t)][0]);
    vectorArea[std::size_t(root[std::size_t(t)])] += 0.5 * mesh.triangleNormal(t);
    area[std::size_t(root[std::size_t(t)])] += mesh.triangleArea(t);
  }
  std::vector<char> open(mesh.triangles.size(), 0);
  for (std::size_t t = 0; t < open.size(); ++t) {
    const std::size_t r = std::size_t(root[t]);
    open[t] = area[r] > 0.0 && vectorArea[r].norm() >= ratio * area[r] ? 1 : 0;
  }
  return open;
}

}  // namespace

double resolvedMinThickness(const TriangleMesh& mesh, const SheetOptions& options) {
  if (options.minThickness > 0.0) return options.minThickness;
  return kDefaultMinThicknessFraction * mesh.bounds().diagonal();
}

std::vector<char> sheetTriangles(const TriangleMesh& mesh, const SheetOptions& options) {
  if (mesh.triangles.empty()) return {};
  return sheetTriangles(MeshSolid(mesh), options);
}

std::vector<char> sheetTriangles(const MeshSolid& solid, const SheetOptions& options) {
  const TriangleMesh& mesh = solid.mesh();
  std::vector<char> sheet(mesh.triangles.size(), 0);
  if (mesh.triangles.empty() || solid.closedConsistent()) return sheet;
  const double half = 0.5 * resolvedMinThickness(mesh, options);
  const std::vector<char> open = sheetOpenPieces(mesh, options.openRatio);
  const FastWindingNumber& wn = solid.winding();
  parallelRows(mesh.numTriangles(), 0, [&](int t) {
    const Vec3 n = mesh.triangleNormal(t);
    const double len = n.norm();
    if (!(len > 0.0)) return;
    if (open[std::size_t(t)]) {
      sheet[std::size_t(t)] = 1;
      return;
    }
    const Vec3 c = mesh.triangleCentroid(t);
    const Vec3 step = (half / len) * n;
    // The inner side first (solid for an outward-oriented closed part): when it is solid the
    // triangle is no sheet, whatever the front.
    if (std::abs(wn.at(c - step)) >= 0.5) return;
    sheet[std::size_t(t)] = std::abs(wn.at(c + step)) >= 0.5 ? 0 : 1;
  });
  return sheet;
}

namespace {

/// One piece of sheet: its triangles (positions in fitSheets' `triangles`) and its SSV.
struct SheetPiece {
  std::vector<int> items;
  SSV ssv;
  Vec3 axisU = Vec3::UnitX(), axisV = Vec3::UnitY();  ///< the core rectangle's edge directions
  double excess = 0.0;    ///< SSV volume beyond the ideal cover (area × min thickness), units³
  bool accepted = false;  ///< flat and filled enough (SheetOptions::minFill), or one triangle
};

/// Convex hull (counter-clockwise, Andrew's monotone chain) of 2-D points.
std::vector<Eigen::Vector2d> sheetHull2d(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lo = k + 1; i > 0; --i) {
    while (k >= lo && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

/// The unit 2-D direction whose bounding rectangle of `hull` has the least area, among the
/// hull's edge directions (at most 64 of them, evenly spread).
Eigen::Vector2d sheetBestDirection(const std::vector<Eigen::Vector2d>& hull) {
  Eigen::Vector2d best(1.0, 0.0);
  if (hull.size() < 3) {
    if (hull.size() == 2 && (hull[1] - hull[0]).norm() > 0.0)
      best = (hull[1] - hull[0]).normalized();
    return best;
  }
  double bestArea = std::numeric_limits<double>::infinity();
  const std::size_t n = hull.size(), stride = std::max<std::size_t>(1, n / 64);
  for (std::size_t i = 0; i < n; i += stride) {
    const Eigen::Vector2d e = hull[(i + 1) % n] - hull[i];
    if (!(e.norm() > 0.0)) continue;
    const Eigen::Vector2d d = e.normalized(), o(-d.y(), d.x());
    double s0 = std::numeric_limits<double>::infinity(), s1 = -s0, t0 = s0, t1 = -s0;
    for (const Eigen::Vector2d& q : hull) {
      s0 = std::min(s0, q.dot(d));
      s1 = std::max(s1, q.dot(d));
      t0 = std::min(t0, q.dot(o));
      t1 = std::max(t1, q.dot(o));
    }
    if ((s1 - s0) * (t1 - t0) < bestArea) {
      bestArea = (s1 - s0) * (t1 - t0);
      best = d;
    }
  }
  return best;
}

/// The principal frame (columns: largest, middle, smallest variance) of `points` about `mean`.
Mat3 sheetFrame(const std::vector<Vec3>& points, const Vec3& mean) {
  Mat3 cov = Mat3::Zero();
  for (const Vec3& p : points) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> es(cov);
  Mat3 axes;
  axes.col(0) = es.eigenvectors().col(2);
  axes.col(1) = es.eigenvectors().col(1);
  axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();
  return axes;
}

/// Fits piece.items' SSV: the least-area rectangle around the vertices projected on their
/// principal plane, lifted to the middle of their spread off it, radius max(half thickness,
/// half the spread), so it contains the vertices' convex hull.
void fitSheetPiece(const TriangleMesh& mesh, const std::vector<int>& triangles, double half,
                   const SheetOptions& options, SheetPiece* piece) {
  std::vector<int> verts;
  for (int i : piece->items)
    for (int v : mesh.triangles[std::size_t(triangles[std::size_t(i)])]) verts.push_back(v);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  std::vector<Vec3> pts;
  Vec3 mean = Vec3::Zero();
  for (int v : verts) pts.push_back(mesh.vertices[std::size_t(v)]);
  for (const Vec3& p : pts) mean += p / double(pts.size());
  const Mat3 axes = sheetFrame(pts, mean);
  std::vector<Eigen::Vector2d> flat;
  double z0 = std::numeric_limits<double>::infinity(), z1 = -z0;
  for (const Vec3& p : pts) {
    flat.emplace_back((p - mean).dot(axes.col(0)), (p - mean).dot(axes.col(1)));
    z0 = std::min(z0, (p - mean).dot(axes.col(2)));
    z1 = std::max(z1, (p - mean).dot(axes.col(2)));
  }
  const Eigen::Vector2d d = sheetBestDirection(sheetHull2d(flat));
  const Vec3 u = d.x() * axes.col(0) + d.y() * axes.col(1);
  const Vec3 w = axes.col(2);
  const Vec3 v = w.cross(u).normalized();
  double s0 = std::numeric_limits<double>::infinity(), s1 = -s0, t0 = s0, t1 = -s0;
  for (const Vec3& p : pts) {
    s0 = std::min(s0, (p - mean).dot(u));
    s1 = std::max(s1, (p - mean).dot(u));
    t0 = std::min(t0, (p - mean).dot(v));
    t1 = std::max(t1, (p - mean).dot(v));
  }
  const double sag = 0.5 * (z1 - z0), radius = std::max(half, sag);
  const Vec3 origin = mean + s0 * u + t0 * v + 0.5 * (z0 + z1) * w;
  const double tiny = 1e-9 * std::max({s1 - s0, t1 - t0, half});
  double projected = 0.0;
  for (int i : piece->items)
    projected += 0.5 * std::abs(mesh.triangleNormal(triangles[std::size_t(i)]).dot(w));
  const double rect = (s1 - s0) * (t1 - t0);
  if (s1 - s0 <= tiny)
    piece->ssv = PointSSV{origin, radius};
  else if (t1 - t0 <= tiny)
    piece->ssv = LineSSV{origin, origin + (s1 - s0) * u, radius};
  else
    piece->ssv = RectSSV{origin, (s1 - s0) * u, (t1 - t0) * v, radius};
  piece->axisU = u;
  piece->axisV = v;
  const double fill = rect > 0.0 ? projected / rect : 1.0;
  piece->accepted =
      piece->items.size() == 1 || (fill >= options.minFill && sag <= options.maxSpread * half);
  piece->excess = std::max(0.0, 2.0 * radius * rect - 2.0 * half * projected);
}

/// Splits `piece` in two across `axis` at the middle of its triangles' centroids' range (at
/// their median when that leaves one side empty). Both halves non-empty for ≥ 2 items.
std::pair<SheetPiece, SheetPiece> splitSheetPiece(const TriangleMesh& mesh,
                                                  const std::vector<int>& triangles,
                                                  const SheetPiece& piece, const Vec3& axis) {
  std::vector<std::pair<double, int>> key;
  for (int i : piece.items)
    key.emplace_back(mesh.triangleCentroid(triangles[std::size_t(i)]).dot(axis), i);
  std::stable_sort(key.begin(), key.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  const double mid = 0.5 * (key.front().first + key.back().first);
  std::size_t cut = 0;
  while (cut < key.size() && key[cut].first < mid) ++cut;
  if (cut == 0 || cut == key.size()) cut = key.size() / 2;
  std::pair<SheetPiece, SheetPiece> out;
  for (std::size_t k = 0; k < key.size(); ++k)
    (k < cut ? out.first : out.second).items.push_back(key[k].second);
  std::sort(out.first.items.begin(), out.first.items.end());
  std::sort(out.second.items.begin(), out.second.items.end());
  return out;
}

/// The initial pieces: the connected pieces of `triangles` (through shared vertices), or, when
/// there are more than maxPieces, maxPieces k-means clusters of their vertices.
std::vector<SheetPiece> initialSheetPieces(const TriangleMesh& mesh,
                                           const std::vector<int>& triangles, int maxPieces) {
  std::vector<int> parent(mesh.vertices.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = int(i);
  for (int t : triangles) {
    const auto& f = mesh.triangles[std::size_t(t)];
    for (int k = 1; k < 3; ++k) {
      const int a = findRoot(parent, f[0]), b = findRoot(parent, f[std::size_t(k)]);
      if (a != b) parent[std::size_t(std::max(a, b))] = std::min(a, b);
    }
  }
  std::vector<int> labels;
  for (int t : triangles) labels.push_back(findRoot(parent, mesh.triangles[std::size_t(t)][0]));
  int count = compactLabels(labels);
  if (count > maxPieces) {
    TriangleMesh sub;
    sub.vertices = mesh.vertices;
    for (int t : triangles) sub.triangles.push_back(mesh.triangles[std::size_t(t)]);
    labels = kMeansRegions(sub, maxPieces, 1);
    count = compactLabels(labels);
  }
  std::vector<SheetPiece> pieces(std::size_t(std::max(count, 0)));
  for (std::size_t i = 0; i < labels.size(); ++i)
    pieces[std::size_t(labels[i])].items.push_back(int(i));
  return pieces;
}

}  // namespace

std::vector<SSV> fitSheets(const TriangleMesh& mesh, const std::vector<int>& triangles,
                           const SheetOptions& options, std::vector<int>* labels) {
  if (labels) labels->assign(triangles.size(), 0);
  if (triangles.empty()) return {};
  const double half = 0.5 * resolvedMinThickness(mesh, options);
  std::vector<SheetPiece> pieces =
      initialSheetPieces(mesh, triangles, std::max(1, options.maxSSVs));
  for (SheetPiece& p : pieces) fitSheetPiece(mesh, triangles, half, options, &p);
  while (int(pieces.size()) < options.maxSSVs) {
    int worst = -1;
    for (std::size_t i = 0; i < pieces.size(); ++i)
      if (!pieces[i].accepted &&
          (worst < 0 || pieces[i].excess > pieces[std::size_t(worst)].excess))
        worst = int(i);
    if (worst < 0) break;
    const SheetPiece& w = pieces[std::size_t(worst)];
    std::pair<SheetPiece, SheetPiece> best;
    double bestExcess = std::numeric_limits<double>::infinity();
    for (const Vec3& axis : {w.axisU, w.axisV}) {
      std::pair<SheetPiece, SheetPiece> s = splitSheetPiece(mesh, triangles, w, axis);
      fitSheetPiece(mesh, triangles, half, options, &s.first);
      fitSheetPiece(mesh, triangles, half, options, &s.second);
      if (s.first.excess + s.second.excess < bestExcess) {
        bestExcess = s.first.excess + s.second.excess;
        best = std::move(s);
      }
    }
    pieces[std::size_t(worst)] = std::move(best.first);
    pieces.push_back(std::move(best.second));
  }
  std::vector<SSV> ssvs;
  for (std::size_t j = 0; j < pieces.size(); ++j) {
    ssvs.push_back(pieces[j].ssv);
    if (labels)
      for (int i : pieces[j].items) (*labels)[std::size_t(i)] = int(j);
  }
  return ssvs;
}

}  // namespace ssv::approx
