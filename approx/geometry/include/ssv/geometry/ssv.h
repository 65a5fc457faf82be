#pragma once
/// \file
/// Swept sphere volumes (Larsen et al. 1999; Kim et al. §3): the Minkowski sum of a core
/// primitive (point, segment, rectangle) and a sphere of radius `radius`.

#include <array>
#include <variant>

#include "ssv/geometry/types.h"

namespace ssv {

/// The kind of an SSV's core; also the row/column of the collide dispatch table.
enum class SSVKind : int { kPoint = 0, kLine = 1, kRect = 2 };
inline constexpr int kSSVKindCount = 3;

/// Point swept sphere (a sphere): core is the point `center`.
struct PointSSV {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
};

/// Line swept sphere (a capsule): core is the segment [a, b].
struct LineSSV {
  Vec3 a = Vec3::Zero();
  Vec3 b = Vec3::Zero();
  double radius = 0.0;
  Vec3 direction() const { return b - a; }
  double length() const { return (b - a).norm(); }
};

/// Rectangle swept sphere: core is {origin + s*edge0 + t*edge1 : s,t in [0,1]} with
/// edge0 ⟂ edge1. In `.ssv.json` the corners are p0 = origin, p1 = origin + edge0,
/// p2 = origin + edge1.
struct RectSSV {
  Vec3 origin = Vec3::Zero();
  Vec3 edge0 = Vec3::UnitX();
  Vec3 edge1 = Vec3::UnitY();
  double radius = 0.0;
  Vec3 normal() const { return edge0.cross(edge1).normalized(); }
  Vec3 center() const { return origin + 0.5 * (edge0 + edge1); }
  /// The four core corners in order origin, +edge0, +edge0+edge1, +edge1.
  std::array<Vec3, 4> corners() const {
    return {origin, origin + edge0, origin + edge0 + edge1, origin + edge1};
  }
};

using SSV = std::variant<PointSSV, LineSSV, RectSSV>;

inline SSVKind kindOf(const SSV& s) { return static_cast<SSVKind>(s.index()); }
inline double radiusOf(const SSV& s) {
  return std::visit([](const auto& v) { return v.radius; }, s);
}
inline const char* kindName(SSVKind k) {
  switch (k) {
    case SSVKind::kPoint: return "point";
    case SSVKind::kLine: return "line";
    case SSVKind::kRect: return "rectangle";
  }
  return "?";
}

/// The SSV with its core moved by `xf` (radius unchanged).
SSV transformed(const SSV& s, const Transform& xf);

}  // namespace ssv
