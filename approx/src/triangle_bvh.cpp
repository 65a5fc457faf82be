#include "ssv/approx/triangle_bvh.h"

#include <algorithm>
#include <limits>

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

TriangleBvh::TriangleBvh(const TriangleMesh& mesh) {
  const int n = mesh.numTriangles();
  std::vector<int> order(static_cast<std::size_t>(n));
  std::vector<Vec3> centroids(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) {
    order[std::size_t(t)] = t;
    centroids[std::size_t(t)] = mesh.triangleCentroid(t);
  }
  tris_.reserve(std::size_t(n));
  for (int t = 0; t < n; ++t) {
    const auto& tr = mesh.triangles[std::size_t(t)];
    tris_.push_back({mesh.vertices[std::size_t(tr[0])], mesh.vertices[std::size_t(tr[1])],
                     mesh.vertices[std::size_t(tr[2])], t});
  }
  nodes_.reserve(std::size_t(2 * n / 2 + 2));
  if (n > 0) build(order, centroids, 0, n);
  std::vector<Tri> sorted(static_cast<std::size_t>(n));
  slotOfTri_.assign(std::size_t(n), -1);
  for (int s = 0; s < n; ++s) {
    sorted[std::size_t(s)] = tris_[std::size_t(order[std::size_t(s)])];
    slotOfTri_[std::size_t(order[std::size_t(s)])] = s;
  }
  tris_ = std::move(sorted);
}

int TriangleBvh::build(std::vector<int>& order, std::vector<Vec3>& centroids, int begin,
                       int end) {
  const int self = int(nodes_.size());
  nodes_.push_back({});
  Aabb box, cbox;
  for (int s = begin; s < end; ++s) {
    const Tri& t = tris_[std::size_t(order[std::size_t(s)])];
    box.extend(t.a);
    box.extend(t.b);
    box.extend(t.c);
    cbox.extend(centroids[std::size_t(order[std::size_t(s)])]);
  }
  nodes_[std::size_t(self)].lo = box.min;
  nodes_[std::size_t(self)].hi = box.max;
  if (end - begin <= 4) {
    nodes_[std::size_t(self)].first = begin;
    nodes_[std::size_t(self)].count = end - begin;
    return self;
  }
  int axis = 0;
  const Vec3 ext = cbox.extent();
  if (ext.y() > ext[axis]) axis = 1;
  if (ext.z() > ext[axis]) axis = 2;
  const int mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&](int x, int y) {
                     const double cx = centroids[std::size_t(x)][axis];
                     const double cy = centroids[std::size_t(y)][axis];
                     return cx < cy || (cx == cy && x < y);
                   });
  const int left = build(order, centroids, begin, mid);
  const int right = build(order, centroids, mid, end);
  SSV_ASSERT(right == left + 1 || right > left);
  // Children are stored at `left` and the node built right after the left subtree.
  nodes_[std::size_t(self)].first = left;
  nodes_[std::size_t(self)].count = -right;  // inner node: −(index of right child)
  return self;
}

namespace {

inline double boxDistance2(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  double d = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double v = p[a] < lo[a] ? lo[a] - p[a] : (p[a] > hi[a] ? p[a] - hi[a] : 0.0);
    d += v * v;
  }
  return d;
}

}  // namespace

ClosestHit TriangleBvh::closest(const Vec3& p, int hintTriangle) const {
  return closest(p, &hintTriangle, 1);
}

ClosestHit TriangleBvh::closest(const Vec3& p, const int* hints, int hintCount) const {
  ClosestHit hit;
  hit.distanceSquared = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return hit;
  for (int h = 0; h < hintCount; ++h) {
    const int id = hints[h];
    if (id < 0 || id >= int(tris_.size()) || id == hit.triangle) continue;
    const Tri& t = tris_[std::size_t(slotOfTri_[std::size_t(id)])];
    const Vec3 q = closestPointOnTriangle(p, t.a, t.b, t.c);
    const double d2 = (q - p).squaredNorm();
    if (d2 < hit.distanceSquared) {
      hit.point = q;
      hit.distanceSquared = d2;
      hit.triangle = t.id;
    }
  }
  struct Entry {
    int node;
    double d2;
  };
  Entry stack[128];
  int top = 0;
  stack[top++] = {0, boxDistance2(p, nodes_[0].lo, nodes_[0].hi)};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.d2 >= hit.distanceSquared) continue;
    const Node& nd = nodes_[std::size_t(e.node)];
    if (nd.count > 0) {
      for (int s = nd.first; s < nd.first + nd.count; ++s) {
        const Tri& t = tris_[std::size_t(s)];
        const Vec3 q = closestPointOnTriangle(p, t.a, t.b, t.c);
        const double d2 = (q - p).squaredNorm();
        if (d2 < hit.distanceSquared) {
          hit.distanceSquared = d2;
          hit.point = q;
          hit.triangle = t.id;
        }
      }
      continue;
    }
    const int l = nd.first, r = -nd.count;
    const double dl = boxDistance2(p, nodes_[std::size_t(l)].lo, nodes_[std::size_t(l)].hi);
    const double dr = boxDistance2(p, nodes_[std::size_t(r)].lo, nodes_[std::size_t(r)].hi);
    SSV_ASSERT(top + 2 <= 128);
    // Push the farther child first so the nearer one is visited first.
    if (dl <= dr) {
      if (dr < hit.distanceSquared) stack[top++] = {r, dr};
      if (dl < hit.distanceSquared) stack[top++] = {l, dl};
    } else {
      if (dl < hit.distanceSquared) stack[top++] = {l, dl};
      if (dr < hit.distanceSquared) stack[top++] = {r, dr};
    }
  }
  return hit;
}

}  // namespace ssv::approx
