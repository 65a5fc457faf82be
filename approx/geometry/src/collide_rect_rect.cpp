#include "collide_detail.h"
#include "ssv/geometry/collide.h"
#include "ssv/geometry/distance.h"

namespace ssv {

using namespace detail;

namespace {

/// A vertex of the clip polygon: parameters on A (s, t) and on B (bs, bt).
struct ClipVertex {
  double s, t, bs, bt;
};

/// Sutherland–Hodgman against one side of A's parameter square: keeps f(v) ≥ 0 with
/// f = v.s (side 0), 1 − v.s (1), v.t (2), 1 − v.t (3); intersection points get the clipped
/// parameter exactly (0 or 1) so their feature ids are exact.
int clipSide(const ClipVertex* in, int n, ClipVertex* out, int side) {
  auto f = [side](const ClipVertex& v) {
    switch (side) {
      case 0: return v.s;
      case 1: return 1.0 - v.s;
      case 2: return v.t;
      default: return 1.0 - v.t;
    }
  };
  int k = 0;
  for (int i = 0; i < n; ++i) {
    const ClipVertex& p = in[i];
    const ClipVertex& q = in[(i + 1) % n];
    const double fp = f(p), fq = f(q);
    const bool pin = fp >= 0.0, qin = fq >= 0.0;
    if (pin != qin && ((pin && fp > 0.0) || (qin && fq > 0.0))) {
      const double al = fp / (fp - fq);
      ClipVertex x{p.s + al * (q.s - p.s), p.t + al * (q.t - p.t), p.bs + al * (q.bs - p.bs),
                   p.bt + al * (q.bt - p.bt)};
      if (side < 2)
        x.s = side == 0 ? 0.0 : 1.0;
      else
        x.t = side == 2 ? 0.0 : 1.0;
      out[k++] = x;
    }
    if (qin) out[k++] = q;
  }
  return k;
}

}  // namespace

/// RSS–RSS.
/// - Closest points by closestRectRect; normal = their direction.
/// - Cores intersecting (closer than kCoreTouch): normal = the face normal (of A or B) with the
///   larger |dot(normal, centre_B − centre_A)|, oriented toward B (symmetric under swapping).
/// - Faces parallel within kParallelSin and the normal within that angle of A's face normal:
///   B's rectangle projected onto A's plane is clipped against A (Sutherland–Hodgman in A's
///   parameter square, ≤ 8 vertices), each vertex giving a core pair (A point, the B point
///   that projects to it), reduced to ≤ 4 points (deepest, farthest, two largest areas).
Manifold collideRectRect(const RectSSV& a, const RectSSV& b, const Transform& bInA,
                         double speculative) {
  Manifold m;
  const Vec3& oA = a.origin;
  const Vec3& e0A = a.edge0;
  const Vec3& e1A = a.edge1;
  const Vec3 oB = bInA.apply(b.origin);
  const Vec3 e0B = bInA.applyVector(b.edge0);
  const Vec3 e1B = bInA.applyVector(b.edge1);
  const double ra = a.radius, rb = b.radius;
  double sA = 0, tA = 0, sB = 0, tB = 0;
  const double d =
      std::sqrt(closestRectRect(oA, e0A, e1A, oB, e0B, e1B, &sA, &tA, &sB, &tB));
  const Vec3 cA = oA + sA * e0A + tA * e1A;
  const Vec3 cB = oB + sB * e0B + tB * e1B;
  const Vec3 nrA = e0A.cross(e1A), nrB = e0B.cross(e1B);
  const double nnA = nrA.squaredNorm(), nnB = nrB.squaredNorm();
  const Vec3 nA = nnA > 0.0 ? Vec3(nrA / std::sqrt(nnA)) : Vec3::Zero();
  const Vec3 nB = nnB > 0.0 ? Vec3(nrB / std::sqrt(nnB)) : Vec3::Zero();
  if (d > kCoreTouch) {
    m.normal = (cB - cA) / d;
  } else {
    const Vec3 towardB = (oB + 0.5 * (e0B + e1B)) - (oA + 0.5 * (e0A + e1A));
    Vec3 n = std::abs(nB.dot(towardB)) > std::abs(nA.dot(towardB)) ? nB : nA;
    if (n.squaredNorm() == 0.0) n = nB.squaredNorm() > 0.0 ? nB : Vec3(Vec3::UnitZ());
    m.normal = orient(n, towardB);
  }
  const Vec3& n = m.normal;
  if (d - ra - rb >= speculative) return m;

  const double l0 = e0A.squaredNorm(), l1 = e1A.squaredNorm();
  if (nnA > 0.0 && nnB > 0.0 && std::abs(nA.dot(nB)) >= kFaceCos &&
      std::abs(n.dot(nA)) >= kFaceCos) {
    // B's corners in A's parameter square.
    ClipVertex buf0[8], buf1[8];
    static constexpr double kCs[4] = {0.0, 1.0, 1.0, 0.0};
    static constexpr double kCt[4] = {0.0, 0.0, 1.0, 1.0};
    for (int k = 0; k < 4; ++k) {
      const Vec3 r = oB + kCs[k] * e0B + kCt[k] * e1B - oA;
      buf0[k] = {r.dot(e0A) / l0, r.dot(e1A) / l1, kCs[k], kCt[k]};
    }
    int cnt = 4;
    cnt = clipSide(buf0, cnt, buf1, 0);
    if (cnt) cnt = clipSide(buf1, cnt, buf0, 1);
    if (cnt) cnt = clipSide(buf0, cnt, buf1, 2);
    if (cnt) cnt = clipSide(buf1, cnt, buf0, 3);
    if (cnt > 0) {
      Candidate c[8];
      for (int i = 0; i < cnt; ++i) {
        const ClipVertex& v = buf0[i];
        const double s = clamp01(v.s), t = clamp01(v.t);
        const double bs = clamp01(v.bs), bt = clamp01(v.bt);
        const Vec3 xA = oA + s * e0A + t * e1A;
        const Vec3 xB = oB + bs * e0B + bt * e1B;
        c[i] = makeCandidate(xA, surfaceDirRect(n, e0A, e1A, s, t), ra, xB,
                             surfaceDirRect(-n, e0B, e1B, bs, bt), rb, n,
                             makeId(rectFeature(s, t), rectFeature(bs, bt)));
      }
      if (addReduced(m, c, cnt, speculative) > 0) return m;
    }
  }
  const Candidate c = makeCandidate(cA, surfaceDirRect(n, e0A, e1A, sA, tA), ra, cB,
                                    surfaceDirRect(-n, e0B, e1B, sB, tB), rb, n,
                                    makeId(rectFeature(sA, tA), rectFeature(sB, tB)));
  if (c.separation < speculative) addPoint(m, c);
  return m;
}

}  // namespace ssv
