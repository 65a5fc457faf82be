#include "ssv/approx/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ssv::approx {

namespace {
double degToRad(double d) { return d * std::numbers::pi / 180.0; }

}  // namespace

Vec3 Camera::forward() const {
  const Vec3 f = target - eye;
  const double n = f.norm();
  return n > 0.0 ? Vec3(f / n) : Vec3(-Vec3::UnitZ());
}

Vec3 Camera::right() const {
  const Vec3 f = forward();
  Vec3 r = f.cross(up);
  if (r.norm() < 1e-12) r = f.cross(std::abs(f.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY());
  return r.normalized();
}

Vec3 Camera::trueUp() const { return right().cross(forward()); }

Mat4 Camera::view() const {
  const Vec3 f = forward(), r = right(), u = trueUp();
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Mat4 Camera::projection() const {
  const double t = 1.0 / std::tan(0.5 * degToRad(fovyDegrees));
  Mat4 m = Mat4::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = -(farPlane + nearPlane) / (farPlane - nearPlane);
  m(2, 3) = -2.0 * farPlane * nearPlane / (farPlane - nearPlane);
  m(3, 2) = -1.0;
  return m;
}

Vec2 Camera::project(const Vec3& world, double* depth) const {
  const Vec3 d = world - eye;
  const double z = d.dot(forward());
  if (depth) *depth = z;
  const double t = std::tan(0.5 * degToRad(fovyDegrees));
  const double zz = std::abs(z) > 1e-300 ? z : 1e-300;
  return Vec2(d.dot(right()) / (zz * t * aspect), d.dot(trueUp()) / (zz * t));
}

Ray Camera::unproject(const Vec2& ndc) const {
  const double t = std::tan(0.5 * degToRad(fovyDegrees));
  const Vec3 dir = forward() + right() * (ndc.x() * t * aspect) + trueUp() * (ndc.y() * t);
  return Ray{eye, dir.normalized()};
}

Camera Camera::fitting(const Aabb& box, const Vec3& fromDirection, const Vec3& up, double aspect,
                       double fovyDegrees) {
  Camera c;
  c.fovyDegrees = fovyDegrees;
  c.aspect = aspect;
  c.up = up;
  const double radius = std::max(0.5 * box.diagonal(), 1e-9);
  const double halfV = 0.5 * degToRad(fovyDegrees);
  const double halfH = std::atan(std::tan(halfV) * aspect);
  const double dist = radius / std::sin(std::min(halfV, halfH)) * 1.05;
  Vec3 dir = fromDirection.norm() > 0 ? Vec3(fromDirection.normalized()) : Vec3(Vec3::UnitZ());
  c.target = box.empty() ? Vec3(Vec3::Zero()) : box.center();
  c.eye = c.target + dir * dist;
  c.nearPlane = std::max(dist - radius * 2.0, dist * 1e-3);
  c.farPlane = dist + radius * 4.0;
  return c;
}

Vec2 ndcFromViewport(const Vec2& v) { return Vec2(2.0 * v.x() - 1.0, 1.0 - 2.0 * v.y()); }
Vec2 viewportFromNdc(const Vec2& n) { return Vec2(0.5 * (n.x() + 1.0), 0.5 * (1.0 - n.y())); }

}  // namespace ssv::approx
