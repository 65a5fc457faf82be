#pragma once
/// \file
/// Scenes for `ssv simulate`, tests and benchmarks, defined once: the built-in
/// scenes `one_body`, `tori10`, `tori50`, `drop15` (Kim et al. §6, Figure 12), `pile250` and
/// `pile1000` (dropped piles) and scene files (JSON, format in scene_file.h /
/// docs/formats.md). A scene is first described by a
/// SceneSpec (mesh sources, sizes, poses); realizeScene() loads the meshes, scales them to
/// metres and approximates each by the project's pipeline (cached on disk, keyed by a hash of
/// the mesh and the options). Frames: Z up, metres, a body pose maps its (scaled, centred)
/// mesh coordinates into the world.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ssv/geometry/collide.h"
#include "ssv/geometry/result.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/sim/world.h"

namespace ssv::scenes {

/// One body of a scene description.
struct BodySpec {
  std::string name;
  /// "torus" (makeTorus(1, 0.25, 50, 20): 2,000 triangles, R = 1 m, r = 0.25 m) or a mesh
  /// file path (relative paths are resolved against the scene file's folder, then the cwd; the
  /// file must lie inside one of the two: io::resolveReferencedMesh).
  std::string mesh;
  /// Scale: > 0 → the longest bounding-box edge becomes `size` metres; ≤ 0 → unit scale.
  /// The mesh is always re-centred on its bounding-box centre.
  double size = 0.0;
  Transform pose;           ///< worldFromMesh (of the scaled, centred mesh) at t = 0
  double density = 1000.0;  ///< kg/m³
  int maxSSVs = 8;          ///< pipeline limit on the number of SSVs (medial maxSSVs / k)
  /// Region method of approx::approximate: "medial" (medial segmentation reduced to maxSSVs,
  /// PCA-chosen SSV kinds), "medial_capsules" (same regions, capsules only), "kmeans"
  /// (k = maxSSVs vertex clusters, one capsule each).
  std::string method = "medial";
};

/// A static wall (solid box).
struct WallSpec {
  Vec3 halfExtents = Vec3::Ones();  ///< m
  Transform pose;                   ///< world from box
};

/// A pile laid out by realizeScene once the bodies' shapes are known: body i at column
/// i % side, row (i / side) % side, layer i / side² of a side × side × layers grid of pitch
/// 2ρ + gap centred on the origin in x and y, the lowest layer at z = ρ + gap, where ρ is the
/// largest bounding radius of any body (about its pose origin, over its mesh and its SSVs): every
/// body's bounding sphere is `gap` clear of its neighbours' and of the floor at t = 0, in any
/// orientation. Four walls `wallThickness` thick stand around the side·pitch square floor, one
/// pitch higher than the highest layer.
struct PileGrid {
  int side = 0;  ///< > 0: lay the bodies out (their poses keep their rotations); 0: poses as given
  int layers = 0;
  double gap = 0.05;            ///< m (more than the 2 cm speculative margin: no contact at t = 0)
  double wallThickness = 0.25;  ///< m
};

struct SceneSpec {
  std::string name;
  bool ground = true;          ///< static half-space z ≤ 0
  std::vector<WallSpec> walls;
  /// A stack (tori): simulate reports top height, tilt and `standing`.
  bool stack = false;
  std::vector<BodySpec> bodies;
  /// Piles (side > 0): realizeScene sets the bodies' positions and the walls (see PileGrid).
  PileGrid pileGrid;
  std::string folder;  ///< folder of the scene file (for relative mesh paths); "" for built-ins
};

/// A realised body: shared mesh (metres, centred) and its SSVs in mesh coordinates.
struct SceneBody {
  std::string name;
  std::shared_ptr<const TriangleMesh> mesh;
  std::shared_ptr<const std::vector<SSV>> ssvs;
  Transform pose;
  double density = 1000.0;
};

struct Scene {
  std::string name;
  bool ground = true;
  std::vector<WallSpec> walls;
  bool stack = false;
  std::vector<SceneBody> bodies;
  std::string method;  ///< region method used for the SSVs ("medial", ...)
  /// SceneOptions::cacheDir of realizeScene: buildWorld keeps hull-mode decompositions there.
  std::string cacheDir;
  int totalTriangles() const;
  int totalSSVs() const;
};

struct SceneOptions {
  /// Approximation cache folder (created when missing); "" disables the cache.
  std::string cacheDir = ".cache/ssv";
  bool progress = false;  ///< print loading / approximation progress on stderr
  /// Worker threads of the approximation (approx MedialSegmentationOptions::threads; 0 = all
  /// cores). The SSVs do not depend on it (not part of the cache key).
  int threads = 0;
};

/// "one_body", "tori10", "tori50", "drop15", "pile250", "pile1000".
std::vector<std::string> builtinSceneNames();

/// The description of a built-in scene, or a one-line error naming the unknown scene.
///   one_body: one torus flat 0.1 mm above the ground (a stack of one).
///   toriN (tori10, tori50): N tori stacked flat (axis Z) 0.1 mm apart, seeded jitter of
///     ±2 mm in x/y and ±1° yaw (seed 50), torus i turned by i·202.5° (rings cross, and the
///     lean of one pair is undone by the next; see scene.cpp); SSVs: the pipeline's
///     medial method with maxSSVs = 8.
///   drop15: 15 closed CGAL meshes (546,852 triangles) scaled to 0.5–1.5 m (seeded), seeded
///     uniform random orientations, in 4 layers of ≤ 4 above a 6 m × 6 m box with 4 m walls.
///   pile250, pile1000: 5 × 5 × 10 and 10 × 10 × 10 dropped bodies, the meshes torus, bunny00,
///     armadillo, elephant, knot1 in turn (longest edge 0.8 m, medial, max 8 SSVs), seeded
///     uniform random orientations (seed = side), laid out by realizeScene on a PileGrid with a
///     5 cm gap: the pitch is the largest bounding diameter plus 5 cm, so no two bodies (and no
///     body and the floor) are within 5 cm of each other at t = 0; four walls around the
///     side·pitch square floor. The spec holds the orientations, the grid and no walls.
Result<SceneSpec> builtinScene(const std::string& name);

/// Parses a scene file (JSON; see docs/formats.md "Scene files"). Errors name the file in one line.
Result<SceneSpec> readSceneFile(const std::string& path);

/// A built-in name or a path to a scene file (anything ending in .json).
Result<SceneSpec> findScene(const std::string& nameOrPath);

/// Loads the meshes (readMesh + prepareMesh, or the torus primitive), scales and centres them,
/// approximates each distinct (mesh, maxSSVs) once with the pipeline (medial segmentation with
/// maxSSVs; cached in options.cacheDir as <hash>.ssvs.json, written atomically).
Result<Scene> realizeScene(const SceneSpec& spec, const SceneOptions& options = {});

/// Builds a simulation world: ground plane, walls, every body (in order). Hull mode decomposes
/// each distinct mesh with options.hull (decomposeHullsCached in scene.cacheDir: seconds per
/// mesh the first time, a file read afterwards).
Result<std::unique_ptr<sim::World>> buildWorld(const Scene& scene,
                                               const sim::WorldOptions& options,
                                               bool progress = false);

/// Highest centre of mass (m, world z) over all bodies.
double topHeight(const sim::World& world);
/// Largest angle (degrees) between a body's mesh Z axis and world Z over all bodies.
double maxTiltDeg(const sim::World& world);

}  // namespace ssv::scenes
