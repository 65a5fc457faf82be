#pragma once
/// \file
/// A pinhole camera (eye, target, up, vertical field of view, aspect, near/far) shared by the
/// sketch operations (Kim et al. §5) and the viewer. The sketch operations take strokes in
/// normalized device coordinates (NDC): x, y ∈ [−1, 1], x to the right, y UP, (0, 0) at the
/// viewport centre — the OpenGL convention. `ndcFromViewport` converts from [0, 1]² viewport
/// coordinates whose origin is the TOP-left corner (window/mouse convention, y down).

#include "ssv/geometry/result.h"
#include "ssv/geometry/types.h"

namespace ssv::approx {

using Mat4 = Eigen::Matrix4d;

/// A ray origin + t·direction, direction unit length, t ≥ 0 in front of the camera.
struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
};

struct Camera {
  Vec3 eye = Vec3(0.0, 0.0, 5.0);  ///< camera position, world units
  Vec3 target = Vec3::Zero();      ///< point looked at
  Vec3 up = Vec3::UnitY();         ///< approximate up direction (need not be ⟂ to the view)
  double fovyDegrees = 45.0;       ///< vertical field of view, degrees, in (0, 180)
  double aspect = 1.0;             ///< viewport width / height
  double nearPlane = 0.01;         ///< near clip distance (> 0), world units
  double farPlane = 100.0;         ///< far clip distance (> near), world units

  /// Unit view direction (target − eye).
  Vec3 forward() const;
  /// Unit right and true-up vectors of the camera frame (right-handed: right × up = −forward).
  Vec3 right() const;
  Vec3 trueUp() const;
  /// World → eye matrix (OpenGL lookAt: camera looks down −Z in eye space).
  Mat4 view() const;
  /// Eye → clip matrix (OpenGL perspective, depth to [−1, 1]).
  Mat4 projection() const;
  /// NDC (x, y) of a world point; `*depth` (optional) receives the distance along forward()
  /// (> 0 in front of the camera). Points behind the camera give meaningless (x, y).
  Vec2 project(const Vec3& world, double* depth = nullptr) const;
  /// The ray from the eye through NDC point `ndc`.
  Ray unproject(const Vec2& ndc) const;
  /// A camera looking at `box` from direction `fromDirection` (eye = centre + k·direction),
  /// far enough that the bounding sphere fits the vertical and horizontal field of view.
  static Camera fitting(const Aabb& box, const Vec3& fromDirection, const Vec3& up,
                        double aspect, double fovyDegrees = 45.0);
};

/// [0,1]² viewport coordinates (origin top-left, y down) → NDC [−1,1]² (y up).
Vec2 ndcFromViewport(const Vec2& viewport01);
/// NDC → [0,1]² viewport coordinates (origin top-left).
Vec2 viewportFromNdc(const Vec2& ndc);

}  // namespace ssv::approx
