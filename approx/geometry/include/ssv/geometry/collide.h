#pragma once
/// \file
/// Narrow phase: pure pair functions (a, b, transform of b in a's frame) → Manifold, with the
/// normal from A to B and everything in A's frame. One dispatch table [kind][kind] with a
/// flipped flag (Box2D b2AddType / MuJoCo mjCOLLISIONFUNC). Implemented in collide*.cpp.

#include "ssv/geometry/manifold.h"
#include "ssv/geometry/ssv.h"

namespace ssv {

/// Collide any two SSVs. `bInA` maps B's local coordinates into A's frame. Points are reported
/// when the SSV separation is below `speculative` (m). Normal points from A to B.
Manifold collide(const SSV& a, const SSV& b, const Transform& bInA,
                 double speculative = kSpeculativeDistance);

Manifold collidePointPoint(const PointSSV& a, const PointSSV& b, const Transform& bInA,
                          double speculative);
Manifold collidePointLine(const PointSSV& a, const LineSSV& b, const Transform& bInA,
                          double speculative);
Manifold collidePointRect(const PointSSV& a, const RectSSV& b, const Transform& bInA,
                          double speculative);
Manifold collideLineLine(const LineSSV& a, const LineSSV& b, const Transform& bInA,
                          double speculative);
Manifold collideLineRect(const LineSSV& a, const RectSSV& b, const Transform& bInA,
                          double speculative);
Manifold collideRectRect(const RectSSV& a, const RectSSV& b, const Transform& bInA,
                          double speculative);

/// A static half-space {x : dot(normal, x) ≤ offset} (the floor), in world/A's frame.
struct Plane {
  Vec3 normal = Vec3::UnitZ();
  double offset = 0.0;
};
/// A static box (walls), centred at its frame's origin with half extents.
struct Box {
  Vec3 halfExtents = Vec3::Ones();
};

/// SSV `b` (posed by bInPlane, in the plane's frame) against a static plane A.
/// Normal from the plane (A) to the SSV (B) = plane normal.
Manifold collidePlaneSSV(const Plane& a, const SSV& b, const Transform& bInPlane,
                         double speculative = kSpeculativeDistance);
/// SSV `b` (posed in the box's frame) against a static box A. Normal from box to SSV.
Manifold collideBoxSSV(const Box& a, const SSV& b, const Transform& bInBox,
                       double speculative = kSpeculativeDistance);

}  // namespace ssv
