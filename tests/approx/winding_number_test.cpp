// The generalized winding number (winding_number.cpp): the hierarchical evaluation against the
// exact sum, and the solid it gives voxelize.cpp for soups that are not closed.
#include "ssv/approx/winding_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ssv/approx/voxelize.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/random.h"

namespace ssv::approx {
namespace {

// The sphere without the triangles whose centroid lies above z = cut·radius.
TriangleMesh cappedOff(const TriangleMesh& m, double zCut) {
  TriangleMesh out;
  out.vertices = m.vertices;
  for (int t = 0; t < m.numTriangles(); ++t)
    if (m.triangleCentroid(t).z() < zCut) out.triangles.push_back(m.triangles[std::size_t(t)]);
  return out;
}

TEST(WindingNumber, SolidAngleOfATriangleSeenFromInsideIsPositive) {
  // A face of the outward unit cube's top seen from its centre subtends 4π/6 (two triangles).
  const TriangleMesh box = makeBox(Vec3::Zero(), Vec3::Ones());
  double total = 0.0;
  for (int t = 0; t < box.numTriangles(); ++t) {
    const auto& f = box.triangles[std::size_t(t)];
    total += triangleSolidAngle(box.vertices[std::size_t(f[0])], box.vertices[std::size_t(f[1])],
                                box.vertices[std::size_t(f[2])], Vec3::Zero());
  }
  EXPECT_NEAR(total, 4.0 * std::numbers::pi, 1e-12);
}

TEST(WindingNumber, ClosedSphereIsOneInsideZeroOutside) {
  const TriangleMesh s = makeIcosphere(Vec3::Zero(), 1.0, 3);
  ASSERT_TRUE(isClosedConsistent(s));
  const FastWindingNumber wn(s);
  Rng rng(7);
  double sumError = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Vec3 p(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    const double r = p.norm();
    if (std::abs(r - 1.0) < 0.05) continue;
    // The far field (β = 2, second order) errs by a few hundredths at worst: far from ½.
    EXPECT_NEAR(wn.at(p), r < 1.0 ? 1.0 : 0.0, 0.1) << p.transpose();
    EXPECT_NEAR(wn.exact(p), r < 1.0 ? 1.0 : 0.0, 1e-9) << p.transpose();
    sumError += std::abs(wn.at(p) - (r < 1.0 ? 1.0 : 0.0));
  }
  EXPECT_LT(sumError / 200.0, 0.01);
  // A larger β is closer to the exact sum.
  const FastWindingNumber fine(s, 6.0);
  EXPECT_NEAR(fine.at(Vec3(0.1, 0.2, 0.3)), 1.0, 2e-3);
  EXPECT_NEAR(fine.at(Vec3(1.5, 0.2, 0.3)), 0.0, 2e-3);
}

TEST(WindingNumber, HierarchyMatchesTheExactSumOnAnOpenSoup) {
  TriangleMesh open = cappedOff(makeIcosphere(Vec3::Zero(), 1.0, 4), 0.6);
  const TriangleMesh shifted = transformed(open, Transform{Mat3::Identity(), Vec3(0.7, 0.1, 0)});
  open = concatenate(open, shifted);  // two overlapping open shells
  ASSERT_FALSE(isClosedConsistent(open));
  const FastWindingNumber wn(open);
  Rng rng(11);
  double worst = 0.0, sum = 0.0;
  for (int k = 0; k < 300; ++k) {
    const Vec3 p(rng.uniform(-1.5, 2.2), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
    worst = std::max(worst, std::abs(wn.at(p) - wn.exact(p)));
    sum += std::abs(wn.at(p) - wn.exact(p));
  }
  EXPECT_LT(worst, 0.1);
  EXPECT_LT(sum / 300.0, 0.01);
  EXPECT_GT(worst, 0.0);  // the far field is an approximation, not the exact sum
}

TEST(WindingNumber, ClosedConsistentDetectsHolesFlipsAndNonManifoldEdges) {
  TriangleMesh s = makeIcosphere(Vec3::Zero(), 1.0, 2);
  EXPECT_TRUE(isClosedConsistent(s));
  TriangleMesh holed = s;
  holed.triangles.pop_back();
  EXPECT_FALSE(isClosedConsistent(holed));
  TriangleMesh flipped = s;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_FALSE(isClosedConsistent(flipped));
  TriangleMesh fin = s;  // an internal face on an existing edge: three triangles share it
  fin.vertices.push_back(Vec3::Zero());
  fin.triangles.push_back({s.triangles[0][0], s.triangles[0][1], fin.numVertices() - 1});
  EXPECT_FALSE(isClosedConsistent(fin));
  TriangleMesh twice = s;  // a closed sphere and its copy on the same vertices: every edge
  const std::size_t n = s.triangles.size();  // traversed twice in each direction
  for (std::size_t t = 0; t < n; ++t) twice.triangles.push_back(s.triangles[t]);
  EXPECT_FALSE(isClosedConsistent(twice));
  TriangleMesh pair = s;  // two closed spheres: closed and consistent
  const int nv = s.numVertices();
  for (const Vec3& v : s.vertices) pair.vertices.push_back(v + Vec3(3, 0, 0));
  for (std::size_t t = 0; t < n; ++t)
    pair.triangles.push_back(
        {s.triangles[t][0] + nv, s.triangles[t][1] + nv, s.triangles[t][2] + nv});
  EXPECT_TRUE(isClosedConsistent(pair));
  TriangleMesh degenerate = s;
  degenerate.triangles[3][1] = degenerate.triangles[3][0];
  EXPECT_FALSE(isClosedConsistent(degenerate));
}

// An open sphere (a cap cut off), one with a flipped triangle and one with an internal face
// voxelize to nearly the closed sphere's solid.
TEST(WindingNumber, DefectiveSpheresVoxelizeToTheSphere) {
  const TriangleMesh s = makeIcosphere(Vec3::Zero(), 1.0, 4);
  const GridSpec g = makeGridSpec(s.bounds(), 32, 1);
  const VoxelGrid closed = voxelizeInterior(s, g);
  TriangleMesh flipped = s;
  for (int t = 0; t < 40; ++t)
    std::swap(flipped.triangles[std::size_t(t)][1], flipped.triangles[std::size_t(t)][2]);
  TriangleMesh internal = s;
  const int c = internal.numVertices();
  internal.vertices.insert(internal.vertices.end(), {Vec3(-0.9, -0.9, 0), Vec3(0.9, -0.9, 0),
                                                     Vec3(0.9, 0.9, 0), Vec3(-0.9, 0.9, 0)});
  internal.triangles.push_back({c, c + 1, c + 2});
  internal.triangles.push_back({c, c + 2, c + 3});
  const TriangleMesh open = cappedOff(s, 0.9);
  const TriangleMesh* meshes[] = {&flipped, &internal, &open};
  for (int n = 0; n < 3; ++n) {
    const TriangleMesh* m = meshes[n];
    ASSERT_FALSE(isClosedConsistent(*m));
    const VoxelGrid v = voxelizeInterior(*m, g);
    int differ = 0;
    for (std::size_t k = 0; k < v.inside.size(); ++k) differ += v.inside[k] != closed.inside[k];
    EXPECT_LT(double(differ), 0.03 * double(closed.insideCount)) << "mesh " << n;
    EXPECT_GT(v.insideCount, 0);
  }
}

// The block shortcut of the soup voxelization (blocks away from the surface take the side their
// corner samples agree on) matches the winding number evaluated at every cell.
TEST(WindingNumber, SoupVoxelizationMatchesEveryCellEvaluated) {
  TriangleMesh m = cappedOff(makeIcosphere(Vec3::Zero(), 1.0, 3), 0.5);
  m = concatenate(m, makeBox(Vec3(0.9, 0, 0), Vec3(0.5, 0.3, 0.3)));
  const GridSpec g = makeGridSpec(m.bounds(), 40, 3);
  const VoxelGrid v = voxelizeInterior(m, g);
  const FastWindingNumber wn(m);
  int differ = 0;
  for (std::int64_t c = 0; c < g.cellCount(); ++c) {
    int i, j, k;
    g.coords(c, &i, &j, &k);
    differ += v.inside[std::size_t(c)] != (std::abs(wn.at(g.center(i, j, k))) >= 0.5 ? 1 : 0);
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(v.insideCount, 1000);
}

// Inward-facing (every triangle flipped) open meshes are solids too: |w| ≥ ½.
TEST(WindingNumber, InwardFacingOpenSphereIsStillInside) {
  TriangleMesh m = cappedOff(makeIcosphere(Vec3::Zero(), 1.0, 3), 0.8);
  for (auto& f : m.triangles) std::swap(f[1], f[2]);
  const FastWindingNumber wn(m);
  EXPECT_LT(wn.at(Vec3::Zero()), -0.5);
  const std::vector<int> w =
      windingNumbers(m, makeGridSpec(m.bounds(), 16, 1), {Vec3::Zero(), Vec3(3, 0, 0)});
  EXPECT_EQ(w[0], -1);
  EXPECT_EQ(w[1], 0);
}

}  // namespace
}  // namespace ssv::approx
