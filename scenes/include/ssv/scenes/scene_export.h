#pragma once
/// \file
/// Exports of a realised scene. As one MuJoCo model (`ssv simulate SCENE --mjcf OUT.xml`): the ground plane,
/// the walls as static boxes, every body with a `<freejoint>` at its start pose (SSV geoms, mass
/// and inertia of its mesh, the render mesh as a visual geom), the solver's timestep, the
/// world's sliding friction and contact buffers raised for the scene (see sceneMjcfModel).

#include <string>

#include <vector>

#include "ssv/geometry/result.h"
#include "ssv/io/gltf_export.h"
#include "ssv/io/mjcf_export.h"
#include "ssv/scenes/scene.h"

namespace ssv::scenes {

/// Most contacts a scene's MJCF reserves: 4 × 2,000 = 8,000 constraint rows, whose njmax²
/// matrix in MuJoCo 2.2's mjData takes 512 MB (16,000 rows would take 2 GB).
constexpr int kMjcfMaxContacts = 2000;

/// The model of `scene` stepped at `hz`. Friction: Bullet multiplies the two bodies' friction
/// (WorldOptions::friction, 0.5 → 0.25 per contact), MuJoCo takes the larger: every geom gets
/// the product. Buffers: nconmax = 24 contacts per body + 200, at most kMjcfMaxContacts, and
/// njmax = 4 rows per contact (MuJoCo's default pyramidal cone at condim 3), what a user raises
/// them to after MuJoCo's "contact buffer full". MuJoCo 2.2 allocates njmax² doubles for the
/// constraint matrix (efc_AR) when it makes its data, so more rows cannot even be allocated on a
/// usual machine: a larger scene (pile250 and up) gets the cap, and MuJoCo drops the contacts
/// beyond it with its own warning.
io::MjcfModel sceneMjcfModel(const Scene& scene, double hz, const sim::WorldOptions& world = {});

/// Writes sceneMjcfModel to `path` (and the render meshes beside it).
Result<io::MjcfResult> writeSceneMjcf(const std::string& path, const Scene& scene, double hz);

/// The bodies of a replay (io::writeReplayGltf): render mesh, SSVs and density, so that each
/// motion carries the mass, centre of mass and inertia of its mesh (as sim::computeBodyMass).
std::vector<io::GltfBody> sceneGltfBodies(const Scene& scene);

/// The static world of a replay: the ground as a box 1 m thick under z = 0 ("ground", centred
/// under the bodies' start positions, half width 2 m beyond the walls and the bodies' start
/// positions plus their meshes' size, at least 5 m) when the scene has one, then "wall<i>".
std::vector<io::GltfStaticBox> sceneStaticBoxes(const Scene& scene);

}  // namespace ssv::scenes
