#pragma once
// A small replay .glb in the layout `ssv simulate --replay` writes (written with tinygltf): body
// "box" (12 triangles, sphere collider r = 0.35, mass 2) translated from x = −1 to x = +1 over 1 s
// at 60 Hz (y = 0.5); body "rod" at (0, 0.5, −1.5) (12 triangles) rotating a quarter turn about Y,
// with a capsule collider (height 0.8, r 0.2) on a child node whose Y axis is world X, and an
// RSS collider (vendor extension, 0.6 × 0.3, r 0.05) at (0, 0.3, 0) with a hidden hull node.
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "ssv/geometry/mesh_primitives.h"

namespace ssv::viewer::test {

/// Appends `count` 4-byte values to buffer 0 as a new buffer view; returns an accessor over it
/// (not yet added) with the given component type and type.
inline tinygltf::Accessor appendView(tinygltf::Model& m, const void* data, std::size_t count,
                                     int componentType, int type) {
  tinygltf::Buffer& buf = m.buffers[0];
  const std::size_t offset = buf.data.size();
  buf.data.resize(offset + count * 4);
  std::memcpy(buf.data.data() + offset, data, count * 4);
  tinygltf::BufferView bv;
  bv.buffer = 0;
  bv.byteOffset = offset;
  bv.byteLength = count * 4;
  m.bufferViews.push_back(bv);
  tinygltf::Accessor a;
  a.bufferView = static_cast<int>(m.bufferViews.size()) - 1;
  a.componentType = componentType;
  a.type = type;
  return a;
}

inline int addFloats(tinygltf::Model& m, const std::vector<float>& data, int type, bool minmax = false) {
  tinygltf::Accessor a = appendView(m, data.data(), data.size(), TINYGLTF_COMPONENT_TYPE_FLOAT, type);
  const int nc = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(type));
  a.count = data.size() / static_cast<std::size_t>(nc);
  if (minmax) {
    a.minValues.assign(static_cast<std::size_t>(nc), 1e30);
    a.maxValues.assign(static_cast<std::size_t>(nc), -1e30);
    for (std::size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < nc; ++c) {
        a.minValues[static_cast<std::size_t>(c)] = std::min(a.minValues[static_cast<std::size_t>(c)], double(data[i * nc + c]));
        a.maxValues[static_cast<std::size_t>(c)] = std::max(a.maxValues[static_cast<std::size_t>(c)], double(data[i * nc + c]));
      }
  }
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size()) - 1;
}

inline int addMesh(tinygltf::Model& m, const TriangleMesh& mesh) {
  std::vector<float> pos;
  for (const Vec3& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) pos.push_back(static_cast<float>(v[k]));
  const int pa = addFloats(m, pos, TINYGLTF_TYPE_VEC3, true);
  std::vector<std::uint32_t> idx;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) idx.push_back(static_cast<std::uint32_t>(t[k]));
  tinygltf::Accessor a = appendView(m, idx.data(), idx.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                    TINYGLTF_TYPE_SCALAR);
  a.count = idx.size();
  m.accessors.push_back(a);
  tinygltf::Primitive p;
  p.attributes["POSITION"] = pa;
  p.indices = static_cast<int>(m.accessors.size()) - 1;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gm;
  gm.primitives.push_back(p);
  m.meshes.push_back(gm);
  return static_cast<int>(m.meshes.size()) - 1;
}

inline tinygltf::Value obj(std::map<std::string, tinygltf::Value> kv) { return tinygltf::Value(std::move(kv)); }

/// The KHR_implicit_shapes of the fixture: shape 0 a sphere r = 0.35, shape 1 a capsule
/// (height 0.8, radius 0.2).
inline void addFixtureShapes(tinygltf::Model& m) {
  using tinygltf::Value;
  Value::Array shapes;
  shapes.push_back(obj({{"type", Value(std::string("sphere"))}, {"sphere", obj({{"radius", Value(0.35)}})}}));
  shapes.push_back(obj({{"type", Value(std::string("capsule"))},
                        {"capsule", obj({{"height", Value(0.8)}, {"radiusTop", Value(0.2)}, {"radiusBottom", Value(0.2)}})}}));
  m.extensions["KHR_implicit_shapes"] = obj({{"shapes", Value(shapes)}});
}

/// A KHR_physics_rigid_bodies collider of implicit shape `shape`.
inline tinygltf::Value shapeCollider(int shape) {
  using tinygltf::Value;
  return obj({{"collider", obj({{"geometry", obj({{"shape", Value(shape)}})}})}});
}

/// Nodes 0 (body "box", mass 2) and 1 (its sphere collider).
inline void addFixtureBox(tinygltf::Model& m) {
  using tinygltf::Value;
  // Body 0: box.
  tinygltf::Node box;
  box.name = "box";
  box.mesh = addMesh(m, makeBox(Vec3::Zero(), Vec3(0.2, 0.2, 0.2)));
  box.translation = {-1.0, 0.5, 0.0};
  box.extensions["KHR_physics_rigid_bodies"] = obj({{"motion", obj({{"mass", Value(2.0)}})}});
  tinygltf::Node boxSsv;
  boxSsv.name = "box.ssv0";
  boxSsv.extensions["KHR_physics_rigid_bodies"] = shapeCollider(0);
  m.nodes.push_back(box);     // 0
  m.nodes.push_back(boxSsv);  // 1
  m.nodes[0].children = {1};
}

/// Nodes 2 (body "rod"), 3 (its capsule collider along X), 4 (its RSS collider, vendor
/// extension, with the hidden convex-hull node 5).
inline void addFixtureRod(tinygltf::Model& m) {
  using tinygltf::Value;
  // Body 1: rod.
  tinygltf::Node rod;
  rod.name = "rod";
  rod.mesh = addMesh(m, makeBox(Vec3::Zero(), Vec3(0.4, 0.2, 0.2)));
  rod.translation = {0.0, 0.5, -1.5};
  tinygltf::Node cap;
  cap.name = "rod.ssv0";
  const double h = std::sqrt(0.5);
  cap.rotation = {0.0, 0.0, -h, h};  // −90° about Z: local Y → world +X
  cap.extensions["KHR_physics_rigid_bodies"] = shapeCollider(1);
  tinygltf::Node slab;
  slab.name = "rod.ssv1";
  slab.translation = {0.0, 0.3, 0.0};
  tinygltf::Node hull;
  hull.name = "rod.ssv1.hull";
  hull.mesh = addMesh(m, makeBox(Vec3::Zero(), Vec3(0.35, 0.05, 0.2)));
  hull.extensions["KHR_node_visibility"] = obj({{"visible", Value(false)}});
  m.nodes.push_back(rod);   // 2
  m.nodes.push_back(cap);   // 3
  m.nodes.push_back(slab);  // 4
  m.nodes.push_back(hull);  // 5
  m.nodes[2].children = {3, 4};
  m.nodes[4].children = {5};
  m.nodes[4].extensions["KHR_physics_rigid_bodies"] = obj(
      {{"collider",
        obj({{"geometry", obj({{"node", Value(5)},
                               {"convexHull", Value(true)},
                               {"extensions", obj({{"SSV_rect_swept_sphere",
                                                    obj({{"sizeX", Value(0.6)}, {"sizeZ", Value(0.3)}, {"radius", Value(0.05)}})}})}})}})}});
}

/// The animation: 61 samples at 60 Hz, box translated, rod rotated.
inline void addFixtureAnimation(tinygltf::Model& m) {
  // Animation: 61 samples at 60 Hz.
  std::vector<float> times, trans, rot;
  for (int i = 0; i <= 60; ++i) {
    const double t = i / 60.0;
    times.push_back(static_cast<float>(t));
    trans.insert(trans.end(), {static_cast<float>(-1.0 + 2.0 * t), 0.5f, 0.0f});
    const double a = 0.25 * M_PI * t;  // half angle of a quarter turn × t
    rot.insert(rot.end(), {0.0f, static_cast<float>(std::sin(a)), 0.0f, static_cast<float>(std::cos(a))});
  }
  const int tIn = addFloats(m, times, TINYGLTF_TYPE_SCALAR, true);
  const int tOut = addFloats(m, trans, TINYGLTF_TYPE_VEC3);
  const int rOut = addFloats(m, rot, TINYGLTF_TYPE_VEC4);
  tinygltf::Animation anim;
  anim.name = "replay";
  tinygltf::AnimationSampler s0, s1;
  s0.input = tIn;
  s0.output = tOut;
  s0.interpolation = "LINEAR";
  s1.input = tIn;
  s1.output = rOut;
  s1.interpolation = "LINEAR";
  anim.samplers = {s0, s1};
  tinygltf::AnimationChannel c0, c1;
  c0.sampler = 0;
  c0.target_node = 0;
  c0.target_path = "translation";
  c1.sampler = 1;
  c1.target_node = 2;
  c1.target_path = "rotation";
  anim.channels = {c0, c1};
  m.animations.push_back(anim);
}

inline bool writeReplayFixture(const std::string& path) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.buffers.resize(1);
  m.extensionsUsed = {"KHR_implicit_shapes", "KHR_physics_rigid_bodies", "KHR_node_visibility",
                      "SSV_rect_swept_sphere"};
  addFixtureShapes(m);
  addFixtureBox(m);
  addFixtureRod(m);
  tinygltf::Scene scene;
  scene.nodes = {0, 2};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  addFixtureAnimation(m);
  tinygltf::TinyGLTF writer;
  return writer.WriteGltfSceneToFile(&m, path, true, true, false, true);
}

}  // namespace ssv::viewer::test
