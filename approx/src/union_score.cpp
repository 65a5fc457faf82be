// The union score and the greedy moves against it. See union_score.h.
#include "ssv/approx/union_score.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <numeric>
#include <unordered_map>

#include "closest_hits.h"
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

// The cache's types have external linkage (distinctive names): UnionScorer::Data holds them, and
// a class member of an internal-linkage type is a -Wsubobject-linkage error in unity builds.

/// The cache key of one SSV: its kind and the bits of its doubles (a point's centre and radius,
/// a line's ends and radius, a rectangle's origin, edges and radius; the rest zero).
struct UnionScoreKey {
  std::array<std::uint64_t, 11> bits{};
  bool operator==(const UnionScoreKey& o) const { return bits == o.bits; }
};

static UnionScoreKey unionScoreKeyOf(const SSV& s) {
  UnionScoreKey k;
  std::array<double, 10> v{};
  if (const auto* p = std::get_if<PointSSV>(&s)) {
    v = {p->center.x(), p->center.y(), p->center.z(), p->radius};
  } else if (const auto* l = std::get_if<LineSSV>(&s)) {
    v = {l->a.x(), l->a.y(), l->a.z(), l->b.x(), l->b.y(), l->b.z(), l->radius};
  } else {
    const RectSSV& r = std::get<RectSSV>(s);
    v = {r.origin.x(), r.origin.y(), r.origin.z(), r.edge0.x(), r.edge0.y(),
         r.edge0.z(),  r.edge1.x(),  r.edge1.y(),  r.edge1.z(), r.radius};
  }
  k.bits[0] = std::uint64_t(kindOf(s));
  for (std::size_t i = 0; i < v.size(); ++i) std::memcpy(&k.bits[i + 1], &v[i], sizeof(double));
  return k;
}

/// A splitmix64 fold of the key's bits (also the seed of the SSV's samples).
struct UnionScoreKeyHash {
  std::size_t operator()(const UnionScoreKey& k) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::uint64_t b : k.bits) {
      std::uint64_t state = h ^ b;
      h = splitmix64(state);
    }
    return std::size_t(h);
  }
};

/// One SSV's terms of the union score, each a pure function of the SSV's parameters and the
/// scorer's fixed data (so any thread may compute it, any time, with the same bits).
struct UnionScoreEntry {
  std::vector<SurfaceSample> samples;  ///< its own surface samples (UnionScorer::Data::density)
  std::vector<double> meshDistance;    ///< per sample, the exact distance to the mesh
  std::vector<double> vertexDistance;  ///< signedDistance to each vertex of the scorer's subset
  std::vector<std::int32_t> cells;     ///< the IoU grid cells whose centre it covers, ascending
  std::size_t bytes() const {
    return sizeof(*this) + samples.size() * sizeof(SurfaceSample) +
           (meshDistance.size() + vertexDistance.size()) * sizeof(double) +
           cells.size() * sizeof(std::int32_t);
  }
};

/// The per-SSV cache's bound: cleared (entries in use stay alive, shared) before an insertion
/// would take it past this many bytes (a machined part's automatic stage with per-SSV samples
/// stays well below it; an organic run holds a few MB).
constexpr std::size_t kUnionScoreCacheBytes = std::size_t(256) << 20;

struct UnionScorer::Data {
  UnionScoreOptions options;
  double diagonal = 1.0;
  double density = 0.0;  // SSV surface samples per unit area: options.samples / mesh area
  std::shared_ptr<const TriangleBvh> bvh;
  std::vector<Vec3> vertices;                 // strided subset
  std::shared_ptr<const VoxelGrid> interior;  // coarse inside flags of the mesh
  std::int64_t insideCells = 0;
  // The per-SSV cache (kUnionScoreCacheBytes).
  std::mutex cacheMutex;
  std::unordered_map<UnionScoreKey, std::shared_ptr<const UnionScoreEntry>, UnionScoreKeyHash>
      cache;
  std::size_t cacheBytes = 0;
  std::shared_ptr<const UnionScoreEntry> entry(const SSV& s);
};

UnionScorer::UnionScorer(const TriangleMesh& mesh, const UnionScoreOptions& options)
    : UnionScorer(mesh, options, nullptr) {}

UnionScorer::UnionScorer(const TriangleMesh& mesh, const UnionScoreOptions& options,
                         std::shared_ptr<const TriangleBvh> bvh, const MeshSolid* solid)
    : d_(std::make_unique<Data>()) {
  d_->options = options;
  const Aabb box = mesh.bounds();
  d_->diagonal = std::max(box.diagonal(), 1e-300);
  double area = 0.0;
  for (int t = 0; t < mesh.numTriangles(); ++t) area += mesh.triangleArea(t);
  d_->density = area > 0.0 ? double(options.samples) / area : 0.0;
  const int V = mesh.numVertices();
  const int stride = std::max(1, (V + options.maxVertices - 1) / std::max(1, options.maxVertices));
  for (int v = 0; v < V; v += stride) d_->vertices.push_back(mesh.vertices[std::size_t(v)]);
  // Padded by an eighth of the grid on every side, so that SSV volume beyond the mesh's box
  // counts against the IoU too.
  const int cells = std::max(2, options.grid);
  // The interior first: a soup's winding-number tree (transient unless `solid` shares it) is
  // gone before a closest-point tree is built here (the two largest buffers of the automatic
  // stage).
  const GridSpec grid = makeGridSpec(box, cells, std::max(1, cells / 8));
  d_->interior = solid ? solid->sharedInterior(grid)
                       : std::make_shared<const VoxelGrid>(voxelizeInterior(mesh, grid));
  for (std::uint8_t c : d_->interior->inside) d_->insideCells += c != 0;
  d_->bvh = bvh ? std::move(bvh) : std::make_shared<const TriangleBvh>(mesh);
}

UnionScorer::~UnionScorer() = default;

namespace {

/// SSV `s`'s cache entry, computed: (options.perSSVSamples) density · area samples (within
/// 16..max(16, options.samples)) seeded by the hash of its bits and their mesh distances; its
/// vertex distances and covered cells.
UnionScoreEntry unionScoreEntryOf(const SSV& s, const UnionScoreKey& key, double density,
                                  const UnionScoreOptions& options, const TriangleBvh& bvh,
                                  const std::vector<Vec3>& vertices, const GridSpec& g) {
  UnionScoreEntry e;
  if (options.perSSVSamples) {
    const int most = std::max(16, options.samples);
    const long count = std::clamp(std::lround(density * ssvSurfaceArea(s)), 16l, long(most));
    e.samples = sampleSurfaceWithNormals(s, int(count), options.seed ^ UnionScoreKeyHash{}(key));
    std::vector<Vec3> points(e.samples.size());
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = e.samples[i].point;
    for (const ClosestHit& h : detail::closestHitsCoherent(bvh, points, nullptr, 1))
      e.meshDistance.push_back(std::sqrt(h.distanceSquared));
  }
  e.vertexDistance.reserve(vertices.size());
  for (const Vec3& x : vertices) e.vertexDistance.push_back(signedDistance(s, x));
  const Aabb box = ssvBounds(s);
  auto cell = [&](double x, double o) { return int(std::floor((x - o) / g.cellSize)); };
  const int i0 = std::max(0, cell(box.min.x(), g.origin.x()));
  const int i1 = std::min(g.nx - 1, cell(box.max.x(), g.origin.x()));
  const int j0 = std::max(0, cell(box.min.y(), g.origin.y()));
  const int j1 = std::min(g.ny - 1, cell(box.max.y(), g.origin.y()));
  const int k0 = std::max(0, cell(box.min.z(), g.origin.z()));
  const int k1 = std::min(g.nz - 1, cell(box.max.z(), g.origin.z()));
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (signedDistance(s, g.center(i, j, k)) <= 0.0)
          e.cells.push_back(std::int32_t(g.index(i, j, k)));
  return e;
}

}  // namespace

std::shared_ptr<const UnionScoreEntry> UnionScorer::Data::entry(const SSV& s) {
  const UnionScoreKey key = unionScoreKeyOf(s);
  {
    const std::lock_guard<std::mutex> lock(cacheMutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  // Computed unlocked (a nested parallel task may take this thread); a racing twin computes
  // the same bits, the first stored is kept.
  auto made = std::make_shared<const UnionScoreEntry>(
      unionScoreEntryOf(s, key, density, options, *bvh, vertices, interior->grid));
  const std::lock_guard<std::mutex> lock(cacheMutex);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  if (cacheBytes + made->bytes() > kUnionScoreCacheBytes) {
    cache.clear();
    cacheBytes = 0;
  }
  cacheBytes += made->bytes();
  cache.emplace(key, made);
  return made;
}

namespace {

/// The union scorer's SSV surface samples on ∂U: point and owning SSV, in sampling order.
struct UnionScoreSamples {
  std::vector<Vec3> points;
  std::vector<int> owner;
};

/// Area-proportional samples of every SSV (at least 16 each; SSV j's from the j-th draw of the
/// seed's splitmix64 sequence) not strictly inside another SSV (onUnionSurface).
UnionScoreSamples unionScoreSamples(const std::vector<SSV>& ssvs, const std::vector<Aabb>& boxes,
                                    const UnionScoreOptions& options, double diagonal) {
  const std::size_t m = ssvs.size();
  double totalArea = 0.0;
  std::vector<double> area(m);
  for (std::size_t j = 0; j < m; ++j) totalArea += area[j] = ssvSurfaceArea(ssvs[j]);
  std::uint64_t seedState = options.seed;
  const double tol = 1e-9 * diagonal;
  UnionScoreSamples out;
  for (std::size_t j = 0; j < m; ++j) {
    const int count = std::max(
        16, totalArea > 0.0 ? int(std::lround(options.samples * area[j] / totalArea)) : 16);
    for (const SurfaceSample& sample :
         sampleSurfaceWithNormals(ssvs[j], count, splitmix64(seedState))) {
      if (!onUnionSurface(ssvs, boxes, j, sample.point, sample.normal, tol)) continue;
      out.points.push_back(sample.point);
      out.owner.push_back(int(j));
    }
  }
  return out;
}

/// The union → mesh half of a score, ssvToMesh: the mean distance to the mesh of the SSVs'
/// samples on ∂U; the farthest of them replaces out's farthest point when farther. Per-SSV
/// samples (`entries`, in SSV then sample order), or with `perSet` the set's own
/// (unionScoreSamples) and their distances queried here.
double unionScoreSsvToMesh(const std::vector<SSV>& ssvs, const std::vector<Aabb>& boxes,
                           const std::vector<std::shared_ptr<const UnionScoreEntry>>& entries,
                           const UnionScoreOptions& options, const TriangleBvh& bvh,
                           double diagonal, UnionScore& out) {
  double sum = 0.0;
  std::size_t kept = 0;
  auto add = [&](double dist, const Vec3& p, std::size_t j) {
    sum += dist;
    ++kept;
    if (dist > out.hausdorff) {
      out.hausdorff = dist;
      out.farthestPoint = p;
      out.farthestSSV = int(j);
    }
  };
  if (!options.perSSVSamples) {
    const UnionScoreSamples samples = unionScoreSamples(ssvs, boxes, options, diagonal);
    const std::vector<ClosestHit> hits =
        detail::closestHitsCoherent(bvh, samples.points, nullptr, 0);
    for (std::size_t i = 0; i < hits.size(); ++i)
      add(std::sqrt(hits[i].distanceSquared), samples.points[i], std::size_t(samples.owner[i]));
  } else {
    const double tol = 1e-9 * diagonal;
    for (std::size_t j = 0; j < ssvs.size(); ++j) {
      const UnionScoreEntry& e = *entries[j];
      for (std::size_t i = 0; i < e.samples.size(); ++i)
        if (onUnionSurface(ssvs, boxes, j, e.samples[i].point, e.samples[i].normal, tol))
          add(e.meshDistance[i], e.samples[i].point, j);
    }
  }
  return kept == 0 ? 0.0 : sum / double(kept);
}

/// Coarse IoU of the union of the SSVs with cached `entries` against `interior` (inside
/// `insideCells` cells): the cells any of them covers.
double unionScoreIoU(const VoxelGrid& interior, std::int64_t insideCells,
                     const std::vector<std::shared_ptr<const UnionScoreEntry>>& entries) {
  std::vector<std::uint8_t> covered(interior.inside.size(), 0);
  std::int64_t both = 0, either = insideCells;
  for (const auto& e : entries)
    for (std::int32_t c : e->cells) {
      std::uint8_t& seen = covered[std::size_t(c)];
      if (seen) continue;
      seen = 1;
      if (interior.inside[std::size_t(c)])
        ++both;
      else
        ++either;
    }
  // SSV volume beyond the padded grid is not counted (ε_union sees it).
  return either > 0 ? double(both) / double(either) : 0.0;
}

}  // namespace

UnionScore UnionScorer::score(const std::vector<SSV>& ssvs) const {
  Data& d = *d_;
  UnionScore out;
  const std::size_t m = ssvs.size();
  if (m == 0) {
    out.epsilon = d.diagonal;
    out.score = 1.0 + d.options.volumeWeight;
    return out;
  }
  std::vector<Aabb> boxes(m);
  std::vector<std::shared_ptr<const UnionScoreEntry>> entries(m);
  for (std::size_t j = 0; j < m; ++j) {
    boxes[j] = ssvBounds(ssvs[j]);
    entries[j] = d.entry(ssvs[j]);
  }
  // Mesh → union: |min_j sd_j| over the vertex subset.
  double meshSum = 0.0;
  for (std::size_t i = 0; i < d.vertices.size(); ++i) {
    double best = entries[0]->vertexDistance[i];
    for (std::size_t j = 1; j < m; ++j) best = std::min(best, entries[j]->vertexDistance[i]);
    meshSum += std::abs(best);
    if (std::abs(best) > out.hausdorff) {
      out.hausdorff = std::abs(best);
      out.farthestPoint = d.vertices[i];
      out.farthestSSV = -1;
    }
  }
  const double meshToSsv = meshSum / double(std::max<std::size_t>(1, d.vertices.size()));
  // Union → mesh: the samples on ∂U, their distances summed in sampling order.
  const double ssvToMesh =
      unionScoreSsvToMesh(ssvs, boxes, entries, d.options, *d.bvh, d.diagonal, out);
  out.epsilon = 0.5 * (meshToSsv + ssvToMesh);
  out.iou = unionScoreIoU(*d.interior, d.insideCells, entries);
  out.score = out.epsilon / d.diagonal + d.options.volumeWeight * (1.0 - out.iou) +
              d.options.hausdorffWeight * out.hausdorff / d.diagonal;
  return out;
}

std::vector<SurfaceSample> UnionScorer::samplesOf(const SSV& s) const {
  return d_->entry(s)->samples;
}

SSV scaledSSV(const SSV& s, double radiusFactor, double coreFactor) {
  if (const auto* p = std::get_if<PointSSV>(&s))
    return PointSSV{p->center, p->radius * radiusFactor};
  if (const auto* l = std::get_if<LineSSV>(&s)) {
    const Vec3 c = 0.5 * (l->a + l->b), h = 0.5 * coreFactor * (l->b - l->a);
    return LineSSV{c - h, c + h, l->radius * radiusFactor};
  }
  const RectSSV& r = std::get<RectSSV>(s);
  const Vec3 c = r.origin + 0.5 * (r.edge0 + r.edge1);
  return RectSSV{c - 0.5 * coreFactor * (r.edge0 + r.edge1), coreFactor * r.edge0,
                 coreFactor * r.edge1, r.radius * radiusFactor};
}

std::vector<SSV> refineAgainstUnion(const UnionScorer& scorer, std::vector<SSV> ssvs,
                                    UnionScore* score, int passes, double step) {
  for (int pass = 0; pass < passes; ++pass, step *= 0.5) {
    for (std::size_t j = 0; j < ssvs.size(); ++j) {
      const SSV original = ssvs[j];
      const std::array<std::array<double, 2>, 4> moves = {
          {{1.0 - step, 1.0}, {1.0 + step, 1.0}, {1.0, 1.0 - step}, {1.0, 1.0 + step}}};
      for (const auto& mv : moves) {
        if (mv[1] != 1.0 && kindOf(original) == SSVKind::kPoint) continue;
        const SSV before = ssvs[j];
        ssvs[j] = scaledSSV(before, mv[0], mv[1]);
        const UnionScore s = scorer.score(ssvs);
        if (s.score < score->score) {
          *score = s;
        } else {
          ssvs[j] = before;
        }
      }
    }
  }
  return ssvs;
}

// ---------------------------------------------------------------------------------------------

std::vector<SSV> editAgainstUnion(const UnionScorer& scorer, std::vector<SSV> ssvs,
                                  const std::vector<SSV>& pool, int budget, UnionScore* score,
                                  int maxMoves, int threads, int* moves, bool drop) {
  int made = 0;
  std::vector<UnionScore> with(pool.size());
  for (int move = 0; move < maxMoves && int(ssvs.size()) < budget && !pool.empty(); ++move) {
    parallelRows(int(pool.size()), threads, [&](int i) {
      std::vector<SSV> trial = ssvs;
      trial.push_back(pool[std::size_t(i)]);
      with[std::size_t(i)] = scorer.score(trial);
    });
    std::size_t best = 0;
    for (std::size_t i = 1; i < pool.size(); ++i)
      if (with[i].score < with[best].score) best = i;
    if (!(with[best].score < score->score)) break;
    ssvs.push_back(pool[best]);
    *score = with[best];
    ++made;
  }
  for (std::size_t j = 0; drop && j < ssvs.size() && ssvs.size() > 1;) {
    std::vector<SSV> trial = ssvs;
    trial.erase(trial.begin() + std::ptrdiff_t(j));
    const UnionScore s = scorer.score(trial);
    if (s.score < score->score) {
      ssvs = std::move(trial);
      *score = s;
      ++made;
    } else {
      ++j;
    }
  }
  if (moves) *moves = made;
  return ssvs;
}

SSV trimmedSSV(const SSV& s, int axis, const Vec3& p, double factor) {
  if (const auto* l = std::get_if<LineSSV>(&s)) {
    if (axis != 0) return s;
    const Vec3 d = l->b - l->a;
    const double t = d.squaredNorm() > 0.0 ? (p - l->a).dot(d) / d.squaredNorm() : 1.0;
    return t >= 0.5 ? SSV(LineSSV{l->a, l->a + factor * d, l->radius})
                    : SSV(LineSSV{l->b - factor * d, l->b, l->radius});
  }
  const auto* r = std::get_if<RectSSV>(&s);
  if (!r) return s;
  RectSSV out = *r;
  Vec3& e = axis == 0 ? out.edge0 : out.edge1;
  const double t = e.squaredNorm() > 0.0 ? (p - r->origin).dot(e) / e.squaredNorm() : 1.0;
  if (t < 0.5) out.origin += (1.0 - factor) * e;  // the end at the origin moves
  e *= factor;
  return out;
}

namespace {

/// repairFarthest's trials for the farthest point of `score`.
std::vector<std::vector<SSV>> repairTrials(const std::vector<SSV>& ssvs,
                                           const std::vector<SSV>& pool, int budget,
                                           const UnionScore& score) {
  const Vec3& p = score.farthestPoint;
  int k = score.farthestSSV;
  double sd = -1.0;  // an SSV's own sample: shrink it
  if (k < 0) {       // a mesh vertex: the SSV nearest it (the deepest when inside)
    sd = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < ssvs.size(); ++j) {
      const double d = signedDistance(ssvs[j], p);
      if (d < sd) {
        sd = d;
        k = int(j);
      }
    }
  }
  std::vector<std::vector<SSV>> trials;
  auto with = [&](const SSV& s) {
    trials.push_back(ssvs);
    trials.back()[std::size_t(k)] = s;
  };
  const SSV& target = ssvs[std::size_t(k)];
  const bool shrink = sd < 0.0;
  const std::vector<double> factors =
      shrink ? std::vector<double>{0.9, 0.75, 0.6} : std::vector<double>{1.1, 1.25};
  for (double f : factors) {
    with(scaledSSV(target, f, 1.0));
    for (int axis = 0; axis < 2; ++axis)
      if (int(kindOf(target)) > axis) with(trimmedSSV(target, axis, p, f));
  }
  if (shrink && ssvs.size() > 1) {
    trials.push_back(ssvs);
    trials.back().erase(trials.back().begin() + k);
  }
  if (!shrink && int(ssvs.size()) < budget) {
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t i = 0; i < pool.size(); ++i)
      near.push_back({std::abs(signedDistance(pool[i], p)), i});
    const std::size_t n = std::min<std::size_t>(8, near.size());
    std::partial_sort(near.begin(), near.begin() + std::ptrdiff_t(n), near.end());
    for (std::size_t i = 0; i < n; ++i) {
      trials.push_back(ssvs);
      trials.back().push_back(pool[near[i].second]);
    }
  }
  return trials;
}

}  // namespace

std::vector<SSV> repairFarthest(const UnionScorer& scorer, std::vector<SSV> ssvs,
                                const std::vector<SSV>& pool, int budget, UnionScore* score,
                                double diagonal, double extraWeight, int rounds, int threads,
                                int* moves) {
  const double w = extraWeight / std::max(diagonal, 1e-300);
  int made = 0;
  for (int round = 0; round < rounds && !ssvs.empty(); ++round) {
    const std::vector<std::vector<SSV>> trials = repairTrials(ssvs, pool, budget, *score);
    std::vector<UnionScore> scores(trials.size());
    parallelRows(int(trials.size()), threads,
                 [&](int i) { scores[std::size_t(i)] = scorer.score(trials[std::size_t(i)]); });
    auto value = [&](const UnionScore& s) { return s.score + w * s.hausdorff; };
    std::size_t best = 0;
    for (std::size_t i = 1; i < trials.size(); ++i)
      if (value(scores[i]) < value(scores[best])) best = i;
    if (trials.empty() || !(value(scores[best]) < value(*score))) break;
    made += trials[best].size() != ssvs.size();
    ssvs = trials[best];
    *score = scores[best];
  }
  if (moves) *moves = made;
  return ssvs;
}

}  // namespace ssv::approx
