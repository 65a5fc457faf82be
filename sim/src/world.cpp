#include "ssv/sim/world.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#if BT_THREADSAFE
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolverMt.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorldMt.h>
#endif

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "iteration_counting_solver.h"
#include "max_residual_solver_mt.h"
#include "ssv/sim/bullet/baseline_shapes.h"
#include "ssv/sim/bullet/convert.h"
#include "ssv/sim/bullet/ssv_body.h"
#include "ssv/sim/bullet/ssv_body_shape.h"
#include "ssv/sim/bullet/ssv_collision_algorithm.h"
#include "ssv/sim/bullet/ssv_collision_dispatcher.h"
#include "tbb_task_scheduler.h"

namespace ssv::sim {

const char* collisionModeName(CollisionMode mode) {
  switch (mode) {
    case CollisionMode::kSsv:
      return "ssv";
    case CollisionMode::kBullet:
      return "bullet";
    case CollisionMode::kMesh:
      return "mesh";
    case CollisionMode::kHull:
      return "hull";
  }
  return "?";
}

Result<CollisionMode> parseCollisionMode(const char* name) {
  for (CollisionMode m :
       {CollisionMode::kSsv, CollisionMode::kBullet, CollisionMode::kMesh, CollisionMode::kHull})
    if (std::strcmp(name, collisionModeName(m)) == 0) return m;
  return Result<CollisionMode>::failure(std::string("unknown collision mode '") + name +
                                        "' (expected ssv, bullet, mesh or hull)");
}

struct World::Impl {
  WorldOptions opt;
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btConstraintSolver> solver;  ///< the big islands' (parallel with BT_THREADSAFE)
#if BT_THREADSAFE
  std::unique_ptr<btConstraintSolverPoolMt> solverPool;  ///< the small islands', one per thread
  std::unique_ptr<tbb::task_arena> arena;                ///< `threads` workers; the step runs in it
#endif
  int threads = 1;
  /// The sequential solvers whose iteration counts World reports: the pool's (owned by the
  /// pool) with BT_THREADSAFE, else the world's one solver; countedMt: the big islands' solver.
  std::vector<detail::IterationCountingSolver<btSequentialImpulseConstraintSolver>*> counted;
#if BT_THREADSAFE
  detail::IterationCountingSolver<detail::MaxResidualSolverMt>* countedMt = nullptr;
#endif
  SolverIterationCounts iterations;
  std::int64_t iterationSum = 0;  ///< Σ over steps of the step's most iterations
  std::unique_ptr<SSVCollisionAlgorithm::CreateFunc> ssvContactFunc, ssvClosestFunc;  // ssv mode
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  ShapeStore shapes;
  std::vector<std::unique_ptr<SSVBodyShape>> ssvShapes;
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<BodyMass> masses;
  std::int64_t steps = 0;

  ~Impl() {
    // Bodies leave the world (and their manifolds are released) before anything is destroyed.
    for (auto& b : bodies) world->removeRigidBody(b.get());
    for (auto& b : statics) world->removeRigidBody(b.get());
    world.reset();
  }

  // The dynamics world: with BT_THREADSAFE Bullet's parallel one (btDiscreteDynamicsWorldMt:
  // islands, integration and the solver on `threads` TBB workers, the big islands through
  // btSequentialImpulseConstraintSolverMt (with the sequential solver's residual:
  // MaxResidualSolverMt), the small ones through a pool of sequential solvers), else Bullet's
  // serial world on one thread.
  void makeWorld() {
#if BT_THREADSAFE
    detail::installTbbTaskScheduler();
    arena = std::make_unique<tbb::task_arena>(threads);
    auto big = std::make_unique<detail::IterationCountingSolver<detail::MaxResidualSolverMt>>();
    countedMt = big.get();
    solver = std::move(big);
    // The pool deletes its solvers (Bullet's aligned new / delete).
    std::vector<btConstraintSolver*> pool;
    for (int t = 0; t < threads; ++t) {
      counted.push_back(new detail::IterationCountingSolver<btSequentialImpulseConstraintSolver>());
      pool.push_back(counted.back());
    }
    solverPool = std::make_unique<btConstraintSolverPoolMt>(pool.data(), threads);
    world = std::make_unique<btDiscreteDynamicsWorldMt>(
        dispatcher.get(), broadphase.get(), solverPool.get(), solver.get(), config.get());
#else
    threads = opt.mode == CollisionMode::kSsv ? threads : 1;
    auto one =
        std::make_unique<detail::IterationCountingSolver<btSequentialImpulseConstraintSolver>>();
    counted.push_back(one.get());
    solver = std::move(one);
    world = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                      solver.get(), config.get());
#endif
  }

  /// After a step: the most iterations any island took in it, into `iterations`.
  void countIterations() {
    int most = 0;
    for (auto* c : counted) most = std::max(most, c->takeMostIterations());
#if BT_THREADSAFE
    most = std::max(most, countedMt->takeMostIterations());
#endif
    iterationSum += most;
    iterations.lastStep = most;
    iterations.most = std::max(iterations.most, most);
    iterations.meanPerStep = static_cast<double>(iterationSum) / static_cast<double>(steps);
  }

  void addStatic(btCollisionShape* shape, const btTransform& pose) {
    btRigidBody::btRigidBodyConstructionInfo ci(0.0, nullptr, shape);
    ci.m_startWorldTransform = pose;
    ci.m_friction = opt.friction;
    ci.m_restitution = opt.restitution;
    auto body = std::make_unique<btRigidBody>(ci);
    world->addRigidBody(body.get());
    statics.push_back(std::move(body));
  }
};

World::World(const WorldOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.opt = options;
  SSV_ASSERT(options.hz > 0.0 && options.solverIterations > 0 && options.solverResidual >= 0.0 &&
             options.threads >= 0);
  s.config = std::make_unique<btDefaultCollisionConfiguration>();
  // ssv mode: the dispatcher that bounds coming hits for the SSV algorithm's margins.
  // More workers than cores would only wait for each other (and TBB caps them anyway).
  const int cores = std::max(1, tbb::info::default_concurrency());
  s.threads = std::clamp(options.threads > 0 ? options.threads : cores, 1, cores);
  if (options.mode == CollisionMode::kSsv)
    s.dispatcher = std::make_unique<SSVCollisionDispatcher>(
        s.config.get(), options.contacts.marginForHits, s.threads);
  else
    s.dispatcher = std::make_unique<btCollisionDispatcher>(s.config.get());
  s.broadphase = std::make_unique<btDbvtBroadphase>();
  s.makeWorld();
  s.world->setGravity(toBt(options.gravity));
  s.world->getSolverInfo().m_numIterations = options.solverIterations;
  s.world->getSolverInfo().m_leastSquaresResidualThreshold = options.solverResidual;
  if (options.allowSleeping) {
    SSV_ASSERT(options.sleepLinearSpeed >= 0.0 && options.sleepAngularSpeed >= 0.0 &&
               options.sleepTime > 0.0);
    gDeactivationTime = static_cast<btScalar>(options.sleepTime);
    // Sleeping bodies do not move: their broadphase boxes stay valid (Bullet's default updates
    // every box every step).
    s.world->setForceUpdateAllAabbs(false);
  }
  if (options.mode == CollisionMode::kSsv) {
    s.ssvContactFunc = std::make_unique<SSVCollisionAlgorithm::CreateFunc>(false, options.contacts);
    s.ssvClosestFunc = std::make_unique<SSVCollisionAlgorithm::CreateFunc>(true, options.contacts);
    registerSSVCollision(s.dispatcher.get(), s.ssvContactFunc.get(), s.ssvClosestFunc.get());
  }
  if (options.mode == CollisionMode::kMesh) registerGImpactCollision(s.dispatcher.get());
}

World::~World() = default;

const WorldOptions& World::options() const { return impl_->opt; }

void World::addStaticPlane(const Plane& plane) {
  auto* shape = impl_->shapes.make<btStaticPlaneShape>(toBt(plane.normal), plane.offset);
  impl_->addStatic(shape, btTransform::getIdentity());
}

void World::addStaticBox(const Box& box, const Transform& pose) {
  auto* shape = impl_->shapes.make<btBoxShape>(toBt(box.halfExtents));
  impl_->addStatic(shape, toBt(pose));
}

Result<int> World::addBody(const BodyDesc& desc) {
  Impl& s = *impl_;
  Result<BodyMass> mass = desc.unitMass ? computeBodyMass(*desc.unitMass, desc.density)
                                        : computeBodyMass(desc.mesh, desc.density);
  if (!mass) return Result<int>::failure(mass.error());
  const Transform& meshToBody = mass->meshToBody;
  btCollisionShape* shape = nullptr;
  switch (s.opt.mode) {
    case CollisionMode::kSsv:
    case CollisionMode::kBullet: {
      if (desc.ssvs.empty()) return Result<int>::failure("body has no SSVs");
      std::vector<SSV> bodySsvs;
      bodySsvs.reserve(desc.ssvs.size());
      for (const SSV& v : desc.ssvs) bodySsvs.push_back(transformed(v, meshToBody));
      if (s.opt.mode == CollisionMode::kSsv) {
        auto ssvShape = std::make_unique<SSVBodyShape>(std::move(bodySsvs), s.opt.speculative);
        ssvShape->setInertiaPerUnitMass(mass->principalInertia / mass->mass);
        shape = ssvShape.get();
        s.ssvShapes.push_back(std::move(ssvShape));
      } else {
        shape = makeBulletCompound(bodySsvs, &s.shapes);
      }
      break;
    }
    case CollisionMode::kMesh: {
      TriangleMesh bodyMesh = desc.mesh;
      for (Vec3& v : bodyMesh.vertices) v = meshToBody.apply(v);
      shape = makeGImpactShape(bodyMesh, &s.shapes);
      break;
    }
    case CollisionMode::kHull: {
      // Decomposed in mesh coordinates (as a precomputed desc.hulls is), then moved rigidly.
      ConvexHullSet bodyHulls;
      if (desc.hulls) {
        bodyHulls = *desc.hulls;
      } else {
        Result<HullDecompositionResult> d = decomposeConvexHulls(desc.mesh, s.opt.hull);
        if (!d) return Result<int>::failure(d.error());
        bodyHulls = std::move(d->hulls);
      }
      for (std::vector<Vec3>& h : bodyHulls)
        for (Vec3& v : h) v = meshToBody.apply(v);
      Result<btCompoundShape*> hull = makeHullCompound(bodyHulls, &s.shapes, s.opt.hull.margin);
      if (!hull) return Result<int>::failure(hull.error());
      shape = *hull;
      break;
    }
  }
  btRigidBody::btRigidBodyConstructionInfo ci(mass->mass, nullptr, shape,
                                              toBt(mass->principalInertia));
  ci.m_startWorldTransform = toBt(desc.pose * mass->bodyToMesh());
  ci.m_friction = s.opt.friction;
  ci.m_restitution = s.opt.restitution;
  auto body = std::make_unique<btRigidBody>(ci);
  body->setLinearVelocity(toBt(desc.linearVelocity));
  body->setAngularVelocity(toBt(desc.angularVelocity));
  if (s.opt.allowSleeping)
    body->setSleepingThresholds(s.opt.sleepLinearSpeed, s.opt.sleepAngularSpeed);
  else
    body->setActivationState(DISABLE_DEACTIVATION);
  s.world->addRigidBody(body.get());
  s.bodies.push_back(std::move(body));
  s.masses.push_back(*mass);
  return static_cast<int>(s.bodies.size()) - 1;
}

void World::step(int steps) {
  const double dt = 1.0 / impl_->opt.hz;
  auto run = [&] {
    for (int i = 0; i < steps; ++i) {
      // maxSubSteps = 0: exactly one internal step of dt (no accumulator, no interpolation).
      impl_->world->stepSimulation(dt, 0, dt);
      ++impl_->steps;
      impl_->countIterations();
    }
  };
#if BT_THREADSAFE
  impl_->arena->execute(run);  // Bullet's parallel loops run on this world's workers
#else
  run();
#endif
}

int World::bodyCount() const { return static_cast<int>(impl_->bodies.size()); }
std::int64_t World::stepCount() const { return impl_->steps; }
double World::time() const { return static_cast<double>(impl_->steps) / impl_->opt.hz; }

Transform World::bodyFrame(int i) const {
  return toEigen(impl_->bodies.at(static_cast<size_t>(i))->getWorldTransform());
}
Transform World::bodyPose(int i) const { return bodyFrame(i) * meshToBody(i); }
Transform World::meshToBody(int i) const {
  return impl_->masses.at(static_cast<size_t>(i)).meshToBody;
}
Vec3 World::centerOfMass(int i) const { return bodyFrame(i).p; }
Vec3 World::linearVelocity(int i) const {
  return toEigen(impl_->bodies.at(static_cast<size_t>(i))->getLinearVelocity());
}
Vec3 World::angularVelocity(int i) const {
  return toEigen(impl_->bodies.at(static_cast<size_t>(i))->getAngularVelocity());
}
double World::mass(int i) const { return impl_->masses.at(static_cast<size_t>(i)).mass; }
Vec3 World::principalInertia(int i) const {
  return toEigen(impl_->bodies.at(static_cast<size_t>(i))->getLocalInertia());
}

double World::maxPenetration() const {
  double deepest = 0.0;
  btDispatcher* d = impl_->world->getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
    for (int k = 0; k < pm->getNumContacts(); ++k)
      deepest = std::max(deepest, -static_cast<double>(pm->getContactPoint(k).getDistance()));
  }
  return deepest;
}

int World::contactPointCount() const {
  int n = 0;
  btDispatcher* d = impl_->world->getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m)
    n += d->getManifoldByIndexInternal(m)->getNumContacts();
  return n;
}

int World::threads() const { return impl_->threads; }

SolverIterationCounts World::solverIterationCounts() const { return impl_->iterations; }

int World::sleepingBodyCount() const {
  int n = 0;
  for (const auto& b : impl_->bodies) n += b->getActivationState() == ISLAND_SLEEPING;
  return n;
}

double World::kineticEnergy() const {
  double e = 0.0;
  for (int i = 0; i < bodyCount(); ++i) {
    const btRigidBody& b = *impl_->bodies[static_cast<size_t>(i)];
    const Vec3 v = toEigen(b.getLinearVelocity());
    const Vec3 wLocal =
        toEigen(b.getWorldTransform().getBasis()).transpose() * toEigen(b.getAngularVelocity());
    const Vec3 I = toEigen(b.getLocalInertia());
    e += 0.5 * mass(i) * v.squaredNorm() + 0.5 * wLocal.dot(I.cwiseProduct(wLocal));
  }
  return e;
}

std::uint64_t World::stateHash() const {
  std::uint64_t h = 14695981039346656037ull;
  auto mix = [&h](double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    for (int k = 0; k < 8; ++k) {
      h ^= (bits >> (8 * k)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  for (const auto& b : impl_->bodies) {
    const btTransform& t = b->getWorldTransform();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) mix(t.getBasis()[r][c]);
    for (int k = 0; k < 3; ++k) mix(t.getOrigin()[k]);
    for (int k = 0; k < 3; ++k) mix(b->getLinearVelocity()[k]);
    for (int k = 0; k < 3; ++k) mix(b->getAngularVelocity()[k]);
  }
  return h;
}

btDiscreteDynamicsWorld* World::bulletWorld() { return impl_->world.get(); }
btRigidBody* World::bulletBody(int i) { return impl_->bodies.at(static_cast<size_t>(i)).get(); }

}  // namespace ssv::sim
