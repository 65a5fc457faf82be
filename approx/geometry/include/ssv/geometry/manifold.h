#pragma once
/// \file
/// Contact manifolds produced by the narrow phase (Box2D v3 style, in 3D).

#include <array>
#include <cstdint>

#include "ssv/geometry/types.h"

namespace ssv {

/// Maximum number of contact points in one manifold.
inline constexpr int kMaxManifoldPoints = 4;
/// Linear slop (m): contacts this close count as touching; the solver allows this overlap.
inline constexpr double kLinearSlop = 0.005;
/// Default speculative margin (m): pairs separated by less than this still report contacts.
inline constexpr double kSpeculativeDistance = 4.0 * kLinearSlop;

/// One contact point. Everything is expressed in A's frame.
struct ManifoldPoint {
  Vec3 pointA = Vec3::Zero();  ///< on A's surface
  Vec3 pointB = Vec3::Zero();  ///< on B's surface
  /// Signed gap along the manifold normal: dot(pointB − pointA, normal); negative = overlap.
  double separation = 0.0;
  /// Stable feature id (same features → same id across frames) for warm starting.
  std::uint32_t id = 0;
};

/// Result of a pair collide function: normal from A to B (unit, A's frame) and up to four points.
struct Manifold {
  Vec3 normal = Vec3::UnitZ();
  std::array<ManifoldPoint, kMaxManifoldPoints> points{};
  int pointCount = 0;
};

}  // namespace ssv
