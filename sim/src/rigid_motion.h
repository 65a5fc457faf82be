#pragma once
// Internal (not installed): rigid-body motion bounds shared by the SSV collision algorithm and
// its dispatcher (speculative margins, the body-pair cache, struck sweeps).
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "ssv/geometry/types.h"
#include "ssv/sim/bullet/convert.h"

namespace ssv::sim::detail {

// Bound (m) on how far any point of `obj` within `radius` of its centre of mass moves in `dt`
// at its current velocity: dt·(|v| + |ω|·radius); 0 for static or kinematic objects and for
// non-rigid bodies.
inline double sweepBound(const btCollisionObject* obj, double radius, double dt) {
  const btRigidBody* body = btRigidBody::upcast(obj);
  if (body == nullptr || body->isStaticOrKinematicObject()) return 0.0;
  return dt * (static_cast<double>(body->getLinearVelocity().length()) +
               static_cast<double>(body->getAngularVelocity().length()) * radius);
}

// Rigid motion of a collision object, expressed in some frame F: the velocity of F's material
// point x is v + w × (x − c). Zero for static objects and non-rigid bodies.
struct Motion {
  Vec3 v = Vec3::Zero();  // linear velocity of the centre of mass (m/s)
  Vec3 w = Vec3::Zero();  // angular velocity (rad/s)
  Vec3 c = Vec3::Zero();  // centre of mass
  Vec3 at(const Vec3& x) const { return v + w.cross(x - c); }
};

// The motion of `obj` in the frame whose world pose is `frame`.
inline Motion motionIn(const btCollisionObject* obj, const Transform& frame) {
  Motion m;
  const btRigidBody* body = btRigidBody::upcast(obj);
  if (body == nullptr || body->isStaticOrKinematicObject()) return m;
  const Mat3 Rt = frame.R.transpose();
  m.v = Rt * toEigen(body->getLinearVelocity());
  m.w = Rt * toEigen(body->getAngularVelocity());
  m.c = Rt * (toEigen(body->getCenterOfMassPosition()) - frame.p);
  return m;
}

// Upper bound (m/s) on the speed, relative to A, of any point within `radius` of B's centre of
// mass: |v_B − v_A(c_B)| + |ω_B − ω_A|·radius (both motions in the same frame; static or
// non-rigid objects do not move).
inline double relativeSpeedBound(const Motion& a, const Motion& b, double radius) {
  return (b.v - a.at(b.c)).norm() + (b.w - a.w).norm() * radius;
}

}  // namespace ssv::sim::detail
