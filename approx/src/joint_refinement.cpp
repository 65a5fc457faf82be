// Joint refinement of all SSVs against the union error with a volume term. See
// joint_refinement.h.
#include "ssv/approx/joint_refinement.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

#include "closest_hits.h"
#include "ssv/approx/error.h"
#include "ssv/approx/parallel.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/approx/voxelize.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/random.h"
#include "ssv/geometry/sampling.h"
#include "union_distance.h"

namespace ssv::approx {
namespace {

/// Parameters of one SSV (unused entries stay 0): point [centre 0–2, radius 3]; line [a 0–2,
/// b 3–5, radius 6]; rectangle [centre 0–2, frame rotation 3–5 (radians, about the centre),
/// half-extent along u 6, along v 7, radius 8].
using JointVec = Eigen::Matrix<double, 9, 1>;
using JointMat = Eigen::Matrix<double, 9, 9>;

/// One SSV in the refinement's parameters.
struct JointSsv {
  SSVKind kind = SSVKind::kPoint;
  Vec3 p0 = Vec3::Zero();           ///< point: centre; line: a; rectangle: centre
  Vec3 p1 = Vec3::Zero();           ///< line: b
  Mat3 frame = Mat3::Identity();    ///< rectangle: columns u ∥ edge0, v ∥ edge1, normal
  double halfA = 0.0, halfB = 0.0;  ///< rectangle: half-extents along u and v
  double radius = 0.0;
};

JointSsv toJoint(const SSV& s) {
  JointSsv j;
  j.kind = kindOf(s);
  if (const auto* p = std::get_if<PointSSV>(&s)) {
    j.p0 = p->center;
    j.radius = p->radius;
  } else if (const auto* l = std::get_if<LineSSV>(&s)) {
    j.p0 = l->a;
    j.p1 = l->b;
    j.radius = l->radius;
  } else {
    const RectSSV& r = std::get<RectSSV>(s);
    j.p0 = r.center();
    j.halfA = 0.5 * r.edge0.norm();
    j.halfB = 0.5 * r.edge1.norm();
    const Vec3 u = j.halfA > 0.0 ? Vec3(r.edge0.normalized()) : Vec3::UnitX();
    Vec3 v = r.edge1 - r.edge1.dot(u) * u;
    v = v.norm() > 0.0 ? Vec3(v.normalized()) : Vec3(u.unitOrthogonal());
    j.frame.col(0) = u;
    j.frame.col(1) = v;
    j.frame.col(2) = u.cross(v);
    j.radius = r.radius;
  }
  return j;
}

SSV fromJoint(const JointSsv& j) {
  switch (j.kind) {
    case SSVKind::kPoint:
      return PointSSV{j.p0, j.radius};
    case SSVKind::kLine:
      return LineSSV{j.p0, j.p1, j.radius};
    case SSVKind::kRect:
      break;
  }
  const Vec3 u = j.frame.col(0), v = j.frame.col(1);
  return RectSSV{j.p0 - j.halfA * u - j.halfB * v, 2.0 * j.halfA * u, 2.0 * j.halfB * v, j.radius};
}

/// ∂(dir · p)/∂θ for the surface point p = c + r·m of `s`, held at its core point c (a
/// segment's parameter, a rectangle's in-plane coordinates and clamped sides fixed) and its
/// outward normal m.
JointVec surfaceGradient(const JointSsv& s, const Vec3& c, const Vec3& m, const Vec3& dir) {
  JointVec g = JointVec::Zero();
  g.segment<3>(0) = dir;
  if (s.kind == SSVKind::kPoint) {
    g[3] = m.dot(dir);
  } else if (s.kind == SSVKind::kLine) {
    double t = 0.0;
    closestPointOnSegment(c, s.p0, s.p1, &t);
    g.segment<3>(0) = (1.0 - t) * dir;
    g.segment<3>(3) = t * dir;
    g[6] = m.dot(dir);
  } else {
    const Vec3 q = c - s.p0;
    g.segment<3>(3) = (q + s.radius * m).cross(dir);
    const double a = q.dot(s.frame.col(0)), b = q.dot(s.frame.col(1));
    const double ua = s.frame.col(0).dot(dir), vb = s.frame.col(1).dot(dir);
    // On a clamped side the core point moves with the half-extent; a zero extent grows
    // towards dir.
    if (std::abs(a) >= s.halfA * (1.0 - 1e-9))
      g[6] = s.halfA > 0.0 ? std::copysign(ua, a) : std::abs(ua);
    if (std::abs(b) >= s.halfB * (1.0 - 1e-9))
      g[7] = s.halfB > 0.0 ? std::copysign(vb, b) : std::abs(vb);
    g[8] = m.dot(dir);
  }
  return g;
}

/// Signed distance of x to `s` (`flat` = fromJoint(s)) and its gradient in s's parameters.
JointVec signedDistanceGradient(const JointSsv& s, const SSV& flat, const Vec3& x, double* sd) {
  const Vec3 c = closestPointOnCore(flat, x);
  const Vec3 d = x - c;
  const double len = d.norm();
  *sd = len - s.radius;
  Vec3 n = s.kind == SSVKind::kRect ? Vec3(s.frame.col(2)) : Vec3::UnitX();
  if (len > 0.0) n = d / len;
  return -surfaceGradient(s, c, n, n);
}

/// One weighted residual e (mesh units) of SSV `ssv` with its gradient.
struct JointResidual {
  int ssv = 0;
  double e = 0.0;
  double weight = 0.0;  ///< before the term's normalisation
  JointVec gradient = JointVec::Zero();
};

/// The residuals of one term, in a fixed order, and the sum of their weights.
struct JointTerm {
  std::vector<JointResidual> residuals;
  double totalWeight = 0.0;
};

/// What stays fixed over the refinement: the mesh, its BVH, the vertex subset and the volume
/// term's cells.
struct JointProblem {
  const TriangleMesh& mesh;
  const TriangleBvh& bvh;
  std::vector<Vec3> vertices;      ///< strided subset of the used vertices
  std::vector<Vec3> insideCells;   ///< grid cell centres inside the mesh
  std::vector<Vec3> outsideCells;  ///< grid cell centres outside the mesh
  double diagonal = 0.0;
  double slack = 0.0;  ///< detail::unionDistanceSlack of the mesh's box
  const RefineOptions& options;
  /// Per SSV and union sample (by index): the closest triangle at the last evaluation, a hint
  /// for the next (the samples move little between evaluations; the answers do not depend on
  /// it). Row j is written only by SSV j's task.
  mutable std::vector<std::vector<int>> unionHints;
};

/// Concatenates per-chunk residual lists in chunk order (deterministic for any thread count).
JointTerm gatherChunks(std::vector<std::vector<JointResidual>>& chunks) {
  JointTerm t;
  for (auto& c : chunks)
    for (JointResidual& r : c) {
      t.totalWeight += r.weight;
      t.residuals.push_back(std::move(r));
    }
  return t;
}

/// Index of the SSV with the smallest signed distance at x (ties: the lower index).
int activeSsv(const JointProblem& p, const std::vector<SSV>& flat, const detail::CoreBoxes& cores,
              const Vec3& x, double* best) {
  int k = 0;
  *best = detail::minSignedDistance(flat, cores, x, p.slack, &k);
  return k;
}

/// Mesh → union: min_j sd_j(x) per vertex of the subset, the active SSV's gradient.
JointTerm meshTerm(const JointProblem& p, const std::vector<JointSsv>& js,
                   const std::vector<SSV>& flat) {
  constexpr int kChunk = 512;
  const int n = int(p.vertices.size());
  const detail::CoreBoxes cores = detail::coreBoxesOf(flat);
  std::vector<std::vector<JointResidual>> chunks(std::size_t((n + kChunk - 1) / kChunk));
  parallelRanges(n, kChunk, p.options.threads, [&](int c, int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const Vec3& x = p.vertices[std::size_t(i)];
      double best = 0.0;
      const int k = activeSsv(p, flat, cores, x, &best);
      JointResidual r;
      r.ssv = k;
      r.gradient = signedDistanceGradient(js[std::size_t(k)], flat[std::size_t(k)], x, &r.e);
      r.weight = r.e > 0.0 ? p.options.uncoveredWeight : 1.0;
      chunks[std::size_t(c)].push_back(r);
    }
  });
  return gatherChunks(chunks);
}

/// The smallest gap g ∈ (0, reach) from p (outward normal n, on SSV j) to another SSV whose
/// outward normal there opposes n (a face across a sliver), with that SSV's outward direction;
/// reach when there is none.
double sliverGap(const std::vector<SSV>& flat, const std::vector<Aabb>& boxes, std::size_t j,
                 const Vec3& p, const Vec3& n, double reach, Vec3* away) {
  double best = reach;
  for (std::size_t k = 0; k < flat.size(); ++k) {
    if (k == j || (p.array() < boxes[k].min.array() - reach).any() ||
        (p.array() > boxes[k].max.array() + reach).any())
      continue;
    const Vec3 out = p - closestPointOnCore(flat[k], p);
    const double gap = out.norm() - radiusOf(flat[k]);
    if (gap <= 0.0 || gap >= best || out.dot(n) >= 0.0) continue;
    best = gap;
    *away = out.normalized();
  }
  return best;
}

/// Union → mesh: unionSamples samples of the SSVs' surfaces split by area (seeds in SSV order),
/// those on the union's surface weighted by their SSV's area over its count; e = the distance
/// to the mesh, the gradient of the sample's SSV along the direction away from the mesh — or,
/// where smaller, the gap across a sliver to an opposing face (sliverGap within
/// contactTolerance), so that opening a sliver between touching SSVs costs its width, not at
/// once the faces' distance to the mesh.
JointTerm unionTerm(const JointProblem& p, const std::vector<JointSsv>& js,
                    const std::vector<SSV>& flat) {
  const std::size_t m = flat.size();
  std::vector<double> area(m);
  double total = 0.0;
  for (std::size_t j = 0; j < m; ++j) total += (area[j] = ssvSurfaceArea(flat[j]));
  std::vector<Aabb> boxes(m);
  for (std::size_t j = 0; j < m; ++j) boxes[j] = ssvBounds(flat[j]);
  std::vector<std::uint64_t> seeds(m);
  std::uint64_t state = p.options.seed ^ 0x6a6f696e74ULL;
  for (std::size_t j = 0; j < m; ++j) seeds[j] = splitmix64(state);
  const double tol = 1e-9 * p.diagonal, reach = p.options.contactTolerance * p.diagonal;
  std::vector<std::vector<JointResidual>> rows(m);
  parallelRows(int(m), p.options.threads, [&](int jj) {
    const std::size_t j = std::size_t(jj);
    const double share = total > 0.0 ? area[j] / total : 1.0 / double(m);
    const int count = std::max(1, int(std::lround(p.options.unionSamples * share)));
    std::vector<SurfaceSample> exposed;
    std::vector<int> sampleOf;  // exposed → sample index
    const std::vector<SurfaceSample> all = sampleSurfaceWithNormals(flat[j], count, seeds[j]);
    for (std::size_t i = 0; i < all.size(); ++i)
      if (onUnionSurface(flat, boxes, j, all[i].point, all[i].normal, tol)) {
        exposed.push_back(all[i]);
        sampleOf.push_back(int(i));
      }
    std::vector<int>& cache = p.unionHints[j];
    cache.resize(all.size(), -1);
    std::vector<Vec3> points(exposed.size());
    std::vector<int> hints(exposed.size());
    for (std::size_t i = 0; i < exposed.size(); ++i) {
      points[i] = exposed[i].point;
      hints[i] = cache[std::size_t(sampleOf[i])];
    }
    const std::vector<ClosestHit> hits = detail::closestHitsCoherent(p.bvh, points, &hints);
    for (std::size_t i = 0; i < exposed.size(); ++i)
      cache[std::size_t(sampleOf[i])] = hits[i].triangle;
    for (std::size_t i = 0; i < exposed.size(); ++i) {
      const SurfaceSample& s = exposed[i];
      const ClosestHit& hit = hits[i];
      Vec3 dir = s.point - hit.point;
      double e = dir.norm();
      if (!(e > tol)) continue;  // on the mesh: no residual, no direction
      dir /= e;
      Vec3 away = Vec3::Zero();
      const double gap = sliverGap(flat, boxes, j, s.point, s.normal, std::min(e, reach), &away);
      if (gap < std::min(e, reach)) {
        e = gap;
        dir = away;
      }
      JointResidual r;
      r.ssv = jj;
      r.e = e;
      r.weight = area[j] / double(count);
      r.gradient = surfaceGradient(js[j], s.point - js[j].radius * s.normal, s.normal, dir);
      rows[j].push_back(r);
    }
  });
  return gatherChunks(rows);
}

/// Volume: cells inside the mesh and outside the union pull the nearest SSV over them (e =
/// min sd > 0); cells outside the mesh push every SSV containing them off (e = sd_j < 0).
JointTerm volumeTerm(const JointProblem& p, const std::vector<JointSsv>& js,
                     const std::vector<SSV>& flat) {
  const int nIn = int(p.insideCells.size()), nOut = int(p.outsideCells.size());
  std::vector<Aabb> boxes(flat.size());
  for (std::size_t j = 0; j < flat.size(); ++j) boxes[j] = ssvBounds(flat[j]);
  const detail::CoreBoxes cores = detail::coreBoxesOf(flat);
  constexpr int kChunk = 1024;
  std::vector<std::vector<JointResidual>> chunks(std::size_t((nIn + nOut + kChunk - 1) / kChunk));
  parallelRanges(nIn + nOut, kChunk, p.options.threads, [&](int c, int begin, int end) {
    auto& out = chunks[std::size_t(c)];
    for (int i = begin; i < end; ++i) {
      JointResidual r;
      r.weight = 1.0;
      if (i < nIn) {
        const Vec3& x = p.insideCells[std::size_t(i)];
        double best = 0.0;
        const int k = activeSsv(p, flat, cores, x, &best);
        if (best <= 0.0) continue;
        r.ssv = k;
        r.gradient = signedDistanceGradient(js[std::size_t(k)], flat[std::size_t(k)], x, &r.e);
        out.push_back(r);
        continue;
      }
      const Vec3& x = p.outsideCells[std::size_t(i - nIn)];
      for (std::size_t j = 0; j < flat.size(); ++j) {
        if ((x.array() < boxes[j].min.array()).any() || (x.array() > boxes[j].max.array()).any())
          continue;
        r.ssv = int(j);
        r.gradient = signedDistanceGradient(js[j], flat[j], x, &r.e);
        if (r.e < 0.0) out.push_back(r);
      }
    }
  });
  JointTerm t = gatherChunks(chunks);
  t.totalWeight = double(std::max(1, nIn));  // mean over the mesh's interior cells
  return t;
}

/// The Gauss–Newton normal equations, one block per SSV, and the objective at the point.
struct JointSystem {
  std::vector<JointMat> H;
  std::vector<JointVec> g;
  double objective = 0.0;
};

/// Adds `term`, its weights divided by its total weight and times `scale`.
void accumulateTerm(const JointTerm& term, double scale, JointSystem* sys) {
  if (term.totalWeight <= 0.0) return;
  const double f = scale / term.totalWeight;
  for (const JointResidual& r : term.residuals) {
    const double w = f * r.weight;
    sys->H[std::size_t(r.ssv)].noalias() += w * r.gradient * r.gradient.transpose();
    sys->g[std::size_t(r.ssv)] += w * r.e * r.gradient;
    sys->objective += w * r.e * r.e;
  }
}

/// The objective and normal equations at `js`.
JointSystem evaluateJoint(const JointProblem& p, const std::vector<JointSsv>& js) {
  std::vector<SSV> flat;
  for (const JointSsv& s : js) flat.push_back(fromJoint(s));
  JointSystem sys;
  sys.H.assign(js.size(), JointMat::Zero());
  sys.g.assign(js.size(), JointVec::Zero());
  accumulateTerm(meshTerm(p, js, flat), 1.0, &sys);
  accumulateTerm(unionTerm(p, js, flat), 1.0, &sys);
  if (p.options.volumeWeight > 0.0)
    accumulateTerm(volumeTerm(p, js, flat), p.options.volumeWeight, &sys);
  return sys;
}

/// One damped step: per SSV (H + μ·diag H) δ = −g, scaled down so that no core point, radius or
/// extent moves more than maxStep · diagonal (a frame's turn counted at the rectangle's corners);
/// radii and extents kept ≥ 1e-4 · diagonal (a rectangle stays a rectangle).
std::vector<JointSsv> dampedStep(const JointProblem& p, const std::vector<JointSsv>& js,
                                 const JointSystem& sys, double mu) {
  std::vector<JointSsv> out = js;
  const double maxMove = p.options.maxStep * p.diagonal;
  for (std::size_t j = 0; j < js.size(); ++j) {
    JointMat A = sys.H[j];
    for (int k = 0; k < 9; ++k) A(k, k) = A(k, k) > 0.0 ? A(k, k) * (1.0 + mu) : 1.0;
    JointVec d = -A.ldlt().solve(sys.g[j]);
    if (!d.allFinite()) continue;
    JointSsv& s = out[j];
    const bool rect = s.kind == SSVKind::kRect;
    double move = d.segment<3>(0).norm();
    if (!rect) move = std::max(move, d.segment<3>(3).norm());
    for (int k = 3; k < 9; ++k)
      if (!rect || k >= 6) move = std::max(move, std::abs(d[k]));
    double scale = move > maxMove ? maxMove / move : 1.0;
    // A frame's turn moves the rectangle's corners by |ω| times its half-diagonal.
    const double arm = std::hypot(s.halfA, s.halfB) + s.radius;
    if (rect && d.segment<3>(3).norm() * arm * scale > maxMove)
      scale = maxMove / (d.segment<3>(3).norm() * arm);
    d *= scale;
    s.p0 += d.segment<3>(0);
    if (s.kind == SSVKind::kPoint) {
      s.radius += d[3];
    } else if (s.kind == SSVKind::kLine) {
      s.p1 += d.segment<3>(3);
      s.radius += d[6];
    } else {
      const Vec3 w = d.segment<3>(3);
      if (w.norm() > 0.0)
        s.frame = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * s.frame;
      s.halfA = std::max(1e-4 * p.diagonal, s.halfA + d[6]);
      s.halfB = std::max(1e-4 * p.diagonal, s.halfB + d[7]);
      s.radius += d[8];
    }
    s.radius = std::max(s.radius, 1e-4 * p.diagonal);
  }
  return out;
}

/// The used vertices, strided to at most `maxVertices`.
std::vector<Vec3> vertexSubset(const TriangleMesh& mesh, int maxVertices) {
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles)
    for (int v : t) used[std::size_t(v)] = 1;
  std::vector<Vec3> all;
  for (std::size_t v = 0; v < used.size(); ++v)
    if (used[v]) all.push_back(mesh.vertices[v]);
  const std::size_t cap = std::size_t(std::max(1, maxVertices));
  if (all.size() <= cap) return all;
  std::vector<Vec3> out;
  const double stride = double(all.size()) / double(cap);
  for (std::size_t i = 0; i < cap; ++i) out.push_back(all[std::size_t(double(i) * stride)]);
  return out;
}

/// Cell centres of a grid over the mesh's box (padded by 4 cells), split by voxelizeInterior.
void classifyCells(const TriangleMesh& mesh, int cells, const MeshSolid* solid, JointProblem* p) {
  const GridSpec g = makeGridSpec(mesh.bounds(), std::max(4, cells), 4);
  const VoxelGrid vox = solid ? voxelizeInterior(*solid, g) : voxelizeInterior(mesh, g);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        (vox.inside[std::size_t(g.index(i, j, k))] ? p->insideCells : p->outsideCells)
            .push_back(g.center(i, j, k));
}

}  // namespace

RefineResult refineJointly(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                           const RefineOptions& options, const TriangleBvh* bvh,
                           const MeshSolid* solid) {
  RefineResult res;
  res.ssvs = ssvs;
  if (ssvs.empty() || mesh.triangles.empty()) return res;
  std::unique_ptr<TriangleBvh> ownBvh;
  if (!bvh) ownBvh = std::make_unique<TriangleBvh>(mesh, options.threads);
  JointProblem p{mesh, bvh ? *bvh : *ownBvh,     vertexSubset(mesh, options.maxVertices),   {},
                 {},   mesh.bounds().diagonal(), detail::unionDistanceSlack(mesh.bounds()), options,
                 {}};
  if (options.volumeWeight > 0.0) classifyCells(mesh, options.grid, solid, &p);
  p.unionHints.resize(ssvs.size());
  std::vector<JointSsv> x;
  for (const SSV& s : ssvs) x.push_back(toJoint(s));
  JointSystem sys = evaluateJoint(p, x);
  res.objectiveBefore = res.objectiveAfter = sys.objective;
  double mu = 1e-2;
  for (int it = 0; it < options.iterations; ++it) {
    bool accepted = false;
    for (int tries = 0; tries < 6 && !accepted; ++tries) {
      std::vector<JointSsv> trial = dampedStep(p, x, sys, mu);
      JointSystem next = evaluateJoint(p, trial);
      if (next.objective < sys.objective) {
        const double drop = (sys.objective - next.objective) / std::max(sys.objective, 1e-300);
        x = std::move(trial);
        sys = std::move(next);
        mu = std::max(1e-6, mu * 0.3);
        accepted = true;
        ++res.iterations;
        if (drop < 1e-4) it = options.iterations;  // converged
      } else {
        mu *= 8.0;
      }
    }
    if (!accepted) break;
  }
  if (res.iterations == 0) return res;
  res.objectiveAfter = sys.objective;
  res.ssvs.clear();
  for (const JointSsv& s : x) res.ssvs.push_back(fromJoint(s));
  return res;
}

}  // namespace ssv::approx
