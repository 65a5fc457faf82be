#pragma once
/// \file
/// MuJoCo model (MJCF XML) export of SSV bodies, written as plain text by the toolkit (MuJoCo is
/// not linked): per body one `<body>` whose collision geoms are the SSVs — PSS → `sphere`,
/// LSS → `capsule` with `fromto`, RSS → a `box` (the core rectangle, half-thickness r) plus four
/// `capsule`s along the rectangle's edges (their union is exactly the RSS) — an `<inertial>` with
/// the mass, centre of mass and inertia of the closed render mesh (principal moments
/// `diaginertia` and axes `quat`, ssv::principalInertia: exact, as ssv simulate's bodies), and the render
/// mesh as a visual-only `mesh` geom (contype = conaffinity = 0), written beside the XML as
/// binary STL. A scene adds the ground plane, static wall boxes, a `<freejoint>` per body and the
/// timestep. Numbers are printed with 17 significant digits (exact round trip). Frames: the
/// body frame is the mesh frame (geoms in mesh coordinates); Z up, metres for scenes.

#include <string>
#include <vector>

#include "ssv/geometry/result.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::io {

/// MuJoCo 2.2's STL reader refuses files with more than this many triangles; a larger render
/// mesh is left out of the model (the colliders and the inertia do not need it).
inline constexpr int kMjcfMaxStlTriangles = 200000;

/// One body of an MJCF model.
struct MjcfBody {
  std::string name;                     ///< body name ("" → "body<i>"; repeats get "_<i>")
  const TriangleMesh* mesh = nullptr;   ///< render mesh in body (mesh) coordinates
  std::vector<SSV> ssvs;                ///< colliders in body (mesh) coordinates
  Transform pose;                       ///< worldFromMesh (body pos / quat)
  double density = 1000.0;  ///< kg/m³; mass and inertia of the mesh's solid (solid_mass.h)
};

/// A static box (a wall): half extents (m) and world pose.
struct MjcfBox {
  Vec3 halfExtents = Vec3::Ones();
  Transform pose;
};

struct MjcfModel {
  std::string name = "ssv";      ///< <mujoco model="...">
  std::vector<MjcfBody> bodies;
  bool freeJoints = false;       ///< every body gets a <freejoint> (a dynamic body)
  bool ground = false;           ///< a ground plane z = 0 (normal +Z)
  std::vector<MjcfBox> walls;    ///< static boxes in the world body
  double timestep = 0.0;         ///< s; 0: not written (MuJoCo's default 2 ms)
  /// Sliding friction of every geom; 0: MuJoCo's default (1). MuJoCo combines two geoms'
  /// friction by the maximum, Bullet by the product (the toolkit's 0.5 gives 0.25).
  double friction = 0.0;
  /// <size nconmax njmax>: contact and constraint-row buffers; 0: MuJoCo's defaults.
  int nconmax = 0, njmax = 0;
};

/// Files written by writeMjcf: the XML and the render meshes beside it.
struct MjcfResult {
  std::string xmlPath;
  std::vector<std::string> meshPaths;  ///< one binary STL per distinct render mesh
  std::vector<std::string> warnings;   ///< e.g. a render mesh over kMjcfMaxStlTriangles left out
};

/// Writes `model` to `path` (atomically; the meshes first, "<stem>.stl" for one distinct mesh,
/// "<stem>.<k>.stl" for several, removed again when the XML cannot be written). Fails with a
/// one-line message naming `path` for an empty or open mesh (volume ≤ 0), density ≤ 0,
/// non-finite data or an unwritable path.
Result<MjcfResult> writeMjcf(const std::string& path, const MjcfModel& model);

/// The MuJoCo geoms of one SSV (what writeMjcf writes for it), in the SSV's frame.
struct MjcfGeom {
  enum class Type { kSphere, kCapsule, kBox } type = Type::kSphere;
  Vec3 pos = Vec3::Zero();       ///< sphere / box centre
  Quat quat = Quat::Identity();  ///< box orientation (columns: edge0, edge1, normal)
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();  ///< capsule segment
  Vec3 size = Vec3::Zero();      ///< sphere/capsule: (r, 0, 0); box: half sizes
};

/// PSS → sphere; LSS → capsule (a zero-length segment: sphere); RSS → box + four edge capsules
/// (a rectangle with one zero edge: capsule; both zero: sphere). Radii below 1e-9 are raised to
/// it (MuJoCo needs positive sizes).
std::vector<MjcfGeom> mjcfGeoms(const SSV& ssv);

}  // namespace ssv::io
