#pragma once
/// \file
/// Basic math types of the geometry core. All geometry is in double precision; lengths are in
/// the mesh's (or scene's) units, metres in simulation.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <numbers>

namespace ssv {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

inline constexpr double kPi = std::numbers::pi;  ///< π

/// A rigid transform x -> R x + p. `Transform bInA` maps B's local coordinates into A's frame.
struct Transform {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();

  static Transform identity() { return {}; }
  Vec3 apply(const Vec3& x) const { return R * x + p; }
  Vec3 applyVector(const Vec3& v) const { return R * v; }
  Transform inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
  /// (this * o)(x) = this(o(x)).
  Transform operator*(const Transform& o) const { return {R * o.R, R * o.p + p}; }
};

/// Axis-aligned bounding box; empty when min > max.
struct Aabb {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  bool empty() const { return (min.array() > max.array()).any(); }
  void extend(const Vec3& x) {
    min = min.cwiseMin(x);
    max = max.cwiseMax(x);
  }
  void extend(const Aabb& b) {
    min = min.cwiseMin(b.min);
    max = max.cwiseMax(b.max);
  }
  Vec3 center() const { return 0.5 * (min + max); }
  Vec3 extent() const { return max - min; }
  double diagonal() const { return empty() ? 0.0 : (max - min).norm(); }
  bool overlaps(const Aabb& b) const {
    return (min.array() <= b.max.array()).all() && (b.min.array() <= max.array()).all();
  }
};

}  // namespace ssv
