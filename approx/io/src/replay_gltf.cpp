// Replay glTF: writeGltf's bodies (written to a temporary .glb, read back with tinygltf, so the
// body / collider layout is exactly gltf_export.cpp's) plus one animation with per-body
// translation and rotation channels. glTF is Y-up: with zUp the node transform is C·pose·Cᵀ
// where C maps (x, y, z) → (x, z, −y) (the same rotation writeGltf applies to the vertices).
#include "ssv/io/replay_gltf.h"

#include <tiny_gltf.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "ssv/io/atomic_file.h"

namespace ssv::io {

namespace {

int appendData(tinygltf::Model& model, const std::vector<float>& data) {
  std::vector<unsigned char>& buf = model.buffers[0].data;
  while (buf.size() % 4 != 0) buf.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buf.size();
  view.byteLength = data.size() * sizeof(float);
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  buf.insert(buf.end(), bytes, bytes + view.byteLength);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int addAccessor(tinygltf::Model& model, const std::vector<float>& data, int type, int comps,
                bool minMax) {
  tinygltf::Accessor a;
  a.bufferView = appendData(model, data);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = type;
  a.count = data.size() / static_cast<std::size_t>(comps);
  if (minMax) {
    a.minValues.assign(static_cast<std::size_t>(comps), INFINITY);
    a.maxValues.assign(static_cast<std::size_t>(comps), -INFINITY);
    for (std::size_t i = 0; i < data.size(); ++i) {
      const std::size_t c = i % static_cast<std::size_t>(comps);
      a.minValues[c] = std::min(a.minValues[c], static_cast<double>(data[i]));
      a.maxValues[c] = std::max(a.maxValues[c], static_cast<double>(data[i]));
    }
  }
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}

}  // namespace

Status writeReplayGltf(const std::string& path, const std::vector<GltfBody>& bodies,
                       const std::vector<double>& times,
                       const std::vector<std::vector<Transform>>& poses,
                       const ReplayOptions& options) {
  auto fail = [&](const std::string& what) { return Status::failure(path + ": " + what); };
  if (times.empty()) return fail("replay has no samples");
  if (poses.size() != times.size()) return fail("pose sample count differs from time count");
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1]))) {
      return fail("sample times must be finite and strictly increasing (sample " +
                  std::to_string(k) + ")");
    }
    if (poses[k].size() != bodies.size()) {
      return fail("sample " + std::to_string(k) + " has " + std::to_string(poses[k].size()) +
                  " poses for " + std::to_string(bodies.size()) + " bodies");
    }
    for (const Transform& t : poses[k]) {
      if (!t.p.allFinite() || !t.R.allFinite()) {
        return fail("sample " + std::to_string(k) + " has a non-finite pose");
      }
    }
  }
  // 1. The static bodies through writeGltf, to a temporary file next to the output.
  static int counter = 0;
  const std::string tmp =
      path + ".bodies.tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  GltfExportOptions go;
  go.zUp = options.zUp;
  go.statics = options.statics;
  Status st = writeGltf(tmp, bodies, go);
  if (!st.ok()) {
    std::remove(tmp.c_str());
    return fail(st.error());
  }
  Result<std::string> bytes = readFile(tmp);
  std::remove(tmp.c_str());
  if (!bytes.ok()) return fail(bytes.error());
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  if (!loader.LoadBinaryFromMemory(&model, &err, &warn,
                                   reinterpret_cast<const unsigned char*>(bytes->data()),
                                   static_cast<unsigned int>(bytes->size()))) {
    return fail("could not re-read the body glTF (" + err + ")");
  }
  if (model.scenes.empty() ||
      model.scenes[0].nodes.size() != bodies.size() + options.statics.size() ||
      model.buffers.size() != 1) {
    return fail("unexpected body glTF layout");
  }
  // 2. Animation.
  Mat3 C = Mat3::Identity();
  if (options.zUp) C << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  std::vector<float> t;
  for (double v : times) t.push_back(static_cast<float>(v));
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (!(t[k] > t[k - 1])) return fail("sample times too close for float keyframes");
  }
  const int input = addAccessor(model, t, TINYGLTF_TYPE_SCALAR, 1, true);
  tinygltf::Animation anim;
  anim.name = "simulation";
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    std::vector<float> tr, rot;
    Quat prev(1, 0, 0, 0);
    for (std::size_t k = 0; k < times.size(); ++k) {
      const Transform& pose = poses[k][b];
      const Vec3 p = C * pose.p;
      Quat q(Mat3(C * pose.R * C.transpose()));
      q.normalize();
      if (k == 0 ? q.w() < 0 : q.dot(prev) < 0) q.coeffs() *= -1.0;  // continuous, deterministic
      prev = q;
      for (int c = 0; c < 3; ++c) tr.push_back(static_cast<float>(p[c]));
      const float qf[4] = {static_cast<float>(q.x()), static_cast<float>(q.y()),
                           static_cast<float>(q.z()), static_cast<float>(q.w())};
      for (float f : qf) rot.push_back(f);
      if (k == 0) {
        tinygltf::Node& node = model.nodes[static_cast<std::size_t>(model.scenes[0].nodes[b])];
        node.translation = {p.x(), p.y(), p.z()};
        node.rotation = {q.x(), q.y(), q.z(), q.w()};
      }
    }
    const int node = model.scenes[0].nodes[b];
    const char* paths[2] = {"translation", "rotation"};
    const int outputs[2] = {addAccessor(model, tr, TINYGLTF_TYPE_VEC3, 3, false),
                            addAccessor(model, rot, TINYGLTF_TYPE_VEC4, 4, false)};
    for (int c = 0; c < 2; ++c) {
      tinygltf::AnimationSampler s;
      s.input = input;
      s.output = outputs[c];
      s.interpolation = "LINEAR";
      anim.samplers.push_back(s);
      tinygltf::AnimationChannel ch;
      ch.sampler = static_cast<int>(anim.samplers.size()) - 1;
      ch.target_node = node;
      ch.target_path = paths[c];
      anim.channels.push_back(ch);
    }
  }
  model.animations.push_back(std::move(anim));
  while (model.buffers[0].data.size() % 4 != 0) model.buffers[0].data.push_back(0);
  std::ostringstream out;
  if (!loader.WriteGltfSceneToStream(&model, out, false, true))
    return fail("glTF serialisation failed");
  Status w = writeFileAtomic(path, out.str());
  if (!w.ok()) return w;
  return Status();
}

}  // namespace ssv::io
