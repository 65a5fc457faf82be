// Built-in scenes, scene realisation (mesh loading, scaling, cached approximation) and world
// building. See scene.h.
#include "ssv/scenes/scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

#include "ssv/approx/approximate.h"
#include "ssv/approx/solid_mass.h"
#include "ssv/approx/winding_number.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/distance.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/random.h"
#include "ssv/io/asset_path.h"
#include "ssv/io/atomic_file.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"
#include "ssv/io/ssv_json.h"
#include "ssv/scenes/hull_cache.h"

#include "cache_key.h"

namespace ssv::scenes {

namespace {

using detail::cachePath;
using detail::hex;
using detail::meshHash;

constexpr const char* kTorus = "torus";
constexpr double kTorusR = 1.0, kTorusr = 0.25;
constexpr int kTorusMajor = 50, kTorusMinor = 20;
// Gap between stacked bodies (and above the ground) at t = 0, m. Small, so that the top of a
// 50-high stack does not fall far while the contacts below settle: with 1 mm gaps the top torus
// of tori50 falls ~10 cm and lands hard enough to tilt in the bullet mode (tori50 and 6
// re-jittered copies: 3.2–5.3°, one fell; with 0.1 mm 2.7–3.3°, all standing).
constexpr double kStackGap = 1e-4;
// Bump when the scenes' use of the pipeline (options, cache format) changes; changes inside the
// pipeline bump approx::kApproximationVersion, which is part of the key as well.
constexpr const char* kCacheVersion = "scenes-cache-v3";

Transform rotZ(double angle) {
  Transform t;
  t.R = Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
  return t;
}

/// Uniform random rotation (Shoemake 1992) from three uniforms of `rng`.
Mat3 randomRotation(Rng& rng) {
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  Quat q(b * std::cos(2 * M_PI * u3), a * std::sin(2 * M_PI * u2), a * std::cos(2 * M_PI * u2),
         b * std::sin(2 * M_PI * u3));
  q.normalize();
  return q.toRotationMatrix();
}

SceneSpec toriStack(const std::string& name, int count) {
  SceneSpec s;
  s.name = name;
  s.stack = true;
  Rng rng(50);
  // The tori are 2r = 0.5 m high; the SSVs may bulge slightly beyond the mesh, so the layer
  // pitch is decided after approximation (realizeScene re-stacks `stack` scenes, see below).
  for (int i = 0; i < count; ++i) {
    BodySpec b;
    b.name = "torus" + std::to_string(i);
    b.mesh = kTorus;
    const double jx = rng.uniform(-0.002, 0.002), jy = rng.uniform(-0.002, 0.002);
    const double yaw = rng.uniform(-1.0, 1.0) * M_PI / 180.0;
    // Layer i is turned by i·(180° + 22.5°): the SSV rings of consecutive tori cross (22.5° is
    // half the pitch of 8 even capsules), and the pair (i, i+1) is the pair (0, 1) turned by
    // i·202.5°, so the small lean an uneven ring gives the torus above it (a few degrees for a
    // ring with one wide gap between capsules) points the other way in the next pair instead of
    // accumulating (the same yaw for every torus, or alternating 0° / 22.5°, topples tori50 with
    // such a ring; this layout keeps every torus within 0.3° of flat).
    b.pose = rotZ(yaw + i * (M_PI + M_PI / 8));
    b.pose.p = Vec3(jx, jy, kTorusr + 0.001 + i * (2 * kTorusr + 0.001));
    // The issue's `--max-ssvs 8` with the paper's medial method (the pipeline decides the
    // kinds and the regions).
    b.maxSSVs = 8;
    b.method = "medial";
    s.bodies.push_back(b);
  }
  return s;
}

/// data/meshes/<name>.off relative to the cwd when it exists there, else in the source tree.
std::string meshPath(const std::string& name) {
  const std::string rel = "data/meshes/" + name + ".off";
  if (std::filesystem::exists(rel)) return rel;
  return std::string(SSV_SOURCE_DIR_FOR_SCENES) + "/" + rel;
}

/// Four walls `thick` m thick and `height` m high standing on the ground around the square
/// floor |x|, |y| ≤ inner (m).
std::vector<WallSpec> boxWalls(double inner, double height, double thick) {
  std::vector<WallSpec> walls;
  for (int k = 0; k < 4; ++k) {
    WallSpec w;
    const bool alongX = k < 2;
    const double sign = (k % 2 == 0) ? 1.0 : -1.0;
    w.halfExtents = alongX ? Vec3(inner + 2 * thick, thick, 0.5 * height)
                           : Vec3(thick, inner + 2 * thick, 0.5 * height);
    w.pose.p = alongX ? Vec3(0, sign * (inner + thick), 0.5 * height)
                      : Vec3(sign * (inner + thick), 0, 0.5 * height);
    walls.push_back(w);
  }
  return walls;
}

SceneSpec drop15() {
  // 15 closed, manifold CGAL demo meshes; sum of triangles = 546,852 (bunny00 twice).
  static const char* kMeshes[15] = {"bunny00",   "refined_elephant",
                                    "armadillo", "diplodocus",
                                    "man",       "fandisk_large",
                                    "bear",      "bear_bis",
                                    "camel",     "turbine",
                                    "cheese",    "fandisk",
                                    "bull",      "knot2",
                                    "bunny00"};
  SceneSpec s;
  s.name = "drop15";
  const double inner = 3.0, wallHeight = 4.0, thick = 0.25;  // half interior, m
  s.walls = boxWalls(inner, wallHeight, thick);
  Rng rng(15);
  // Layers of 4 on a 2 × 2 grid with 2.9 m pitch: a body of longest edge ≤ 1.5 m fits in a
  // sphere of radius ≤ 0.75·√3 ≈ 1.3 m, so no two bodies overlap at t = 0 in any orientation.
  const double pitch = 2.9;
  for (int i = 0; i < 15; ++i) {
    BodySpec b;
    b.name = std::string(kMeshes[i]) + (i == 14 ? "_2" : "");
    b.mesh = meshPath(kMeshes[i]);
    b.size = rng.uniform(0.5, 1.5);
    b.pose.R = randomRotation(rng);
    const int layer = i / 4, slot = i % 4;
    b.pose.p = Vec3((slot % 2 == 0 ? -0.5 : 0.5) * pitch * 0.9,
                    (slot / 2 == 0 ? -0.5 : 0.5) * pitch * 0.9, 1.4 + layer * pitch);
    // Keep the 0.9-scaled grid inside the box: |x| ≤ 1.31 m plus the body's 1.3 m radius.
    b.maxSSVs = 18;
    s.bodies.push_back(b);
  }
  return s;
}

/// pileN: the five meshes torus, bunny00, armadillo, elephant, knot1 in turn (longest edge
/// 0.8 m, medial method, at most 8 SSVs), seeded uniform random orientations (seed = side), on a
/// side × side × 10 PileGrid (positions and walls set by realizeScene): the mesh changes from
/// one body to the next.
SceneSpec pile(const std::string& name, int side) {
  static const char* kMeshes[5] = {kTorus, "bunny00", "armadillo", "elephant", "knot1"};
  SceneSpec s;
  s.name = name;
  s.pileGrid.side = side;
  s.pileGrid.layers = 10;
  Rng rng(static_cast<std::uint64_t>(side));
  const int count = side * side * s.pileGrid.layers;
  for (int i = 0; i < count; ++i) {
    BodySpec b;
    const char* mesh = kMeshes[i % 5];
    b.name = std::string(mesh) + "_" + std::to_string(i);
    b.mesh = mesh == kTorus ? std::string(kTorus) : meshPath(mesh);
    b.size = 0.8;
    b.maxSSVs = 8;
    b.method = "medial";
    b.pose.R = randomRotation(rng);
    s.bodies.push_back(b);
  }
  return s;
}

/// Scaled and centred copy.
TriangleMesh normalised(TriangleMesh m, double size) {
  const Aabb box = m.bounds();
  const Vec3 c = box.center();
  const double longest = box.extent().maxCoeff();
  const double s = size > 0 && longest > 0 ? size / longest : 1.0;
  for (Vec3& v : m.vertices) v = (v - c) * s;
  return m;
}

Result<TriangleMesh> loadMesh(const BodySpec& b, const std::string& folder,
                              const std::string& scene) {
  if (b.mesh == kTorus) {
    return normalised(makeTorus(kTorusR, kTorusr, kTorusMajor, kTorusMinor), b.size);
  }
  std::string path = b.mesh;
  if (!folder.empty()) {  // a scene file's mesh: in its folder or the current directory only
    const Result<std::filesystem::path> r = io::resolveReferencedMesh(folder, b.mesh);
    if (!r) {
      return Result<TriangleMesh>::failure(scene + ": body '" + b.name + "' mesh " + r.error());
    }
    path = r->string();
  }
  Result<TriangleMesh> raw = io::readMesh(path);
  if (!raw.ok()) return Result<TriangleMesh>::failure(raw.error());
  Result<io::PreparedMesh> prep = io::prepareMesh(*raw, path);
  if (!prep.ok()) return Result<TriangleMesh>::failure(prep.error());
  // An open or non-manifold mesh's mass comes from its winding-number solid (buildWorld).
  if (prep->defects.boundaryEdges > 0 || prep->defects.nonManifoldEdges > 0) {
    std::fprintf(stderr, "%s: warning: body mass from the winding-number solid (%s)\n",
                 path.c_str(), io::describeDefects(prep->defects).c_str());
  }
  return normalised(std::move(prep->mesh), b.size);
}

approx::ApproximateOptions approxOptions(const std::string& method, int maxSSVs) {
  approx::ApproximateOptions o;
  o.medial = approx::medialPreset(approx::SegmentationLevel::kBalanced);
  o.medial.maxSSVs = maxSSVs;
  // Bodies keep the segmentation's fits, unrefined: the joint refinement's strided samples make
  // a symmetric body (the stacks' tori) slightly uneven, and a 50-high stack of Bullet's capsule
  // compounds of such tori topples (Scenes.Tori50StandsWithBullet).
  o.refine.enabled = false;
  if (method == "medial_capsules") {
    o.method = approx::RegionMethod::kMedial;
    o.fit.forceKind = static_cast<int>(SSVKind::kLine);
  } else if (method == "kmeans") {  // k-means regions, one PCA capsule each (approximate.h)
    o.method = approx::RegionMethod::kKMeans;
    o.clusters = maxSSVs;
  } else {
    o.method = approx::RegionMethod::kMedial;
  }
  return o;
}

Result<std::vector<SSV>> readCache(const std::string& path, const std::string& key) {
  Result<std::string> text = io::readFile(path);
  if (!text.ok()) return Result<std::vector<SSV>>::failure(text.error());
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("key", std::string()) != key ||
      !j.contains("ssvs") || !j["ssvs"].is_array()) {
    return Result<std::vector<SSV>>::failure(path + ": stale or unreadable cache entry");
  }
  std::vector<SSV> out;
  for (std::size_t i = 0; i < j["ssvs"].size(); ++i) {
    Result<SSV> s = io::ssvFromJson(j["ssvs"][i], path + ": ssvs[" + std::to_string(i) + "]");
    if (!s.ok()) return Result<std::vector<SSV>>::failure(s.error());
    out.push_back(*s);
  }
  if (out.empty()) return Result<std::vector<SSV>>::failure(path + ": no SSVs");
  return out;
}

Result<std::vector<SSV>> approximateCached(const TriangleMesh& mesh, const std::string& method,
                                           int maxSSVs, const std::string& label,
                                           const SceneOptions& options) {
  const std::string key = std::string(kCacheVersion) + "|approx-v" +
                          std::to_string(approx::kApproximationVersion) + "|" + method +
                          "|balanced|maxSSVs=" + std::to_string(maxSSVs) +
                          "|mesh=" + hex(meshHash(mesh));
  const std::string file = cachePath(options.cacheDir, key, ".ssvs.json");
  if (!file.empty() && std::filesystem::exists(file)) {
    Result<std::vector<SSV>> cached = readCache(file, key);
    if (cached.ok()) return cached;
  }
  if (options.progress) {
    std::fprintf(stderr, "scenes: approximating %s (%d triangles, max %d SSVs)...\n", label.c_str(),
                 mesh.numTriangles(), maxSSVs);
  }
  approx::ApproximateOptions ao = approxOptions(method, maxSSVs);
  ao.medial.threads =
      options.threads;  // not in the key: the pipeline's output does not depend on it
  Result<approx::ApproximateResult> r = approx::approximate(mesh, ao);
  if (!r.ok()) return Result<std::vector<SSV>>::failure(label + ": " + r.error());
  if (options.progress) {
    std::fprintf(stderr, "scenes: %s -> %zu SSVs in %.1f s\n", label.c_str(), r->ssvs.size(),
                 r->seconds);
  }
  // The SSVs as the cache file holds them: an RSS is stored by its corners, so its edges come
  // back rounded in the last bits; returning the stored form makes the run that computes them
  // simulate exactly what every later run (reading them) does, and the same without a cache.
  std::vector<SSV> stored;
  nlohmann::json j;
  j["key"] = key;
  j["ssvs"] = nlohmann::json::array();
  for (const SSV& s : r->ssvs) {
    j["ssvs"].push_back(io::ssvToJson(s));
    Result<SSV> back = io::ssvFromJson(j["ssvs"].back(), label);
    SSV_ASSERT(back.ok());
    stored.push_back(*back);
  }
  if (!file.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.cacheDir, ec);
    Status st = io::writeFileAtomic(file, j.dump(1) + "\n");
    if (!st.ok() && options.progress) {
      std::fprintf(stderr, "scenes: warning: cache not written: %s\n", st.error().c_str());
    }
  }
  return stored;
}

/// Lowest and highest world z of the body's SSVs and mesh at `pose`.
std::pair<double, double> zRange(const TriangleMesh& mesh, const std::vector<SSV>& ssvs,
                                 const Transform& pose) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Vec3& v : mesh.vertices) {
    const double z = pose.apply(v).z();
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  for (const SSV& s : ssvs) {
    const double r = radiusOf(s);
    auto ext = [&](const Vec3& p) {
      const double z = pose.apply(p).z();
      lo = std::min(lo, z - r);
      hi = std::max(hi, z + r);
    };
    if (const auto* p = std::get_if<PointSSV>(&s)) ext(p->center);
    if (const auto* l = std::get_if<LineSSV>(&s)) {
      ext(l->a);
      ext(l->b);
    }
    if (const auto* q = std::get_if<RectSSV>(&s)) {
      for (const Vec3& c : q->corners()) ext(c);
    }
  }
  return {lo, hi};
}

// The lowest height z ≥ zMin at which `upper` (its SSVs at `at` with at.p.z() = z) keeps at
// least `gap` from the SSVs of `lower` (at `lowerPose`): the largest z ≤ zTop where the closest
// SSV pair is exactly `gap` apart, or zMin when no pair comes that close on [zMin, zTop]. zTop
// must hold the gap already (SSV z-ranges ≥ gap apart guarantee it). Scans down in steps of
// half the smallest radius of the two bodies (so no SSV pair passes through another within
// one step), then bisects the first step that breaks the gap.
double restHeightOn(const std::vector<SSV>& upper, Transform at, const std::vector<SSV>& lower,
                    const Transform& lowerPose, double zMin, double zTop, double gap) {
  if (upper.empty() || lower.empty() || zTop <= zMin) return zMin;
  double rMin = INFINITY;
  for (const SSV& s : upper) rMin = std::min(rMin, radiusOf(s));
  for (const SSV& s : lower) rMin = std::min(rMin, radiusOf(s));
  const double step = std::max(0.5 * rMin, 1e-4 * (zTop - zMin));
  const Transform lowerInv = lowerPose.inverse();
  auto closest = [&](double z) {
    at.p.z() = z;
    const Transform upperInLower = lowerInv * at;
    double d = INFINITY;
    for (const SSV& a : lower)
      for (const SSV& b : upper) d = std::min(d, ssvDistance(a, b, upperInLower));
    return d;
  };
  double hi = zTop;  // holds the gap
  for (;;) {
    const double lo = std::max(zMin, hi - step);
    if (closest(lo) < gap) {
      double a = lo, b = hi;  // closest(a) < gap <= closest(b)
      for (int it = 0; it < 60 && b - a > 1e-12 * std::max(1.0, std::abs(b)); ++it) {
        const double m = 0.5 * (a + b);
        (closest(m) < gap ? a : b) = m;
      }
      return b;
    }
    if (lo <= zMin) return zMin;
    hi = lo;
  }
}

}  // namespace

int Scene::totalTriangles() const {
  int n = 0;
  for (const SceneBody& b : bodies) n += b.mesh->numTriangles();
  return n;
}

int Scene::totalSSVs() const {
  int n = 0;
  for (const SceneBody& b : bodies) n += static_cast<int>(b.ssvs->size());
  return n;
}

std::vector<std::string> builtinSceneNames() {
  return {"one_body", "tori10", "tori50", "drop15", "pile250", "pile1000"};
}

Result<SceneSpec> builtinScene(const std::string& name) {
  if (name == "one_body") {
    SceneSpec s = toriStack("one_body", 1);
    s.bodies[0].pose = Transform();  // flat, resting kStackGap above the ground (stack placement)
    return s;
  }
  if (name == "tori10") return toriStack(name, 10);
  if (name == "tori50") return toriStack(name, 50);
  if (name == "drop15") return drop15();
  if (name == "pile250") return pile(name, 5);
  if (name == "pile1000") return pile(name, 10);
  std::string known;
  for (const std::string& n : builtinSceneNames()) known += (known.empty() ? "" : ", ") + n;
  return Result<SceneSpec>::failure("unknown scene '" + name + "' (built-in: " + known +
                                    "; or a .json scene file)");
}

Result<SceneSpec> findScene(const std::string& nameOrPath) {
  const bool isFile =
      nameOrPath.size() > 5 && nameOrPath.compare(nameOrPath.size() - 5, 5, ".json") == 0;
  if (isFile) return readSceneFile(nameOrPath);
  return builtinScene(nameOrPath);
}

namespace {

/// Re-stacks the bodies in body order, every body as low as it goes with kStackGap gaps: its
/// SSVs kStackGap from the SSVs of every body below (exact SSV distances, restHeightOn), its
/// lowest point kStackGap above the ground and its mesh's z-range kStackGap above the meshes'
/// below (so the mesh and hull modes start without overlap too). Every collision mode starts
/// from the same poses. The gaps are measured on the SSVs themselves, not on their z-ranges:
/// a fitted ring's highest point is not where the next ring touches it, and z-range gaps
/// (different for every fitted ring) add up over the layers to a free fall of the top bodies.
void restack(std::vector<SceneBody>& bodies) {
  double meshTop = -INFINITY;
  std::vector<double> ssvTop;  // per body placed so far: its SSVs' highest point
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    SceneBody& b = bodies[i];
    Transform at = b.pose;
    at.p.z() = 0.0;
    const auto [mlo, mhi] = zRange(*b.mesh, {}, at);
    const auto [slo, shi] = zRange(TriangleMesh{}, *b.ssvs, at);
    double z = std::max(kStackGap - std::min(mlo, slo), meshTop + kStackGap - mlo);
    for (std::size_t j = 0; j < i; ++j) {
      const double zTop = ssvTop[j] + kStackGap - slo;  // z-ranges kStackGap apart: it holds
      if (zTop <= z) continue;
      z = std::max(z,
                   restHeightOn(*b.ssvs, at, *bodies[j].ssvs, bodies[j].pose, z, zTop, kStackGap));
    }
    b.pose.p.z() = z;
    meshTop = std::max(meshTop, z + mhi);
    ssvTop.push_back(z + shi);
  }
}

/// Largest distance (m) from the mesh origin of any vertex of `mesh` or any point of `ssvs`.
double pileBoundingRadius(const TriangleMesh& mesh, const std::vector<SSV>& ssvs) {
  double r = 0.0;
  for (const Vec3& v : mesh.vertices) r = std::max(r, v.norm());
  for (const SSV& s : ssvs) {
    const double sr = radiusOf(s);
    if (const auto* p = std::get_if<PointSSV>(&s)) r = std::max(r, p->center.norm() + sr);
    if (const auto* l = std::get_if<LineSSV>(&s))
      r = std::max({r, l->a.norm() + sr, l->b.norm() + sr});
    if (const auto* q = std::get_if<RectSSV>(&s)) {
      for (const Vec3& c : q->corners()) r = std::max(r, c.norm() + sr);
    }
  }
  return r;
}

/// Lays the bodies of a pile out on `grid` (see PileGrid) and puts the four walls around it.
void layOutPile(const PileGrid& grid, Scene& scene) {
  double rho = 0.0;
  for (const SceneBody& b : scene.bodies) rho = std::max(rho, pileBoundingRadius(*b.mesh, *b.ssvs));
  const double pitch = 2.0 * rho + grid.gap, lowest = rho + grid.gap;
  const int side = grid.side;
  for (std::size_t k = 0; k < scene.bodies.size(); ++k) {
    const int i = static_cast<int>(k);
    const int col = i % side, row = (i / side) % side, layer = i / (side * side);
    scene.bodies[k].pose.p = Vec3((col - 0.5 * (side - 1)) * pitch,
                                  (row - 0.5 * (side - 1)) * pitch, lowest + layer * pitch);
  }
  const int layers = std::max(
      grid.layers, (static_cast<int>(scene.bodies.size()) + side * side - 1) / (side * side));
  scene.walls = boxWalls(0.5 * side * pitch, lowest + layers * pitch + pitch, grid.wallThickness);
}

/// A body's mesh and SSVs, shared by every body with the same (mesh source, size, maxSSVs,
/// method).
using SharedShape =
    std::pair<std::shared_ptr<const TriangleMesh>, std::shared_ptr<const std::vector<SSV>>>;

/// The shape of body `i` of `spec`: from `shared` when an earlier body has the same key, else
/// loaded, approximated (cached on disk) and added to `shared`.
Result<SharedShape> bodyShape(const SceneSpec& spec, std::size_t i, const SceneOptions& options,
                              std::map<std::string, SharedShape>& shared) {
  const BodySpec& b = spec.bodies[i];
  char sizeKey[64];
  std::snprintf(sizeKey, sizeof sizeKey, "|%.17g|%d", b.size, b.maxSSVs);
  const std::string key = b.mesh + sizeKey + "|" + b.method;
  if (b.method != "medial" && b.method != "medial_capsules" && b.method != "kmeans") {
    return Result<SharedShape>::failure(spec.name + ": body '" + b.name + "': unknown method '" +
                                        b.method + "' (medial, medial_capsules, kmeans)");
  }
  if (auto it = shared.find(key); it != shared.end()) return it->second;
  if (options.progress) {
    std::fprintf(stderr, "scenes: loading %s (%zu/%zu)\n", b.mesh.c_str(), i + 1,
                 spec.bodies.size());
  }
  Result<TriangleMesh> mesh = loadMesh(b, spec.folder, spec.name);
  if (!mesh.ok()) return Result<SharedShape>::failure(mesh.error());
  if (b.maxSSVs < 1) {
    return Result<SharedShape>::failure(spec.name + ": body '" + b.name + "' max_ssvs must be ≥ 1");
  }
  Result<std::vector<SSV>> ssvs = approximateCached(*mesh, b.method, b.maxSSVs, b.mesh, options);
  if (!ssvs.ok()) return Result<SharedShape>::failure(ssvs.error());
  SharedShape shape(std::make_shared<const TriangleMesh>(std::move(*mesh)),
                    std::make_shared<const std::vector<SSV>>(std::move(*ssvs)));
  shared.emplace(key, shape);
  return shape;
}

}  // namespace

Result<Scene> realizeScene(const SceneSpec& spec, const SceneOptions& options) {
  Scene scene;
  scene.name = spec.name;
  scene.cacheDir = options.cacheDir;
  scene.ground = spec.ground;
  scene.walls = spec.walls;
  scene.stack = spec.stack;
  for (const BodySpec& b : spec.bodies) {
    if (scene.method.find(b.method) == std::string::npos) {
      scene.method += (scene.method.empty() ? "" : "+") + b.method;
    }
  }
  if (spec.bodies.empty()) return Result<Scene>::failure(spec.name + ": scene has no bodies");
  std::map<std::string, SharedShape> shared;
  for (std::size_t i = 0; i < spec.bodies.size(); ++i) {
    const BodySpec& b = spec.bodies[i];
    Result<SharedShape> shape = bodyShape(spec, i, options, shared);
    if (!shape.ok()) return Result<Scene>::failure(shape.error());
    SceneBody body;
    body.name = b.name.empty() ? "body" + std::to_string(i) : b.name;
    body.mesh = shape->first;
    body.ssvs = shape->second;
    body.pose = b.pose;
    body.density = b.density;
    scene.bodies.push_back(std::move(body));
  }
  if (spec.stack) restack(scene.bodies);
  if (spec.pileGrid.side > 0) layOutPile(spec.pileGrid, scene);
  return scene;
}

Result<std::unique_ptr<sim::World>> buildWorld(const Scene& scene, const sim::WorldOptions& options,
                                               bool progress) {
  auto world = std::make_unique<sim::World>(options);
  if (scene.ground) world->addStaticPlane(Plane{Vec3::UnitZ(), 0.0});
  for (const WallSpec& w : scene.walls) world->addStaticBox(Box{w.halfExtents}, w.pose);
  // Hull mode: one (cached) decomposition per distinct mesh, in mesh coordinates.
  std::map<const TriangleMesh*, std::shared_ptr<const sim::ConvexHullSet>> hulls;
  // Meshes that are not closed and consistent: one solid's mass properties per distinct mesh.
  std::map<const TriangleMesh*, MassProperties> solids;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const SceneBody& b = scene.bodies[i];
    if (progress &&
        (options.mode == sim::CollisionMode::kHull || scene.bodies.size() < 20 || i % 10 == 0)) {
      std::fprintf(stderr, "simulate: adding body %zu/%zu (%s)\n", i + 1, scene.bodies.size(),
                   b.name.c_str());
    }
    sim::BodyDesc d;
    d.mesh = *b.mesh;
    d.ssvs = *b.ssvs;
    d.density = b.density;
    d.pose = b.pose;
    if (!approx::isClosedConsistent(*b.mesh)) {
      auto it = solids.find(b.mesh.get());
      if (it == solids.end())
        it = solids.emplace(b.mesh.get(), approx::solidMassProperties(*b.mesh, *b.ssvs).mass).first;
      d.unitMass = it->second;
    }
    if (options.mode == sim::CollisionMode::kHull) {
      auto it = hulls.find(b.mesh.get());
      if (it == hulls.end()) {
        Result<HullCacheResult> h =
            decomposeHullsCached(*b.mesh, options.hull, scene.cacheDir, b.name, progress);
        if (!h.ok()) {
          return Result<std::unique_ptr<sim::World>>::failure(scene.name + ": body '" + b.name +
                                                              "': " + h.error());
        }
        it = hulls.emplace(b.mesh.get(), h->hulls).first;
      }
      d.hulls = it->second;
    }
    Result<int> id = world->addBody(d);
    if (!id.ok()) {
      return Result<std::unique_ptr<sim::World>>::failure(scene.name + ": body '" + b.name +
                                                          "': " + id.error());
    }
  }
  return world;
}

double topHeight(const sim::World& world) {
  double top = -INFINITY;
  for (int i = 0; i < world.bodyCount(); ++i) top = std::max(top, world.centerOfMass(i).z());
  return top;
}

double maxTiltDeg(const sim::World& world) {
  double worst = 0.0;
  for (int i = 0; i < world.bodyCount(); ++i) {
    const Vec3 axis = world.bodyPose(i).R.col(2);
    const double c = std::clamp(axis.z(), -1.0, 1.0);
    worst = std::max(worst, std::acos(c) * 180.0 / M_PI);
  }
  return worst;
}

}  // namespace ssv::scenes
