// The .ssv.json writer and parser (approx/io/src/ssv_json.cpp): exact round trip of random
// doubles, deterministic text, and one test per schema violation checking the field named.
#include "ssv/io/ssv_json.h"

#include <gtest/gtest.h>

#include <tuple>

#include <cstring>

#include "io_test_util.h"
#include "ssv/io/atomic_file.h"

namespace ssv::io {
namespace {

using nlohmann::json;

/// Random doubles over many magnitudes (and exact bit patterns that are hard to print).
double randomDouble(test::SplitMix64& rng) {
  switch (rng.below(4)) {
    case 0:
      return rng.uniform() * 2 - 1;
    case 1:
      return (rng.uniform() - 0.5) * std::pow(10.0, rng.below(40) - 20);
    case 2: {
      double d;
      std::uint64_t bits = rng.next();
      std::memcpy(&d, &bits, 8);
      return std::isfinite(d) ? d : 0.1;
    }
    default:
      return 1.0 / (1 + rng.below(1000));
  }
}

Vec3 randomVec(test::SplitMix64& rng) {
  return Vec3(randomDouble(rng), randomDouble(rng), randomDouble(rng));
}

ApproximationFile randomFile(std::uint64_t seed, bool withMedialAxis) {
  test::SplitMix64 rng(seed);
  ApproximationFile f;
  f.sourcePath = "data/meshes/bunny \"00\".off";
  f.sourceVertices = 37706;
  for (int i = 0; i < 30; ++i) {
    const double r = std::abs(randomDouble(rng));
    switch (i % 3) {
      case 0:
        f.ssvs.push_back(PointSSV{randomVec(rng), r});
        break;
      case 1:
        f.ssvs.push_back(LineSSV{randomVec(rng), randomVec(rng), r});
        break;
      default: {
        // exactly perpendicular edges: e0 = (x, y, 0), e1 = (-y, x, z=0) scaled
        const double x = rng.uniform() + 0.1, y = rng.uniform() - 0.5, s = rng.uniform() + 0.5;
        // (a huge origin would swallow the edges when stored as corners: see the writer test)
        const Vec3 o(rng.uniform() * 20 - 10, rng.uniform() * 20 - 10, rng.uniform() * 20 - 10);
        f.ssvs.push_back(RectSSV{o, Vec3(x, y, 0), Vec3(-y * s, x * s, 0), r});
      }
    }
  }
  f.sourceTriangles = 500;
  for (int t = 0; t < f.sourceTriangles; ++t) f.triangleRegion.push_back(rng.below(30));
  f.error = {randomDouble(rng),
             randomDouble(rng),
             randomDouble(rng),
             randomDouble(rng),
             1.60244,
             0.93,
             {},
             {}};
  // Half the files carry the union error, half leave the optional union keys out.
  if (seed % 4 < 2) f.error.unionError = {randomDouble(rng), randomDouble(rng), randomDouble(rng), 0.125, 12345, 0.75};
  f.stats = {{"seconds", 1.25}, {"ssvs", {{"point", 10}, {"line", 10}, {"rectangle", 10}}}, {"note", "ok"}};
  if (withMedialAxis) {
    approx::MedialAxisData m;
    for (int i = 0; i < 40; ++i) {
      m.points.push_back(randomVec(rng));
      m.radius.push_back(std::abs(randomDouble(rng)));
      m.region.push_back(rng.below(31) - 1);
    }
    f.medialAxis = m;
  }
  return f;
}

void expectSameSSV(const SSV& a, const SSV& b) {
  ASSERT_EQ(a.index(), b.index());
  EXPECT_EQ(radiusOf(a), radiusOf(b));
  switch (kindOf(a)) {
    case SSVKind::kPoint:
      EXPECT_EQ(std::get<PointSSV>(a).center, std::get<PointSSV>(b).center);
      break;
    case SSVKind::kLine:
      EXPECT_EQ(std::get<LineSSV>(a).a, std::get<LineSSV>(b).a);
      EXPECT_EQ(std::get<LineSSV>(a).b, std::get<LineSSV>(b).b);
      break;
    case SSVKind::kRect: {
      const auto& x = std::get<RectSSV>(a);
      const auto& y = std::get<RectSSV>(b);
      EXPECT_EQ(x.origin, y.origin);
      // the file holds corners; edges come back as (origin + edge) - origin
      EXPECT_EQ((x.origin + x.edge0) - x.origin, y.edge0);
      EXPECT_EQ((x.origin + x.edge1) - x.origin, y.edge1);
      break;
    }
  }
}

TEST(SsvJson, RoundTripIsExactAndTextIsDeterministic) {
  test::TempDir d;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const ApproximationFile f = randomFile(seed, seed % 2 == 0);
    const std::string path = d.file("a.ssv.json");
    ASSERT_TRUE(writeApproximation(path, f).ok());
    const Result<ApproximationFile> g = readApproximation(path);
    ASSERT_TRUE(g.ok()) << g.error();
    EXPECT_EQ(g->sourcePath, f.sourcePath);
    EXPECT_EQ(g->sourceTriangles, f.sourceTriangles);
    EXPECT_EQ(g->sourceVertices, f.sourceVertices);
    ASSERT_EQ(g->ssvs.size(), f.ssvs.size());
    for (size_t i = 0; i < f.ssvs.size(); ++i) expectSameSSV(f.ssvs[i], g->ssvs[i]);
    EXPECT_EQ(g->triangleRegion, f.triangleRegion);
    EXPECT_EQ(g->error.epsilon, f.error.epsilon);
    EXPECT_EQ(g->error.epsilon1, f.error.epsilon1);
    EXPECT_EQ(g->error.epsilon2, f.error.epsilon2);
    EXPECT_EQ(g->error.hausdorff, f.error.hausdorff);
    EXPECT_EQ(g->error.bboxDiagonal, f.error.bboxDiagonal);
    EXPECT_EQ(g->error.iou, f.error.iou);
    ASSERT_EQ(g->error.unionError.has_value(), f.error.unionError.has_value());
    if (f.error.unionError) {
      EXPECT_EQ(g->error.unionError->epsilon, f.error.unionError->epsilon);
      EXPECT_EQ(g->error.unionError->meshToSsv, f.error.unionError->meshToSsv);
      EXPECT_EQ(g->error.unionError->ssvToMesh, f.error.unionError->ssvToMesh);
      EXPECT_EQ(g->error.unionError->hausdorff, f.error.unionError->hausdorff);
      EXPECT_EQ(g->error.unionError->samples, f.error.unionError->samples);
      EXPECT_EQ(g->error.unionError->exposedArea, f.error.unionError->exposedArea);
    }
    EXPECT_EQ(g->stats, f.stats);
    ASSERT_EQ(g->medialAxis.has_value(), f.medialAxis.has_value());
    if (f.medialAxis) {
      EXPECT_EQ(g->medialAxis->points, f.medialAxis->points);
      EXPECT_EQ(g->medialAxis->radius, f.medialAxis->radius);
      EXPECT_EQ(g->medialAxis->region, f.medialAxis->region);
    }
    // same input -> same bytes; re-serialising the parsed file gives the file's bytes again
    const Result<std::string> text = readFile(path);
    ASSERT_TRUE(text.ok());
    EXPECT_EQ(*text, toJsonText(f));
    EXPECT_EQ(toJsonText(*g), *text);
  }
}

TEST(SsvJson, SchemaShape) {
  ApproximationFile f = randomFile(3, false);
  const json j = json::parse(toJsonText(f));
  EXPECT_EQ(j["format"], "ssv-approximation");
  EXPECT_EQ(j["version"], 2);
  EXPECT_TRUE(j["source"].contains("path") && j["source"].contains("triangles") &&
              j["source"].contains("vertices"));
  // Version 2: the reader's name, the declared frame (null: none declared) and --scale.
  EXPECT_TRUE(j["source"]["format"].is_string());
  EXPECT_TRUE(j["source"]["up_axis"].is_null());
  EXPECT_TRUE(j["source"]["unit_m"].is_null());
  EXPECT_EQ(j["source"]["scale"], 1.0);
  EXPECT_EQ(j["ssvs"][0]["type"], "point");
  EXPECT_EQ(j["ssvs"][0]["points"].size(), 1u);
  EXPECT_EQ(j["ssvs"][1]["type"], "line");
  EXPECT_EQ(j["ssvs"][1]["points"].size(), 2u);
  EXPECT_EQ(j["ssvs"][2]["type"], "rectangle");
  EXPECT_EQ(j["ssvs"][2]["points"].size(), 3u);
  for (const char* k : {"epsilon", "epsilon1", "epsilon2", "hausdorff", "bbox_diagonal"}) {
    EXPECT_TRUE(j["error"][k].is_number()) << k;
  }
  EXPECT_EQ(j["triangle_region"].size(), 500u);
  EXPECT_FALSE(j.contains("medial_axis"));
}

/// A valid minimal document to break one field at a time.
json minimal() {
  return json::parse(R"({"format":"ssv-approximation","version":1,
    "source":{"path":"m.off","triangles":3,"vertices":5},
    "ssvs":[{"type":"point","radius":1,"points":[[0,0,0]]},
            {"type":"line","radius":0.5,"points":[[0,0,0],[1,0,0]]},
            {"type":"rectangle","radius":0.1,"points":[[0,0,0],[2,0,0],[0,3,0]]},
            {"type":"point","radius":1,"points":[[5,0,0]]},
            {"type":"point","radius":1,"points":[[6,0,0]]}],
    "triangle_region":[0,1,2],
    "error":{"epsilon":0.1,"epsilon1":0.1,"epsilon2":0.1,"hausdorff":0.3,"bbox_diagonal":2},
    "stats":{}})");
}

std::string parseError(const json& j) {
  const auto r = parseApproximation(j.dump(), "out.ssv.json");
  return r.ok() ? std::string("(parsed fine)") : r.error();
}

TEST(SsvJson, SourceFrameRoundTripsAndIsChecked) {
  json j = minimal();
  j["version"] = 2;
  j["source"]["format"] = "Autodesk FBX Importer";
  j["source"]["up_axis"] = "+Y";
  j["source"]["unit_m"] = 0.01;
  j["source"]["scale"] = 0.5;
  const auto f = parseApproximation(j.dump(), "v.ssv.json");
  ASSERT_TRUE(f.ok()) << f.error();
  EXPECT_EQ(f->sourceFormat, "Autodesk FBX Importer");
  EXPECT_EQ(f->sourceUpAxis, "+Y");
  EXPECT_EQ(f->sourceUnitMeters, 0.01);
  EXPECT_EQ(f->sourceScale, 0.5);
  EXPECT_EQ(json::parse(toJsonText(*f))["source"], j["source"]);
  // A version 1 file has none of them: the defaults (unknown, nothing declared, scale 1).
  const auto v1 = parseApproximation(minimal().dump(), "v1.ssv.json");
  ASSERT_TRUE(v1.ok()) << v1.error();
  EXPECT_EQ(v1->sourceScale, 1.0);
  EXPECT_TRUE(v1->sourceUpAxis.empty());
  for (const auto& [key, bad, message] : std::vector<std::tuple<std::string, json, std::string>>{
           {"scale", 0, "source.scale must be positive"},
           {"scale", "x", "source.scale must be a number"},
           {"unit_m", -1, "source.unit_m must be positive or null"},
           {"up_axis", 3, "source.up_axis must be a string or null"},
           {"format", 1, "source.format must be a string"}}) {
    json b = j;
    b["source"][key] = bad;
    EXPECT_EQ(parseError(b), "out.ssv.json: " + message);
  }
}

TEST(SsvJson, ReadsEveryVersionUpToTheCurrentOne) {
  for (int v = 1; v <= kSsvJsonFormatVersion; ++v) {
    json j = minimal();
    j["version"] = v;
    const auto f = parseApproximation(j.dump(), "v.ssv.json");
    EXPECT_TRUE(f.ok()) << "version " << v << ": " << f.error();
  }
  EXPECT_EQ(json::parse(toJsonText(*parseApproximation(minimal().dump(), "m.ssv.json")))["version"],
            kSsvJsonFormatVersion);
}

TEST(SsvJson, Version1UnionKeysReadWithoutTheSampleCount) {
  json j = minimal();
  j["error"]["union_epsilon"] = 0.01;
  j["error"]["union_mesh_to_ssv"] = 0.02;
  j["error"]["union_ssv_to_mesh"] = 0.03;
  j["error"]["union_hausdorff"] = 0.3;
  const auto v1 = parseApproximation(j.dump(), "v1.ssv.json");
  ASSERT_TRUE(v1.ok()) << v1.error();
  ASSERT_TRUE(v1->error.unionError.has_value());
  EXPECT_EQ(v1->error.unionError->ssvToMesh, 0.03);
  EXPECT_EQ(v1->error.unionError->samples, 0);  // not stated in a version-1 file
  j["version"] = 2;
  j["error"]["union_samples"] = 4096;
  j["error"]["union_exposed_area"] = 2.5;
  const auto v2 = parseApproximation(j.dump(), "v2.ssv.json");
  ASSERT_TRUE(v2.ok()) << v2.error();
  EXPECT_EQ(v2->error.unionError->samples, 4096);
  EXPECT_EQ(v2->error.unionError->exposedArea, 2.5);
  j["error"]["union_samples"] = 1.5;
  EXPECT_EQ(parseError(j), "out.ssv.json: error.union_samples must be an integer");
}

TEST(SsvJson, SourceDefectsRoundTripAndAreOptional) {
  ApproximationFile f = *parseApproximation(minimal().dump(), "m.ssv.json");
  EXPECT_FALSE(f.sourceDefects.has_value());  // absent (as in every version 1 file)
  MeshDefects d;
  d.boundaryEdges = 72;
  d.nonManifoldEdges = 16;
  d.nonManifoldVertices = 6;
  d.components = 3;
  d.flippedPatches = 2;
  d.nonOrientable = true;
  f.sourceDefects = d;
  const json j = json::parse(toJsonText(f));
  EXPECT_EQ(j["source"]["defects"]["boundary_edges"], 72);
  const Result<ApproximationFile> g = parseApproximation(j.dump(), "d.ssv.json");
  ASSERT_TRUE(g.ok()) << g.error();
  ASSERT_TRUE(g->sourceDefects.has_value());
  EXPECT_EQ(g->sourceDefects->nonManifoldEdges, 16);
  EXPECT_EQ(g->sourceDefects->nonManifoldVertices, 6);
  EXPECT_EQ(g->sourceDefects->components, 3);
  EXPECT_EQ(g->sourceDefects->flippedPatches, 2);
  EXPECT_TRUE(g->sourceDefects->nonOrientable);
  json bad = j;
  bad["source"]["defects"]["components"] = -1;
  EXPECT_EQ(parseError(bad),
            "out.ssv.json: source.defects.components must be between 0 and 2^31-1");
}

TEST(SsvJson, SchemaViolationsNameTheField) {
  ASSERT_TRUE(parseApproximation(minimal().dump(), "out.ssv.json").ok());
  json j = minimal();
  j["ssvs"][3]["type"] = "rectangle";
  EXPECT_EQ(parseError(j),
            "out.ssv.json: ssvs[3].points must have 3 points for a rectangle (has 1)");
  j = minimal();
  j["ssvs"][2]["points"][2] = {1, 3, 0};
  EXPECT_NE(parseError(j).find("out.ssv.json: ssvs[2] rectangle edges not perpendicular"),
            std::string::npos)
      << parseError(j);
  j = minimal();
  j["triangle_region"] = {0, 1, 7};
  EXPECT_EQ(parseError(j), "out.ssv.json: triangle_region[2] = 7 out of range (5 ssvs)");
  j = minimal();
  j["triangle_region"] = {0, 1};
  EXPECT_EQ(parseError(j), "out.ssv.json: triangle_region has 2 entries but source.triangles is 3");
  j = minimal();
  j["triangle_region"][1] = 1.5;
  EXPECT_EQ(parseError(j), "out.ssv.json: triangle_region[1] must be an integer");
  j = minimal();
  j["version"] = kSsvJsonFormatVersion + 1;
  EXPECT_EQ(parseError(j), "out.ssv.json: version " + std::to_string(kSsvJsonFormatVersion + 1) +
                               " is newer than this build reads (versions 1 to " +
                               std::to_string(kSsvJsonFormatVersion) + ")");
  j["version"] = 0;
  EXPECT_EQ(parseError(j), "out.ssv.json: invalid version 0 (versions start at 1)");
  j = minimal();
  j["format"] = "something-else";
  EXPECT_NE(parseError(j).find("not an SSV approximation"), std::string::npos);
  j = minimal();
  j["ssvs"][1]["type"] = "cone";
  EXPECT_EQ(parseError(j),
            "out.ssv.json: ssvs[1].type 'cone' is not one of point, line, rectangle");
  j = minimal();
  j["ssvs"][0]["radius"] = -1;
  EXPECT_EQ(parseError(j), "out.ssv.json: ssvs[0].radius must be finite and >= 0");
  j = minimal();
  j["ssvs"][0].erase("radius");
  EXPECT_EQ(parseError(j), "out.ssv.json: ssvs[0].radius is missing");
  j = minimal();
  j["ssvs"][1]["points"][1] = {1, "x", 0};
  EXPECT_EQ(parseError(j), "out.ssv.json: ssvs[1].points[1][1] must be a finite number");
  j = minimal();
  j.erase("error");
  EXPECT_EQ(parseError(j), "out.ssv.json: error is missing");
  j = minimal();
  j["error"]["hausdorff"] = "big";
  EXPECT_EQ(parseError(j), "out.ssv.json: error.hausdorff must be a number");
  j = minimal();
  j["error"]["union_epsilon"] = 0.5;  // one union key implies all four
  EXPECT_EQ(parseError(j), "out.ssv.json: error.union_mesh_to_ssv is missing");
  j["error"]["union_mesh_to_ssv"] = 0.4;
  j["error"]["union_ssv_to_mesh"] = 0.6;
  j["error"]["union_hausdorff"] = "far";
  EXPECT_EQ(parseError(j), "out.ssv.json: error.union_hausdorff must be a number");
  j = minimal();
  j["source"].erase("path");
  EXPECT_EQ(parseError(j), "out.ssv.json: source.path is missing");
  j = minimal();
  j["source"]["triangles"] = -3;
  EXPECT_NE(parseError(j).find("source.triangles must be between"), std::string::npos);
  j = minimal();
  j["ssvs"] = json::object();
  EXPECT_EQ(parseError(j), "out.ssv.json: ssvs must be an array");
  j = minimal();
  j["medial_axis"] = {{"points", {{0, 0, 0}}}, {"radius", {1, 2}}, {"region", {0}}};
  EXPECT_NE(parseError(j).find("medial_axis.points, .radius and .region must have the same length"),
            std::string::npos);
  j = minimal();
  j["medial_axis"] = {{"points", {{0, 0, 0}}}, {"radius", {1}}, {"region", {9}}};
  EXPECT_NE(parseError(j).find("medial_axis.region[0] = 9 out of range"), std::string::npos);
  j = minimal();
  j["stats"] = 3;
  EXPECT_EQ(parseError(j), "out.ssv.json: stats must be an object");
}

TEST(SsvJson, MalformedTextAndFiles) {
  auto r = parseApproximation("{\"format\": ", "x.ssv.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind("x.ssv.json: malformed JSON (", 0), 0u) << r.error();
  EXPECT_EQ(r.error().find("[json.exception"), std::string::npos);
  r = parseApproximation("", "x.ssv.json");
  EXPECT_EQ(r.error(), "x.ssv.json: file is empty");
  // Found by fuzz_ssv_json: a number out of double range threw json::out_of_range.
  r = parseApproximation("{\"version\": 0.07e7777}", "x.ssv.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind("x.ssv.json: malformed JSON (", 0), 0u) << r.error();
  r = parseApproximation(std::string(100000, '['), "x.ssv.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("nesting deeper than 64"), std::string::npos);
  r = parseApproximation("[1, 2]", "x.ssv.json");
  EXPECT_EQ(r.error(), "x.ssv.json: top level must be a JSON object");
  r = readApproximation("/nonexistent/x.ssv.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("/nonexistent/x.ssv.json: cannot open"), std::string::npos);
}

TEST(SsvJson, WriterRefusesWhatTheParserWouldRefuse) {
  test::TempDir d;
  ApproximationFile f = randomFile(5, false);
  f.ssvs[4] = LineSSV{Vec3::Zero(), Vec3(std::nan(""), 0, 0), 1.0};
  const std::string p = d.file("bad.ssv.json");
  Status s = writeApproximation(p, f);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("ssvs[4].points[1][0] is not finite"), std::string::npos) << s.error();
  EXPECT_FALSE(std::filesystem::exists(p)) << "no partial output";
  f = randomFile(5, false);
  // next to a large origin, the corners round the tiny edges off perpendicular
  f.ssvs[2] =
      RectSSV{Vec3(1e6, 1e6, 0), Vec3(3.3e-10, 7.7e-10, 0), Vec3(-1.309e-9, 5.61e-10, 0), 1.0};
  s = writeApproximation(p, f);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("ssvs[2] rectangle edges not perpendicular"), std::string::npos)
      << s.error();
  f = randomFile(5, false);
  f.triangleRegion[7] = 99;
  s = writeApproximation(p, f);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("triangle_region[7] = 99 out of range"), std::string::npos);
  s = writeApproximation(d.file("no/such/dir/x.ssv.json"), randomFile(5, false));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("cannot write"), std::string::npos);
}

TEST(SsvJson, SsvObjectHelpers) {
  const SSV r = RectSSV{Vec3(1, 2, 3), Vec3(2, 0, 0), Vec3(0, 0, 4), 0.25};
  const json j = ssvToJson(r);
  EXPECT_EQ(
      j.dump(),
      R"({"points":[[1.0,2.0,3.0],[3.0,2.0,3.0],[1.0,2.0,7.0]],"radius":0.25,"type":"rectangle"})");
  const Result<SSV> back = ssvFromJson(j, "f: ssvs[0]");
  ASSERT_TRUE(back.ok());
  expectSameSSV(r, *back);
  EXPECT_EQ(
      ssvFromJson(json::array(), "f: ssvs[0]").error().rfind("f: ssvs[0] must be an object", 0),
      0u);
}

}  // namespace
}  // namespace ssv::io
