// MJCF (MuJoCo XML) export; layout in mjcf_export.h. Written by hand as text: the toolkit does
// not link MuJoCo. Mass properties: ssv::meshMassProperties (the same as ssv simulate's bodies).
#include "ssv/io/mjcf_export.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "ssv/approx/solid_mass.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/io/atomic_file.h"
#include "ssv/io/mesh_io.h"

namespace ssv::io {

namespace {

constexpr double kMjcfMinSize = 1e-9;     // m: smallest radius / half size written
constexpr double kMjcfMinLength = 1e-12;  // m: shorter cores are treated as points

std::string xmlNum(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", d == 0.0 ? 0.0 : d);  // no "-0"
  return buf;
}

std::string xmlVec(const Vec3& v) {
  return xmlNum(v.x()) + " " + xmlNum(v.y()) + " " + xmlNum(v.z());
}

std::string xmlQuat(Quat q) {
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;  // canonical sign: deterministic output
  return xmlNum(q.w()) + " " + xmlNum(q.x()) + " " + xmlNum(q.y()) + " " + xmlNum(q.z());
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

MjcfGeom sphereGeom(const Vec3& c, double r) {
  MjcfGeom g;
  g.type = MjcfGeom::Type::kSphere;
  g.pos = c;
  g.size = Vec3(r, 0, 0);
  return g;
}

MjcfGeom capsuleGeom(const Vec3& a, const Vec3& b, double r) {
  if ((b - a).norm() <= kMjcfMinLength) return sphereGeom(0.5 * (a + b), r);
  MjcfGeom g;
  g.type = MjcfGeom::Type::kCapsule;
  g.from = a, g.to = b;
  g.size = Vec3(r, 0, 0);
  g.pos = 0.5 * (a + b);
  return g;
}

std::string mjcfGeomXml(const MjcfGeom& g, const std::string& name) {
  std::string s = "      <geom name=\"" + xmlEscape(name) + "\" ";
  switch (g.type) {
    case MjcfGeom::Type::kSphere:
      s += "type=\"sphere\" pos=\"" + xmlVec(g.pos) + "\" size=\"" + xmlNum(g.size.x()) + "\"";
      break;
    case MjcfGeom::Type::kCapsule:
      s += "type=\"capsule\" fromto=\"" + xmlVec(g.from) + " " + xmlVec(g.to) + "\" size=\"" +
           xmlNum(g.size.x()) + "\"";
      break;
    case MjcfGeom::Type::kBox:
      s += "type=\"box\" pos=\"" + xmlVec(g.pos) + "\" quat=\"" + xmlQuat(g.quat) + "\" size=\"" +
           xmlVec(g.size) + "\"";
      break;
  }
  return s + "/>\n";
}

/// Unique body names: "" → body<i>, a repeated name gets "_<i>".
std::vector<std::string> mjcfBodyNames(const std::vector<MjcfBody>& bodies) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (size_t i = 0; i < bodies.size(); ++i) {
    std::string n = bodies[i].name;
    if (n.empty())
      n = std::string("body").append(
          std::to_string(i));  // (GCC 12's -Wrestrict misfires on "lit" + string)
    if (!seen.insert(n).second) n.append("_").append(std::to_string(i));
    seen.insert(n);
    names.push_back(n);
  }
  return names;
}

/// The <inertial> of a body from its closed mesh, or an error message.
Result<std::string> mjcfInertialXml(const MjcfBody& b, const std::string& name) {
  if (!(b.density > 0) || !std::isfinite(b.density)) {
    return Result<std::string>::failure("body '" + name + "': density must be > 0");
  }
  if (!b.mesh || b.mesh->numTriangles() == 0) {
    return Result<std::string>::failure("body '" + name + "' has no mesh for its mass");
  }
  const MassProperties mp = approx::solidMassProperties(*b.mesh, b.ssvs).mass;
  if (!(mp.volume > 0) || !mp.inertia.allFinite() || !mp.centroid.allFinite()) {
    return Result<std::string>::failure("body '" + name + "': mesh volume is " + xmlNum(mp.volume) +
                                        " (mesh is open or inward-facing)");
  }
  // The principal frame (as ssv simulate's bodies): MuJoCo 2.2 diagonalises a fullinertia itself
  // with an iterative Jacobi method good to ~1e-7 only, diaginertia + quat are kept exactly.
  const PrincipalInertia pi = principalInertia(b.density * mp.inertia);
  return "      <inertial pos=\"" + xmlVec(mp.centroid) + "\" quat=\"" + xmlQuat(Quat(pi.axes)) +
         "\" mass=\"" + xmlNum(b.density * mp.volume) + "\" diaginertia=\"" + xmlVec(pi.moments) +
         "\"/>\n";
}

bool mjcfFiniteSsv(const SSV& s) {
  return std::visit(
      [](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, PointSSV>)
          return v.center.allFinite() && std::isfinite(v.radius);
        if constexpr (std::is_same_v<T, LineSSV>)
          return v.a.allFinite() && v.b.allFinite() && std::isfinite(v.radius);
        if constexpr (std::is_same_v<T, RectSSV>) {
          return v.origin.allFinite() && v.edge0.allFinite() && v.edge1.allFinite() &&
                 std::isfinite(v.radius);
        }
      },
      s);
}

/// The <worldbody> static part and the <option>/<size>/<default> header.
std::string mjcfHeaderXml(const MjcfModel& model, const std::vector<std::string>& meshFiles) {
  std::string s = "<mujoco model=\"" + xmlEscape(model.name) + "\">\n";
  s += "  <!-- written by ssv-toolkit: SSVs as sphere / capsule / box+capsules, mass from the "
       "render mesh -->\n";
  s += "  <compiler angle=\"radian\" convexhull=\"false\"/>\n";
  if (model.timestep > 0) s += "  <option timestep=\"" + xmlNum(model.timestep) + "\"/>\n";
  if (model.nconmax > 0 || model.njmax > 0) {
    s += "  <size";
    if (model.nconmax > 0) s += " nconmax=\"" + std::to_string(model.nconmax) + "\"";
    if (model.njmax > 0) s += " njmax=\"" + std::to_string(model.njmax) + "\"";
    s += "/>\n";
  }
  if (model.friction > 0) {
    s += "  <default>\n    <geom friction=\"" + xmlNum(model.friction) +
         " 0.005 0.0001\"/>\n  </default>\n";
  }
  if (!meshFiles.empty()) {
    s += "  <asset>\n";
    for (size_t k = 0; k < meshFiles.size(); ++k) {
      s += "    <mesh name=\"mesh" + std::to_string(k) + "\" file=\"" + xmlEscape(meshFiles[k]) +
           "\"/>\n";
    }
    s += "  </asset>\n";
  }
  s += "  <worldbody>\n";
  if (model.ground) s += "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\"/>\n";
  for (size_t w = 0; w < model.walls.size(); ++w) {
    const MjcfBox& b = model.walls[w];
    s += "    <geom name=\"wall" + std::to_string(w) + "\" type=\"box\" pos=\"" + xmlVec(b.pose.p) +
         "\" quat=\"" + xmlQuat(Quat(b.pose.R)) + "\" size=\"" + xmlVec(b.halfExtents) + "\"/>\n";
  }
  return s;
}

}  // namespace

std::vector<MjcfGeom> mjcfGeoms(const SSV& ssv) {
  const double r = std::max(kMjcfMinSize, radiusOf(ssv));
  switch (kindOf(ssv)) {
    case SSVKind::kPoint:
      return {sphereGeom(std::get<PointSSV>(ssv).center, r)};
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(ssv);
      return {capsuleGeom(l.a, l.b, r)};
    }
    case SSVKind::kRect:
      break;
  }
  const auto& rc = std::get<RectSSV>(ssv);
  const double a = rc.edge0.norm(), b = rc.edge1.norm();
  if (a <= kMjcfMinLength || b <= kMjcfMinLength) {  // a segment or a point swept by the sphere
    return {capsuleGeom(rc.origin, rc.origin + rc.edge0 + rc.edge1, r)};
  }
  MjcfGeom box;
  box.type = MjcfGeom::Type::kBox;
  box.pos = rc.center();
  const Vec3 X = rc.edge0 / a;
  Vec3 Y = rc.edge1 - rc.edge1.dot(X) * X;  // exact perpendicularity for a proper rotation
  Y.normalize();
  Mat3 R;
  R.col(0) = X, R.col(1) = Y, R.col(2) = X.cross(Y);
  box.quat = Quat(R);
  box.size = Vec3(0.5 * a, 0.5 * b, r);
  std::vector<MjcfGeom> out{box};
  const auto c = rc.corners();
  for (int e = 0; e < 4; ++e)
    out.push_back(capsuleGeom(c[static_cast<size_t>(e)], c[static_cast<size_t>((e + 1) % 4)], r));
  return out;
}

Result<MjcfResult> writeMjcf(const std::string& path, const MjcfModel& model) {
  using R = Result<MjcfResult>;
  auto fail = [&](const std::string& msg) { return R::failure(path + ": " + msg); };
  if (!std::isfinite(model.timestep) || model.timestep < 0) return fail("timestep must be >= 0");
  const std::filesystem::path xml(path);
  const std::vector<std::string> names = mjcfBodyNames(model.bodies);
  MjcfResult result;
  result.xmlPath = path;
  // 1. Distinct render meshes (by address: a scene shares one mesh between its copies).
  std::map<const TriangleMesh*, int> meshIndex;
  std::vector<const TriangleMesh*> meshes;
  for (const MjcfBody& b : model.bodies) {
    if (!b.mesh || b.mesh->numTriangles() == 0 || meshIndex.count(b.mesh)) continue;
    if (b.mesh->numTriangles() > kMjcfMaxStlTriangles) {
      result.warnings.push_back("render mesh of " + std::to_string(b.mesh->numTriangles()) +
                                " triangles left out (MuJoCo's STL reader takes at most " +
                                std::to_string(kMjcfMaxStlTriangles) + ")");
      meshIndex[b.mesh] = -1;
      continue;
    }
    meshIndex[b.mesh] = static_cast<int>(meshes.size());
    meshes.push_back(b.mesh);
  }
  std::vector<std::string> meshFiles;
  for (size_t k = 0; k < meshes.size(); ++k) {
    meshFiles.push_back(xml.stem().string() + (meshes.size() == 1 ? "" : "." + std::to_string(k)) +
                        ".stl");
  }
  // 2. The XML text (all checks before any file is written).
  std::string s = mjcfHeaderXml(model, meshFiles);
  for (size_t i = 0; i < model.bodies.size(); ++i) {
    const MjcfBody& b = model.bodies[i];
    const std::string& name = names[i];
    if (!b.pose.p.allFinite() || !b.pose.R.allFinite())
      return fail("body '" + name + "' has a non-finite pose");
    Result<std::string> inertial = mjcfInertialXml(b, name);
    if (!inertial.ok()) return fail(inertial.error());
    s += "    <body name=\"" + xmlEscape(name) + "\" pos=\"" + xmlVec(b.pose.p) + "\" quat=\"" +
         xmlQuat(Quat(b.pose.R)) + "\">\n";
    if (model.freeJoints) s += "      <freejoint name=\"" + xmlEscape(name) + ".free\"/>\n";
    s += *inertial;
    for (size_t k = 0; k < b.ssvs.size(); ++k) {
      if (!mjcfFiniteSsv(b.ssvs[k]))
        return fail("body '" + name + "' ssv " + std::to_string(k) + " is not finite");
      const std::vector<MjcfGeom> geoms = mjcfGeoms(b.ssvs[k]);
      const std::string base = name + ".ssv" + std::to_string(k);
      for (size_t g = 0; g < geoms.size(); ++g) {
        s += mjcfGeomXml(
            geoms[g],
            geoms.size() == 1 ? base : base + (g == 0 ? ".box" : ".edge" + std::to_string(g - 1)));
      }
    }
    const auto it = meshIndex.find(b.mesh);
    if (it != meshIndex.end() && it->second >= 0) {
      s += "      <geom name=\"" + xmlEscape(name) + ".render\" type=\"mesh\" mesh=\"mesh" +
           std::to_string(it->second) +
           "\" contype=\"0\" conaffinity=\"0\" group=\"1\" "
           "rgba=\"0.8 0.8 0.8 1\"/>\n";
    }
    s += "    </body>\n";
  }
  s += "  </worldbody>\n</mujoco>\n";
  // 3. Meshes first, the XML last (its presence means the set is complete).
  const std::filesystem::path folder = xml.parent_path();
  for (size_t k = 0; k < meshes.size(); ++k) {
    const std::string mp = (folder / meshFiles[k]).string();
    if (Status st = writeMesh(mp, *meshes[k]); !st.ok()) {
      for (const std::string& done : result.meshPaths) std::remove(done.c_str());
      return fail(st.error());
    }
    result.meshPaths.push_back(mp);
  }
  if (Status st = writeFileAtomic(path, s); !st.ok()) {
    for (const std::string& done : result.meshPaths) std::remove(done.c_str());
    return R::failure(st.error());
  }
  return result;
}

}  // namespace ssv::io
