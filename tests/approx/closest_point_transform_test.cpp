// Closest-point transform by characteristic polyhedra (approx/src/closest_point_transform.h)
// against TriangleBvh::closest, bit for bit, on meshes with reflex edges and vertices,
// self-intersections and large triangles; its preconditions; and its use by
// computeDistanceField (the same field as the BVH search, for any thread count).
#include "../../approx/src/closest_point_transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "ssv/approx/distance_field.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/random.h"

namespace ssv::approx {
namespace {

// Icosphere with every vertex moved radially by a seeded amount: a closed, oriented mesh with
// many reflex edges and vertices (dents) next to convex ones.
TriangleMesh bumpySphere(double amplitude, std::uint64_t seed) {
  TriangleMesh m = makeIcosphere(Vec3(0.1, -0.2, 0.05), 1.0, 3);
  Rng rng(seed);
  const Vec3 c(0.1, -0.2, 0.05);
  for (Vec3& v : m.vertices) v = c + (v - c) * (1.0 + amplitude * rng.uniform(-1.0, 1.0));
  return m;
}

// Two capsules crossing each other in one mesh: self-intersecting, edge-manifold.
TriangleMesh crossingCapsules() {
  TriangleMesh a = makeCapsule(Vec3(-1, 0, 0), Vec3(1, 0, 0), 0.3, 16, 4);
  const TriangleMesh b = makeCapsule(Vec3(0, -1, 0.1), Vec3(0, 1, 0.1), 0.25, 16, 4);
  const int off = a.numVertices();
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  return a;
}

// Output arrays of scanConvertClosestPoints.
struct Output {
  explicit Output(int n)
      : distanceSquared(std::size_t(n)), point(std::size_t(n)), triangle(std::size_t(n)) {}
  detail::ClosestPointOutput out() {
    return {distanceSquared.data(), point.data(), triangle.data()};
  }
  std::vector<double> distanceSquared;
  std::vector<Vec3> point;
  std::vector<std::int32_t> triangle;
};

// The interior cells of a mesh's voxelisation on a grid of `cells` along its longest axis.
struct Interior {
  GridSpec grid;
  std::vector<std::int32_t> index;  ///< per grid cell: interior index or −1
  std::vector<std::int64_t> cell;   ///< per interior index: grid cell
  int count() const { return int(cell.size()); }
};

Interior interiorOf(const TriangleMesh& mesh, int cells) {
  Interior in;
  in.grid = makeGridSpec(mesh.bounds(), cells, 1);
  const VoxelGrid vox = voxelizeInterior(mesh, in.grid);
  in.index.assign(std::size_t(in.grid.cellCount()), -1);
  for (std::int64_t c = 0; c < in.grid.cellCount(); ++c)
    if (vox.inside[std::size_t(c)]) {
      in.index[std::size_t(c)] = std::int32_t(in.cell.size());
      in.cell.push_back(c);
    }
  return in;
}

// Every interior cell (the mesh's voxelisation) equals TriangleBvh::closest.
void expectMatchesBvh(const TriangleMesh& mesh, int cells, int threads = 2) {
  const Interior in = interiorOf(mesh, cells);
  const GridSpec& g = in.grid;
  const std::vector<std::int64_t>& cell = in.cell;
  ASSERT_GT(cell.size(), 100u);
  Output r(in.count());
  ASSERT_TRUE(detail::scanConvertClosestPoints(mesh, g, in.index, in.count(), threads, r.out()));
  const TriangleBvh bvh(mesh);
  int wrong = 0;
  for (std::size_t id = 0; id < cell.size(); ++id) {
    int i, j, k;
    g.coords(cell[id], &i, &j, &k);
    const ClosestHit h = bvh.closest(g.center(i, j, k));
    const bool same =
        r.triangle[id] == h.triangle &&
        std::memcmp(&r.distanceSquared[id], &h.distanceSquared, sizeof(double)) == 0 &&
        r.point[id] == h.point;
    if (!same && ++wrong <= 5) {
      ADD_FAILURE() << "cell " << i << "," << j << "," << k << ": polyhedra triangle "
                    << r.triangle[id] << " d² " << r.distanceSquared[id] << ", BVH triangle "
                    << h.triangle << " d² " << h.distanceSquared;
    }
  }
  EXPECT_EQ(wrong, 0) << "of " << cell.size() << " interior cells";
}

TEST(ClosestPointTransform, MatchesBvhOnTorus) {
  expectMatchesBvh(makeTorus(1.0, 0.3, 40, 16), 64);
}

TEST(ClosestPointTransform, MatchesBvhWithReflexEdgesAndVertices) {
  for (std::uint64_t seed : {1u, 2u, 3u}) expectMatchesBvh(bumpySphere(0.08, seed), 48);
}

TEST(ClosestPointTransform, MatchesBvhOnLargeTriangles) {
  // An icosahedron's 20 triangles span the whole grid: deep, overlapping prisms.
  expectMatchesBvh(makeIcosphere(Vec3(0.3, 0.1, -0.2), 1.0, 0), 40);
}

TEST(ClosestPointTransform, MatchesBvhOnSelfIntersectingMesh) {
  // Inside the other capsule, points face a triangle's outer side: the two-sided polyhedra.
  expectMatchesBvh(crossingCapsules(), 64);
}

TEST(ClosestPointTransform, SameForOneAndTwoThreads) {
  const TriangleMesh m = bumpySphere(0.1, 7);
  const Interior in = interiorOf(m, 40);
  const GridSpec& g = in.grid;
  const std::vector<std::int32_t>& index = in.index;
  const int n = in.count();
  Output a(n), b(n);
  ASSERT_TRUE(detail::scanConvertClosestPoints(m, g, index, n, 1, a.out()));
  ASSERT_TRUE(detail::scanConvertClosestPoints(m, g, index, n, 2, b.out()));
  EXPECT_EQ(a.triangle, b.triangle);
  EXPECT_EQ(a.distanceSquared, b.distanceSquared);
  EXPECT_EQ(a.point, b.point);
}

TEST(ClosestPointTransform, RefusesMeshesOutsideItsPreconditions) {
  const TriangleMesh good = makeTorus(1.0, 0.3, 20, 8);
  const Interior in = interiorOf(good, 24);
  const GridSpec& g = in.grid;
  const std::vector<std::int32_t>& index = in.index;
  const int n = in.count();
  Output r(n);
  EXPECT_TRUE(detail::scanConvertClosestPoints(good, g, index, n, 2, r.out()));

  TriangleMesh open = good;  // a boundary edge
  open.triangles.pop_back();
  EXPECT_FALSE(detail::scanConvertClosestPoints(open, g, index, n, 2, r.out()));

  TriangleMesh flipped = good;  // one triangle against its neighbours
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_FALSE(detail::scanConvertClosestPoints(flipped, g, index, n, 2, r.out()));

  TriangleMesh degenerate = good;  // a zero-area triangle: a vertex moved onto its neighbour
  const auto t0 = degenerate.triangles[0];
  degenerate.vertices[std::size_t(t0[2])] =
      0.5 * (degenerate.vertices[std::size_t(t0[0])] + degenerate.vertices[std::size_t(t0[1])]);
  EXPECT_FALSE(detail::scanConvertClosestPoints(degenerate, g, index, n, 2, r.out()));
}

TEST(ClosestPointTransform, DistanceFieldIsTheBvhField) {
  // 1,280 triangles and many cells per triangle: computeDistanceField takes the polyhedra.
  const TriangleMesh m = bumpySphere(0.05, 11);
  ASSERT_EQ(m.numTriangles(), 1280);
  DistanceFieldOptions withCpt, withBvh;
  withCpt.grid = withBvh.grid = 64;
  withBvh.scanConversion = false;
  for (int threads : {1, 2}) {
    withCpt.threads = withBvh.threads = threads;
    const DistanceField a = computeDistanceField(m, withCpt);
    const DistanceField b = computeDistanceField(m, withBvh);
    ASSERT_GT(a.interiorCount(), 20000);
    EXPECT_TRUE(a.byPolyhedra);
    EXPECT_FALSE(b.byPolyhedra);
    EXPECT_EQ(a.cell, b.cell);
    EXPECT_EQ(a.distance, b.distance);
    EXPECT_EQ(a.closestPoint, b.closestPoint);
    EXPECT_EQ(a.closestTriangle, b.closestTriangle);
  }
}

}  // namespace
}  // namespace ssv::approx
