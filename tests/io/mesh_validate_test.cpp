// Mesh validation and repair (approx/io/src/mesh_validate.cpp): hand-computed reports, each
// defect class refused with its message, each repair checked against the known-good mesh, and
// the CGAL demo meshes with known defects.
#include "ssv/io/mesh_validate.h"

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "ssv/io/mesh_io.h"

namespace ssv::io {
namespace {

bool contains(const std::vector<std::string>& v, const std::string& fragment) {
  for (const auto& s : v) {
    if (s.find(fragment) != std::string::npos) return true;
  }
  return false;
}

TEST(AnalyzeMesh, CubeHandComputed) {
  const MeshReport r = analyzeMesh(test::cubeMesh(1.0));
  EXPECT_EQ(r.vertices, 8);
  EXPECT_EQ(r.triangles, 12);
  EXPECT_EQ(r.boundaryEdges, 0);
  EXPECT_EQ(r.nonManifoldEdges, 0);
  EXPECT_EQ(r.nonManifoldVertices, 0);
  EXPECT_EQ(r.inconsistentEdges, 0);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.degenerateTriangles, 0);
  EXPECT_EQ(r.duplicateTriangles, 0);
  EXPECT_EQ(r.genus, 0);
  EXPECT_DOUBLE_EQ(r.bboxDiagonal, std::sqrt(12.0));
  EXPECT_NEAR(r.volume, 8.0, 1e-14);
  EXPECT_NEAR(r.area, 24.0, 1e-14);
  EXPECT_TRUE(r.closed() && r.manifold() && r.oriented());
}

TEST(AnalyzeMesh, TorusGenusOneAndTwoComponents) {
  const TriangleMesh t = test::torusMesh(2.0, 0.5, 24, 12);
  MeshReport r = analyzeMesh(t);
  EXPECT_EQ(r.genus, 1);
  EXPECT_EQ(r.components, 1);
  EXPECT_GT(r.volume, 0.0);
  TriangleMesh two = test::cubeMesh(1.0, Vec3(10, 0, 0));
  const int off = two.numVertices();
  for (const Vec3& v : t.vertices) two.vertices.push_back(v);
  for (auto f : t.triangles) two.triangles.push_back({f[0] + off, f[1] + off, f[2] + off});
  r = analyzeMesh(two);
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.genus, 1);
  ASSERT_EQ(r.componentGenus.size(), 2u);
  EXPECT_EQ(r.componentGenus[0], 0);
  EXPECT_EQ(r.componentGenus[1], 1);
}

TEST(AnalyzeMesh, DefectCounts) {
  TriangleMesh m = test::cubeMesh();
  m.triangles.pop_back();  // open: 3 boundary edges
  MeshReport r = analyzeMesh(m);
  EXPECT_EQ(r.boundaryEdges, 3);
  EXPECT_FALSE(r.closed());
  EXPECT_EQ(r.genus, -1);

  m = test::cubeMesh();
  m.vertices.push_back(Vec3(0, 0, 5));
  m.triangles.push_back({0, 1, 8});  // a fin on edge 0-1: that edge now has 3 triangles
  r = analyzeMesh(m);
  EXPECT_EQ(r.nonManifoldEdges, 1);
  EXPECT_EQ(r.boundaryEdges, 2);
  EXPECT_FALSE(r.manifold());

  m = test::cubeMesh();
  m.triangles.push_back(m.triangles[3]);  // duplicate
  m.triangles.push_back({2, 2, 5});       // repeated index
  r = analyzeMesh(m);
  EXPECT_EQ(r.duplicateTriangles, 1);
  EXPECT_EQ(r.degenerateTriangles, 1);

  m = test::cubeMesh();
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  r = analyzeMesh(m);
  EXPECT_EQ(r.inconsistentEdges, 3);
  EXPECT_TRUE(r.orientable);

  m = test::cubeMesh();
  m.vertices[2].x() = std::numeric_limits<double>::quiet_NaN();
  r = analyzeMesh(m);
  EXPECT_EQ(r.nonFiniteVertices, 1);
}

TriangleMesh twoTetrahedraSharingAVertex() {
  TriangleMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1),
                Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, -1)};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                 {0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}};
  return m;
}

TEST(AnalyzeMesh, NonManifoldVertex) {
  const MeshReport r = analyzeMesh(twoTetrahedraSharingAVertex());
  EXPECT_EQ(r.nonManifoldVertices, 1);
  EXPECT_EQ(r.nonManifoldEdges, 0);
  EXPECT_TRUE(r.closed());
  EXPECT_FALSE(r.manifold());
}

/// Reference count of non-manifold vertices straight from the definition: for each vertex, a
/// flood fill over its incident proper triangles (three distinct indices) through triangles
/// that share a second vertex with each other (an edge at the vertex); more than one fill is
/// non-manifold.
int bruteForceNonManifoldVertices(const TriangleMesh& m) {
  auto proper = [&](const std::array<int, 3>& f) {
    return f[0] != f[1] && f[1] != f[2] && f[0] != f[2];
  };
  int bad = 0;
  for (int v = 0; v < m.numVertices(); ++v) {
    std::vector<int> fan;
    for (int t = 0; t < m.numTriangles(); ++t) {
      const auto& f = m.triangles[static_cast<size_t>(t)];
      if (proper(f) && (f[0] == v || f[1] == v || f[2] == v)) fan.push_back(t);
    }
    std::vector<char> seen(fan.size(), 0);
    int fills = 0;
    for (size_t s = 0; s < fan.size(); ++s) {
      if (seen[s]) continue;
      ++fills;
      std::vector<size_t> stack{s};
      seen[s] = 1;
      while (!stack.empty()) {
        const auto& a = m.triangles[static_cast<size_t>(fan[stack.back()])];
        stack.pop_back();
        for (size_t j = 0; j < fan.size(); ++j) {
          const auto& b = m.triangles[static_cast<size_t>(fan[j])];
          bool shareEdge = false;  // a vertex other than v in both triangles
          for (int x : a) {
            if (x != v && (x == b[0] || x == b[1] || x == b[2])) shareEdge = true;
          }
          if (!seen[j] && shareEdge) seen[j] = 1, stack.push_back(j);
        }
      }
    }
    if (fills > 1) ++bad;
  }
  return bad;
}

TEST(AnalyzeMesh, NonManifoldVerticesMatchTheDefinitionOnRandomMeshes) {
  // Random triangles over few vertices: fans split, joined through non-manifold edges, repeated
  // indices (degenerate, ignored) and duplicates all occur. Seeded, so the cases are fixed.
  test::SplitMix64 rng(24);
  int nonManifoldSeen = 0;
  for (int trial = 0; trial < 300; ++trial) {
    TriangleMesh m;
    const int nv = 3 + trial % 12;
    for (int v = 0; v < nv; ++v) m.vertices.push_back(Vec3(v, v * v % 7, v % 3));
    const int nt = 1 + rng.below(3 * nv);
    for (int t = 0; t < nt; ++t) {
      std::array<int, 3> f;
      for (int& c : f) c = rng.below(nv);
      m.triangles.push_back(f);
    }
    const int expected = bruteForceNonManifoldVertices(m);
    nonManifoldSeen += expected > 0;
    const MeshReport r = analyzeMesh(m);
    EXPECT_EQ(r.nonManifoldVertices, expected) << "trial " << trial;
    const TopologyDefects d = countTopologyDefects(m);
    EXPECT_EQ(d.nonManifoldVertices, expected) << "trial " << trial;
    EXPECT_EQ(d.boundaryEdges, r.boundaryEdges) << "trial " << trial;
    EXPECT_EQ(d.nonManifoldEdges, r.nonManifoldEdges) << "trial " << trial;
  }
  EXPECT_GT(nonManifoldSeen, 50);  // the random meshes do exercise the split-fan case
  EXPECT_EQ(countTopologyDefects(twoTetrahedraSharingAVertex()).nonManifoldVertices, 1);
  const TopologyDefects cube = countTopologyDefects(test::cubeMesh(1.0));
  EXPECT_EQ(cube.boundaryEdges + cube.nonManifoldEdges + cube.nonManifoldVertices, 0);
}

TEST(PrepareMesh, CountsOpenAndNonManifoldDefectsWithoutRefusing) {
  TriangleMesh open = test::cubeMesh();
  open.triangles.pop_back();
  auto r = prepareMesh(open, "open.off");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->defects.boundaryEdges, 3);
  EXPECT_EQ(r->defects.components, 1);
  EXPECT_TRUE(r->defects.any());
  EXPECT_EQ(describeDefects(r->defects),
            "3 boundary edges, 0 non-manifold edges, 0 non-manifold vertices, 1 component, "
            "0 flipped patches");
  PrepareMeshOptions allow;
  allow.allowOpen = true;  // accepted, no longer needed
  EXPECT_TRUE(prepareMesh(open, "open.off", allow).ok());

  TriangleMesh fin = test::cubeMesh();
  fin.vertices.push_back(Vec3(0, 0, 5));
  fin.triangles.push_back({0, 1, 8});
  r = prepareMesh(fin, "fin.off");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->defects.nonManifoldEdges, 1);
  EXPECT_EQ(r->defects.boundaryEdges, 2);

  r = prepareMesh(twoTetrahedraSharingAVertex(), "pinch.off");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->defects.nonManifoldVertices, 1);
  EXPECT_EQ(r->defects.components, 2);

  // A patch of two adjacent triangles flipped against the rest: re-oriented, counted once.
  TriangleMesh flipped = test::cubeMesh();
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  r = prepareMesh(flipped, "flip.off");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->defects.flippedPatches, 1);
  EXPECT_FALSE(prepareMesh(test::cubeMesh(), "cube.off")->defects.any());
}

TEST(PrepareMesh, RefusesWhatHasNothingToApproximateWithOneLine) {
  Result<PreparedMesh> r = prepareMesh(TriangleMesh{}, "none.off");
  ASSERT_FALSE(r.ok());
  TriangleMesh nan = test::cubeMesh();
  nan.vertices[4].z() = std::numeric_limits<double>::infinity();
  r = prepareMesh(nan, "nan.off");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("nan.off: 1 vertex has a non-finite coordinate"), std::string::npos) << r.error();

  r = prepareMesh(TriangleMesh{}, "empty.off");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "empty.off: mesh has no triangles");

  TriangleMesh bad = test::cubeMesh();
  bad.triangles[5][1] = 99;
  r = prepareMesh(bad, "bad.off");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("bad.off: triangle 5 references vertex 99 but the mesh has 8"), std::string::npos);

  TriangleMesh onlyDegenerate;
  onlyDegenerate.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  onlyDegenerate.triangles = {{0, 0, 1}};
  r = prepareMesh(onlyDegenerate, "deg.off");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("no triangles left"), std::string::npos);
}

TEST(PrepareMesh, ReorientsRandomFlipsBackToTheOriginal) {
  const TriangleMesh good = test::sphereMesh(1.0, 3);
  test::SplitMix64 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    TriangleMesh m = good;
    int flipped = 0;
    for (auto& t : m.triangles) {
      if (rng.uniform() < 0.3) std::swap(t[1], t[2]), ++flipped;
    }
    const auto r = prepareMesh(m, "s.off");
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r->mesh.triangles, good.triangles) << "trial " << trial;
    EXPECT_EQ(r->report.inconsistentEdges > 0, flipped > 0);
    EXPECT_EQ(contains(r->warnings, "re-oriented"), flipped > 0);
  }
  // more than half flipped: BFS keeps the majority, then the volume sign fixes the rest
  TriangleMesh m = good;
  for (size_t i = 0; i < m.triangles.size(); ++i) {
    if (i % 5 != 0) std::swap(m.triangles[i][1], m.triangles[i][2]);
  }
  const auto r = prepareMesh(m, "s.off");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->mesh.triangles, good.triangles);
  EXPECT_TRUE(contains(r->warnings, "flipped 1 inward-facing component"));
  PrepareMeshOptions noFix;
  noFix.fixOrientation = false;
  const auto refused = prepareMesh(m, "s.off", noFix);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("inconsistently oriented"), std::string::npos);
}

TEST(PrepareMesh, InwardMeshIsFlippedButCavityIsKept) {
  TriangleMesh inward = test::cubeMesh();
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  auto r = prepareMesh(inward, "in.off");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->mesh.triangles, test::cubeMesh().triangles);
  EXPECT_TRUE(contains(r->warnings, "flipped 1 inward-facing component (negative volume)"));
  EXPECT_LT(r->report.volume, 0.0);  // the report is of the input

  // A hollow box: outer shell outward, inner shell (cavity) inward: already right.
  TriangleMesh hollow = test::cubeMesh(2.0);
  TriangleMesh inner = test::cubeMesh(1.0);
  for (auto& t : inner.triangles) std::swap(t[1], t[2]);
  const int off = hollow.numVertices();
  for (const Vec3& v : inner.vertices) hollow.vertices.push_back(v);
  for (auto t : inner.triangles) hollow.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  r = prepareMesh(hollow, "hollow.off");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->warnings.empty()) << r->warnings[0];
  EXPECT_NEAR(analyzeMesh(r->mesh).volume, 64.0 - 8.0, 1e-12);
  // The same with the cavity facing outward: it gets flipped to face inward.
  TriangleMesh wrong = hollow;
  for (int t = 12; t < 24; ++t) std::swap(wrong.triangles[static_cast<size_t>(t)][1], wrong.triangles[static_cast<size_t>(t)][2]);
  r = prepareMesh(wrong, "hollow.off");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->mesh.triangles, hollow.triangles);
}

TEST(PrepareMesh, DropsDegenerateAndDuplicateTriangles) {
  TriangleMesh m = test::cubeMesh();
  m.vertices.push_back(Vec3(7, 7, 7));  // unreferenced
  const auto dupOf5 = m.triangles[5];
  m.triangles.push_back(dupOf5);  // duplicate (same order)
  m.triangles.push_back({m.triangles[0][0], m.triangles[0][2], m.triangles[0][1]});  // reversed duplicate
  m.triangles.push_back({3, 3, 4});                                 // repeated index
  const auto r = prepareMesh(m, "d.off");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->mesh.triangles, test::cubeMesh().triangles);
  EXPECT_EQ(r->mesh.vertices, test::cubeMesh().vertices);
  EXPECT_TRUE(contains(r->warnings, "dropped 2 duplicate triangles"));
  EXPECT_TRUE(contains(r->warnings, "dropped 1 degenerate triangle (repeated vertex index)"));
  EXPECT_TRUE(contains(r->warnings, "dropped 1 unreferenced vertex"));
  ASSERT_EQ(r->originalTriangle.size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(r->originalTriangle[static_cast<size_t>(i)], i);
  EXPECT_EQ(r->originalVertex.size(), 8u);
}

TEST(PrepareMesh, KeepsZeroAreaTrianglesTheSurfaceNeeds) {
  // Tetrahedron a b c d with edge a-b split at its midpoint m on one side only; the zero-area
  // triangle (a, b, m) closes the T-junction, so it must stay.
  TriangleMesh t;
  t.vertices = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0), Vec3(0, 0, 2), Vec3(1, 0, 0)};
  const int a = 0, b = 1, c = 3, d = 2, m = 4;
  // outward tetrahedron faces: (0,2,1) bottom, (0,1,3), (0,3,2), (1,2,3)
  t.triangles = {{a, d, b}, {a, m, c}, {m, b, c}, {a, c, d}, {b, d, c}, {a, b, m}};
  const MeshReport before = analyzeMesh(t);
  EXPECT_TRUE(before.closed());
  EXPECT_EQ(before.zeroAreaTriangles, 1);
  const auto r = prepareMesh(t, "t.off");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->mesh.numTriangles(), 6);
  EXPECT_TRUE(contains(r->warnings, "kept 1 zero-area triangle (removing them would open the mesh)"));
  // A zero-area triangle glued to nothing (both of its copies can go) is dropped.
  TriangleMesh cube = test::cubeMesh();
  cube.vertices.push_back(Vec3(5, 0, 0));
  cube.vertices.push_back(Vec3(6, 0, 0));
  cube.vertices.push_back(Vec3(7, 0, 0));
  cube.triangles.push_back({8, 9, 10});
  cube.triangles.push_back({8, 10, 9});
  const auto r2 = prepareMesh(cube, "c.off");
  ASSERT_TRUE(r2.ok()) << r2.error();
  EXPECT_EQ(r2->mesh.numTriangles(), 12);
}

// ---- CGAL meshes with known defects ----

std::string cgal(const char* name) { return std::string(SSV_SOURCE_DIR) + "/data/meshes/" + name; }

TEST(PrepareMesh, CgalMeshes) {
  if (!test::haveCgalData()) GTEST_SKIP() << "data/meshes missing (run examples/scripts/setup.sh)";
  {
    const auto m = readMesh(cgal("blobby-shuffled.off"));
    ASSERT_TRUE(m.ok());
    const auto p = prepareMesh(*m, "blobby-shuffled.off");
    ASSERT_TRUE(p.ok()) << p.error();
    EXPECT_GT(p->report.inconsistentEdges, 0);
    EXPECT_TRUE(contains(p->warnings, "re-oriented"));
    const MeshReport after = analyzeMesh(p->mesh);
    EXPECT_TRUE(after.oriented());
    EXPECT_NEAR(after.volume, 0.0500825, 1e-6);  // blobby.off, the unshuffled original
  }
  {
    const auto m = readMesh(cgal("ellipe0.003.off"));
    ASSERT_TRUE(m.ok());
    const auto p = prepareMesh(*m, "ellipe0.003.off");
    ASSERT_TRUE(p.ok()) << p.error();
    EXPECT_TRUE(contains(p->warnings, "flipped 1 inward-facing component"));
    EXPECT_NEAR(analyzeMesh(p->mesh).volume, 1.47402, 1e-4);
  }
  {
    const auto m = readMesh(cgal("cube-ouvert.off"));
    ASSERT_TRUE(m.ok());
    const auto p = prepareMesh(*m, "cube-ouvert.off");
    ASSERT_TRUE(p.ok()) << p.error();
    EXPECT_EQ(p->defects.boundaryEdges, 4);
  }
  {
    const auto m = readMesh(cgal("bones.off"));
    ASSERT_TRUE(m.ok());
    const auto p = prepareMesh(*m, "bones.off");
    ASSERT_TRUE(p.ok()) << p.error();
    EXPECT_EQ(p->report.components, 26);
    EXPECT_EQ(p->report.genus, 0);
    EXPECT_EQ(p->report.componentGenus.size(), 26u);
    EXPECT_TRUE(p->warnings.empty());  // interpenetrating bones are not cavities
  }
  {
    const auto m = readMesh(cgal("elephant.off"));
    ASSERT_TRUE(m.ok());
    const auto p = prepareMesh(*m, "elephant.off");
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(p->report.genus, 3);
    EXPECT_TRUE(p->warnings.empty());
  }
  {
    const auto m = readMesh(cgal("armadillo.off"));
    ASSERT_TRUE(m.ok());
    const auto p = prepareMesh(*m, "armadillo.off");
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(p->mesh.triangles, m->triangles);  // nothing to fix: untouched
    EXPECT_EQ(p->report.genus, 0);
  }
}

}  // namespace
}  // namespace ssv::io
