#include "ssv/sim/bullet/baseline_shapes.h"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btMultiSphereShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>
#include <BulletCollision/Gimpact/btGImpactCollisionAlgorithm.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "ssv/geometry/assert.h"
#include "ssv/sim/bullet/convert.h"

namespace ssv::sim {
namespace {

// Rotation taking local +Y onto unit vector d (shortest arc; d ≈ −Y handled).
Mat3 rotationYTo(const Vec3& d) {
  return Quat::FromTwoVectors(Vec3::UnitY(), d).toRotationMatrix();
}

}  // namespace

btCompoundShape* makeBulletCompound(const std::vector<SSV>& ssvs, ShapeStore* store) {
  auto* compound =
      store->make<btCompoundShape>(/*enableDynamicAabbTree=*/true, static_cast<int>(ssvs.size()));
  for (const SSV& s : ssvs) {
    if (const auto* p = std::get_if<PointSSV>(&s)) {
      compound->addChildShape(btTransform(btMatrix3x3::getIdentity(), toBt(p->center)),
                              store->make<btSphereShape>(p->radius));
    } else if (const auto* l = std::get_if<LineSSV>(&s)) {
      const double len = l->length();
      const Vec3 mid = 0.5 * (l->a + l->b);
      if (len <= 1e-12 * std::max(1.0, l->radius)) {
        compound->addChildShape(btTransform(btMatrix3x3::getIdentity(), toBt(mid)),
                                store->make<btSphereShape>(l->radius));
      } else {
        compound->addChildShape(
            btTransform(toBtBasis(rotationYTo(l->direction() / len)), toBt(mid)),
            store->make<btCapsuleShape>(l->radius, len));
      }
    } else {
      const RectSSV& r = std::get<RectSSV>(s);
      const auto c = r.corners();
      btVector3 pos[4];
      btScalar rad[4];
      for (int i = 0; i < 4; ++i) {
        pos[i] = toBt(c[static_cast<size_t>(i)]);
        rad[i] = r.radius;
      }
      auto* ms = store->make<btMultiSphereShape>(pos, rad, 4);
      // The support function subtracts the margin from the sphere radii; keep it below r.
      ms->setMargin(std::min<double>(ms->getMargin(), 0.5 * r.radius));
      compound->addChildShape(btTransform::getIdentity(), ms);
    }
  }
  return compound;
}

btGImpactMeshShape* makeGImpactShape(const TriangleMesh& mesh, ShapeStore* store, double margin) {
  auto* vertices = store->make<std::vector<btScalar>>();
  auto* indices = store->make<std::vector<int>>();
  vertices->reserve(3 * mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) vertices->insert(vertices->end(), {v.x(), v.y(), v.z()});
  indices->reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) indices->insert(indices->end(), {t[0], t[1], t[2]});
  auto* array = store->make<btTriangleIndexVertexArray>(
      mesh.numTriangles(), indices->data(), static_cast<int>(3 * sizeof(int)), mesh.numVertices(),
      vertices->data(), static_cast<int>(3 * sizeof(btScalar)));
  auto* shape = store->make<btGImpactMeshShape>(array);
  shape->setMargin(margin);
  shape->updateBound();
  return shape;
}

Result<btCompoundShape*> makeHullCompound(const ConvexHullSet& hulls, ShapeStore* store,
                                          double margin) {
  auto* compound = store->make<btCompoundShape>(true, static_cast<int>(hulls.size()));
  for (const std::vector<Vec3>& h : hulls) {
    if (h.size() < 4) continue;
    auto* hull = store->make<btConvexHullShape>();
    for (const Vec3& p : h) hull->addPoint(toBt(p), false);
    hull->recalcLocalAabb();
    hull->setMargin(margin);
    compound->addChildShape(btTransform::getIdentity(), hull);
  }
  if (compound->getNumChildShapes() == 0)
    return Result<btCompoundShape*>::failure("no convex hull with 4 or more points");
  return compound;
}

void registerGImpactCollision(btCollisionDispatcher* dispatcher) {
  btGImpactCollisionAlgorithm::registerAlgorithm(dispatcher);
  static btGImpactCollisionAlgorithm::CreateFunc closestFunc;
  for (int t = 0; t < MAX_BROADPHASE_COLLISION_TYPES; ++t) {
    dispatcher->registerClosestPointsCreateFunc(GIMPACT_SHAPE_PROXYTYPE, t, &closestFunc);
    dispatcher->registerClosestPointsCreateFunc(t, GIMPACT_SHAPE_PROXYTYPE, &closestFunc);
  }
}

}  // namespace ssv::sim
