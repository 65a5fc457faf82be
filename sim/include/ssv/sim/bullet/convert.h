#pragma once
/// \file
/// Conversions between the geometry core's Eigen types and Bullet's (double precision build,
/// BT_USE_DOUBLE_PRECISION, so the conversions are exact).

#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include "ssv/geometry/types.h"

namespace ssv::sim {

static_assert(sizeof(btScalar) == sizeof(double),
              "ssv::sim needs Bullet built with double precision");

inline btVector3 toBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Vec3 toEigen(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

inline btMatrix3x3 toBtBasis(const Mat3& m) {
  return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1),
                     m(2, 2));
}
inline Mat3 toEigen(const btMatrix3x3& m) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}

inline btTransform toBt(const Transform& t) { return btTransform(toBtBasis(t.R), toBt(t.p)); }
inline Transform toEigen(const btTransform& t) {
  return {toEigen(t.getBasis()), toEigen(t.getOrigin())};
}

}  // namespace ssv::sim
