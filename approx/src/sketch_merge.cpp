// Sketch-based region merging (Kim et al. §5.2), ray casting and refitting of edited regions.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include "ssv/approx/sketch.h"

namespace ssv::approx {

int raycastMesh(const TriangleMesh& mesh, const Ray& ray, double* tOut) {
  int best = -1;
  double bestT = std::numeric_limits<double>::infinity();
  const Vec3& o = ray.origin;
  const Vec3& d = ray.direction;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3& v0 = mesh.vertices[tri[0]];
    const Vec3 e1 = mesh.vertices[tri[1]] - v0, e2 = mesh.vertices[tri[2]] - v0;
    const Vec3 p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-300) continue;
    const double inv = 1.0 / det;
    const Vec3 s = o - v0;
    const double u = s.dot(p) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const Vec3 q = s.cross(e1);
    const double v = d.dot(q) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    const double tt = e2.dot(q) * inv;
    if (tt > 0.0 && tt < bestT) {
      bestT = tt;
      best = t;
    }
  }
  if (tOut) *tOut = bestT;
  return best;
}

namespace {

/// Appends the samples of segment a–b inside the view: the segment clipped to the NDC square
/// [−1,1]² (Liang–Barsky), its start and points every `spacing` up to its end.
void sampleSegmentInView(const Vec2& a, const Vec2& b, double spacing, std::vector<Vec2>& samples) {
  const Vec2 d = b - a;
  if (!d.allFinite()) return;  // both ends finite but the difference overflows: off screen
  // Liang–Barsky: the parameter range [t0, t1] of a + t·d inside |x|, |y| ≤ 1, and the view
  // edge each end lies on (−1: an end of the segment itself).
  double t0 = 0.0, t1 = 1.0;
  int axis0 = -1, axis1 = -1;
  double edge0 = 0.0, edge1 = 0.0;
  bool visible = true;
  for (int axis = 0; axis < 2 && visible; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      const double p = side * d[axis], q = 1.0 - side * a[axis];  // inside: t·p ≤ q
      if (p == 0.0) {
        if (q < 0.0) visible = false;
      } else if (p < 0.0 && q / p > t0) {
        t0 = q / p;
        axis0 = axis;
        edge0 = side;
      } else if (p > 0.0 && q / p < t1) {
        t1 = q / p;
        axis1 = axis;
        edge1 = side;
      }
    }
    if (t0 > t1) visible = false;
  }
  if (!visible) return;
  // A clipped end is put on its edge exactly, its other coordinate from the slope (a + t·d
  // would lose the edge to rounding when a is far away).
  auto onEdge = [&](int axis, double edge, const Vec2& end) {
    if (axis < 0) return end;
    const int o = 1 - axis;
    Vec2 r;
    r[axis] = edge;
    const double off = edge - a[axis];  // 0: the segment starts on this edge
    r[o] = off == 0.0 ? a[o] : a[o] + off * (d[o] / d[axis]);
    return r;
  };
  // Both ends clamped to the square: rounding moves a clipped end off its edge, and an end
  // that rounding put "inside" (q/p == 1 for a huge far end) is still far outside, and would
  // ask for billions of samples.
  const Vec2 u = onEdge(axis0, edge0, a).cwiseMax(-1.0).cwiseMin(1.0);
  const Vec2 v = onEdge(axis1, edge1, b).cwiseMax(-1.0).cwiseMin(1.0);
  const int steps = std::max(1, static_cast<int>(std::ceil((v - u).norm() / spacing)));
  samples.push_back(u);
  for (int k = 1; k <= steps; ++k) samples.push_back(u + (v - u) * (double(k) / steps));
}

/// Joins the regions in `hit` (at least two) into the lowest of them and compacts the labels
/// in order; fills out.oldToNew, the relabelled segmentation and out.mergedRegion.
void joinRegions(const Segmentation& seg, const std::set<int>& hit, MergeResult& out) {
  const int target = *hit.begin();
  int next = 0;
  for (int l = 0; l < seg.regionCount; ++l) {
    if (hit.count(l) && l != target) continue;
    out.oldToNew[static_cast<std::size_t>(l)] = next++;
  }
  for (int l : hit)
    out.oldToNew[static_cast<std::size_t>(l)] = out.oldToNew[static_cast<std::size_t>(target)];
  for (int& l : out.segmentation.triangleRegion) l = out.oldToNew[static_cast<std::size_t>(l)];
  for (MedialPoint& m : out.segmentation.medial)
    if (m.region >= 0 && m.region < seg.regionCount)
      m.region = out.oldToNew[static_cast<std::size_t>(m.region)];
  out.segmentation.regionCount = next;
  out.mergedRegion = out.oldToNew[static_cast<std::size_t>(target)];
}

}  // namespace

Result<MergeResult> mergeRegions(const TriangleMesh& mesh, const Segmentation& seg,
                                 const Camera& camera, const std::vector<Vec2>& stroke,
                                 const MergeOptions& options) {
  using R = Result<MergeResult>;
  if (static_cast<int>(seg.triangleRegion.size()) != mesh.numTriangles())
    return R::failure("merge: segmentation has " + std::to_string(seg.triangleRegion.size()) +
                      " triangle labels for a mesh of " + std::to_string(mesh.numTriangles()) +
                      " triangles");
  if (stroke.empty()) return R::failure("merge: empty stroke");
  for (const Vec2& p : stroke)
    if (!p.allFinite()) return R::failure("merge: stroke point is not finite");
  // Spacings below kMinSpacing are raised to it (a view holds at most ~2.9/kMinSpacing samples
  // per segment).
  constexpr double kMinSpacing = 1e-5;
  const double spacing =
      options.sampleSpacing > 0.0 ? std::max(kMinSpacing, options.sampleSpacing) : 0.005;
  // Resample the polyline inside the view (every vertex plus points at `spacing` along each
  // segment, each segment clipped to the view: what lies outside is not on screen, and a
  // far-off point would otherwise ask for an unbounded number of samples).
  std::vector<Vec2> samples;
  auto inView = [](const Vec2& p) { return std::abs(p.x()) <= 1.0 && std::abs(p.y()) <= 1.0; };
  if (stroke.size() == 1 && inView(stroke.front())) samples.push_back(stroke.front());
  for (std::size_t i = 1; i < stroke.size(); ++i)
    sampleSegmentInView(stroke[i - 1], stroke[i], spacing, samples);
  std::set<int> hit;
  for (const Vec2& s : samples) {
    const int t = raycastMesh(mesh, camera.unproject(s));
    if (t >= 0) hit.insert(seg.triangleRegion[static_cast<std::size_t>(t)]);
  }
  MergeResult out;
  out.segmentation = seg;
  out.hitRegions.assign(hit.begin(), hit.end());
  out.oldToNew.resize(static_cast<std::size_t>(seg.regionCount));
  std::iota(out.oldToNew.begin(), out.oldToNew.end(), 0);
  if (hit.size() < 2) {
    out.message = hit.empty() ? "merge: the curve hits no region"
                              : "merge: the curve hits only region " + std::to_string(*hit.begin());
    out.mergedRegion = hit.empty() ? -1 : *hit.begin();
    return out;
  }
  joinRegions(seg, hit, out);
  out.applied = true;
  out.message =
      "merged " + std::to_string(hit.size()) + " regions into " + std::to_string(out.mergedRegion);
  return out;
}

void refitRegions(const TriangleMesh& mesh, const Segmentation& seg,
                  const std::vector<int>& regions, std::vector<SSV>* ssvs,
                  const FitOptions& options) {
  ssvs->resize(static_cast<std::size_t>(seg.regionCount), SSV(PointSSV{}));
  std::vector<std::vector<int>> tris(static_cast<std::size_t>(seg.regionCount));
  for (int t = 0; t < static_cast<int>(seg.triangleRegion.size()); ++t) {
    const int l = seg.triangleRegion[static_cast<std::size_t>(t)];
    if (l >= 0 && l < seg.regionCount) tris[static_cast<std::size_t>(l)].push_back(t);
  }
  for (int r : regions) {
    if (r < 0 || r >= seg.regionCount) continue;
    if (tris[static_cast<std::size_t>(r)].empty()) {
      (*ssvs)[static_cast<std::size_t>(r)] = PointSSV{};
      continue;
    }
    (*ssvs)[static_cast<std::size_t>(r)] =
        fitSSV(mesh, tris[static_cast<std::size_t>(r)], options).ssv;
  }
}

std::vector<SSV> refitRegions(const TriangleMesh& mesh, const Segmentation& seg,
                              const FitOptions& options) {
  std::vector<SSV> out;
  std::vector<int> all(static_cast<std::size_t>(seg.regionCount));
  std::iota(all.begin(), all.end(), 0);
  refitRegions(mesh, seg, all, &out, options);
  return out;
}

}  // namespace ssv::approx
