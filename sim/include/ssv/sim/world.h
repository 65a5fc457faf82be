#pragma once
/// \file
/// ssv::sim::World: a small, deterministic rigid-body world on Bullet 3.24 (double precision,
/// btDiscreteDynamicsWorld + btSequentialImpulseConstraintSolver, fixed step). Bodies are made
/// from a closed render mesh (mass, inertia, body frame) and its SSVs; the collision geometry
/// depends on the world's CollisionMode. Frames: Z up; a body pose maps the body's MESH
/// coordinates into the world (worldFromMesh); internally Bullet simulates the body frame at
/// the centre of mass with principal axes (body_mass.h).

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "ssv/geometry/collide.h"
#include "ssv/geometry/manifold.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/result.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/sim/hull_decomposition.h"
#include "ssv/sim/ssv_contact_options.h"

class btDiscreteDynamicsWorld;
class btRigidBody;

namespace ssv::sim {

/// Which collision geometry represents the bodies.
enum class CollisionMode {
  kSsv,     ///< the SSVs with the bespoke narrow phase (SSVBodyShape + SSVCollisionAlgorithm)
  kBullet,  ///< the same SSVs as Bullet's own btSphere/btCapsule/btMultiSphere compound
  kMesh,    ///< the render mesh as btGImpactMeshShape
  kHull,    ///< HACD convex decomposition of the render mesh (btConvexHullShape compound)
};
/// "ssv", "bullet", "mesh", "hull".
const char* collisionModeName(CollisionMode mode);
/// Parses a collisionModeName; fails with a one-line message for anything else.
Result<CollisionMode> parseCollisionMode(const char* name);

struct WorldOptions {
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  ///< m/s², world frame (Z up)
  double hz = 240.0;                     ///< fixed steps per second (one Bullet step each)
  /// btContactSolverInfo::m_numIterations: the MOST sequential-impulse iterations per step (the
  /// solver stops earlier once converged, see solverResidual). A cap, not a cost: with the
  /// residual threshold below, resting stacks converge in a few iterations and impacts take as
  /// many as they need (docs/results.md has the iteration counts and depths).
  int solverIterations = 100;
  /// btContactSolverInfo::m_leastSquaresResidualThreshold, (m/s)²: the solver stops when the
  /// largest squared velocity change of any constraint row in an iteration is below this
  /// (Bullet's residual is Δimpulse · effective inverse mass). 1e-3 (≈ 3 cm/s): settled stacks
  /// stop after a few warm-started iterations, impacts get as many as they need.
  double solverResidual = 1e-3;
  CollisionMode mode = CollisionMode::kSsv;
  double speculative = kSpeculativeDistance;  ///< ssv mode: contact margin (m)
  SSVContactOptions contacts;            ///< ssv mode: contact reduction (ssv_contact_options.h)
  double friction = 0.5;                 ///< friction of every body and static (Bullet combines by product)
  double restitution = 0.0;
  /// Sleeping (Bullet's deactivation), on by default as in game engines: a body whose speed
  /// stays below sleepLinearSpeed and whose angular speed stays below sleepAngularSpeed for
  /// sleepTime goes to sleep once every body of its island (bodies linked by contacts) does;
  /// sleeping bodies are neither integrated nor collided with each other (their AABBs are not
  /// updated either) until an awake body touches their island. The same in every collision mode.
  /// Defaults as Box2D v3 (b2_timeToSleep 0.5 s, sleep threshold 0.05 m/s) and Jolt
  /// (mTimeBeforeSleep 0.5 s, 0.03 m/s point velocity); Bullet's own 0.8 m/s, 1 rad/s, 2 s let
  /// a body still sliding at 0.5 m/s fall asleep. false: every body is simulated every step
  /// (drift tests of resting contacts).
  bool allowSleeping = true;
  double sleepLinearSpeed = 0.05;   ///< m/s (btRigidBody::setSleepingThresholds)
  double sleepAngularSpeed = 0.05;  ///< rad/s
  /// s. Bullet reads it from the process-wide gDeactivationTime, which World sets on
  /// construction: worlds in one process share the last one's value.
  double sleepTime = 0.5;
  HullOptions hull;  ///< hull mode: simplification + HACD parameters
  /// Threads of the step (0 = all cores, at most the cores: tbb::info::default_concurrency).
  /// With the thread-safe Bullet (the default build, SSV_BULLET=source: BT_THREADSAFE) the
  /// whole step runs on a TBB arena of this many workers in every mode: the ssv mode's narrow
  /// phase (SSVCollisionDispatcher) and Bullet's parallel world (btDiscreteDynamicsWorldMt:
  /// islands, integration, btSequentialImpulseConstraintSolverMt for the big islands, a
  /// btConstraintSolverPoolMt for the small ones; the other modes' narrow phase stays
  /// Bullet's serial btCollisionDispatcher). With Debian's libbullet-dev (SSV_BULLET=system,
  /// no BT_THREADSAFE) only the ssv mode's narrow phase is parallel and the other modes step
  /// on one thread (threads() is 1 there). The results are bit-identical for every value.
  int threads = 0;
};

/// Velocity iterations the sequential-impulse solver really ran: each island stops once its
/// residual is below WorldOptions::solverResidual, or at WorldOptions::solverIterations.
struct SolverIterationCounts {
  int lastStep = 0;          ///< most iterations any island took in the last step (0: no step)
  int most = 0;              ///< the largest lastStep so far
  double meanPerStep = 0.0;  ///< mean of lastStep over all steps so far
};

/// A dynamic body. The mesh must be closed and outward-oriented (mass properties); the SSVs are
/// in mesh coordinates.
struct BodyDesc {
  TriangleMesh mesh;
  std::vector<SSV> ssvs;
  double density = 1000.0;  ///< kg/m³
  Transform pose;           ///< worldFromMesh at t = 0
  Vec3 linearVelocity = Vec3::Zero();   ///< m/s of the centre of mass, world frame
  Vec3 angularVelocity = Vec3::Zero();  ///< rad/s, world frame
  /// Hull mode: a convex decomposition of `mesh` in mesh coordinates computed beforehand (e.g.
  /// ssv::scenes' on-disk cache of decomposeConvexHulls with WorldOptions::hull); null → addBody
  /// decomposes the mesh itself. Ignored by the other modes.
  std::shared_ptr<const ConvexHullSet> hulls;
  /// Unit-density mass properties in mesh coordinates to use instead of `mesh`'s closed-surface
  /// ones (e.g. the winding-number solid of an open mesh); empty: from `mesh`.
  std::optional<MassProperties> unitMass;
};

class World {
 public:
  explicit World(const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldOptions& options() const;

  /// A static half-space {x : dot(normal, x) ≤ offset} in world coordinates (normal unit).
  void addStaticPlane(const Plane& plane);
  /// A static solid box with half extents `box.halfExtents` posed by `pose` (world from box).
  void addStaticBox(const Box& box, const Transform& pose);
  /// Adds a dynamic body; returns its index (0, 1, ... in insertion order). Fails (one line) for
  /// an unusable mesh, no SSVs (ssv/bullet modes) or a failed decomposition (hull mode).
  Result<int> addBody(const BodyDesc& desc);

  /// Advances `steps` fixed steps of 1/hz seconds.
  void step(int steps = 1);

  int bodyCount() const;
  std::int64_t stepCount() const;
  double time() const;  ///< stepCount / hz (s)

  /// worldFromMesh of body `i` (render-mesh coordinates to world).
  Transform bodyPose(int i) const;
  /// worldFromBody: the simulated frame (centre of mass, principal axes).
  Transform bodyFrame(int i) const;
  /// meshToBody of body `i` (constant).
  Transform meshToBody(int i) const;
  Vec3 centerOfMass(int i) const;
  Vec3 linearVelocity(int i) const;
  Vec3 angularVelocity(int i) const;
  double mass(int i) const;
  /// Principal inertia (kg·m²) as given to Bullet.
  Vec3 principalInertia(int i) const;

  /// Deepest penetration (m, ≥ 0) over the contact points currently in Bullet's manifolds.
  double maxPenetration() const;
  /// Number of contact points currently in Bullet's manifolds (including speculative ones).
  int contactPointCount() const;
  /// The solver's iterations (see SolverIterationCounts); deterministic like the state.
  SolverIterationCounts solverIterationCounts() const;
  /// Threads the step runs on (WorldOptions::threads resolved; see there for which stages).
  int threads() const;
  /// Number of bodies asleep (Bullet ISLAND_SLEEPING: deactivated, not simulated until touched).
  int sleepingBodyCount() const;
  /// Total kinetic energy (J): Σ ½ m v² + ½ ωᵀ I ω.
  double kineticEnergy() const;
  /// FNV-1a hash of the bit patterns of every body's position, orientation and velocities in
  /// body order: equal hashes ⇔ (with overwhelming probability) identical states.
  std::uint64_t stateHash() const;

  /// For tests and tools that need Bullet directly (e.g. contact tests, dispatcher access).
  btDiscreteDynamicsWorld* bulletWorld();
  btRigidBody* bulletBody(int i);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ssv::sim
