#include "ssv/geometry/mass_properties.h"

#include <Eigen/Eigenvalues>
#include <numbers>

#include "core_frame.h"

namespace ssv {
namespace {

/// Eberly's per-coordinate subexpressions for one triangle (w0, w1, w2 = one coordinate of the
/// three vertices).
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};
Sub subexpressions(double w0, double w1, double w2) {
  Sub s;
  const double temp0 = w0 + w1;
  s.f1 = temp0 + w2;
  const double temp1 = w0 * w0;
  const double temp2 = temp1 + w1 * temp0;
  s.f2 = temp2 + w2 * s.f1;
  s.f3 = w0 * temp1 + w1 * temp2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}

/// Inertia tensor about the centroid from the volume integrals of x², y², z², xy, yz, zx taken
/// about the centroid: I = ∫ (|r|² 1 − r rᵀ) dV.
Mat3 inertiaFromSecondMoments(const Mat3& secondMoments) {
  return secondMoments.trace() * Mat3::Identity() - secondMoments;
}

}  // namespace

MassProperties meshMassProperties(const TriangleMesh& mesh) {
  MassProperties mp;
  if (mesh.vertices.empty()) return mp;
  // Integrate about the vertex-bbox centre: keeps the cubic terms well conditioned for meshes
  // far from the origin, and makes the result translation invariant up to rounding.
  const Vec3 ref = mesh.bounds().center();
  // Integrals of 1, x, y, z, x², y², z², xy, yz, zx (Eberly, "Polyhedral Mass Properties
  // (Revisited)", 2002, itself a simplification of Mirtich 1996).
  double intg[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (const auto& tri : mesh.triangles) {
    const Vec3 p0 = mesh.vertices[tri[0]] - ref;
    const Vec3 p1 = mesh.vertices[tri[1]] - ref;
    const Vec3 p2 = mesh.vertices[tri[2]] - ref;
    const Vec3 d = (p1 - p0).cross(p2 - p0);
    const Sub x = subexpressions(p0.x(), p1.x(), p2.x());
    const Sub y = subexpressions(p0.y(), p1.y(), p2.y());
    const Sub z = subexpressions(p0.z(), p1.z(), p2.z());
    intg[0] += d.x() * x.f1;
    intg[1] += d.x() * x.f2;
    intg[2] += d.y() * y.f2;
    intg[3] += d.z() * z.f2;
    intg[4] += d.x() * x.f3;
    intg[5] += d.y() * y.f3;
    intg[6] += d.z() * z.f3;
    intg[7] += d.x() * (p0.y() * x.g0 + p1.y() * x.g1 + p2.y() * x.g2);
    intg[8] += d.y() * (p0.z() * y.g0 + p1.z() * y.g1 + p2.z() * y.g2);
    intg[9] += d.z() * (p0.x() * z.g0 + p1.x() * z.g1 + p2.x() * z.g2);
  }
  const double mult[10] = {1.0 / 6,  1.0 / 24, 1.0 / 24,  1.0 / 24,  1.0 / 60,
                           1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) intg[i] *= mult[i];

  mp.volume = intg[0];
  if (mp.volume == 0.0) {
    mp.centroid = ref;
    return mp;
  }
  const Vec3 c(intg[1] / mp.volume, intg[2] / mp.volume, intg[3] / mp.volume);
  // Second moments about the centroid (signed like the volume).
  Mat3 m2;
  m2(0, 0) = intg[4] - mp.volume * c.x() * c.x();
  m2(1, 1) = intg[5] - mp.volume * c.y() * c.y();
  m2(2, 2) = intg[6] - mp.volume * c.z() * c.z();
  m2(0, 1) = m2(1, 0) = intg[7] - mp.volume * c.x() * c.y();
  m2(1, 2) = m2(2, 1) = intg[8] - mp.volume * c.y() * c.z();
  m2(0, 2) = m2(2, 0) = intg[9] - mp.volume * c.z() * c.x();
  mp.centroid = ref + c;
  mp.inertia = inertiaFromSecondMoments(m2);
  return mp;
}

double ssvVolume(const SSV& s) {
  const detail::CoreFrame f = detail::coreFrame(s);
  const double r = f.radius, a = 2.0 * f.halfA, b = 2.0 * f.halfB;
  // Slab a·b·2r + four half-cylinders along the edges (total π r² (a + b)) + four corner
  // wedges that together form one ball. A segment is the case b = 0, a point a = b = 0.
  return 2.0 * r * a * b + kPi * r * r * (a + b) + 4.0 / 3.0 * kPi * r * r * r;
}

MassProperties ssvMassProperties(const SSV& s) {
  const detail::CoreFrame f = detail::coreFrame(s);
  const double r = f.radius, A = f.halfA, B = f.halfB;
  const double r2 = r * r, r3 = r2 * r, r4 = r3 * r, r5 = r4 * r;

  // Second moments ∫u², ∫v², ∫w² in the core frame (all products vanish by symmetry), summed
  // over the decomposition of the RSS [−A,A]×[−B,B] ⊕ ball(r):
  //  - slab [−A,A]×[−B,B]×[−r,r];
  //  - two half-cylinders along u (length 2A) centred on the edges v = ±B, half-disc
  //    cross-section in (v,w) pointing outwards; two along v (length 2B) at u = ±A;
  //  - four corner wedges {s,t ≥ 0 (outwards), s² + t² + w² ≤ r²}, each a quarter ball.
  // Half-disc (radius r, s ≥ 0): area πr²/2, ∫s = 2r³/3, ∫s² = ∫w² = πr⁴/8.
  // Quarter ball: volume πr³/3, ∫s = πr⁴/8, ∫s² = ∫t² = ∫w² = πr⁵/15.
  // Offsets by the parallel-axis expansion ∫(A + s)² = A²V + 2A∫s + ∫s².
  auto slab = [&](double P, double Q) {  // ∫p² over the slab, P the half-length along p
    return 8.0 * P * P * P * Q * r / 3.0;
  };
  // ∫p² over the two half-cylinders running along p (half-length P).
  auto halfCylAlong = [&](double P) { return 2.0 * (kPi * r2 * P * P * P / 3.0); };
  // ∫p² over the two half-cylinders across p (at p = ±P, length 2Q).
  auto halfCylAcross = [&](double P, double Q) {
    return 2.0 * 2.0 * Q * (P * P * kPi * r2 / 2.0 + 2.0 * P * (2.0 * r3 / 3.0) + kPi * r4 / 8.0);
  };
  // ∫p² over the four corner wedges (offset ±P along p).
  auto corners = [&](double P) {
    return 4.0 * (P * P * kPi * r3 / 3.0 + 2.0 * P * kPi * r4 / 8.0 + kPi * r5 / 15.0);
  };
  const double su = slab(A, B) + halfCylAlong(A) + halfCylAcross(A, B) + corners(A);
  const double sv = slab(B, A) + halfCylAlong(B) + halfCylAcross(B, A) + corners(B);
  const double sw = 8.0 * A * B * r3 / 3.0              // slab
                    + 2.0 * (2.0 * A * kPi * r4 / 8.0)  // half-cylinders along u
                    + 2.0 * (2.0 * B * kPi * r4 / 8.0)  // half-cylinders along v
                    + 4.0 * kPi * r5 / 15.0;            // corners
  Mat3 axes;
  axes.col(0) = f.u;
  axes.col(1) = f.v;
  axes.col(2) = f.w;
  const Vec3 local(sv + sw, su + sw, su + sv);

  MassProperties mp;
  mp.volume = ssvVolume(s);
  mp.centroid = f.center;
  const Mat3 inertia = axes * local.asDiagonal() * axes.transpose();
  mp.inertia = 0.5 * (inertia + inertia.transpose());  // exactly symmetric
  return mp;
}

Aabb ssvBounds(const SSV& s) {
  // The AABB of a Minkowski sum is the sum of the AABBs: core bounds ± r.
  Aabb box;
  switch (kindOf(s)) {
    case SSVKind::kPoint:
      box.extend(std::get<PointSSV>(s).center);
      break;
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(s);
      box.extend(l.a);
      box.extend(l.b);
      break;
    }
    case SSVKind::kRect:
      for (const Vec3& c : std::get<RectSSV>(s).corners()) box.extend(c);
      break;
  }
  const Vec3 r = Vec3::Constant(radiusOf(s));
  box.min -= r;
  box.max += r;
  return box;
}

PrincipalInertia principalInertia(const Mat3& I) {
  PrincipalInertia out;
  const double offDiag = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
  if (offDiag <= 1e-12 * I.trace()) {
    out.moments = I.diagonal();
    return out;
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (I + I.transpose()));
  out.axes = eig.eigenvectors();
  if (out.axes.determinant() < 0.0) out.axes.col(2) = -out.axes.col(2);
  out.moments = eig.eigenvalues();
  return out;
}

}  // namespace ssv
