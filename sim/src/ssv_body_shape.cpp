#include "ssv/sim/bullet/ssv_body_shape.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>

#include "ssv/geometry/assert.h"
#include "ssv/sim/bullet/convert.h"

namespace ssv::sim {
namespace {

// Core points whose convex hull is the SSV's core (1, 2 or 4 points).
int corePoints(const SSV& s, std::array<Vec3, 4>* pts) {
  if (const auto* p = std::get_if<PointSSV>(&s)) {
    (*pts)[0] = p->center;
    return 1;
  }
  if (const auto* l = std::get_if<LineSSV>(&s)) {
    (*pts)[0] = l->a;
    (*pts)[1] = l->b;
    return 2;
  }
  *pts = std::get<RectSSV>(s).corners();
  return 4;
}

// Smallest sphere enclosing two spheres.
BoundingSphere merge(const BoundingSphere& a, const BoundingSphere& b) {
  const Vec3 d = b.center - a.center;
  const double dist = d.norm();
  if (dist + b.radius <= a.radius) return a;
  if (dist + a.radius <= b.radius) return b;
  const double r = 0.5 * (dist + a.radius + b.radius);
  return {a.center + d * ((r - a.radius) / dist), r};
}

inline bool spheresClose(const BoundingSphere& a, const Vec3& bCenterInA, double bRadius,
                         double margin) {
  const double reach = a.radius + bRadius + margin;
  return (bCenterInA - a.center).squaredNorm() < reach * reach;
}

}  // namespace

BoundingSphere ssvBoundingSphere(const SSV& s) {
  std::array<Vec3, 4> pts;
  const int n = corePoints(s, &pts);
  Aabb box;
  for (int i = 0; i < n; ++i) box.extend(pts[static_cast<size_t>(i)]);
  const Vec3 c = box.center();
  double r = 0.0;
  for (int i = 0; i < n; ++i) r = std::max(r, (pts[static_cast<size_t>(i)] - c).norm());
  return {c, r + radiusOf(s)};
}

SSVBodyShape::SSVBodyShape(std::vector<SSV> ssvs, double speculative)
    : ssvs_(std::move(ssvs)), speculative_(speculative) {
  SSV_ASSERT(!ssvs_.empty());
  SSV_ASSERT(speculative_ >= 0.0);
  m_shapeType = kSSVBodyShapeType;
  spheres_.reserve(ssvs_.size());
  for (const SSV& s : ssvs_) {
    spheres_.push_back(ssvBoundingSphere(s));
    std::array<Vec3, 4> pts;
    const int n = corePoints(s, &pts);
    const double r = radiusOf(s);
    for (int i = 0; i < n; ++i) {
      corePoints_.push_back({pts[static_cast<size_t>(i)], r});
      boundingRadius_ = std::max(boundingRadius_, pts[static_cast<size_t>(i)].norm() + r);
      localBounds_.extend(pts[static_cast<size_t>(i)] - Vec3::Constant(r));
      localBounds_.extend(pts[static_cast<size_t>(i)] + Vec3::Constant(r));
    }
  }
  if (ssvs_.size() > 1) {
    std::vector<int> items(ssvs_.size());
    std::iota(items.begin(), items.end(), 0);
    tree_.reserve(2 * ssvs_.size());
    buildTree(items, 0, static_cast<int>(items.size()));
  }
  // Centred where the tree's root is (or the one SSV's sphere), radius so that it holds every
  // sphere as computed here (the culls below add a rounding slack on top).
  enclosing_.center = tree_.empty() ? spheres_[0].center : tree_.back().bound.center;
  for (const BoundingSphere& sp : spheres_)
    enclosing_.radius =
        std::max(enclosing_.radius, (sp.center - enclosing_.center).norm() + sp.radius);
}

// Top-down build: split at the median of the sphere centres along the widest axis (ties broken
// by index, so the tree is deterministic). Returns the node index; the root is built last.
int SSVBodyShape::buildTree(std::vector<int>& items, int begin, int end) {
  Node node;
  if (end - begin == 1) {
    node.ssv = items[static_cast<size_t>(begin)];
    node.bound = spheres_[static_cast<size_t>(node.ssv)];
  } else {
    Aabb box;
    for (int i = begin; i < end; ++i) box.extend(spheres_[static_cast<size_t>(items[static_cast<size_t>(i)])].center);
    int axis = 0;
    box.extent().maxCoeff(&axis);
    const int mid = (begin + end) / 2;
    std::sort(items.begin() + begin, items.begin() + end, [&](int x, int y) {
      const double cx = spheres_[static_cast<size_t>(x)].center[axis];
      const double cy = spheres_[static_cast<size_t>(y)].center[axis];
      return cx < cy || (cx == cy && x < y);
    });
    node.left = buildTree(items, begin, mid);
    node.right = buildTree(items, mid, end);
    node.bound = merge(tree_[static_cast<size_t>(node.left)].bound, tree_[static_cast<size_t>(node.right)].bound);
  }
  tree_.push_back(node);
  return static_cast<int>(tree_.size()) - 1;
}

void SSVBodyShape::traverse(const SSVBodyShape& a, int na, const SSVBodyShape& b, int nb,
                            const Transform& bInA, double margin,
                            std::vector<std::pair<int, int>>* out) {
  const Node& A = a.tree_[static_cast<size_t>(na)];
  const Node& B = b.tree_[static_cast<size_t>(nb)];
  if (!spheresClose(A.bound, bInA.apply(B.bound.center), B.bound.radius, margin)) return;
  const bool leafA = A.left < 0;
  const bool leafB = B.left < 0;
  if (leafA && leafB) {
    out->emplace_back(A.ssv, B.ssv);
    return;
  }
  if (leafB || (!leafA && A.bound.radius >= B.bound.radius)) {
    traverse(a, A.left, b, nb, bInA, margin, out);
    traverse(a, A.right, b, nb, bInA, margin, out);
  } else {
    traverse(a, na, b, B.left, bInA, margin, out);
    traverse(a, na, b, B.right, bInA, margin, out);
  }
}

void SSVBodyShape::overlappingPairsBruteForce(const SSVBodyShape& a, const SSVBodyShape& b,
                                              const Transform& bInA, double margin,
                                              std::vector<std::pair<int, int>>* out) {
  // B's sphere centres in A's frame once; then (i, j) in lexicographic order (already sorted).
  thread_local std::vector<Vec3> centers;
  centers.resize(b.spheres_.size());
  for (size_t j = 0; j < b.spheres_.size(); ++j) centers[j] = bInA.apply(b.spheres_[j].center);
  for (int i = 0; i < a.size(); ++i) {
    const BoundingSphere& sa = a.spheres_[static_cast<size_t>(i)];
    for (int j = 0; j < b.size(); ++j) {
      if (spheresClose(sa, centers[static_cast<size_t>(j)], b.spheres_[static_cast<size_t>(j)].radius, margin))
        out->emplace_back(i, j);
    }
  }
}

double SSVBodyShape::minSphereGap(const SSVBodyShape& a, const SSVBodyShape& b, const Transform& bInA) {
  // The exact minimum over all sphere pairs, skipping the spheres of a whose gap to b's
  // enclosing sphere (a lower bound on their gap to any sphere of b) is no smaller than the
  // best gap so far: the same value as the all-against-all loop.
  thread_local std::vector<Vec3> centers;
  centers.resize(b.spheres_.size());
  for (size_t j = 0; j < b.spheres_.size(); ++j) centers[j] = bInA.apply(b.spheres_[j].center);
  const Vec3 bCenter = bInA.apply(b.enclosing_.center);
  double gap = INFINITY;
  for (const BoundingSphere& sa : a.spheres_) {
    if ((bCenter - sa.center).norm() - sa.radius - b.enclosing_.radius - kSSVCullSlack >= gap)
      continue;
    for (size_t j = 0; j < centers.size(); ++j)
      gap = std::min(gap, (centers[j] - sa.center).norm() - sa.radius - b.spheres_[j].radius);
  }
  return gap;
}

void SSVBodyShape::overlappingPairsCulled(const SSVBodyShape& a, const SSVBodyShape& b,
                                          const Transform& bInA, double margin,
                                          std::vector<std::pair<int, int>>* out) {
  // Only the spheres of a near b's enclosing sphere and those of b near a's can be in a close
  // pair: the survivors are tested against each other with the brute force's own test, in
  // its order, so the result is the brute force's.
  thread_local std::vector<int> nearA, nearB;
  thread_local std::vector<Vec3> centers;  // b's survivors' centres in a's frame
  const Vec3 bCenterInA = bInA.apply(b.enclosing_.center);
  const BoundingSphere aInB{bInA.R.transpose() * (a.enclosing_.center - bInA.p),
                            a.enclosing_.radius};
  nearA.clear();
  for (int i = 0; i < a.size(); ++i) {
    const BoundingSphere& sa = a.spheres_[static_cast<size_t>(i)];
    if (spheresClose(sa, bCenterInA, b.enclosing_.radius, margin + kSSVCullSlack))
      nearA.push_back(i);
  }
  if (nearA.empty()) return;
  nearB.clear();
  centers.clear();
  for (int j = 0; j < b.size(); ++j) {
    const BoundingSphere& sb = b.spheres_[static_cast<size_t>(j)];
    if (!spheresClose(aInB, sb.center, sb.radius, margin + kSSVCullSlack)) continue;
    nearB.push_back(j);
    centers.push_back(bInA.apply(sb.center));
  }
  for (const int i : nearA) {
    const BoundingSphere& sa = a.spheres_[static_cast<size_t>(i)];
    for (size_t k = 0; k < nearB.size(); ++k) {
      if (spheresClose(sa, centers[k], b.spheres_[static_cast<size_t>(nearB[k])].radius, margin))
        out->emplace_back(i, nearB[k]);
    }
  }
}

std::uint64_t SSVBodyShape::candidateMask(const SSVBodyShape& a, const SSVBodyShape& b,
                                          const Transform& bInA, double margin) {
  SSV_ASSERT(a.size() * b.size() <= kMaskPairLimit);
  thread_local std::vector<std::pair<int, int>> pairs;
  pairs.clear();
  overlappingPairsCulled(a, b, bInA, margin, &pairs);
  std::uint64_t mask = 0;
  for (const auto& [i, j] : pairs) mask |= std::uint64_t{1} << (i * b.size() + j);
  return mask;
}

void SSVBodyShape::pairsInMask(const SSVBodyShape& a, const SSVBodyShape& b, const Transform& bInA,
                               double margin, std::uint64_t mask,
                               std::vector<std::pair<int, int>>* out) {
  // Ascending bits are (i, j) in lexicographic order; each pair gets the brute force's test.
  const int nb = b.size();
  while (mask != 0) {
    const int bit = std::countr_zero(mask);
    mask &= mask - 1;
    const int i = bit / nb, j = bit % nb;
    const BoundingSphere& sb = b.spheres_[static_cast<size_t>(j)];
    if (spheresClose(a.spheres_[static_cast<size_t>(i)], bInA.apply(sb.center), sb.radius, margin))
      out->emplace_back(i, j);
  }
}

void SSVBodyShape::overlappingPairs(const SSVBodyShape& a, const SSVBodyShape& b,
                                    const Transform& bInA, double margin,
                                    std::vector<std::pair<int, int>>* out) {
  if (static_cast<long>(a.size()) * b.size() <= kFlatPairLimit || a.tree_.empty() || b.tree_.empty()) {
    overlappingPairsCulled(a, b, bInA, margin, out);
    return;
  }
  const size_t first = out->size();
  traverse(a, static_cast<int>(a.tree_.size()) - 1, b, static_cast<int>(b.tree_.size()) - 1, bInA,
           margin, out);
  std::sort(out->begin() + static_cast<std::ptrdiff_t>(first), out->end());
}

void SSVBodyShape::getAabb(const btTransform& t, btVector3& aabbMin, btVector3& aabbMax) const {
  // The exact box of the SSVs at this pose: every core corner moved, grown by its radius (a
  // rotated local box would be up to √3 times wider, and in piles each extra broadphase pair is
  // a pair the narrow phase must look at).
  const Mat3 R = toEigen(t.getBasis());
  const Vec3 p = toEigen(t.getOrigin());
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const CorePoint& c : corePoints_) {
    const Vec3 w = R * c.point;
    lo = lo.cwiseMin(w - Vec3::Constant(c.radius));
    hi = hi.cwiseMax(w + Vec3::Constant(c.radius));
  }
  aabbMin = toBt(p + lo - Vec3::Constant(speculative_));
  aabbMax = toBt(p + hi + Vec3::Constant(speculative_));
}

void SSVBodyShape::calculateLocalInertia(btScalar mass, btVector3& inertia) const {
  if (hasInertia_) {
    inertia = toBt(mass * inertiaPerMass_);
    return;
  }
  // Fallback (no mesh given): solid box of the local AABB, like Bullet's own shapes.
  const Vec3 e = localBounds_.extent();
  inertia = btVector3(mass / 12.0 * (e.y() * e.y() + e.z() * e.z()),
                      mass / 12.0 * (e.x() * e.x() + e.z() * e.z()),
                      mass / 12.0 * (e.x() * e.x() + e.y() * e.y()));
}

void SSVBodyShape::setLocalScaling(const btVector3& scaling) {
  SSV_ASSERT(scaling.x() == 1.0 && scaling.y() == 1.0 && scaling.z() == 1.0);
  scaling_ = scaling;
}

void SSVBodyShape::processAllTriangles(btTriangleCallback*, const btVector3&, const btVector3&) const {}

}  // namespace ssv::sim
