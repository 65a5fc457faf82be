#pragma once
// The camera of the sketch tests: on +X at distance 8 looking at the origin, Y up (45° fovy,
// square viewport), so a mesh along Z appears horizontal and NDC x maps to world z.
#include "ssv/approx/camera.h"

namespace ssv::approx::test {

inline Camera sideCamera() {
  Camera c;
  c.eye = Vec3(8.0, 0.0, 0.0);
  c.target = Vec3::Zero();
  c.up = Vec3::UnitY();
  c.fovyDegrees = 45.0;
  c.aspect = 1.0;
  c.nearPlane = 0.1;
  c.farPlane = 50.0;
  return c;
}

}  // namespace ssv::approx::test
