#include "ssv/approx/triangle_bvh.h"

#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "large_buffer.h"
#include "ssv/approx/parallel.h"
#include "ssv/geometry/assert.h"

namespace ssv::approx {

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return a + v * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return b + w * (c - b);
  }
  const double denom = va + vb + vc;
  if (!(denom > 0.0)) {  // degenerate triangle: best of the three edges
    Vec3 best = a;
    double bd = (p - a).squaredNorm();
    auto seg = [&](const Vec3& u, const Vec3& v) {
      const Vec3 d = v - u;
      const double len2 = d.squaredNorm();
      double t = len2 > 0.0 ? std::clamp((p - u).dot(d) / len2, 0.0, 1.0) : 0.0;
      const Vec3 q = u + t * d;
      const double qd = (p - q).squaredNorm();
      if (qd < bd) {
        bd = qd;
        best = q;
      }
    };
    seg(a, b);
    seg(b, c);
    seg(c, a);
    return best;
  }
  const double inv = 1.0 / denom;
  const double v = vb * inv, w = vc * inv;
  return a + ab * v + ac * w;
}

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

float roundDown(double x) {
  float f = float(x);
  if (double(f) > x) f = std::nextafter(f, -kInf);
  return f;
}

float roundUp(double x) {
  float f = float(x);
  if (double(f) < x) f = std::nextafter(f, kInf);
  return f;
}

}  // namespace

/// Binary median-split tree used only during construction.
struct detail::BvhBuildNode {
  Aabb box;
  int left = -1, right = -1;  // children (inner) or −1
  int first = 0, count = 0;   // range in the triangle order
};

namespace {

using BuildNode = detail::BvhBuildNode;

struct Builder {
  const std::vector<Aabb>& triBox;
  const std::vector<Vec3>& centroid;
  std::vector<int>& order;
  std::vector<BuildNode> nodes;

  // Fills `node`'s box and range for [begin, end); for more than 4 triangles also partitions
  // the range at its median along the longest centroid axis and returns the split (else −1).
  int splitRange(int begin, int end, BuildNode* node) {
    Aabb box, cbox;
    for (int s = begin; s < end; ++s) {
      const int t = order[std::size_t(s)];
      box.extend(triBox[std::size_t(t)]);
      cbox.extend(centroid[std::size_t(t)]);
    }
    node->box = box;
    node->first = begin;
    node->count = end - begin;
    if (end - begin <= 4) return -1;
    int axis = 0;
    const Vec3 ext = cbox.extent();
    if (ext.y() > ext[axis]) axis = 1;
    if (ext.z() > ext[axis]) axis = 2;
    const int mid = begin + (end - begin) / 2;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                     [&](int x, int y) {
                       const double cx = centroid[std::size_t(x)][axis];
                       const double cy = centroid[std::size_t(y)][axis];
                       return cx < cy || (cx == cy && x < y);
                     });
    return mid;
  }

  int build(int begin, int end) {
    const int self = int(nodes.size());
    nodes.push_back({});
    const int mid = splitRange(begin, end, &nodes[std::size_t(self)]);
    if (mid < 0) return self;
    const int l = build(begin, mid);
    const int r = build(mid, end);
    nodes[std::size_t(self)].left = l;
    nodes[std::size_t(self)].right = r;
    return self;
  }
};

// Work on ranges of kChunk triangles (or nodes) is spread over the threads; every range
// writes only its own entries, so the tree does not depend on the thread count.
constexpr int kChunk = 4096;

/// Per mesh triangle: its centroid and box; `order` the identity (the build permutes it).
struct TriangleInputs {
  std::vector<int> order;
  std::vector<Vec3> centroids;
  std::vector<Aabb> boxes;
  Aabb all;  ///< the mesh's box
};

TriangleInputs triangleInputs(const TriangleMesh& mesh, int threads) {
  const int n = mesh.numTriangles();
  TriangleInputs in;
  in.order.resize(static_cast<std::size_t>(n));
  in.centroids = detail::largeVector<Vec3>(static_cast<std::size_t>(n), Vec3::Zero());
  in.boxes = detail::largeVector<Aabb>(static_cast<std::size_t>(n));
  parallelRanges(n, kChunk, threads, [&](int, int begin, int end) {
    for (int t = begin; t < end; ++t) {
      in.order[std::size_t(t)] = t;
      in.centroids[std::size_t(t)] = mesh.triangleCentroid(t);
      const auto& tr = mesh.triangles[std::size_t(t)];
      for (int k = 0; k < 3; ++k)
        in.boxes[std::size_t(t)].extend(mesh.vertices[std::size_t(tr[std::size_t(k)])]);
    }
  });
  for (const Aabb& b : in.boxes) in.all.extend(b);
  return in;
}

/// The binary tree over in.order (permuted into the leaves' order) in pre-order. For large
/// meshes with two or more threads the root is split here and its two subtrees are built as two
/// TBB tasks (on disjoint ranges of `order`), then concatenated: the same nodes, in the same
/// order, as one recursive build.
std::vector<BuildNode> buildBinaryTree(TriangleInputs& in, int threads) {
  const int n = int(in.order.size());
  Builder b{in.boxes, in.centroids, in.order, {}};
  b.nodes.reserve(std::size_t(n));
  detail::adviseHugePages(b.nodes.data(), std::size_t(n) * sizeof(BuildNode));
  if (workerCount(threads) < 2 || n <= 2 * kChunk) {
    b.build(0, n);
    return std::move(b.nodes);
  }
  b.nodes.push_back({});
  const int mid = b.splitRange(0, n, &b.nodes[0]);
  Builder left{in.boxes, in.centroids, in.order, {}}, right{in.boxes, in.centroids, in.order, {}};
  // Two tasks, in the calling thread's arena when it has two workers or more (where the worker
  // threads are: an arena of its own left them out, see parallelRows), else in an arena of
  // two; TBB rethrows a task's exception here.
  const auto halves = [&] {
    tbb::parallel_invoke([&] { left.build(0, mid); }, [&] { right.build(mid, n); });
  };
  if (tbb::this_task_arena::max_concurrency() >= 2) {
    halves();
  } else {
    tbb::task_arena arena(2);
    arena.execute(halves);
  }
  auto append = [&](const std::vector<BuildNode>& sub) {
    const int base = int(b.nodes.size());
    for (BuildNode bn : sub) {
      if (bn.left >= 0) {
        bn.left += base;
        bn.right += base;
      }
      b.nodes.push_back(bn);
    }
    return base;
  };
  b.nodes[0].left = append(left.nodes);
  b.nodes[0].right = append(right.nodes);
  return std::move(b.nodes);
}

std::int32_t leafRef(const BuildNode& bn) { return ~std::int32_t((bn.first << 3) | bn.count); }

}  // namespace

TriangleBvh::TriangleBvh(const TriangleMesh& mesh, int threads) {
  const int n = mesh.numTriangles();
  TriangleInputs in = triangleInputs(mesh, threads);
  tris_.clear();
  slotOfTri_.assign(std::size_t(n), -1);
  if (n == 0) return;
  // Float rounding of a query point moves it by ≤ 2⁻²⁴·|p|; the margin covers that for every
  // point within a few bounding-box sizes of the mesh (queries farther away widen their bound
  // by the excess, see closest()).
  const double scale =
      std::max(in.all.min.cwiseAbs().maxCoeff(), in.all.max.cwiseAbs().maxCoeff()) +
      in.all.extent().maxCoeff();
  margin_ = 1e-6 * scale;
  const std::vector<BuildNode> binary = buildBinaryTree(in, threads);
  scale_ = scale;
  storeTriangles(mesh, in.order, threads);
  collapseToFourWide(binary, threads);
}

/// tris_, bounds_ in the leaves' `order`, and slotOfTri_ (margin_ set).
void TriangleBvh::storeTriangles(const TriangleMesh& mesh, const std::vector<int>& order,
                                 int threads) {
  const int n = int(order.size());
  tris_ = detail::largeVector<Tri>(std::size_t(n));
  bounds_ = detail::largeVector<TriBound>(std::size_t(n));
  parallelRanges(n, kChunk, threads, [&](int, int begin, int end) {
    for (int s = begin; s < end; ++s) {
      const int t = order[std::size_t(s)];
      const auto& tr = mesh.triangles[std::size_t(t)];
      Tri& tri = tris_[std::size_t(s)];
      TriBound& tb = bounds_[std::size_t(s)];
      tri.a = mesh.vertices[std::size_t(tr[0])];
      tri.b = mesh.vertices[std::size_t(tr[1])];
      tri.c = mesh.vertices[std::size_t(tr[2])];
      tri.id = t;
      const Vec3 nrm = (tri.b - tri.a).cross(tri.c - tri.a);
      const double len = nrm.norm();
      // Degenerate triangles get n = 0: their plane bound is 0 and never culls.
      tb.normal = len > 0.0 && std::isfinite(len) ? Vec3(nrm / len) : Vec3::Zero();
      tb.offset = tb.normal.dot(tri.a);
      // Bounding sphere: centroid and the largest vertex distance, enlarged by the margin (far
      // above the rounding of the distances compared against it).
      tb.center = (tri.a + tri.b + tri.c) / 3.0;
      tb.radius =
          std::sqrt(std::max({(tri.a - tb.center).squaredNorm(), (tri.b - tb.center).squaredNorm(),
                              (tri.c - tb.center).squaredNorm()})) +
          margin_;
      slotOfTri_[std::size_t(t)] = s;
    }
  });
}

namespace {

/// Slot k of `nd` with no bounds beyond its box: no slab normal, an unbounded slab, no cylinder.
template <class NodeT>
void clearSlabAndCylinder(NodeT& nd, int k) {
  nd.nx[k] = nd.ny[k] = nd.nz[k] = 0.0f;
  nd.slo[k] = -kInf;
  nd.shi[k] = kInf;
  nd.cx[k] = nd.cy[k] = nd.cz[k] = 0.0f;
  nd.rad[k] = 0.0f;
}

/// Empty slots: no child, an inverted box and an unbounded slab, so queries skip them.
template <class NodeT>
void clearNode(NodeT& nd, std::int32_t empty) {
  for (int k = 0; k < 4; ++k) {
    nd.child[k] = empty;
    for (int a = 0; a < 3; ++a) {
      nd.lo[a][k] = kInf;
      nd.hi[a][k] = -kInf;
    }
    clearSlabAndCylinder(nd, k);
  }
}

}  // namespace

/// Slot `slot` of `nd` bounds binary node `bn`'s triangles (tris_ set): its box, and where
/// the triangles' normals agree, the slab along their mean normal and the cylinder around it.
void TriangleBvh::setChildBounds(Node& nd, int slot, const BuildNode& bn) const {
  const int k = slot;
  const double m = margin_;
  for (int a = 0; a < 3; ++a) {
    nd.lo[a][k] = roundDown(bn.box.min[a] - m);
    nd.hi[a][k] = roundUp(bn.box.max[a] + m);
  }
  // Slab {z : lo ≤ n·z ≤ hi} around the triangles along their mean normal (in float, |n| ≤ 1
  // up to rounding), enlarged by the margin for the float evaluation of n·p.
  // Two passes over the triangles: the normal sum, area and vertex mean, then the slab's and
  // the cylinder's extents (the same sums and maxima, in the same order, as one pass each).
  Vec3 sum = Vec3::Zero();
  double areaSum = 0.0;
  Vec3 mean = Vec3::Zero();
  for (int s2 = bn.first; s2 < bn.first + bn.count; ++s2) {
    const Tri& t = tris_[std::size_t(s2)];
    const Vec3 c = (t.b - t.a).cross(t.c - t.a);
    sum += c;
    areaSum += c.norm();
    mean += t.a + t.b + t.c;
  }
  clearSlabAndCylinder(nd, k);
  const double len = sum.norm();
  if (!(len > 0.3 * areaSum) || !std::isfinite(len)) return;  // wide normal cone: no slab
  const Vec3 n = sum / len;
  const float fx = float(n.x()), fy = float(n.y()), fz = float(n.z());
  const Vec3 nf(fx, fy, fz);
  // Cylinder {z : |(z − c) × nf| ≤ rad} around the normal through the mean vertex c. It holds
  // the triangles (the function is convex). The query evaluates |(p − c) × nf| in float for
  // points with |p|∞ ≤ 2·scale_, off by less than 3·margin_ (including the rounding of p);
  // the radius is enlarged by 8·margin_ to cover that.
  mean /= 3.0 * bn.count;
  const Vec3 cf(double(float(mean.x())), double(float(mean.y())), double(float(mean.z())));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  double rad = 0.0;
  for (int s2 = bn.first; s2 < bn.first + bn.count; ++s2) {
    const Tri& t = tris_[std::size_t(s2)];
    for (const Vec3* v : {&t.a, &t.b, &t.c}) {
      const double d = nf.dot(*v);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      rad = std::max(rad, (*v - cf).cross(nf).norm());
    }
  }
  nd.nx[k] = fx;
  nd.ny[k] = fy;
  nd.nz[k] = fz;
  nd.slo[k] = roundDown(lo - 4.0 * m);
  nd.shi[k] = roundUp(hi + 4.0 * m);
  nd.cx[k] = float(cf.x());
  nd.cy[k] = float(cf.y());
  nd.cz[k] = float(cf.z());
  nd.rad[k] = roundUp(rad * (1.0 + 1e-12) + 8.0 * m);
}

namespace {

/// The up to four binary nodes that become the children of 4-wide node built from binary node
/// `build`: its two children, then repeatedly the child inner node with the largest box opened.
int collapsedChildren(const std::vector<BuildNode>& binary, int build, int kids[4]) {
  int nk = 0;
  kids[nk++] = binary[std::size_t(build)].left;
  kids[nk++] = binary[std::size_t(build)].right;
  while (nk < 4) {
    int pick = -1;
    double bestArea = -1.0;
    for (int k = 0; k < nk; ++k) {
      const BuildNode& bn = binary[std::size_t(kids[k])];
      if (bn.left < 0) continue;
      const Vec3 e = bn.box.extent();
      const double area = e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
      if (area > bestArea) {
        bestArea = area;
        pick = k;
      }
    }
    if (pick < 0) break;
    const BuildNode& bn = binary[std::size_t(kids[pick])];
    kids[pick] = bn.left;
    kids[nk++] = bn.right;
  }
  return nk;
}

}  // namespace

/// nodes_ from the binary tree (tris_ set): the structure first, depth first from the root
/// (which binary node fills which slot), then every slot's bounds in parallel (each reads its
/// subtree's triangles once).
void TriangleBvh::collapseToFourWide(const std::vector<BuildNode>& binary, int threads) {
  nodes_.clear();
  nodes_.reserve(binary.size() / 2 + 1);
  detail::adviseHugePages(nodes_.data(), (binary.size() / 2 + 1) * sizeof(Node));
  nodes_.push_back({});
  if (binary[0].left < 0) {  // a single leaf: the root holds it in slot 0
    Node& nd = nodes_[0];
    clearNode(nd, kEmpty);
    setChildBounds(nd, 0, binary[0]);
    nd.child[0] = leafRef(binary[0]);
    return;
  }
  struct Job {
    int build;  // binary node
    int node;   // 4-wide node to fill
  };
  struct BoxJob {
    int node, slot, build;
  };
  std::vector<Job> jobs;
  jobs.push_back({0, 0});
  std::vector<BoxJob> boxJobs;
  while (!jobs.empty()) {
    const Job job = jobs.back();
    jobs.pop_back();
    int kids[4];
    const int nk = collapsedChildren(binary, job.build, kids);
    Node nd;
    clearNode(nd, kEmpty);
    for (int k = 0; k < nk; ++k) {
      const BuildNode& bn = binary[std::size_t(kids[k])];
      boxJobs.push_back({job.node, k, kids[k]});
      if (bn.left < 0) {
        nd.child[k] = leafRef(bn);
      } else {
        nd.child[k] = std::int32_t(nodes_.size());
        nodes_.push_back({});
        jobs.push_back({kids[k], nd.child[k]});
      }
    }
    nodes_[std::size_t(job.node)] = nd;
  }
  parallelRanges(int(boxJobs.size()), 256, threads, [&](int, int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const BoxJob& j = boxJobs[std::size_t(i)];
      setChildBounds(nodes_[std::size_t(j.node)], j.slot, binary[std::size_t(j.build)]);
    }
  });
}

/// One query point of a search: its best hit so far and the float culling bound.
struct TriangleBvh::Query {
  Vec3 p = Vec3::Zero();
  ClosestHit hit;
  int bestSlot = -1;                      ///< slot of hit.triangle
  float px = 0.0f, py = 0.0f, pz = 0.0f;  ///< p rounded to float
  double slack = 0.0;     ///< rounding of p beyond margin_ (far points), widens the bound
  bool cylinder = false;  ///< the cylinder bound's float error is covered (|p|∞ ≤ 2·scale_)
  float bound = kInf;     ///< float bound ≥ the best squared distance (see updateBound)

  void init(const Vec3& point, double margin, double scale) {
    p = point;
    hit = ClosestHit{};
    bestSlot = -1;
    hit.distanceSquared = std::numeric_limits<double>::infinity();
    px = float(p.x());
    py = float(p.y());
    pz = float(p.z());
    // Far from the mesh the rounding of p can exceed the margin: widen the bound by the excess.
    slack = std::max(0.0, (Vec3(double(px), double(py), double(pz)) - p).norm() - margin);
    cylinder = std::max({std::abs(p.x()), std::abs(p.y()), std::abs(p.z())}) <= 2.0 * scale;
    bound = kInf;
  }
  // Float bound ≥ the double bound, with slack for the float arithmetic of the box distances
  // (≤ a few ulps relative); the box distances are lower bounds of the true ones (outward
  // rounded boxes enlarged by margin_ ≥ the rounding of p), so nothing that could reach the
  // bound, ties included, is culled.
  void updateBound() {
    double d2 = hit.distanceSquared;
    if (!(d2 < 1e38)) {
      bound = kInf;
      return;
    }
    if (slack > 0.0) d2 = (std::sqrt(d2) + slack) * (std::sqrt(d2) + slack);
    bound = roundUp(d2 * (1.0 + 1e-5) + 1e-30);
  }
};

inline void TriangleBvh::consider(Query& qs, int slot) const {
  if (slot == qs.bestSlot) return;  // the current best again (from a hint): nothing to change
  const TriBound& t = bounds_[std::size_t(slot)];
  const Vec3& p = qs.p;
  ClosestHit& hit = qs.hit;
  // |n·p − n·a| ≤ distance to the triangle: cull when it already exceeds the best (with a
  // relative slack far above the rounding, so ties and near ties are still evaluated).
  const double pd = t.normal.dot(p) - t.offset;
  if (pd * pd > hit.distanceSquared * (1.0 + 1e-9)) return;
  // In the triangle's plane the triangle lies within `radius` of its centroid, so with
  // ℓ = |p' − centre| the distance of p's projection p' to it: distance² ≥ pd² + (ℓ − radius)².
  const double ell2 = (p - t.center).squaredNorm() - pd * pd;
  if (ell2 > t.radius * t.radius) {
    const double lat = std::sqrt(ell2) - t.radius;
    if (pd * pd + lat * lat > hit.distanceSquared * (1.0 + 1e-9)) return;
  }
  const Tri& tri = tris_[std::size_t(slot)];
  const Vec3 q = closestPointOnTriangle(p, tri.a, tri.b, tri.c);
  const double d2 = (q - p).squaredNorm();
  if (d2 < hit.distanceSquared || (d2 == hit.distanceSquared && tri.id < hit.triangle)) {
    hit.point = q;
    hit.distanceSquared = d2;
    hit.triangle = tri.id;
    qs.bestSlot = slot;
  }
}

void TriangleBvh::seed(Query& qs, const int* hints, int hintCount) const {
  for (int h = 0; h < hintCount; ++h) {
    const int id = hints[h];
    if (id < 0 || id >= int(tris_.size()) || id == qs.hit.triangle) continue;
    consider(qs, slotOfTri_[std::size_t(id)]);
  }
  qs.updateBound();
}

ClosestHit TriangleBvh::closest(const Vec3& p, int hintTriangle) const {
  return closest(p, &hintTriangle, 1);
}

ClosestHit TriangleBvh::closest(const Vec3& p, const int* hints, int hintCount) const {
  Query qs;
  qs.init(p, margin_, scale_);
  if (nodes_.empty()) return qs.hit;
  seed(qs, hints, hintCount);
  search(&qs, 1);
  return qs.hit;
}

void TriangleBvh::closestPacket(const Vec3* points, int count, const int* hints,
                                ClosestHit* out) const {
  SSV_ASSERT(count >= 0 && count <= kPacket);
  Query qs[kPacket];
  for (int i = 0; i < count; ++i) {
    qs[i].init(points[i], margin_, scale_);
    if (!nodes_.empty()) seed(qs[i], hints + 4 * i, 4);
  }
  if (!nodes_.empty() && count > 0) search(qs, count);
  for (int i = 0; i < count; ++i) out[i] = qs[i].hit;
}

namespace {

/// Lower bounds d[k] on the squared distance from query Q to the four children of `nd` (the
/// largest of the box, slab and cylinder bounds, in float) and the bit mask of the children
/// with d[k] ≤ Q.bound (empty slots included: the caller skips them).
template <class NodeT, class QueryT>
int childLowerBounds(const NodeT& nd, const QueryT& Q, float* d) {
#if defined(__SSE2__)
  const __m128 vx = _mm_set1_ps(Q.px), vy = _mm_set1_ps(Q.py), vz = _mm_set1_ps(Q.pz);
  const __m128 zero = _mm_setzero_ps();
  auto gap = [zero](const float* lo, const float* hi, __m128 v) {
    return _mm_max_ps(_mm_max_ps(_mm_sub_ps(_mm_load_ps(lo), v), _mm_sub_ps(v, _mm_load_ps(hi))),
                      zero);
  };
  const __m128 gx = gap(nd.lo[0], nd.hi[0], vx);
  const __m128 gy = gap(nd.lo[1], nd.hi[1], vy);
  const __m128 gz = gap(nd.lo[2], nd.hi[2], vz);
  const __m128 box =
      _mm_add_ps(_mm_add_ps(_mm_mul_ps(gx, gx), _mm_mul_ps(gy, gy)), _mm_mul_ps(gz, gz));
  const __m128 nx = _mm_load_ps(nd.nx), ny = _mm_load_ps(nd.ny), nz = _mm_load_ps(nd.nz);
  const __m128 np =
      _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, vx), _mm_mul_ps(ny, vy)), _mm_mul_ps(nz, vz));
  const __m128 gs = gap(nd.slo, nd.shi, np);
  // Cylinder: lateral distance |(p − c) × n| beyond the radius.
  const __m128 rx = _mm_sub_ps(vx, _mm_load_ps(nd.cx));
  const __m128 ry = _mm_sub_ps(vy, _mm_load_ps(nd.cy));
  const __m128 rz = _mm_sub_ps(vz, _mm_load_ps(nd.cz));
  const __m128 ux = _mm_sub_ps(_mm_mul_ps(ry, nz), _mm_mul_ps(rz, ny));
  const __m128 uy = _mm_sub_ps(_mm_mul_ps(rz, nx), _mm_mul_ps(rx, nz));
  const __m128 uz = _mm_sub_ps(_mm_mul_ps(rx, ny), _mm_mul_ps(ry, nx));
  const __m128 ell = _mm_sqrt_ps(
      _mm_add_ps(_mm_add_ps(_mm_mul_ps(ux, ux), _mm_mul_ps(uy, uy)), _mm_mul_ps(uz, uz)));
  __m128 lat = _mm_max_ps(_mm_sub_ps(ell, _mm_load_ps(nd.rad)), zero);
  if (!Q.cylinder) lat = zero;
  const __m128 cyl = _mm_add_ps(_mm_mul_ps(gs, gs), _mm_mul_ps(lat, lat));
  const __m128 dd = _mm_max_ps(box, cyl);
  _mm_storeu_ps(d, dd);
  return _mm_movemask_ps(_mm_cmple_ps(dd, _mm_set1_ps(Q.bound)));
#else
  int bits = 0;
  for (int k = 0; k < 4; ++k) {
    const float px = Q.px, py = Q.py, pz = Q.pz;
    const float gx = std::max(std::max(nd.lo[0][k] - px, px - nd.hi[0][k]), 0.0f);
    const float gy = std::max(std::max(nd.lo[1][k] - py, py - nd.hi[1][k]), 0.0f);
    const float gz = std::max(std::max(nd.lo[2][k] - pz, pz - nd.hi[2][k]), 0.0f);
    const float np = nd.nx[k] * px + nd.ny[k] * py + nd.nz[k] * pz;
    const float gs = std::max(std::max(nd.slo[k] - np, np - nd.shi[k]), 0.0f);
    const float rx = px - nd.cx[k], ry = py - nd.cy[k], rz = pz - nd.cz[k];
    const float ux = ry * nd.nz[k] - rz * nd.ny[k];
    const float uy = rz * nd.nx[k] - rx * nd.nz[k];
    const float uz = rx * nd.ny[k] - ry * nd.nx[k];
    const float lat =
        Q.cylinder ? std::max(std::sqrt(ux * ux + uy * uy + uz * uz) - nd.rad[k], 0.0f) : 0.0f;
    d[k] = std::max(gx * gx + gy * gy + gz * gz, gs * gs + lat * lat);
    if (d[k] <= Q.bound) bits |= 1 << k;
  }
  return bits;
#endif
}

/// The children with a nonzero childMask, farthest first (the smallest bound over the packet's
/// queries as the key), so that the nearest is popped first; returns their number.
int childrenFarthestFirst(const std::uint32_t childMask[4], const float (*d2)[4], int count,
                          int idx[4]) {
  float key[4];
  int n = 0;
  for (int k = 0; k < 4; ++k) {
    if (childMask[k] == 0) continue;
    float kk = kInf;
    for (int q = 0; q < count; ++q)
      if (childMask[k] >> q & 1u) kk = std::min(kk, d2[q][k]);
    key[k] = kk;
    int j = n++;
    while (j > 0 && key[idx[j - 1]] < kk) {
      idx[j] = idx[j - 1];
      --j;
    }
    idx[j] = k;
  }
  return n;
}

}  // namespace

void TriangleBvh::search(Query* qs, int count) const {
  // Each stack entry keeps, per query of the packet, whether the subtree is still of interest
  // and its lower bound, re-checked against the (shrinking) bounds when it is popped.
  struct Entry {
    std::int32_t ref;
    std::uint32_t mask;
    float d2[kPacket];
  };
  Entry stack[256];
  int top = 0;
  stack[top].ref = 0;
  stack[top].mask = (1u << count) - 1u;
  for (int q = 0; q < kPacket; ++q) stack[top].d2[q] = 0.0f;
  ++top;
  while (top > 0) {
    const Entry e = stack[--top];
    std::uint32_t mask = 0;
    for (int q = 0; q < count; ++q)
      if ((e.mask >> q & 1u) && e.d2[q] <= qs[q].bound) mask |= 1u << q;
    if (mask == 0) continue;
    if (e.ref < 0) {
      const std::int32_t code = ~e.ref;
      const int first = code >> 3, n = code & 7;
      for (int q = 0; q < count; ++q) {
        if (!(mask >> q & 1u)) continue;
        for (int s = first; s < first + n; ++s) consider(qs[q], s);
        qs[q].updateBound();
      }
      continue;
    }
    const Node& nd = nodes_[std::size_t(e.ref)];
    float d2[kPacket][4];
    std::uint32_t childMask[4] = {0u, 0u, 0u, 0u};
    for (int q = 0; q < count; ++q) {
      if (!(mask >> q & 1u)) continue;
      const Query& Q = qs[q];
      float* d = d2[q];
      const int bits = childLowerBounds(nd, Q, d);
      for (int k = 0; k < 4; ++k)
        if ((bits >> k & 1) && nd.child[k] != kEmpty) childMask[k] |= 1u << q;
    }
    // Push the children of interest, farthest first, so the nearest is visited first.
    int idx[4];
    const int n = childrenFarthestFirst(childMask, d2, count, idx);
    SSV_ASSERT(top + n <= 256);
    for (int j = 0; j < n; ++j) {
      const int k = idx[j];
      Entry& out = stack[top++];
      out.ref = nd.child[k];
      out.mask = childMask[k];
      for (int q = 0; q < count; ++q) out.d2[q] = d2[q][k];
    }
  }
}

}  // namespace ssv::approx
