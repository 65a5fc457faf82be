#pragma once
/// \file
/// Bullet adapter: baseline collision shapes built from Bullet's own primitives, for the
/// collision modes other than `ssv` (see world.h): the same SSVs as btSphere/btCapsule/
/// btMultiSphere children of a btCompoundShape, the render mesh as btGImpactMeshShape, and a
/// convex decomposition (hull_decomposition.h) as a btCompoundShape of btConvexHullShape. All
/// inputs are in the body frame.

#include <BulletCollision/CollisionShapes/btCollisionShape.h>

#include <memory>
#include <vector>

#include "ssv/geometry/result.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/sim/hull_decomposition.h"

class btCompoundShape;
class btGImpactMeshShape;
class btCollisionDispatcher;

namespace ssv::sim {

/// Owns Bullet shapes and the arrays they reference (Bullet shapes own neither their children
/// nor their vertex data). Destroys in reverse creation order.
class ShapeStore {
 public:
  ShapeStore() = default;
  ShapeStore(const ShapeStore&) = delete;
  ShapeStore& operator=(const ShapeStore&) = delete;
  ~ShapeStore() {
    while (!items_.empty()) items_.pop_back();
  }
  template <class T, class... Args>
  T* make(Args&&... args) {
    auto p = std::make_shared<T>(std::forward<Args>(args)...);
    items_.push_back(p);
    return p.get();
  }

 private:
  std::vector<std::shared_ptr<void>> items_;
};

/// The SSVs as Bullet's own convex shapes in one btCompoundShape: PointSSV → btSphereShape,
/// LineSSV → btCapsuleShape (Bullet's capsule axis is local Y; the child transform rotates Y onto
/// the segment; a zero-length segment becomes a sphere), RectSSV → btMultiSphereShape with four
/// spheres at the core corners (their convex hull is exactly the RSS).
btCompoundShape* makeBulletCompound(const std::vector<SSV>& ssvs, ShapeStore* store);

/// The triangle mesh as a btGImpactMeshShape (bound updated). `margin` (m) is GImpact's
/// collision margin.
btGImpactMeshShape* makeGImpactShape(const TriangleMesh& mesh, ShapeStore* store,
                                     double margin = 0.004);

/// The hulls as a btCompoundShape of btConvexHullShape (identity child transforms), each with
/// collision margin `margin` (m). Hulls with fewer than 4 points are skipped; fails when none
/// is left.
Result<btCompoundShape*> makeHullCompound(const ConvexHullSet& hulls, ShapeStore* store,
                                          double margin = 0.004);

/// Registers btGImpactCollisionAlgorithm for contacts (its registerAlgorithm) AND for closest
/// points (registerAlgorithm registers none) in both orders for every shape type.
void registerGImpactCollision(btCollisionDispatcher* dispatcher);

}  // namespace ssv::sim
