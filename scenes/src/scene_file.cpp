// Scene files (JSON). Format:
//   {
//     "name": "my_scene",                 // optional, default: file stem
//     "ground": true,                     // optional: static half-space z <= 0
//     "stack": false,                     // optional: report stack metrics, re-stack bodies
//     "walls": [ {"half_extents": [hx, hy, hz], "position": [x, y, z],
//                 "rotation": [qx, qy, qz, qw]} ],            // optional; rotation optional
//     "bodies": [ {"name": "b0",                               // optional
//                  "mesh": "torus" | "path/to/mesh.off",       // relative: to the scene file
//                  "size": 1.0,            // optional: longest bbox edge in m (default: as is)
//                  "position": [x, y, z], "rotation": [qx, qy, qz, qw],  // optional
//                  "density": 1000,        // optional, kg/m^3
//                  "max_ssvs": 8,          // optional
//                  "method": "medial"} ]   // optional: medial | medial_capsules | kmeans
//   }
// Units: metres, Z up; rotation is a unit quaternion (x, y, z, w) applied to the centred mesh.
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

#include "ssv/io/atomic_file.h"
#include "ssv/io/json_int.h"
#include "ssv/scenes/scene.h"

namespace ssv::scenes {

namespace {

using nlohmann::json;

/// Most SSVs per body a scene file may ask for (the limit of `ssv approximate --max-ssvs`).
constexpr int kMaxSceneSSVs = 100000;

bool readVec(const json& j, int n, double* out) {
  if (!j.is_array() || static_cast<int>(j.size()) != n) return false;
  for (int i = 0; i < n; ++i) {
    if (!j[static_cast<std::size_t>(i)].is_number()) return false;
    out[i] = j[static_cast<std::size_t>(i)].get<double>();
    if (!std::isfinite(out[i])) return false;
  }
  return true;
}

/// Reads optional "position"/"rotation" of `j` into `pose`; returns "" or the problem.
std::string readPose(const json& j, Transform* pose) {
  if (j.contains("position")) {
    double p[3];
    if (!readVec(j["position"], 3, p)) return "'position' must be 3 finite numbers";
    pose->p = Vec3(p[0], p[1], p[2]);
  }
  if (j.contains("rotation")) {
    double q[4];
    if (!readVec(j["rotation"], 4, q)) return "'rotation' must be 4 finite numbers (x, y, z, w)";
    Quat quat(q[3], q[0], q[1], q[2]);
    if (quat.norm() < 1e-9) return "'rotation' is a zero quaternion";
    pose->R = quat.normalized().toRotationMatrix();
  }
  return "";
}

}  // namespace

Result<SceneSpec> readSceneFile(const std::string& path) {
  Result<std::string> text = io::readFile(path);
  if (!text.ok()) return Result<SceneSpec>::failure(text.error());
  json j = json::parse(*text, nullptr, false);
  auto fail = [&](const std::string& what) {
    return Result<SceneSpec>::failure(path + ": " + what);
  };
  if (j.is_discarded()) return fail("not valid JSON");
  if (!j.is_object()) return fail("top level must be an object");
  SceneSpec s;
  s.name = std::filesystem::path(path).stem().string();
  s.folder = std::filesystem::path(path).parent_path().string();
  if (s.folder.empty()) s.folder = ".";  // "" means a built-in scene (no folder restriction)
  try {
    if (j.contains("name")) s.name = j.at("name").get<std::string>();
    if (j.contains("ground")) s.ground = j.at("ground").get<bool>();
    if (j.contains("stack")) s.stack = j.at("stack").get<bool>();
    if (j.contains("walls")) {
      if (!j["walls"].is_array()) return fail("'walls' must be an array");
      for (std::size_t i = 0; i < j["walls"].size(); ++i) {
        const json& w = j["walls"][i];
        const std::string where = "walls[" + std::to_string(i) + "]: ";
        if (!w.is_object()) return fail(where + "must be an object");
        WallSpec ws;
        double h[3];
        if (!w.contains("half_extents") || !readVec(w["half_extents"], 3, h) || h[0] <= 0 ||
            h[1] <= 0 || h[2] <= 0) {
          return fail(where + "'half_extents' must be 3 positive numbers");
        }
        ws.halfExtents = Vec3(h[0], h[1], h[2]);
        const std::string e = readPose(w, &ws.pose);
        if (!e.empty()) return fail(where + e);
        s.walls.push_back(ws);
      }
    }
    if (!j.contains("bodies") || !j["bodies"].is_array() || j["bodies"].empty()) {
      return fail("'bodies' must be a non-empty array");
    }
    for (std::size_t i = 0; i < j["bodies"].size(); ++i) {
      const json& b = j["bodies"][i];
      const std::string where = "bodies[" + std::to_string(i) + "]: ";
      if (!b.is_object()) return fail(where + "must be an object");
      BodySpec bs;
      bs.name = b.value("name", "body" + std::to_string(i));
      if (!b.contains("mesh") || !b["mesh"].is_string() || b["mesh"].get<std::string>().empty()) {
        return fail(where + "'mesh' must be \"torus\" or a mesh file path");
      }
      bs.mesh = b["mesh"].get<std::string>();
      if (b.contains("size")) {
        bs.size = b["size"].get<double>();
        if (!(bs.size > 0) || !std::isfinite(bs.size)) return fail(where + "'size' must be > 0");
      }
      if (b.contains("density")) {
        bs.density = b["density"].get<double>();
        if (!(bs.density > 0) || !std::isfinite(bs.density)) {
          return fail(where + "'density' must be > 0");
        }
      }
      if (b.contains("max_ssvs")) {
        if (!io::jsonIntInRange(b["max_ssvs"], 1, kMaxSceneSSVs, &bs.maxSSVs)) {
          return fail(where + "'max_ssvs' must be an integer from 1 to " +
                      std::to_string(kMaxSceneSSVs));
        }
      }
      if (b.contains("method")) {
        bs.method = b["method"].get<std::string>();
        if (bs.method != "medial" && bs.method != "medial_capsules" && bs.method != "kmeans") {
          return fail(where + "'method' must be medial, medial_capsules or kmeans");
        }
      }
      const std::string e = readPose(b, &bs.pose);
      if (!e.empty()) return fail(where + e);
      s.bodies.push_back(bs);
    }
  } catch (const json::exception& e) {
    return fail(std::string("wrong value type (") + e.what() + ")");
  }
  return s;
}

}  // namespace ssv::scenes
