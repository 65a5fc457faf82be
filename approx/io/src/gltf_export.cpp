// glTF 2.0 binary (.glb) export of bodies (render mesh + SSV colliders) with tinygltf.
//
// Layout per body:
//   node "<name>"            mesh = render mesh (POSITION, NORMAL, indices),
//                            KHR_physics_rigid_bodies.motion ({"mass"} when given, else
//                            {"isKinematic": false}), children:
//   node "<name>.ssv<i>"     one per SSV, translation/rotation place the shape:
//     PSS -> KHR_implicit_shapes sphere {radius}
//     LSS -> KHR_implicit_shapes capsule {height = segment length, radiusTop = radiusBottom = r}
//            on the node's local Y axis (the node's rotation maps +Y to b - a)
//     RSS -> collider geometry {"node": <hull node>, "convexHull": true} whose hull node (a child
//            with identity transform, hidden with KHR_node_visibility) holds a coarse rounded-
//            slab mesh of the RSS: engines without the vendor extension collide with its convex
//            hull. The same geometry object carries the vendor extension
//              "SSV_rect_swept_sphere": {"sizeX": |p1 - p0|, "sizeZ": |p2 - p0|, "radius": r}
//            = the rectangle of those sizes centred at the node origin in its local XZ plane
//            (normal +Y, like KHR_implicit_shapes' plane), swept by a sphere of radius r.
//     The collider is {"geometry": {"shape": index}} for spheres and capsules.
// Coordinates: glTF is Y-up in metres; positions are multiplied by unitScale and, when zUp,
// rotated by -90 degrees about X ((x, y, z) -> (x, z, -y)).
// Radii below kMinRadius metres are raised to it (KHR_implicit_shapes forbids zero radii; a
// perfectly flat region gives r = 0).
#include "ssv/io/gltf_export.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "ssv/approx/solid_mass.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/geometry/mesh_primitives.h"
#include "ssv/geometry/ssv_mesh.h"
#include "ssv/io/atomic_file.h"

namespace ssv::io {

namespace {

constexpr double kMinRadius = 1e-6;  // m
constexpr double kMinLength = 1e-9;  // m: shorter cores are treated as points
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

using tinygltf::Value;

Value num(double d) { return Value(d); }
Value integer(int i) { return Value(i); }
Value obj(std::initializer_list<std::pair<const std::string, Value>> kv) {
  return Value(Value::Object(kv));
}

std::vector<double> quatXYZW(const Mat3& R) {
  Quat q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;  // canonical sign: deterministic output
  return {q.x(), q.y(), q.z(), q.w()};
}

/// Rotation whose second column (local +Y) is `dir` (unit).
Mat3 frameWithY(const Vec3& dir) {
  return Quat::FromTwoVectors(Vec3::UnitY(), dir).toRotationMatrix();
}

}  // namespace

namespace {

/// The convex-hull fallback mesh of an RSS in its collider node's frame: the rectangle
/// sizeX × sizeZ centred at the origin in the XZ plane (normal +Y) swept by `radius`; closed,
/// outward-oriented, vertices on the RSS surface, 8 + 4·5·4 vertices.
TriangleMesh slabHullMesh(double sizeX, double sizeZ, double radius) {
  const RectSSV inNodeFrame{Vec3(-0.5 * sizeX, 0.0, 0.5 * sizeZ), Vec3(sizeX, 0.0, 0.0),
                            Vec3(0.0, 0.0, -sizeZ), radius};
  return meshSSVSurface(inNodeFrame, {SSVMeshLayout::kConvexHull, 12, 3}).mesh;
}

class GlbBuilder {
 public:
  GlbBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "ssv-toolkit";
    model_.buffers.emplace_back();
    model_.scenes.emplace_back();
    model_.defaultScene = 0;
  }

  /// Adds a mesh with one TRIANGLES primitive; returns its index.
  int addMesh(const std::string& name, const std::vector<Vec3>& positions,
              const std::vector<std::array<int, 3>>& triangles, bool withNormals) {
    std::vector<float> pos;
    pos.reserve(positions.size() * 3);
    std::vector<double> mn(3, std::numeric_limits<double>::infinity()), mx(3, -std::numeric_limits<double>::infinity());
    for (const Vec3& p : positions) {
      for (int k = 0; k < 3; ++k) {
        const float f = static_cast<float>(p[k]);
        pos.push_back(f);
        mn[static_cast<size_t>(k)] = std::min(mn[static_cast<size_t>(k)], static_cast<double>(f));
        mx[static_cast<size_t>(k)] = std::max(mx[static_cast<size_t>(k)], static_cast<double>(f));
      }
    }
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = addAccessor(addView(pos.data(), pos.size() * 4, kArrayBuffer),
                                              TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                              positions.size(), mn, mx);
    if (withNormals) {
      std::vector<Vec3> n(positions.size(), Vec3::Zero());
      for (const auto& t : triangles) {
        const Vec3 a = positions[static_cast<size_t>(t[0])];
        const Vec3 fn = (positions[static_cast<size_t>(t[1])] - a).cross(positions[static_cast<size_t>(t[2])] - a);
        for (int c : t) n[static_cast<size_t>(c)] += fn;  // area-weighted
      }
      std::vector<float> nf;
      nf.reserve(n.size() * 3);
      for (Vec3 v : n) {
        const double len = v.norm();
        v = len > 0 && std::isfinite(len) ? Vec3(v / len) : Vec3::UnitY();
        Eigen::Vector3f f = v.cast<float>();
        f.normalize();
        for (int k = 0; k < 3; ++k) nf.push_back(f[k]);
      }
      prim.attributes["NORMAL"] = addAccessor(addView(nf.data(), nf.size() * 4, kArrayBuffer),
                                              TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                              n.size(), {}, {});
    }
    if (positions.size() <= 65535) {
      std::vector<std::uint16_t> idx;
      for (const auto& t : triangles) {
        for (int c : t) idx.push_back(static_cast<std::uint16_t>(c));
      }
      prim.indices = addAccessor(addView(idx.data(), idx.size() * 2, kElementArrayBuffer),
                                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR,
                                 idx.size(), {}, {});
    } else {
      std::vector<std::uint32_t> idx;
      for (const auto& t : triangles) {
        for (int c : t) idx.push_back(static_cast<std::uint32_t>(c));
      }
      prim.indices = addAccessor(addView(idx.data(), idx.size() * 4, kElementArrayBuffer),
                                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                 idx.size(), {}, {});
    }
    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(std::move(prim));
    model_.meshes.push_back(std::move(mesh));
    return static_cast<int>(model_.meshes.size()) - 1;
  }

  int addNode(tinygltf::Node node) {
    model_.nodes.push_back(std::move(node));
    return static_cast<int>(model_.nodes.size()) - 1;
  }
  tinygltf::Node& node(int i) { return model_.nodes[static_cast<size_t>(i)]; }
  void addRoot(int node) { model_.scenes[0].nodes.push_back(node); }
  int addShape(Value shape) {
    shapes_.push_back(std::move(shape));
    return static_cast<int>(shapes_.size()) - 1;
  }
  void use(const std::string& ext) {
    for (const auto& e : model_.extensionsUsed) {
      if (e == ext) return;
    }
    model_.extensionsUsed.push_back(ext);
  }

  Result<std::string> serialize() {
    if (!shapes_.empty()) {
      model_.extensions["KHR_implicit_shapes"] = obj({{"shapes", Value(shapes_)}});
    }
    if (model_.buffers[0].data.empty()) model_.buffers.clear();
    tinygltf::TinyGLTF writer;
    std::ostringstream os;
    if (!writer.WriteGltfSceneToStream(&model_, os, false, true)) {
      return Result<std::string>::failure("tinygltf could not serialize the model");
    }
    return os.str();
  }

 private:
  int addView(const void* data, size_t bytes, int target) {
    auto& buf = model_.buffers[0].data;
    while (buf.size() % 4) buf.push_back(0);
    tinygltf::BufferView bv;
    bv.buffer = 0;
    bv.byteOffset = buf.size();
    bv.byteLength = bytes;
    bv.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    while (buf.size() % 4) buf.push_back(0);
    model_.bufferViews.push_back(bv);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }
  int addAccessor(int view, int componentType, int type, size_t count, std::vector<double> mn,
                  std::vector<double> mx) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.byteOffset = 0;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    a.minValues = std::move(mn);
    a.maxValues = std::move(mx);
    model_.accessors.push_back(std::move(a));
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  tinygltf::Model model_;
  Value::Array shapes_;
};

Value numbers(const Vec3& v) { return Value(Value::Array{num(v.x()), num(v.y()), num(v.z())}); }

/// KHR_physics_rigid_bodies motion of a body: mass properties of its closed mesh at `density`
/// (mapped by `up`·scale into the glTF frame), or an explicit mass, or {"isKinematic": false}.
Result<Value> motionOf(const GltfBody& body, double mass, const Mat3& up, double scale) {
  Value::Object motion;
  if (body.density > 0 && body.mesh && body.mesh->numTriangles() > 0) {
    const MassProperties mp = approx::solidMassProperties(*body.mesh, body.ssvs).mass;
    if (!(mp.volume > 0)) {
      return Result<Value>::failure("body '" + body.name + "': mesh volume is " + std::to_string(mp.volume) +
                                    " (mesh is open or inward-facing)");
    }
    const double s3 = scale * scale * scale;
    const PrincipalInertia pi = principalInertia(body.density * s3 * scale * scale * (up * mp.inertia * up.transpose()));
    motion["mass"] = num(body.density * s3 * mp.volume);
    motion["centerOfMass"] = numbers(up * (scale * mp.centroid));
    motion["inertiaDiagonal"] = numbers(pi.moments);
    const std::vector<double> q = quatXYZW(pi.axes);
    motion["inertiaOrientation"] = Value(Value::Array{num(q[0]), num(q[1]), num(q[2]), num(q[3])});
  } else if (mass > 0) {
    motion["mass"] = num(mass);
  } else {
    // tinygltf writes an empty object as null, so "no mass" is the explicit default
    // {"isKinematic": false} (a dynamic body whose mass the engine computes).
    motion["isKinematic"] = Value(false);
  }
  return Value(motion);
}

Value colliderWithShape(int shape) {
  return obj({{"collider", obj({{"geometry", obj({{"shape", integer(shape)}})}})}});
}

/// The file's frame: p ↦ up · (scale · p).
struct OutputFrame {
  Mat3 up = Mat3::Identity();
  double scale = 1.0;
  Vec3 map(const Vec3& p) const { return up * (scale * p); }
};

/// How one SSV becomes a glTF collider: a sphere, a capsule along the node's Y, or a rounded
/// slab (sizeX × sizeZ in the node's XZ plane) given as the convex hull of slabHullMesh.
struct ColliderPlacement {
  enum Shape { kSphere, kCapsule, kSlab } shape = kSphere;
  Vec3 center = Vec3::Zero();  ///< output frame
  Mat3 R = Mat3::Identity();   ///< the node's rotation
  double height = 0, sizeX = 0, sizeZ = 0;
};

ColliderPlacement placeCollider(const SSV& ssv, const OutputFrame& frame) {
  const Mat3& up = frame.up;
  const double s = frame.scale;
  auto map = [&](const Vec3& p) { return frame.map(p); };
  ColliderPlacement pl;
  Vec3& center = pl.center;
  Mat3& R = pl.R;
  double& height = pl.height;
  double& sizeX = pl.sizeX;
  double& sizeZ = pl.sizeZ;
  auto& shape = pl.shape;
  using enum ColliderPlacement::Shape;
  switch (kindOf(ssv)) {
    case SSVKind::kPoint:
      center = map(std::get<PointSSV>(ssv).center);
      break;
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(ssv);
      const Vec3 a = map(l.a), bb = map(l.b);
      center = 0.5 * (a + bb);
      height = (bb - a).norm();
      if (height > kMinLength) {
        shape = kCapsule;
        R = frameWithY((bb - a) / height);
      }
      break;
    }
    case SSVKind::kRect: {
      const auto& rc = std::get<RectSSV>(ssv);
      const Vec3 o = map(rc.origin), e0 = up * (s * rc.edge0), e1 = up * (s * rc.edge1);
      center = o + 0.5 * (e0 + e1);
      sizeX = e0.norm(), sizeZ = e1.norm();
      if (sizeX > kMinLength && sizeZ > kMinLength) {
        shape = kSlab;
        const Vec3 X = e0 / sizeX;
        Vec3 Z = e1 - e1.dot(X) * X;  // exact perpendicularity for a proper rotation
        Z.normalize();
        R.col(0) = X;
        R.col(1) = Z.cross(X);
        R.col(2) = Z;
      } else if (std::max(sizeX, sizeZ) > kMinLength) {
        shape = kCapsule;  // a rectangle with one vanishing edge is a capsule
        const Vec3 d = sizeX > sizeZ ? Vec3(e0 / sizeX) : Vec3(e1 / sizeZ);
        height = std::max(sizeX, sizeZ);
        R = frameWithY(d);
      }
      break;
    }
  }
  return pl;
}

/// Adds collider node `cn` (translation and rotation set) of SSV radius `r` (output units)
/// under body node `bodyIndex`.
void addCollider(GlbBuilder& glb, int bodyIndex, tinygltf::Node cn, const std::string& cname,
                 const ColliderPlacement& pl, double r) {
  const double height = pl.height, sizeX = pl.sizeX, sizeZ = pl.sizeZ;
  using enum ColliderPlacement::Shape;
  const auto shape = pl.shape;
  if (shape == kSphere) {
    const int sh = glb.addShape(
        obj({{"type", Value(std::string("sphere"))}, {"sphere", obj({{"radius", num(r)}})}}));
    cn.extensions["KHR_physics_rigid_bodies"] = colliderWithShape(sh);
    const int colliderIndex = glb.addNode(cn);  // (adding a node invalidates references)
    glb.node(bodyIndex).children.push_back(colliderIndex);
  } else if (shape == kCapsule) {
    const int sh = glb.addShape(
        obj({{"type", Value(std::string("capsule"))},
             {"capsule",
              obj({{"height", num(height)}, {"radiusTop", num(r)}, {"radiusBottom", num(r)}})}}));
    cn.extensions["KHR_physics_rigid_bodies"] = colliderWithShape(sh);
    const int colliderIndex = glb.addNode(cn);  // (adding a node invalidates references)
    glb.node(bodyIndex).children.push_back(colliderIndex);
  } else {
    glb.use("SSV_rect_swept_sphere");
    glb.use("KHR_node_visibility");
    const TriangleMesh hull = slabHullMesh(sizeX, sizeZ, r);
    tinygltf::Node hn;
    hn.name = cname + ".hull";
    hn.mesh = glb.addMesh(cname + ".hull", hull.vertices, hull.triangles, false);
    hn.extensions["KHR_node_visibility"] = obj({{"visible", Value(false)}});
    const int colliderIndex = glb.addNode(cn);
    glb.node(bodyIndex).children.push_back(colliderIndex);
    const int hullIndex = glb.addNode(hn);
    glb.node(colliderIndex).children.push_back(hullIndex);
    Value geometry =
        obj({{"node", integer(hullIndex)},
             {"convexHull", Value(true)},
             {"extensions",
              obj({{"SSV_rect_swept_sphere",
                    obj({{"sizeX", num(sizeX)}, {"sizeZ", num(sizeZ)}, {"radius", num(r)}})}})}});
    glb.node(colliderIndex).extensions["KHR_physics_rigid_bodies"] =
        obj({{"collider", obj({{"geometry", geometry}})}});
  }
}

/// Adds body `b` (its render mesh, motion and one collider per SSV) as a root node.
Status addBody(GlbBuilder& glb, const GltfBody& body, std::size_t b, const OutputFrame& frame,
               double mass) {
  auto fail = [](const std::string& msg) { return Status::failure(msg); };
  const double s = frame.scale;
  const std::string name = body.name.empty() ? "body" + std::to_string(b) : body.name;
  tinygltf::Node bodyNode;
  bodyNode.name = name;
  if (body.mesh && body.mesh->numTriangles() > 0) {
    const TriangleMesh& m = *body.mesh;
    std::vector<Vec3> pos;
    pos.reserve(m.vertices.size());
    for (size_t i = 0; i < m.vertices.size(); ++i) {
      pos.push_back(frame.map(m.vertices[i]));
      if (!pos.back().allFinite())
        return fail("body '" + name + "' vertex " + std::to_string(i) + " is not finite");
    }
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      for (int c : m.triangles[t]) {
        if (c < 0 || c >= m.numVertices()) {
          return fail("body '" + name + "' triangle " + std::to_string(t) +
                      " has an out-of-range vertex index");
        }
      }
    }
    bodyNode.mesh = glb.addMesh(name, pos, m.triangles, true);
  }
  if (!std::isfinite(body.density) || body.density < 0)
    return fail("body '" + name + "': density must be >= 0");
  Result<Value> motion = motionOf(body, mass, frame.up, s);
  if (!motion.ok()) return fail(motion.error());
  bodyNode.extensions["KHR_physics_rigid_bodies"] = obj({{"motion", *motion}});
  const int bodyIndex = glb.addNode(bodyNode);
  glb.addRoot(bodyIndex);
  for (size_t i = 0; i < body.ssvs.size(); ++i) {
    const SSV& ssv = body.ssvs[i];
    const std::string cname = name + ".ssv" + std::to_string(i);
    const double r = std::max(kMinRadius, s * radiusOf(ssv));
    if (!std::isfinite(r))
      return fail("body '" + name + "' ssv " + std::to_string(i) + " has a non-finite radius");
    tinygltf::Node cn;
    cn.name = cname;
    const ColliderPlacement pl = placeCollider(ssv, frame);
    if (!pl.center.allFinite() || !pl.R.allFinite())
      return fail("body '" + name + "' ssv " + std::to_string(i) + " has non-finite coordinates");
    cn.translation = {pl.center.x(), pl.center.y(), pl.center.z()};
    if (!pl.R.isIdentity(0.0)) cn.rotation = quatXYZW(pl.R);
    addCollider(glb, bodyIndex, std::move(cn), cname, pl, r);
  }
  return {};
}

/// Adds static box `k` (render mesh and box collider, no motion) as a root node.
Status addStaticBox(GlbBuilder& glb, const GltfStaticBox& st, std::size_t k,
                    const OutputFrame& frame) {
  const Mat3& up = frame.up;
  const double s = frame.scale;
  const std::string name =
      st.name.empty() ? std::string("static").append(std::to_string(k)) : st.name;
  if (!st.halfExtents.allFinite() || !(st.halfExtents.minCoeff() > 0) || !st.pose.p.allFinite() ||
      !st.pose.R.allFinite()) {
    return Status::failure("static box '" + name +
                           "' needs finite positive half extents and a finite pose");
  }
  const TriangleMesh box = makeBox(Vec3::Zero(), st.halfExtents);
  std::vector<Vec3> pos;
  for (const Vec3& v : box.vertices) pos.push_back(frame.map(v));
  tinygltf::Node node;
  node.name = name;
  node.mesh = glb.addMesh(name, pos, box.triangles, true);
  const Vec3 t = frame.map(st.pose.p);
  node.translation = {t.x(), t.y(), t.z()};
  const Mat3 R = up * st.pose.R * up.transpose();
  if (!R.isIdentity(0.0)) node.rotation = quatXYZW(R);
  const Vec3 size = (up * (2.0 * s * st.halfExtents)).cwiseAbs();
  const int sh = glb.addShape(
      obj({{"type", Value(std::string("box"))}, {"box", obj({{"size", numbers(size)}})}}));
  node.extensions["KHR_physics_rigid_bodies"] = colliderWithShape(sh);  // no motion: static
  glb.addRoot(glb.addNode(node));
  return {};
}

}  // namespace

Status writeGltf(const std::string& path, const std::vector<GltfBody>& bodies,
                 const GltfExportOptions& options) {
  auto fail = [&](const std::string& msg) { return Status::failure(path + ": " + msg); };
  if (!(options.unitScale > 0) || !std::isfinite(options.unitScale)) {
    return fail("unit scale must be a positive number");
  }
  if (!std::isfinite(options.mass) || options.mass < 0) return fail("mass must be >= 0");
  OutputFrame frame;
  if (options.zUp) frame.up << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // (x, y, z) -> (x, z, -y)
  frame.scale = options.unitScale;
  GlbBuilder glb;
  glb.use("KHR_implicit_shapes");
  glb.use("KHR_physics_rigid_bodies");
  for (size_t b = 0; b < bodies.size(); ++b)
    if (Status st = addBody(glb, bodies[b], b, frame, options.mass); !st) return fail(st.error());
  for (size_t k = 0; k < options.statics.size(); ++k)
    if (Status st = addStaticBox(glb, options.statics[k], k, frame); !st) return fail(st.error());
  Result<std::string> bytes = glb.serialize();
  if (!bytes) return fail(bytes.error());
  return writeFileAtomic(path, *bytes);
}

}  // namespace ssv::io
