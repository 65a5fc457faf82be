#pragma once
/// \file
/// SSVBodyShape: the collision shape of one rigid body made of swept sphere volumes (the SSVs of
/// one approximated mesh), expressed in the body frame (centre of mass, principal axes; see
/// body_mass.h). Midphase: one bounding sphere per SSV plus the body's local AABB, and a
/// small bounding-sphere tree when a pair of bodies has many SSV pairs.
///
/// Shape type: CUSTOM_CONCAVE_SHAPE_TYPE, and the class derives from btConcaveShape. Why:
///  * the union of several SSVs is not convex, so it must not claim to be a btConvexShape
///    (CUSTOM_CONVEX_SHAPE_TYPE would make Bullet's GJK paths, ray and convex-sweep tests
///    static_cast it to btConvexShape and call support functions it does not have);
///  * Bullet's generic code casts concave types to btConcaveShape and calls processAllTriangles,
///    which this class implements as "no triangles" — so ray tests and convex sweeps simply miss
///    the body instead of crashing;
///  * CUSTOM_CONCAVE_SHAPE_TYPE == SDF_SHAPE_PROXYTYPE, and Bullet's convex–concave algorithm
///    treats that type as btSdfCollisionShape. registerSSVCollision() therefore registers the SSV
///    algorithm for EVERY (SSV, other) and (other, SSV) pair, in both the contact-point and the
///    closest-point tables, so the default SDF path is never reached; concave–concave (SSV–SSV)
///    has no default algorithm and is registered explicitly as well.
/// Consequence: a world must not also contain btSdfCollisionShape objects.

#include <BulletCollision/CollisionShapes/btConcaveShape.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "ssv/geometry/manifold.h"
#include "ssv/geometry/ssv.h"

namespace ssv::sim {

/// Bullet shape type of SSVBodyShape (see the file comment for why this one).
inline constexpr int kSSVBodyShapeType = CUSTOM_CONCAVE_SHAPE_TYPE;

/// A bounding sphere (body frame).
struct BoundingSphere {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
};

/// Bounding sphere of one SSV: centre of its core's bounding box, radius = half the core's extent
/// (segment half-length, rectangle half-diagonal) + SSV radius.
BoundingSphere ssvBoundingSphere(const SSV& s);

class SSVBodyShape : public btConcaveShape {
 public:
  /// Pairs of bodies with at most this many SSV pairs are tested all-against-all; larger
  /// products use the bounding-sphere trees.
  static constexpr int kFlatPairLimit = 256;

  /// `ssvs` in the body frame (non-empty). `speculative` (m) is the contact breaking threshold
  /// used for the persistent manifolds and the extra margin of the broadphase AABB.
  explicit SSVBodyShape(std::vector<SSV> ssvs, double speculative = kSpeculativeDistance);

  const std::vector<SSV>& ssvs() const { return ssvs_; }
  int size() const { return static_cast<int>(ssvs_.size()); }
  const BoundingSphere& sphere(int i) const { return spheres_[static_cast<size_t>(i)]; }
  const std::vector<BoundingSphere>& spheres() const { return spheres_; }
  /// Tight AABB of all SSVs in the body frame.
  const Aabb& localBounds() const { return localBounds_; }
  /// Radius (m) of the smallest origin-centred sphere that contains every SSV (the origin is the
  /// body frame's, i.e. the centre of mass): bounds how far a point moves per unit rotation.
  double boundingRadius() const { return boundingRadius_; }
  double speculative() const { return speculative_; }

  /// Inertia per unit mass (diagonal, body frame) returned by calculateLocalInertia. Set by
  /// makeRigidBodyInfo from the closed render mesh; until set, the AABB box approximation.
  void setInertiaPerUnitMass(const Vec3& diag) {
    inertiaPerMass_ = diag;
    hasInertia_ = true;
  }

  /// Appends to `out` every pair (i, j) of SSV i of `a` and SSV j of `b` whose bounding spheres
  /// are closer than `margin` (m), `bInA` mapping b's body frame into a's. Output sorted by
  /// (i, j). Uses the trees when a.size()*b.size() > kFlatPairLimit; same result either way.
  static void overlappingPairs(const SSVBodyShape& a, const SSVBodyShape& b, const Transform& bInA,
                               double margin, std::vector<std::pair<int, int>>* out);
  /// Most SSV pairs (a.size() * b.size()) a candidate mask holds.
  static constexpr int kMaskPairLimit = 64;
  /// The SSV pairs of overlappingPairs(a, b, bInA, margin) as a mask: bit i·b.size() + j for
  /// pair (i, j); a.size() * b.size() ≤ kMaskPairLimit.
  static std::uint64_t candidateMask(const SSVBodyShape& a, const SSVBodyShape& b,
                                     const Transform& bInA, double margin);
  /// Appends to `out` the pairs of `mask` whose bounding spheres are closer than `margin` at
  /// `bInA`, in (i, j) order: overlappingPairs(a, b, bInA, margin) whenever `mask` holds every
  /// such pair (a mask made with a larger margin at a pose that B has since left by less than
  /// the difference).
  static void pairsInMask(const SSVBodyShape& a, const SSVBodyShape& b, const Transform& bInA,
                          double margin, std::uint64_t mask, std::vector<std::pair<int, int>>* out);
  /// Smallest gap (m) between a bounding sphere of `a` and one of `b` (centre distance minus
  /// both radii; negative when some overlap), `bInA` mapping b's body frame into a's.
  static double minSphereGap(const SSVBodyShape& a, const SSVBodyShape& b, const Transform& bInA);
  /// A sphere (body frame) holding every SSV bounding sphere (the tree's root, or the one SSV's
  /// sphere): overlappingPairs and minSphereGap cull each body's SSVs against the other's.
  const BoundingSphere& enclosingSphere() const { return enclosing_; }
  /// Reference version of overlappingPairs (always all-against-all); for tests.
  static void overlappingPairsBruteForce(const SSVBodyShape& a, const SSVBodyShape& b,
                                         const Transform& bInA, double margin,
                                         std::vector<std::pair<int, int>>* out);

  // ---- btCollisionShape / btConcaveShape interface ----
  /// The exact world box of the SSVs at pose `t`, grown by speculative().
  void getAabb(const btTransform& t, btVector3& aabbMin, btVector3& aabbMax) const override;
  /// Inertia tensor diagonal for `mass` (see setInertiaPerUnitMass).
  void calculateLocalInertia(btScalar mass, btVector3& inertia) const override;
  void setLocalScaling(const btVector3& scaling) override;  ///< only (1,1,1) is supported
  const btVector3& getLocalScaling() const override { return scaling_; }
  const char* getName() const override { return "SSVBody"; }
  /// No triangles: ray tests and convex sweeps do not see SSV bodies.
  void processAllTriangles(btTriangleCallback* callback, const btVector3& aabbMin,
                           const btVector3& aabbMax) const override;
  btScalar getContactBreakingThreshold(btScalar) const override { return speculative_; }

 private:
  struct Node {
    BoundingSphere bound;
    int left = -1;  ///< child node index, −1 for a leaf
    int right = -1;
    int ssv = -1;  ///< SSV index of a leaf
  };
  /// Rounding slack (m) of the enclosing-sphere culls: they keep anything within it of passing.
  static constexpr double kSSVCullSlack = 1e-9;
  int buildTree(std::vector<int>& items, int begin, int end);
  /// overlappingPairs without the trees: the spheres of each body near the other's enclosing
  /// sphere, all against all (the brute force's result).
  static void overlappingPairsCulled(const SSVBodyShape& a, const SSVBodyShape& b,
                                     const Transform& bInA, double margin,
                                     std::vector<std::pair<int, int>>* out);
  static void traverse(const SSVBodyShape& a, int na, const SSVBodyShape& b, int nb,
                       const Transform& bInA, double margin, std::vector<std::pair<int, int>>* out);

  std::vector<SSV> ssvs_;
  std::vector<BoundingSphere> spheres_;
  std::vector<Node> tree_;  ///< root = tree_.back(); empty for a single SSV
  BoundingSphere enclosing_;  ///< holds every sphere of spheres_ (enclosingSphere)
  struct CorePoint {
    Vec3 point;     ///< a corner of an SSV's core (body frame)
    double radius;  ///< that SSV's radius
  };
  std::vector<CorePoint> corePoints_;  ///< every SSV's core corners (getAabb)
  Aabb localBounds_;
  double boundingRadius_ = 0.0;
  double speculative_;
  Vec3 inertiaPerMass_ = Vec3::Ones();
  bool hasInertia_ = false;
  btVector3 scaling_{1, 1, 1};
};

}  // namespace ssv::sim
