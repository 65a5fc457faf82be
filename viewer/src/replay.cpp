#include "ssv/viewer/replay.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

#include <tiny_gltf.h>

namespace ssv::viewer {

namespace {

using tinygltf::Model;
using tinygltf::Value;

/// Reads a float (or normalized/int) accessor into rows of `comps` doubles.
bool readAccessor(const Model& model, int index, int comps, std::vector<double>* out) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size())) return false;
  const tinygltf::Accessor& acc = model.accessors[static_cast<std::size_t>(index)];
  const int nc = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type));
  if (nc != comps || acc.bufferView < 0) return false;
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(acc.bufferView)];
  const tinygltf::Buffer& buf = model.buffers[static_cast<std::size_t>(bv.buffer)];
  const int csize = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(acc.componentType));
  if (csize <= 0) return false;
  const std::size_t stride = bv.byteStride ? bv.byteStride : static_cast<std::size_t>(csize * nc);
  const std::size_t base = bv.byteOffset + acc.byteOffset;
  if (acc.count > 0 && base + stride * (acc.count - 1) + static_cast<std::size_t>(csize * nc) > buf.data.size())
    return false;
  out->resize(acc.count * static_cast<std::size_t>(nc));
  for (std::size_t i = 0; i < acc.count; ++i)
    for (int c = 0; c < nc; ++c) {
      const unsigned char* p = buf.data.data() + base + stride * i + static_cast<std::size_t>(c * csize);
      double v = 0.0;
      switch (acc.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
          float f;
          std::memcpy(&f, p, 4);
          v = f;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_DOUBLE: {
          std::memcpy(&v, p, 8);
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
          std::uint32_t u;
          std::memcpy(&u, p, 4);
          v = u;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          std::uint16_t u;
          std::memcpy(&u, p, 2);
          v = acc.normalized ? u / 65535.0 : u;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          v = acc.normalized ? *p / 255.0 : *p;
          break;
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
          std::int16_t s;
          std::memcpy(&s, p, 2);
          v = acc.normalized ? std::max(s / 32767.0, -1.0) : s;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
          std::int8_t s;
          std::memcpy(&s, p, 1);
          v = acc.normalized ? std::max(s / 127.0, -1.0) : s;
          break;
        }
        default:
          return false;
      }
      (*out)[i * static_cast<std::size_t>(nc) + static_cast<std::size_t>(c)] = v;
    }
  return true;
}

/// Node local transform as rotation+translation plus a uniform scale factor.
struct NodeXf {
  Transform xf;
  double scale = 1.0;
};

NodeXf nodeTransform(const tinygltf::Node& n) {
  NodeXf out;
  if (n.matrix.size() == 16) {
    Mat3 m;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) m(r, c) = n.matrix[static_cast<std::size_t>(c * 4 + r)];
    const double s = std::cbrt(std::abs(m.determinant()));
    out.scale = s > 0 ? s : 1.0;
    out.xf.R = m / out.scale;
    out.xf.p = Vec3(n.matrix[12], n.matrix[13], n.matrix[14]);
    return out;
  }
  if (n.rotation.size() == 4)
    out.xf.R = Quat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized().toRotationMatrix();
  if (n.translation.size() == 3) out.xf.p = Vec3(n.translation[0], n.translation[1], n.translation[2]);
  if (n.scale.size() == 3) out.scale = std::cbrt(std::abs(n.scale[0] * n.scale[1] * n.scale[2]));
  return out;
}

bool meshTriangles(const Model& model, int meshIndex, const Transform& xf, double scale,
                   TriangleMesh* out) {
  if (meshIndex < 0 || meshIndex >= static_cast<int>(model.meshes.size())) return false;
  for (const tinygltf::Primitive& prim : model.meshes[static_cast<std::size_t>(meshIndex)].primitives) {
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;
    const auto it = prim.attributes.find("POSITION");
    if (it == prim.attributes.end()) continue;
    std::vector<double> pos;
    if (!readAccessor(model, it->second, 3, &pos)) return false;
    const int base = out->numVertices();
    const int nv = static_cast<int>(pos.size() / 3);
    for (int i = 0; i < nv; ++i)
      out->vertices.push_back(xf.apply(scale * Vec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2])));
    std::vector<double> idx;
    if (prim.indices >= 0) {
      if (!readAccessor(model, prim.indices, 1, &idx)) return false;
    } else {
      idx.resize(static_cast<std::size_t>(nv));
      for (int i = 0; i < nv; ++i) idx[static_cast<std::size_t>(i)] = i;
    }
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
      std::array<int, 3> t{};
      for (int k = 0; k < 3; ++k) {
        t[k] = static_cast<int>(idx[i + static_cast<std::size_t>(k)]);
        if (t[k] < 0 || t[k] >= nv) return false;
        t[k] += base;
      }
      out->triangles.push_back(t);
    }
  }
  return true;
}

double number(const Value& v, const char* key, double fallback) {
  if (!v.IsObject() || !v.Has(key)) return fallback;
  const Value& x = v.Get(key);
  return x.IsNumber() || x.IsInt() ? x.GetNumberAsDouble() : fallback;
}

int integer(const Value& v, const char* key) {
  if (!v.IsObject() || !v.Has(key)) return -1;
  const Value& x = v.Get(key);
  return x.IsInt() || x.IsNumber() ? static_cast<int>(x.GetNumberAsDouble()) : -1;
}

/// The vendor extension for RSS colliders (io/gltf_export.cpp): {"sizeX","sizeZ","radius"} = the
/// rectangle of those sizes centred at the node origin in its local XZ plane (normal +Y) swept
/// by a sphere of radius r. Also accepted: the three core corners "points":[[p0],[p1],[p2]] in
/// the node frame (as in .ssv.json), or "size":[sx, sz].
bool rectFromExtension(const Value& e, const Transform& xf, double scale, RectSSV* out) {
  if (!e.IsObject()) return false;
  out->radius = scale * number(e, "radius", 0.0);
  if (e.Has("points") && e.Get("points").IsArray() && e.Get("points").ArrayLen() == 3) {
    Vec3 p[3];
    for (int i = 0; i < 3; ++i) {
      const Value& a = e.Get("points").Get(i);
      if (!a.IsArray() || a.ArrayLen() != 3) return false;
      p[i] = xf.apply(scale * Vec3(a.Get(0).GetNumberAsDouble(), a.Get(1).GetNumberAsDouble(),
                                   a.Get(2).GetNumberAsDouble()));
    }
    out->origin = p[0];
    out->edge0 = p[1] - p[0];
    out->edge1 = p[2] - p[0];
    return true;
  }
  double sx = 0, sz = 0;
  if (e.Has("sizeX") || e.Has("sizeZ")) {
    sx = number(e, "sizeX", 0.0);
    sz = number(e, "sizeZ", 0.0);
  } else if (e.Has("size") && e.Get("size").IsArray() && e.Get("size").ArrayLen() >= 2) {
    sx = e.Get("size").Get(0).GetNumberAsDouble();
    sz = e.Get("size").Get(static_cast<int>(e.Get("size").ArrayLen()) - 1).GetNumberAsDouble();
  } else if (e.Has("halfExtents") && e.Get("halfExtents").IsArray() && e.Get("halfExtents").ArrayLen() >= 2) {
    sx = 2 * e.Get("halfExtents").Get(0).GetNumberAsDouble();
    sz = 2 * e.Get("halfExtents").Get(static_cast<int>(e.Get("halfExtents").ArrayLen()) - 1).GetNumberAsDouble();
  } else {
    sx = number(e, "width", 0.0);
    sz = number(e, "depth", number(e, "height", 0.0));
  }
  sx *= scale;
  sz *= scale;
  out->edge0 = xf.applyVector(Vec3(sx, 0, 0));
  out->edge1 = xf.applyVector(Vec3(0, 0, sz));
  out->origin = xf.p - 0.5 * (out->edge0 + out->edge1);
  return true;
}

/// Loads a .glb (binary) or .gltf (ASCII) file; the one-line error names `path`.
Result<Model> loadGltfModel(const std::string& path) {
  tinygltf::TinyGLTF loader;
  Model model;
  std::string err, warn;
  const bool binary = path.size() >= 4 && (path.substr(path.size() - 4) == ".glb" || path.substr(path.size() - 4) == ".GLB");
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) {
    std::string e = err.empty() ? warn : err;
    std::replace(e.begin(), e.end(), '\n', ' ');
    return Result<Model>::failure(path + ": cannot load glTF (" + e + ")");
  }
  return model;
}

/// The shapes of the model's KHR_implicit_shapes extension (empty without it).
std::vector<Value> implicitShapes(const Model& model) {
  std::vector<Value> shapes;
  if (auto it = model.extensions.find("KHR_implicit_shapes"); it != model.extensions.end()) {
    const Value& s = it->second.Get("shapes");
    if (s.IsArray())
      for (int i = 0; i < static_cast<int>(s.ArrayLen()); ++i) shapes.push_back(s.Get(i));
  }
  return shapes;
}

/// The root nodes of the default scene (scene 0 without one; every node without scenes).
std::vector<int> sceneRoots(const Model& model) {
  const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
  std::vector<int> roots;
  if (sceneIndex < static_cast<int>(model.scenes.size()))
    roots = model.scenes[static_cast<std::size_t>(sceneIndex)].nodes;
  else
    for (int i = 0; i < static_cast<int>(model.nodes.size()); ++i) roots.push_back(i);
  return roots;
}

/// Reads one body from its root node's subtree: the render mesh of the nodes that are neither
/// colliders nor hidden, the SSV proxies and convex-hull proxies of the collider nodes, the
/// mass. Coordinates are in the body frame (the root node's frame).
struct BodyReader {
  const Model& model;
  const std::vector<Value>& shapes;
  ReplayBody body;
  std::string failure;  ///< first unreadable mesh, "" when none
  bool hasMotion = false, hasCollider = false;
  std::vector<int> hiddenNodes;  ///< collider geometry nodes: not part of the render mesh

  /// Node `ni` and its children; `xf`/`scale` map the parent's frame into the body frame.
  void walk(int ni, const Transform& xf, double scale, bool isRoot) {
    const tinygltf::Node& n = model.nodes[static_cast<std::size_t>(ni)];
    Transform here = xf;
    double s = scale;
    if (!isRoot) {
      const NodeXf local = nodeTransform(n);
      here = Transform{xf.R * local.xf.R, xf.apply(scale * local.xf.p)};
      s = scale * local.scale;
    }
    bool collider = false;
    if (auto it = n.extensions.find("KHR_physics_rigid_bodies"); it != n.extensions.end()) {
      const Value& ext = it->second;
      if (ext.Has("motion")) {
        hasMotion = true;
        body.mass = std::max(body.mass, number(ext.Get("motion"), "mass", 0.0));
      }
      if (ext.Has("collider")) collider = readCollider(n, ext.Get("collider"), here, s);
    }
    bool hidden = std::find(hiddenNodes.begin(), hiddenNodes.end(), ni) != hiddenNodes.end();
    if (auto vis = n.extensions.find("KHR_node_visibility"); vis != n.extensions.end())
      if (vis->second.Has("visible") && vis->second.Get("visible").IsBool() &&
          !vis->second.Get("visible").Get<bool>())
        hidden = true;
    if (!collider && !hidden && n.mesh >= 0 && !meshTriangles(model, n.mesh, here, s, &body.mesh))
      failure = "mesh " + std::to_string(n.mesh) + " has unreadable triangle data";
    for (int c : n.children)
      if (c >= 0 && c < static_cast<int>(model.nodes.size())) walk(c, here, s, false);
  }

  /// A collider of node `n` (in the frame `here`, scale `s`): an SSV proxy, else a convex-hull
  /// mesh proxy. Returns whether the node counts as a collider (false for a static box, whose
  /// node's mesh is the drawn box itself).
  bool readCollider(const tinygltf::Node& n, const Value& col, const Transform& here, double s) {
    hasCollider = true;
    const Value& geom = col.Has("geometry") ? col.Get("geometry") : col;
    bool staticBox = false;
    const bool done = readShapeProxy(n, geom, here, s, &staticBox);
    readMeshProxy(n, geom, here, s, done);
    return !staticBox;
  }

  /// The RSS of an SSV_rect_swept_sphere extension, appended to the body's SSVs.
  bool pushRect(const Value& ext, const Transform& here, double s) {
    RectSSV r;
    if (!rectFromExtension(ext, here, s, &r)) return false;
    body.ssvs.push_back(r);
    return true;
  }

  /// The SSV proxy of a collider: the vendor RSS extension (on the node, the geometry or the
  /// shape), or a KHR_implicit_shapes sphere / capsule; a box shape sets *staticBox. Returns
  /// whether the collider was read.
  bool readShapeProxy(const tinygltf::Node& n, const Value& geom, const Transform& here, double s,
                      bool* staticBox) {
    if (n.extensions.count("SSV_rect_swept_sphere") &&
        pushRect(n.extensions.at("SSV_rect_swept_sphere"), here, s))
      return true;
    if (geom.Has("extensions") && geom.Get("extensions").Has("SSV_rect_swept_sphere") &&
        pushRect(geom.Get("extensions").Get("SSV_rect_swept_sphere"), here, s))
      return true;
    const int shapeIndex = integer(geom, "shape");
    if (shapeIndex < 0 || shapeIndex >= static_cast<int>(shapes.size())) return false;
    const Value& sh = shapes[static_cast<std::size_t>(shapeIndex)];
    const std::string type = sh.Has("type") ? sh.Get("type").Get<std::string>() : "";
    if (sh.Has("extensions") && sh.Get("extensions").Has("SSV_rect_swept_sphere") &&
        pushRect(sh.Get("extensions").Get("SSV_rect_swept_sphere"), here, s))
      return true;
    if (type == "sphere") {
      body.ssvs.push_back(PointSSV{here.p, s * number(sh.Get("sphere"), "radius", 0.0)});
      return true;
    }
    if (type == "box") {
      *staticBox = true;
      return true;
    }
    if (type == "capsule") {
      const Value& c = sh.Get("capsule");
      const double h = s * number(c, "height", 0.0);
      const double r = s * 0.5 * (number(c, "radiusTop", 0.0) + number(c, "radiusBottom", 0.0));
      body.ssvs.push_back(
          LineSSV{here.apply(Vec3(0, -0.5 * h, 0)), here.apply(Vec3(0, 0.5 * h, 0)), r});
      return true;
    }
    return false;
  }

  /// The mesh proxy of a collider: its geometry node (hidden from the render mesh either way)
  /// or its mesh (the geometry's, else the node's own) as a convex-hull proxy, unless `done`.
  void readMeshProxy(const tinygltf::Node& n, const Value& geom, const Transform& here, double s,
                     bool done) {
    const int meshIndex = integer(geom, "mesh");
    const int geomNode = integer(geom, "node");
    if (geomNode >= 0 && geomNode < static_cast<int>(model.nodes.size())) {
      hiddenNodes.push_back(geomNode);
      if (!done && model.nodes[static_cast<std::size_t>(geomNode)].mesh >= 0) {
        const NodeXf gl = nodeTransform(model.nodes[static_cast<std::size_t>(geomNode)]);
        const Transform gx{here.R * gl.xf.R, here.apply(s * gl.xf.p)};
        TriangleMesh hull;
        if (!meshTriangles(model, model.nodes[static_cast<std::size_t>(geomNode)].mesh, gx,
                           s * gl.scale, &hull))
          failure = "bad collider mesh";
        body.hullProxies.push_back(std::move(hull));
        done = true;
      }
    }
    const int hullMesh = meshIndex >= 0 ? meshIndex : (done ? -1 : n.mesh);
    if (!done && hullMesh >= 0) {
      TriangleMesh hull;
      if (!meshTriangles(model, hullMesh, here, s, &hull)) failure = "bad collider mesh";
      body.hullProxies.push_back(std::move(hull));
    }
  }
};

/// The body of root node `root`; the one-line error names `path` and the body.
Result<ReplayBody> readBody(const Model& model, const std::vector<Value>& shapes, int root,
                            const std::string& path) {
  BodyReader reader{model, shapes, {}, {}, false, false, {}};
  const tinygltf::Node& rn = model.nodes[static_cast<std::size_t>(root)];
  reader.body.name = rn.name.empty() ? "node" + std::to_string(root) : rn.name;
  const NodeXf rootXf = nodeTransform(rn);
  reader.body.rest = rootXf.xf;
  reader.walk(root, Transform::identity(), rootXf.scale, true);
  reader.body.isStatic = reader.hasCollider && !reader.hasMotion;
  if (!reader.failure.empty())
    return Result<ReplayBody>::failure(path + ": body '" + reader.body.name +
                                       "': " + reader.failure);
  return std::move(reader.body);
}

/// One animation channel's translation or rotation track into `body` (other paths are
/// skipped: returns true with `times` empty). false for unreadable or mismatched data.
bool readChannel(const Model& model, const tinygltf::AnimationChannel& ch,
                 const tinygltf::AnimationSampler& sm, ReplayBody* body,
                 std::vector<double>* times) {
  std::vector<double> values;
  if (ch.target_path == "translation") {
    if (!readAccessor(model, sm.input, 1, times) || !readAccessor(model, sm.output, 3, &values) ||
        values.size() != 3 * times->size())
      return false;
    body->translationTimes = *times;
    body->translations.clear();
    for (std::size_t i = 0; i < times->size(); ++i)
      body->translations.emplace_back(values[3 * i], values[3 * i + 1], values[3 * i + 2]);
  } else if (ch.target_path == "rotation") {
    if (!readAccessor(model, sm.input, 1, times) || !readAccessor(model, sm.output, 4, &values) ||
        values.size() != 4 * times->size())
      return false;
    body->rotationTimes = *times;
    body->rotations.clear();
    for (std::size_t i = 0; i < times->size(); ++i)
      body->rotations.push_back(
          Quat(values[4 * i + 3], values[4 * i], values[4 * i + 1], values[4 * i + 2])
              .normalized());
  } else {
    times->clear();
  }
  return true;
}

/// The animation channels that target body nodes (`bodyOfNode`): the bodies' tracks, the
/// replay's duration and its frame rate (from the first track's first interval).
Status readAnimations(const Model& model, const std::vector<int>& bodyOfNode,
                      const std::string& path, Replay* out) {
  double firstDt = 0.0;
  for (const tinygltf::Animation& anim : model.animations)
    for (const tinygltf::AnimationChannel& ch : anim.channels) {
      if (ch.target_node < 0 || ch.target_node >= static_cast<int>(bodyOfNode.size())) continue;
      const int b = bodyOfNode[static_cast<std::size_t>(ch.target_node)];
      if (b < 0 || ch.sampler < 0 || ch.sampler >= static_cast<int>(anim.samplers.size())) continue;
      const tinygltf::AnimationSampler& sm = anim.samplers[static_cast<std::size_t>(ch.sampler)];
      ReplayBody& body = out->bodies[static_cast<std::size_t>(b)];
      std::vector<double> times;
      if (!readChannel(model, ch, sm, &body, &times))
        return Status::failure(path + ": animation channel for '" + body.name + "' has bad data");
      if (ch.target_path != "translation" && ch.target_path != "rotation") continue;
      if (!times.empty()) out->duration = std::max(out->duration, times.back());
      if (firstDt == 0.0 && times.size() >= 2) firstDt = times[1] - times[0];
    }
  if (firstDt > 0.0) out->frameRate = 1.0 / firstDt;
  return {};
}

}  // namespace

int Replay::frameCount() const { return static_cast<int>(std::lround(duration * frameRate)) + 1; }

Result<Replay> loadReplay(const std::string& path) {
  using R = Result<Replay>;
  Result<Model> model = loadGltfModel(path);
  if (!model.ok()) return R::failure(model.error());
  const std::vector<Value> shapes = implicitShapes(*model);
  Replay out;
  std::vector<int> bodyOfNode(model->nodes.size(), -1);
  for (int root : sceneRoots(*model)) {
    if (root < 0 || root >= static_cast<int>(model->nodes.size())) continue;
    bodyOfNode[static_cast<std::size_t>(root)] = static_cast<int>(out.bodies.size());
    Result<ReplayBody> body = readBody(*model, shapes, root, path);
    if (!body.ok()) return R::failure(body.error());
    out.bodies.push_back(std::move(*body));
  }
  if (Status s = readAnimations(*model, bodyOfNode, path, &out); !s.ok())
    return R::failure(s.error());
  if (out.bodies.empty()) return R::failure(path + ": no nodes in the default scene");
  return out;
}

namespace {
template <class T, class F>
T sampleTrack(const std::vector<double>& times, const std::vector<T>& values, double t, F lerp) {
  if (times.size() == 1 || t <= times.front()) return values.front();
  if (t >= times.back()) return values.back();
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - times.begin());
  const double t0 = times[i - 1], t1 = times[i];
  const double u = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  return lerp(values[i - 1], values[i], u);
}
}  // namespace

Transform bodyPose(const ReplayBody& body, double t) {
  Transform x = body.rest;
  if (!body.translationTimes.empty())
    x.p = sampleTrack(body.translationTimes, body.translations, t,
                      [](const Vec3& a, const Vec3& b, double u) -> Vec3 { return a + (b - a) * u; });
  if (!body.rotationTimes.empty())
    x.R = sampleTrack(body.rotationTimes, body.rotations, t,
                      [](const Quat& a, const Quat& b, double u) { return a.slerp(u, b); })
              .toRotationMatrix();
  return x;
}

Aabb replayBounds(const Replay& replay, double t) {
  Aabb box;
  const bool anyMoving = std::any_of(replay.bodies.begin(), replay.bodies.end(), [](const ReplayBody& b) { return !b.isStatic; });
  for (const ReplayBody& b : replay.bodies) {
    if (b.isStatic && anyMoving) continue;
    const Transform x = bodyPose(b, t);
    for (const Vec3& v : b.mesh.vertices) box.extend(x.apply(v));
    for (const TriangleMesh& h : b.hullProxies)
      for (const Vec3& v : h.vertices) box.extend(x.apply(v));
    for (const SSV& s : b.ssvs) {
      const SSV w = transformed(s, x);
      const double r = radiusOf(w);
      std::visit(
          [&](const auto& c) {
            using C = std::decay_t<decltype(c)>;
            auto add = [&](const Vec3& p) {
              box.extend(p - Vec3::Constant(r));
              box.extend(p + Vec3::Constant(r));
            };
            if constexpr (std::is_same_v<C, PointSSV>) add(c.center);
            else if constexpr (std::is_same_v<C, LineSSV>) {
              add(c.a);
              add(c.b);
            } else {
              for (const Vec3& p : c.corners()) add(p);
            }
          },
          w);
    }
  }
  return box;
}

}  // namespace ssv::viewer
