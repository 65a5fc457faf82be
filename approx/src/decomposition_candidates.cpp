// Candidate decompositions of machined parts: planar patches, the dominant frame, slab and
// section stacks. See decomposition_candidates.h.
#include "ssv/approx/decomposition_candidates.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <numeric>

#include "ssv/approx/error.h"
#include "ssv/approx/medial_segmentation.h"
#include "ssv/approx/parallel.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/approx/voxelize.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/random.h"
#include "ssv/geometry/sampling.h"

namespace ssv::approx {
namespace {

/// Normal groups (either sign) by total area, for dominantFrame.
struct NormalGroup {
  Vec3 normal;
  double area;
};

std::vector<NormalGroup> normalGroups(const TriangleMesh& mesh, const std::vector<int>& tris) {
  constexpr int kMaxGroups = 48;
  const double cosTol = std::cos(2.0 * kPi / 180.0);
  std::vector<NormalGroup> groups;
  for (int t : tris) {
    const double a = mesh.triangleArea(t);
    if (!(a > 0.0)) continue;
    const Vec3 n = mesh.triangleNormal(t).normalized();
    bool found = false;
    for (NormalGroup& g : groups) {
      if (std::abs(g.normal.dot(n)) >= cosTol) {
        g.area += a;
        found = true;
        break;
      }
    }
    if (!found && int(groups.size()) < kMaxGroups) groups.push_back({n, a});
  }
  return groups;
}

/// Bounds along frame axes of triangle t clipped to lo ≤ (frameᵀx)[axis] ≤ hi.
void addClipped(const std::array<Vec3, 3>& p, int axis, double lo, double hi, Vec3* bmin,
                Vec3* bmax, bool* any) {
  // Sutherland–Hodgman against the two planes, in frame coordinates: a triangle clipped by
  // two planes keeps at most 5 corners (each plane adds at most one).
  std::array<Vec3, 8> poly, next;
  std::size_t size = 3, nextSize = 0;
  for (std::size_t i = 0; i < 3; ++i) poly[i] = p[i];
  for (int side = 0; side < 2; ++side) {
    nextSize = 0;
    auto in = [&](const Vec3& x) { return side == 0 ? x[axis] >= lo : x[axis] <= hi; };
    const double plane = side == 0 ? lo : hi;
    for (std::size_t i = 0; i < size; ++i) {
      const Vec3& a = poly[i];
      const Vec3& b = poly[(i + 1) % size];
      if (in(a)) next[nextSize++] = a;
      if (in(a) != in(b)) {
        const double s = (plane - a[axis]) / (b[axis] - a[axis]);
        next[nextSize++] = a + s * (b - a);
      }
    }
    SSV_ASSERT(nextSize <= poly.size());
    std::swap(poly, next);
    size = nextSize;
    if (size == 0) return;
  }
  for (std::size_t i = 0; i < size; ++i) {
    *bmin = bmin->cwiseMin(poly[i]);
    *bmax = bmax->cwiseMax(poly[i]);
  }
  *any = true;
}

/// A part's triangles with its vertices in a frame's coordinates (frameᵀx), each vertex
/// transformed once.
struct FramedPart {
  std::vector<Vec3> vertices;                 ///< frame coordinates of the part's vertices
  std::vector<std::array<int, 3>> triangles;  ///< corners, indices into `vertices`
};

FramedPart framedPart(const TriangleMesh& mesh, const std::vector<int>& triangles,
                      const Mat3& frame) {
  std::vector<int> used;
  used.reserve(3 * triangles.size());
  for (int t : triangles)
    for (int v : mesh.triangles[std::size_t(t)]) used.push_back(v);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  const Mat3 toFrame = frame.transpose();
  FramedPart part;
  part.vertices.reserve(used.size());
  for (int v : used) part.vertices.push_back(toFrame * mesh.vertices[std::size_t(v)]);
  part.triangles.reserve(triangles.size());
  for (int t : triangles) {
    std::array<int, 3> f = mesh.triangles[std::size_t(t)];
    for (int& v : f) v = int(std::lower_bound(used.begin(), used.end(), v) - used.begin());
    part.triangles.push_back(f);
  }
  return part;
}

/// slabStack on a framed part: one pass over the triangles, each clipped only to the slabs its
/// extent along `axis` overlaps (the slab bounds grow with the slab index, so those form one
/// interval, found by binary search).
std::vector<SSV> slabStackOfPart(const FramedPart& part, const Mat3& frame, int axis, int n) {
  SSV_ASSERT(n >= 1 && axis >= 0 && axis < 3);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& f : part.triangles)
    for (int v : f) {
      const double c = part.vertices[std::size_t(v)][axis];
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
  std::vector<SSV> out;
  if (!(hi >= lo)) return out;
  const double w = (hi - lo) / n;
  std::vector<double> slabLo(static_cast<std::size_t>(n)), slabHi(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    slabLo[std::size_t(i)] = lo + w * i;
    slabHi[std::size_t(i)] = i + 1 == n ? hi : lo + w * (i + 1);
  }
  std::vector<Vec3> bmin(static_cast<std::size_t>(n),
                         Vec3::Constant(std::numeric_limits<double>::infinity()));
  std::vector<Vec3> bmax(static_cast<std::size_t>(n), -bmin[0]);
  std::vector<char> any(static_cast<std::size_t>(n), 0);
  for (const auto& f : part.triangles) {
    const std::array<Vec3, 3> p = {part.vertices[std::size_t(f[0])],
                                   part.vertices[std::size_t(f[1])],
                                   part.vertices[std::size_t(f[2])]};
    const double tmin = std::min({p[0][axis], p[1][axis], p[2][axis]});
    const double tmax = std::max({p[0][axis], p[1][axis], p[2][axis]});
    // Slabs i with slabHi[i] ≥ tmin and slabLo[i] ≤ tmax (both bounds non-decreasing in i).
    const std::size_t first =
        std::size_t(std::lower_bound(slabHi.begin(), slabHi.end(), tmin) - slabHi.begin());
    const std::size_t last =
        std::size_t(std::upper_bound(slabLo.begin(), slabLo.end(), tmax) - slabLo.begin());
    for (std::size_t i = first; i < last; ++i) {
      if (tmin >= slabLo[i] && tmax <= slabHi[i]) {  // within the slab: clipping keeps it whole
        for (const Vec3& x : p) {
          bmin[i] = bmin[i].cwiseMin(x);
          bmax[i] = bmax[i].cwiseMax(x);
        }
        any[i] = 1;
        continue;
      }
      bool hit = false;
      addClipped(p, axis, slabLo[i], slabHi[i], &bmin[i], &bmax[i], &hit);
      any[i] = char(any[i] | hit);
    }
  }
  for (std::size_t i = 0; i < std::size_t(n); ++i) {
    if (!any[i]) continue;
    bmin[i][axis] = slabLo[i];
    bmax[i][axis] = slabHi[i];
    out.push_back(
        inscribedSSV(frame * (0.5 * (bmin[i] + bmax[i])), frame, 0.5 * (bmax[i] - bmin[i])));
  }
  return out;
}

/// Largest rectangle of set cells of the nu × nv mask (u fastest), by the histogram method;
/// ties to the first found (lowest top row v1, then lowest u). Returns its area (0: none).
int largestRectangle(const std::vector<std::uint8_t>& mask, int nu, int nv, int* u0, int* v0,
                     int* u1, int* v1) {
  std::vector<int> height(std::size_t(nu), 0), stack;
  int best = 0;
  for (int v = 0; v < nv; ++v) {
    for (int u = 0; u < nu; ++u)
      height[std::size_t(u)] = mask[std::size_t(u + nu * v)] ? height[std::size_t(u)] + 1 : 0;
    stack.clear();
    for (int u = 0; u <= nu; ++u) {
      const int h = u < nu ? height[std::size_t(u)] : 0;
      while (!stack.empty() && height[std::size_t(stack.back())] >= h) {
        const int top = stack.back();
        stack.pop_back();
        const int hh = height[std::size_t(top)];
        const int left = stack.empty() ? 0 : stack.back() + 1;
        const int area = hh * (u - left);
        if (area > best) {
          best = area;
          *u0 = left;
          *u1 = u - 1;
          *v0 = v - hh + 1;
          *v1 = v;
        }
      }
      stack.push_back(u);
    }
  }
  return best;
}

}  // namespace

double planarPatchFraction(const TriangleMesh& mesh) {
  const int T = mesh.numTriangles();
  if (T == 0) return 0.0;
  const std::vector<std::array<int, 3>> nb = triangleNeighbors(mesh);
  std::vector<Vec3> normal(static_cast<std::size_t>(T));
  std::vector<double> area(static_cast<std::size_t>(T));
  double total = 0.0;
  for (int t = 0; t < T; ++t) {
    normal[std::size_t(t)] = mesh.triangleNormal(t).normalized();
    area[std::size_t(t)] = mesh.triangleArea(t);
    total += area[std::size_t(t)];
  }
  if (!(total > 0.0)) return 0.0;
  // Patches grow from a seed (the lowest unvisited triangle) over edges to triangles whose
  // normal is within 1° of the seed's: comparing with the neighbour instead would chain a
  // finely tessellated curved surface (a sphere of 300k triangles) into one "plane".
  const double cosTol = std::cos(kPi / 180.0);
  std::vector<char> seen(std::size_t(T), 0);
  std::vector<int> stack;
  double planar = 0.0;
  for (int seed = 0; seed < T; ++seed) {
    if (seen[std::size_t(seed)]) continue;
    seen[std::size_t(seed)] = 1;
    const Vec3 n = normal[std::size_t(seed)];
    double patch = 0.0;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      patch += area[std::size_t(t)];
      for (int u : nb[std::size_t(t)]) {
        if (u < 0 || seen[std::size_t(u)] || !(normal[std::size_t(u)].dot(n) > cosTol)) continue;
        seen[std::size_t(u)] = 1;
        stack.push_back(u);
      }
    }
    if (patch >= 0.002 * total) planar += patch;
  }
  return planar / total;
}

SSV inscribedSSV(const Vec3& center, const Mat3& frame, const Vec3& halfExtents) {
  std::array<int, 3> order = {0, 1, 2};  // axes by decreasing half extent
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return halfExtents[a] > halfExtents[b]; });
  const double r = std::max(0.0, halfExtents[order[2]]);
  const double h0 = std::max(0.0, halfExtents[order[0]] - r);
  const double h1 = std::max(0.0, halfExtents[order[1]] - r);
  const Vec3 u0 = frame.col(order[0]), u1 = frame.col(order[1]);
  if (h0 <= 1e-12 * std::max(r, 1e-300)) return PointSSV{center, r};
  if (h1 <= 1e-12 * std::max(h0, 1e-300)) return LineSSV{center - h0 * u0, center + h0 * u0, r};
  return RectSSV{center - h0 * u0 - h1 * u1, 2.0 * h0 * u0, 2.0 * h1 * u1, r};
}

Mat3 dominantFrame(const TriangleMesh& mesh, const std::vector<int>& triangles,
                   const Mat3& fallback) {
  const std::vector<NormalGroup> groups = normalGroups(mesh, triangles);
  const double sinTol = std::sin(2.0 * kPi / 180.0);
  int first = -1;
  for (int g = 0; g < int(groups.size()); ++g)
    if (first < 0 || groups[std::size_t(g)].area > groups[std::size_t(first)].area) first = g;
  Vec3 e0 = first >= 0 ? groups[std::size_t(first)].normal : Vec3(fallback.col(0));
  int second = -1;
  for (int g = 0; g < int(groups.size()); ++g) {
    if (g == first || std::abs(groups[std::size_t(g)].normal.dot(e0)) > sinTol) continue;
    if (second < 0 || groups[std::size_t(g)].area > groups[std::size_t(second)].area) second = g;
  }
  Vec3 e1;
  if (second >= 0) {
    e1 = groups[std::size_t(second)].normal;
  } else {
    // The fallback axis least parallel to e0.
    int k = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(fallback.col(c).dot(e0)) < std::abs(fallback.col(k).dot(e0))) k = c;
    e1 = fallback.col(k);
  }
  e1 = (e1 - e1.dot(e0) * e0).normalized();
  Mat3 f;
  f.col(0) = e0;
  f.col(1) = e1;
  f.col(2) = e0.cross(e1);
  return f;
}

std::vector<SSV> slabStack(const TriangleMesh& mesh, const std::vector<int>& triangles,
                           const Mat3& frame, int axis, int n) {
  SSV_ASSERT(n >= 1 && axis >= 0 && axis < 3);
  return slabStackOfPart(framedPart(mesh, triangles, frame), frame, axis, n);
}

SectionVolume::SectionVolume(const TriangleMesh& mesh, const std::vector<int>& triangles,
                             const Mat3& frame, int cells)
    : frame_(frame) {
  // The part's own vertices only (a mesh of many small parts must not copy all of them each).
  std::vector<int> used;
  for (int t : triangles)
    for (int v : mesh.triangles[std::size_t(t)]) used.push_back(v);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  TriangleMesh part;
  const Mat3 toFrame = frame.transpose();
  Aabb box;
  for (int v : used) {
    part.vertices.push_back(toFrame * mesh.vertices[std::size_t(v)]);
    box.extend(part.vertices.back());
  }
  auto local = [&](int v) {
    return int(std::lower_bound(used.begin(), used.end(), v) - used.begin());
  };
  for (int t : triangles) {
    const auto& tr = mesh.triangles[std::size_t(t)];
    part.triangles.push_back({local(tr[0]), local(tr[1]), local(tr[2])});
  }
  for (int a = 0; a < 3; ++a) {
    lo_[a] = box.min[a];
    hi_[a] = box.max[a];
  }
  if (part.triangles.empty()) return;
  voxels_ = voxelizeInterior(part, makeGridSpec(box, std::max(2, cells), 1));
}

std::vector<SSV> SectionVolume::sectionSlabs(int axis, int n, int maxPerSlab,
                                             double minFraction) const {
  SSV_ASSERT(n >= 1 && axis >= 0 && axis < 3 && maxPerSlab >= 1);
  std::vector<SSV> out;
  if (voxels_.insideCount == 0) return out;
  const GridSpec& g = voxels_.grid;
  const int dims[3] = {g.nx, g.ny, g.nz};
  const int p = (axis + 1) % 3, q = (axis + 2) % 3;
  const int nu = dims[p], nv = dims[q];
  const double h = g.cellSize;
  const double w = (hi_[axis] - lo_[axis]) / n;
  std::vector<int> count(std::size_t(nu) * std::size_t(nv));
  std::vector<std::uint8_t> mask(count.size());
  for (int i = 0; i < n; ++i) {
    const double a = lo_[axis] + w * i, b = i + 1 == n ? hi_[axis] : lo_[axis] + w * (i + 1);
    // Cell layers whose centres lie in [a, b]; else the one nearest the middle.
    int k0 = int(std::ceil((a - g.origin[axis]) / h - 0.5));
    int k1 = int(std::floor((b - g.origin[axis]) / h - 0.5));
    if (k1 < k0) k0 = k1 = int(std::floor((0.5 * (a + b) - g.origin[axis]) / h));
    k0 = std::clamp(k0, 0, dims[axis] - 1);
    k1 = std::clamp(k1, 0, dims[axis] - 1);
    std::fill(count.begin(), count.end(), 0);
    for (int k = k0; k <= k1; ++k)
      for (int v = 0; v < nv; ++v)
        for (int u = 0; u < nu; ++u) {
          int idx[3];
          idx[axis] = k;
          idx[p] = u;
          idx[q] = v;
          count[std::size_t(u + nu * v)] +=
              voxels_.inside[std::size_t(g.index(idx[0], idx[1], idx[2]))];
        }
    const int layers = k1 - k0 + 1;
    int occupied = 0;
    for (std::size_t c = 0; c < count.size(); ++c) {
      mask[c] = 2 * count[c] >= layers && count[c] > 0;
      occupied += mask[c];
    }
    if (occupied == 0) continue;
    for (int r = 0; r < maxPerSlab; ++r) {
      int u0 = 0, v0 = 0, u1 = 0, v1 = 0;
      const int area = largestRectangle(mask, nu, nv, &u0, &v0, &u1, &v1);
      if (area == 0 || area < minFraction * occupied) break;
      for (int v = v0; v <= v1; ++v)
        for (int u = u0; u <= u1; ++u) mask[std::size_t(u + nu * v)] = 0;
      Vec3 bmin, bmax;
      bmin[axis] = a;
      bmax[axis] = b;
      bmin[p] = g.origin[p] + h * u0;
      bmax[p] = g.origin[p] + h * (u1 + 1);
      bmin[q] = g.origin[q] + h * v0;
      bmax[q] = g.origin[q] + h * (v1 + 1);
      for (int c : {p, q}) {  // the outer cells reach beyond the part by up to half a cell
        bmin[c] = std::max(bmin[c], lo_[c]);
        bmax[c] = std::min(bmax[c], hi_[c]);
      }
      out.push_back(inscribedSSV(frame_ * (0.5 * (bmin + bmax)), frame_, 0.5 * (bmax - bmin)));
    }
  }
  return out;
}

std::vector<int> nearestSSVRegions(const TriangleMesh& mesh, const std::vector<SSV>& ssvs) {
  SSV_ASSERT(!ssvs.empty());
  std::vector<int> region(mesh.triangles.size(), 0);
  // |sd_j(c)| ≥ sd_j(c) ≥ (distance from c to j's core box) − r_j: an SSV whose bound exceeds
  // a distance already known (the previous triangle's SSV's, then the best so far) by more
  // than `slack` (far above the rounding of either) cannot be the nearest, nor tie with it, so
  // it is not evaluated; the pick is the loop's over every SSV.
  const std::size_t m = ssvs.size();
  std::vector<Aabb> cores(m);
  std::vector<double> radii(m);
  Aabb all = mesh.bounds();
  for (std::size_t j = 0; j < m; ++j) {
    radii[j] = radiusOf(ssvs[j]);
    const Aabb box = ssvBounds(ssvs[j]);
    cores[j].min = box.min + Vec3::Constant(radii[j]);
    cores[j].max = box.max - Vec3::Constant(radii[j]);
    all.extend(box);
  }
  const double slack = 1e-9 * all.diagonal();
  int last = 0;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Vec3 c = mesh.triangleCentroid(t);
    const double known = std::abs(signedDistance(ssvs[std::size_t(last)], c));
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < m; ++j) {
      if (!(cores[j].min.array() > cores[j].max.array()).any()) {
        const Vec3 gap = (cores[j].min - c).cwiseMax(c - cores[j].max).cwiseMax(0.0);
        if (std::sqrt(gap.squaredNorm()) - radii[j] > std::min(best, known) + slack) continue;
      }
      const double d = std::abs(signedDistance(ssvs[j], c));
      if (d < best) {
        best = d;
        region[std::size_t(t)] = int(j);
      }
    }
    last = region[std::size_t(t)];
  }
  return region;
}

namespace {

/// slabDecompositions' hole-aware half: per frame, axis, slab count and rectangles per slab,
/// each component's SectionVolume slabs (a component too thin for its grid: its slab stack).
/// The (frame, axis, count) groups are built in parallel and appended in order.
void sectionDecompositions(const TriangleMesh& mesh, const std::vector<std::vector<int>>& parts,
                           const std::vector<std::array<Mat3, 2>>& frames,
                           const std::vector<std::array<FramedPart, 2>>& framed,
                           const std::vector<std::array<Vec3, 2>>& extent, int budget,
                           std::vector<Decomposition>* out) {
  static constexpr int kSlabs[] = {1, 2, 3, 4, 5, 6, 8, 10};
  static constexpr int kPerSlab[] = {1, 2, 3, 4, 6, 8};
  constexpr int kSlabCounts = int(std::size(kSlabs));
  const std::size_t C = parts.size();
  // One volume at a time (each voxelisation runs on all cores; a soup's winding-number tree
  // is the largest buffer of the stage).
  std::vector<std::array<std::unique_ptr<SectionVolume>, 2>> volumes(C);
  for (std::size_t c = 0; c < C; ++c)
    for (std::size_t f = 0; f < 2; ++f)
      volumes[c][f] = std::make_unique<SectionVolume>(mesh, parts[c], frames[c][f]);
  std::vector<std::vector<Decomposition>> groups(std::size_t(2 * 3 * kSlabCounts));
  parallelRows(int(groups.size()), 0, [&](int g) {
    const int f = g / (3 * kSlabCounts), axis = (g / kSlabCounts) % 3, n = kSlabs[g % kSlabCounts];
    double maxExtent = 0.0;
    for (std::size_t c = 0; c < C; ++c)
      maxExtent = std::max(maxExtent, extent[c][std::size_t(f)][axis]);
    std::size_t previous = 0;  // more rectangles allowed but none added: the same SSVs
    for (int k : kPerSlab) {
      Decomposition cand;
      cand.name = "sections";
      for (std::size_t c = 0; c < C; ++c) {
        const double e = extent[c][std::size_t(f)][axis];
        const int nc = std::max(1, int(std::lround(n * (maxExtent > 0.0 ? e / maxExtent : 1.0))));
        std::vector<SSV> s = volumes[c][std::size_t(f)]->sectionSlabs(axis, nc, k);
        if (s.empty())
          s = slabStackOfPart(framed[c][std::size_t(f)], frames[c][std::size_t(f)], axis, nc);
        cand.ssvs.insert(cand.ssvs.end(), s.begin(), s.end());
      }
      if (cand.ssvs.size() == previous || int(cand.ssvs.size()) > budget) break;
      previous = cand.ssvs.size();
      groups[std::size_t(g)].push_back(std::move(cand));
    }
  });
  for (std::vector<Decomposition>& group : groups)
    for (Decomposition& cand : group) out->push_back(std::move(cand));
}

}  // namespace

std::vector<Decomposition> slabDecompositions(const TriangleMesh& mesh,
                                              const std::vector<int>& components,
                                              int componentCount,
                                              const std::vector<Mat3>& pcaFrames, int budget) {
  SSV_ASSERT(int(pcaFrames.size()) == componentCount);
  std::vector<std::vector<int>> parts(static_cast<std::size_t>(componentCount));
  for (std::size_t t = 0; t < components.size(); ++t)
    parts[std::size_t(components[t])].push_back(int(t));
  // Frames per component: dominant normals, then PCA.
  std::vector<std::array<Mat3, 2>> frames(static_cast<std::size_t>(componentCount));
  std::vector<std::array<Vec3, 2>> extent(static_cast<std::size_t>(componentCount));
  for (int c = 0; c < componentCount; ++c) {
    const auto& tri = parts[std::size_t(c)];
    frames[std::size_t(c)] = {dominantFrame(mesh, tri, pcaFrames[std::size_t(c)]),
                              pcaFrames[std::size_t(c)]};
    for (int f = 0; f < 2; ++f) {
      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
      for (int t : tri)
        for (int v : mesh.triangles[std::size_t(t)]) {
          const Vec3 p =
              frames[std::size_t(c)][std::size_t(f)].transpose() * mesh.vertices[std::size_t(v)];
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
      extent[std::size_t(c)][std::size_t(f)] = hi - lo;
    }
  }
  // The parts in their frames (each vertex transformed once per frame), then the candidates
  // (frame, axis, count) in order, up to the first count beyond the budget per (frame, axis),
  // built in parallel (each writes only its own).
  std::vector<std::array<FramedPart, 2>> framed(static_cast<std::size_t>(componentCount));
  parallelRows(2 * componentCount, 0, [&](int r) {
    const std::size_t c = std::size_t(r / 2), f = std::size_t(r % 2);
    framed[c][f] = framedPart(mesh, parts[c], frames[c][f]);
  });
  struct SlabJob {
    int frame, axis;
    std::vector<int> perPart;
  };
  std::vector<SlabJob> jobs;
  static constexpr int kCounts[] = {1, 2, 3, 4, 5, 6, 7, 8, 10, 12, 14, 16, 20};
  for (int f = 0; f < 2; ++f)
    for (int axis = 0; axis < 3; ++axis) {
      double maxExtent = 0.0;
      for (int c = 0; c < componentCount; ++c)
        maxExtent = std::max(maxExtent, extent[std::size_t(c)][std::size_t(f)][axis]);
      for (int n : kCounts) {
        std::vector<int> perPart(static_cast<std::size_t>(componentCount));
        int total = 0;
        for (int c = 0; c < componentCount; ++c) {
          const double e = extent[std::size_t(c)][std::size_t(f)][axis];
          perPart[std::size_t(c)] =
              std::max(1, int(std::lround(n * (maxExtent > 0.0 ? e / maxExtent : 1.0))));
          total += perPart[std::size_t(c)];
        }
        if (total > budget) break;
        jobs.push_back({f, axis, std::move(perPart)});
      }
    }
  std::vector<Decomposition> slabs(jobs.size());
  parallelRows(int(jobs.size()), 0, [&](int i) {
    const SlabJob& job = jobs[std::size_t(i)];
    Decomposition& cand = slabs[std::size_t(i)];
    cand.name = "slabs";
    for (int c = 0; c < componentCount; ++c) {
      const std::vector<SSV> s = slabStackOfPart(framed[std::size_t(c)][std::size_t(job.frame)],
                                                 frames[std::size_t(c)][std::size_t(job.frame)],
                                                 job.axis, job.perPart[std::size_t(c)]);
      cand.ssvs.insert(cand.ssvs.end(), s.begin(), s.end());
    }
  });
  std::vector<Decomposition> out;
  for (Decomposition& cand : slabs)
    if (!cand.ssvs.empty()) out.push_back(std::move(cand));
  sectionDecompositions(mesh, parts, frames, framed, extent, budget, &out);
  return out;
}

}  // namespace ssv::approx
