// Inside/outside by exact winding numbers (voxelize.cpp) against analytic shapes.
#include "ssv/approx/voxelize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/random.h"

namespace ssv::approx {
namespace {

TEST(Voxelize, GridSpecCoversTheBoxWithPadding) {
  Aabb b;
  b.extend(Vec3(0, 0, 0));
  b.extend(Vec3(4, 2, 1));
  const GridSpec g = makeGridSpec(b, 8, 1);
  EXPECT_DOUBLE_EQ(g.cellSize, 0.5);
  EXPECT_EQ(g.nx, 10);
  EXPECT_EQ(g.ny, 6);
  EXPECT_EQ(g.nz, 4);
  EXPECT_LE(g.origin.x(), -0.5 + 1e-12);
  int i, j, k;
  g.coords(g.index(3, 4, 2), &i, &j, &k);
  EXPECT_EQ(i, 3);
  EXPECT_EQ(j, 4);
  EXPECT_EQ(k, 2);
}

// A box aligned so that its faces, edges and corners pass exactly through cell-centre rays:
// the tie-breaking must count every shared edge once. Compare with the analytic test.
TEST(Voxelize, LatticeAlignedBoxIsExact) {
  const TriangleMesh box = makeBox(Vec3::Zero(), Vec3(1.0, 0.75, 0.5));
  GridSpec g;
  g.cellSize = 0.25;
  g.nx = g.ny = g.nz = 12;
  g.origin = Vec3::Constant(-1.5 + 0.125);  // cell centres on multiples of 0.25: on the faces
  const VoxelGrid v = voxelizeInterior(box, g);
  std::int64_t strictInside = 0, strictOutside = 0, wrong = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const Vec3 c = g.center(i, j, k);
        const bool in = std::abs(c.x()) < 1.0 && std::abs(c.y()) < 0.75 && std::abs(c.z()) < 0.5;
        const bool out = std::abs(c.x()) > 1.0 || std::abs(c.y()) > 0.75 || std::abs(c.z()) > 0.5;
        const bool got = v.inside[std::size_t(g.index(i, j, k))] != 0;
        if (in) ++strictInside, wrong += !got;
        if (out) ++strictOutside, wrong += got;
      }
  EXPECT_GT(strictInside, 0);
  EXPECT_GT(strictOutside, 0);
  EXPECT_EQ(wrong, 0);
}

TEST(Voxelize, SphereMatchesAnalyticAwayFromTheSurface) {
  const TriangleMesh s = makeIcosphere(Vec3(0.1, -0.2, 0.05), 1.0, 4);
  const GridSpec g = makeGridSpec(s.bounds(), 40, 1);
  const VoxelGrid v = voxelizeInterior(s, g);
  int wrong = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double r = (g.center(i, j, k) - Vec3(0.1, -0.2, 0.05)).norm();
        const bool got = v.inside[std::size_t(g.index(i, j, k))] != 0;
        if (r < 0.98 && !got) ++wrong;
        if (r > 1.0 && got) ++wrong;
      }
  EXPECT_EQ(wrong, 0);
  const double vol = double(v.insideCount) * std::pow(g.cellSize, 3);
  EXPECT_NEAR(vol, 4.0 / 3.0 * std::numbers::pi, 0.05 * 4.0);
}

// Seeded fuzz: randomly rotated and shifted boxes, cell centres classified against the exact
// point-in-box test (cells within 1e-9 of a face skipped).
TEST(Voxelize, RandomRotatedBoxes) {
  Rng rng(7);
  for (int trial = 0; trial < 8; ++trial) {
    const Vec3 half(0.3 + rng.uniform(), 0.3 + rng.uniform(), 0.3 + rng.uniform());
    const Quat q = Quat(Eigen::AngleAxisd(
        6.28 * rng.uniform(),
        Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5).normalized()));
    Transform xf;
    xf.R = q.toRotationMatrix();
    xf.p = Vec3(rng.uniform(), rng.uniform(), rng.uniform());
    const TriangleMesh m = transformed(makeBox(Vec3::Zero(), half), xf);
    const GridSpec g = makeGridSpec(m.bounds(), 24, 1);
    const VoxelGrid v = voxelizeInterior(m, g);
    int wrong = 0;
    for (std::int64_t c = 0; c < g.cellCount(); ++c) {
      int i, j, k;
      g.coords(c, &i, &j, &k);
      const Vec3 local = xf.inverse().apply(g.center(i, j, k));
      const Vec3 gap = half - local.cwiseAbs();
      if (std::abs(gap.minCoeff()) < 1e-9) continue;
      wrong += (gap.minCoeff() > 0) != (v.inside[std::size_t(c)] != 0);
    }
    EXPECT_EQ(wrong, 0) << "trial " << trial;
  }
}

TEST(Voxelize, OverlappingComponentsGiveTheUnion) {
  const TriangleMesh a = makeBox(Vec3(-0.5, 0, 0), Vec3(1, 0.5, 0.5));
  const TriangleMesh b = makeBox(Vec3(0.5, 0, 0), Vec3(1, 0.5, 0.5));
  const TriangleMesh u = concatenate(a, b);
  const GridSpec g = makeGridSpec(u.bounds(), 30, 1);
  const VoxelGrid v = voxelizeInterior(u, g);
  // Union = box [-1.5,1.5]×[-0.5,0.5]², volume 3.
  const double vol = double(v.insideCount) * std::pow(g.cellSize, 3);
  EXPECT_NEAR(vol, 3.0, 0.15);
  // The overlap [−0.5,0.5] (winding 2) counts as inside.
  const int i = int((0.0 - g.origin.x()) / g.cellSize);
  const int j = int((0.0 - g.origin.y()) / g.cellSize);
  const int k = int((0.0 - g.origin.z()) / g.cellSize);
  EXPECT_EQ(v.inside[std::size_t(g.index(i, j, k))], 1);
}

TEST(Voxelize, WindingNumbersCountTheComponentsAroundAPoint) {
  // Two overlapping boxes, a disjoint sphere and an inward-facing (flipped) box.
  const Vec3 ca(-0.4, 0, 0), cb(0.4, 0.1, 0), ha(0.7, 0.5, 0.5), hb(0.6, 0.45, 0.4);
  const Vec3 cs(2.2, 0, 0), cf(0, 1.6, 0), hf(0.5, 0.3, 0.3);
  TriangleMesh flipped = makeBox(cf, hf);
  for (auto& t : flipped.triangles) std::swap(t[1], t[2]);
  const TriangleMesh m = concatenate(concatenate(makeBox(ca, ha), makeBox(cb, hb)),
                                     concatenate(makeIcosphere(cs, 0.5, 3), flipped));
  const GridSpec g = makeGridSpec(m.bounds(), 20, 1);
  auto inBox = [](const Vec3& p, const Vec3& c, const Vec3& h, double* gap) {
    const Vec3 d = (h - (p - c).cwiseAbs());
    *gap = std::min(*gap, std::abs(d.minCoeff()));
    return d.minCoeff() > 0.0;
  };
  Rng rng(11);
  std::vector<Vec3> pts;
  std::vector<int> expected;
  while (pts.size() < 3000) {
    const Vec3 p(rng.uniform(-1.5, 3.0), rng.uniform(-0.8, 2.2), rng.uniform(-0.8, 0.8));
    double gap = 1e300;
    int w = int(inBox(p, ca, ha, &gap)) + int(inBox(p, cb, hb, &gap)) - int(inBox(p, cf, hf, &gap));
    // The sphere: count only points clearly inside the inscribed polyhedron or outside the sphere.
    const double r = (p - cs).norm();
    if (r > 0.48 && r < 0.501) continue;
    w += r < 0.48 ? 1 : 0;
    if (gap < 1e-6) continue;
    pts.push_back(p);
    expected.push_back(w);
  }
  pts.push_back(Vec3(0.0, 50.0, 0.0));  // beyond the grid
  expected.push_back(0);
  pts.push_back(Vec3(std::nan(""), 0.0, 0.0));
  expected.push_back(0);
  const std::vector<int> w = windingNumbers(m, g, pts);
  ASSERT_EQ(w.size(), pts.size());
  int overlap = 0, flippedInside = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(w[i], expected[i]) << pts[i].transpose();
    overlap += expected[i] == 2;
    flippedInside += expected[i] == -1;
  }
  EXPECT_GT(overlap, 20);  // the cases of interest occur
  EXPECT_GT(flippedInside, 20);
}

TEST(Voxelize, VolumeIoUOfASphereAndItsSSV) {
  const TriangleMesh s = makeIcosphere(Vec3::Zero(), 1.0, 4);
  EXPECT_GT(volumeIoU(s, {PointSSV{Vec3::Zero(), 1.0}}, 48), 0.95);
  // Half the radius: IoU = 1/8.
  EXPECT_NEAR(volumeIoU(s, {PointSSV{Vec3::Zero(), 0.5}}, 64), 0.125, 0.02);
  // Disjoint: 0. Deterministic.
  EXPECT_EQ(volumeIoU(s, {PointSSV{Vec3(5, 0, 0), 0.5}}, 48), 0.0);
  EXPECT_EQ(volumeIoU(s, {PointSSV{Vec3::Zero(), 0.7}}, 48),
            volumeIoU(s, {PointSSV{Vec3::Zero(), 0.7}}, 48));
}

// A MeshSolid shared by several classifications gives the cells and numbers of the one-shot
// functions, for a closed mesh (rays) and for a soup (an open sphere: the winding number).
TEST(Voxelize, MeshSolidClassifiesLikeTheOneShotFunctions) {
  const TriangleMesh closed = makeIcosphere(Vec3::Zero(), 1.0, 3);
  TriangleMesh open = closed;
  open.triangles.clear();
  for (int t = 0; t < closed.numTriangles(); ++t)
    if (closed.triangleCentroid(t).z() < 0.7) open.triangles.push_back(closed.triangles[size_t(t)]);
  Rng rng(5);
  std::vector<Vec3> points;
  for (int i = 0; i < 200; ++i)
    points.emplace_back(rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2));
  for (const TriangleMesh* m : {&closed, static_cast<const TriangleMesh*>(&open)}) {
    const MeshSolid solid(*m);
    EXPECT_EQ(solid.closedConsistent(), m == &closed);
    for (int cells : {12, 20}) {
      const GridSpec g = makeGridSpec(m->bounds(), cells, 2);
      const VoxelGrid a = voxelizeInterior(*m, g), b = voxelizeInterior(solid, g);
      EXPECT_EQ(a.inside, b.inside);
      EXPECT_EQ(a.insideCount, b.insideCount);
      EXPECT_GT(b.insideCount, 0);
      EXPECT_EQ(windingNumbers(*m, g, points), windingNumbers(solid, g, points));
    }
  }
}

}  // namespace
}  // namespace ssv::approx
