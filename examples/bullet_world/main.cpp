// SSV bodies in your own Bullet world: approximates a torus and a mesh (argv[1], e.g. the CGAL
// bunny data/meshes/bunny00.off) with SSV Toolkit, drops both on a plane in a world this program
// owns (the SSV algorithm registered on its own dispatcher), prints their rest heights and exits
// 1 unless both lie at rest on the plane.
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "ssv/approx/approximate.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"
#include "ssv/sim/bullet/convert.h"
#include "ssv/sim/bullet/ssv_body.h"
#include "ssv/sim/bullet/ssv_collision_algorithm.h"

using namespace ssv;

int main(int argc, char** argv) {
  if (argc != 2) return std::fprintf(stderr, "usage: bullet_world MESH\n"), 2;
  Result<TriangleMesh> mesh = io::readMesh(argv[1]);
  if (!mesh) return std::fprintf(stderr, "%s\n", mesh.error().c_str()), 1;
  const TriangleMesh meshes[2] = {makeTorus(0.2, 0.06, 48, 16), *mesh};
  const char* names[2] = {"torus", argv[1]};

  btDefaultCollisionConfiguration config;  // the user's own world and dispatcher
  btCollisionDispatcher dispatcher(&config);
  sim::registerSSVCollision(&dispatcher);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.81));
  btStaticPlaneShape planeShape(btVector3(0, 0, 1), 0);
  btRigidBody plane(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &planeShape));
  world.addRigidBody(&plane);

  sim::SSVBodyParts parts[2];
  std::unique_ptr<btRigidBody> bodies[2];
  for (int i = 0; i < 2; ++i) {
    Result<io::PreparedMesh> prepared = io::prepareMesh(meshes[i], names[i]);
    if (!prepared) return std::fprintf(stderr, "%s\n", prepared.error().c_str()), 1;
    Result<approx::ApproximateResult> fit = approx::approximate(prepared->mesh, {});
    if (!fit) return std::fprintf(stderr, "%s\n", fit.error().c_str()), 1;
    Result<sim::SSVBodyParts> body = sim::makeSSVBody(prepared->mesh, fit->ssvs, 1000.0);
    if (!body) return std::fprintf(stderr, "%s\n", body.error().c_str()), 1;
    parts[i] = std::move(*body);
    btRigidBody::btRigidBodyConstructionInfo ci = parts[i].constructionInfo();
    const Transform worldFromMesh{Mat3::Identity(), Vec3(i ? 0.8 : -0.8, 0.0, 0.6)};
    ci.m_startWorldTransform = sim::toBt(worldFromMesh * parts[i].mass.bodyToMesh());
    ci.m_friction = 0.8;
    bodies[i] = std::make_unique<btRigidBody>(ci);
    world.addRigidBody(bodies[i].get());
    std::printf("%s: %zu SSVs, %.2f kg\n", names[i], fit->ssvs.size(), parts[i].mass.mass);
  }
  for (int step = 0; step < 6 * 240; ++step) world.stepSimulation(1.0 / 240, 0, 1.0 / 240);

  bool allAtRest = true;
  for (int i = 0; i < 2; ++i) {
    btVector3 lo, hi;  // the SSVs' exact world box, grown by the speculative margin
    parts[i].shape->getAabb(bodies[i]->getWorldTransform(), lo, hi);
    const double lowest = lo.z() + parts[i].shape->speculative();
    const double speed = bodies[i]->getLinearVelocity().length();
    const bool atRest =
        std::abs(lowest) < 0.01 && speed < 0.01 && bodies[i]->getAngularVelocity().length() < 0.1;
    std::printf("%s: rest height %.4f m (lowest SSV point %+.4f m, speed %.4f m/s)%s\n", names[i],
                bodies[i]->getWorldTransform().getOrigin().z(), lowest, speed,
                atRest ? "" : " NOT AT REST ON THE PLANE");
    allAtRest = allAtRest && atRest;
  }
  for (auto& b : bodies) world.removeRigidBody(b.get());
  world.removeRigidBody(&plane);
  return allAtRest ? 0 : 1;
}
