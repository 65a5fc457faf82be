// `ssv approximate MESH --mjcf OUT.xml` and the batch form `--mjcf MJDIR`: every written model
// loads in MuJoCo 2.2 (mj_loadXML) without a warning, has the SSVs of the .ssv.json as geoms
// (count, type, radius, placement within 1e-9 relative), the mass of the mesh at --density,
// and the render mesh beside it; bad input leaves no model.
#include <gtest/gtest.h>

#include "cli_test_util.h"
#include "mujoco_peer.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/ssv_json.h"

namespace ssv::clitest {
namespace {

double rel(double a, double b) { return std::abs(a - b) / std::max(1.0, std::max(std::abs(a), std::abs(b))); }

/// Checks the model at xml against the approximation and the mesh (density kg/m³).
void expectModelMatches(const std::string& xml, const io::ApproximationFile& approx, const TriangleMesh& mesh,
                        double density) {
  const auto mj = bench::loadMujoco(xml);
  ASSERT_TRUE(mj->ok()) << xml << ": " << mj->error;
  EXPECT_TRUE(bench::mujocoWarnings().empty()) << bench::mujocoWarnings().front();
  const mjModel* m = mj->m;
  int g = 0;
  for (const SSV& s : approx.ssvs) {
    ASSERT_LT(g, m->ngeom);
    const double r = radiusOf(s);
    const Vec3 pos(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]);
    if (kindOf(s) != SSVKind::kRect) {
      EXPECT_LT(rel(m->geom_size[3 * g], r), 1e-9) << "geom " << g;
    }
    switch (kindOf(s)) {
      case SSVKind::kPoint:
        EXPECT_EQ(m->geom_type[g], mjGEOM_SPHERE);
        EXPECT_LT((pos - std::get<PointSSV>(s).center).norm(), 1e-9 * (1 + pos.norm()));
        g += 1;
        break;
      case SSVKind::kLine: {
        const auto& l = std::get<LineSSV>(s);
        EXPECT_EQ(m->geom_type[g], mjGEOM_CAPSULE);
        EXPECT_LT(rel(2 * m->geom_size[3 * g + 1], l.length()), 1e-9);
        EXPECT_LT((pos - 0.5 * (l.a + l.b)).norm(), 1e-9 * (1 + pos.norm()));
        g += 1;
        break;
      }
      case SSVKind::kRect: {
        const auto& rc = std::get<RectSSV>(s);
        EXPECT_EQ(m->geom_type[g], mjGEOM_BOX);
        EXPECT_LT(rel(m->geom_size[3 * g + 2], r), 1e-9);
        EXPECT_LT(rel(2 * m->geom_size[3 * g], rc.edge0.norm()), 1e-9);
        EXPECT_LT(rel(2 * m->geom_size[3 * g + 1], rc.edge1.norm()), 1e-9);
        EXPECT_LT((pos - rc.center()).norm(), 1e-9 * (1 + pos.norm()));
        for (int e = 1; e <= 4; ++e) {
          EXPECT_EQ(m->geom_type[g + e], mjGEOM_CAPSULE);
          EXPECT_LT(rel(m->geom_size[3 * (g + e)], r), 1e-9);
        }
        g += 5;
        break;
      }
    }
  }
  ASSERT_EQ(m->ngeom, g + 1);  // + the render mesh
  EXPECT_EQ(m->geom_type[g], mjGEOM_MESH);
  EXPECT_EQ(m->geom_contype[g], 0);
  const MassProperties mp = meshMassProperties(mesh);
  EXPECT_LT(rel(m->body_mass[1], density * mp.volume), 1e-9);
  EXPECT_LT(rel(m->body_ipos[3], mp.centroid.x()), 1e-9);
}

class MjcfCommandTest : public CliFixture {};

TEST_F(MjcfCommandTest, ApproximateWritesAModelMujocoLoads) {
  const TriangleMesh mesh = concatenate(makeCapsule({0, 0, 0}, {3, 0, 0}, 0.4, 16, 4),
                                        makeBox(Vec3(0, 4, 0), Vec3(2, 1.5, 0.2)));
  spit(dir_ / "part.off", offText(mesh));
  const CmdResult r = run("approximate " + path("part.off") + " -o " + path("part.ssv.json") + " --mjcf " +
                          path("part.xml") + " --density 500 --method components -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"part.off", "part.ssv.json", "part.stl", "part.xml"}));
  const Result<io::ApproximationFile> approx = io::readApproximation(path("part.ssv.json"));
  ASSERT_TRUE(approx.ok()) << approx.error();
  ASSERT_EQ(approx->ssvs.size(), 2u);
  const Result<TriangleMesh> read = io::readMesh(path("part.off"));
  ASSERT_TRUE(read.ok());
  expectModelMatches(path("part.xml"), *approx, *read, 500.0);
}

TEST_F(MjcfCommandTest, BatchWritesOneModelPerMesh) {
  fs::create_directories(dir_ / "in");
  spit(dir_ / "in" / "caps.off", offText(makeCapsule({0, 0, 0}, {3, 0, 0}, 0.4, 16, 4)));
  ASSERT_TRUE(io::writeMesh(path("in/torus.stl"), makeTorus(1.0, 0.3, 24, 12)).ok());
  const CmdResult r = run("approximate " + path("in") + " -o " + path("out") + " --mjcf " + path("mj") + " --jobs 2 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(files("mj"), (std::vector<std::string>{"caps.stl", "caps.xml", "torus.stl", "torus.xml"}));
  for (const char* name : {"caps", "torus"}) {
    const Result<io::ApproximationFile> approx = io::readApproximation(path(std::string("out/") + name + ".ssv.json"));
    ASSERT_TRUE(approx.ok()) << approx.error();
    const Result<TriangleMesh> mesh = io::readMesh(path(std::string("in/") + name + (name[0] == 'c' ? ".off" : ".stl")));
    ASSERT_TRUE(mesh.ok());
    expectModelMatches(path(std::string("mj/") + name + ".xml"), *approx, *mesh, 1000.0);
  }
}

TEST_F(MjcfCommandTest, RefusedMeshOrPathWritesNoModel) {
  // Every triangle degenerate: nothing to approximate, a one-line error and no file written.
  spit(dir_ / "flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n");
  CmdResult r = run("approximate " + path("flat.off") + " -o " + path("o.ssv.json") + " --mjcf " + path("o.xml"));
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(files(), (std::vector<std::string>{"flat.off"}));
  spit(dir_ / "box.off", offText(makeBox(Vec3::Zero(), Vec3(1, 1, 1))));
  r = run("approximate " + path("box.off") + " -o " + path("b.ssv.json") + " --mjcf " + path("no/such/b.xml"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("b.xml: cannot write (folder"), std::string::npos) << r.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"box.off", "flat.off"}));
}

}  // namespace
}  // namespace ssv::clitest
