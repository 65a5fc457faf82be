#include "ssv/scenes/scene_export.h"

#include <algorithm>

namespace ssv::scenes {

io::MjcfModel sceneMjcfModel(const Scene& scene, double hz, const sim::WorldOptions& world) {
  io::MjcfModel model;
  model.name = scene.name;
  model.ground = scene.ground;
  model.freeJoints = true;
  model.timestep = 1.0 / hz;
  model.friction = world.friction * world.friction;
  for (const WallSpec& w : scene.walls) model.walls.push_back(io::MjcfBox{w.halfExtents, w.pose});
  for (const SceneBody& b : scene.bodies) {
    model.bodies.push_back(io::MjcfBody{b.name, b.mesh.get(), *b.ssvs, b.pose, b.density});
  }
  model.nconmax = std::min(24 * static_cast<int>(scene.bodies.size()) + 200, kMjcfMaxContacts);
  model.njmax = 4 * model.nconmax;
  return model;
}

Result<io::MjcfResult> writeSceneMjcf(const std::string& path, const Scene& scene, double hz) {
  return io::writeMjcf(path, sceneMjcfModel(scene, hz));
}

std::vector<io::GltfBody> sceneGltfBodies(const Scene& scene) {
  std::vector<io::GltfBody> bodies;
  for (const SceneBody& b : scene.bodies) {
    io::GltfBody g;
    g.name = b.name;
    g.mesh = b.mesh.get();
    g.ssvs = *b.ssvs;
    g.density = b.density;
    bodies.push_back(std::move(g));
  }
  return bodies;
}

std::vector<io::GltfStaticBox> sceneStaticBoxes(const Scene& scene) {
  std::vector<io::GltfStaticBox> out;
  if (scene.ground) {
    Aabb reach;  // horizontal reach of the walls and the bodies at the start
    for (const WallSpec& w : scene.walls) {
      for (int k = 0; k < 8; ++k) {
        const Vec3 c((k & 1 ? 1 : -1) * w.halfExtents.x(), (k & 2 ? 1 : -1) * w.halfExtents.y(),
                     (k & 4 ? 1 : -1) * w.halfExtents.z());
        reach.extend(w.pose.apply(c));
      }
    }
    for (const SceneBody& b : scene.bodies) {
      const double size = b.mesh->bounds().diagonal();
      reach.extend(b.pose.p - Vec3::Constant(size));
      reach.extend(b.pose.p + Vec3::Constant(size));
    }
    const Vec3 centre = reach.empty() ? Vec3::Zero() : Vec3(reach.center());
    const double half = reach.empty() ? 5.0 : std::max(5.0, 0.5 * std::max(reach.max.x() - reach.min.x(), reach.max.y() - reach.min.y()) + 2.0);
    out.push_back(io::GltfStaticBox{"ground", Vec3(half, half, 0.5), Transform{Mat3::Identity(), Vec3(centre.x(), centre.y(), -0.5)}});
  }
  for (std::size_t i = 0; i < scene.walls.size(); ++i) {
    out.push_back(io::GltfStaticBox{"wall" + std::to_string(i), scene.walls[i].halfExtents, scene.walls[i].pose});
  }
  return out;
}

}  // namespace ssv::scenes
