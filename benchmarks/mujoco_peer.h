#pragma once
// MuJoCo as a peer (benchmarks, tests): load an MJCF written by ssv::io::writeMjcf with MuJoCo's
// own parser, step it, and read the same metrics as ssv::scenes::runScene (deepest contact, top
// height, tilt). Header-only; only the benchmarks and the tests link MuJoCo.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace ssv::bench {

/// Messages MuJoCo passed to mju_user_warning since the last loadMujoco (the hook is installed
/// by loadMujoco; MuJoCo warns through it while compiling a model and when a buffer overflows).
inline std::vector<std::string>& mujocoWarnings() {
  static std::vector<std::string> w;
  return w;
}

/// A loaded model and its data; frees both.
struct MujocoModel {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::string error;  ///< mj_loadXML's message when m is null
  MujocoModel() = default;
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;
  ~MujocoModel() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
  bool ok() const { return m && d; }
};

/// mj_loadXML + mj_makeData + mj_forward; warnings go to mujocoWarnings() (cleared first).
inline std::unique_ptr<MujocoModel> loadMujoco(const std::string& path) {
  mujocoWarnings().clear();
  mju_user_warning = [](const char* msg) { mujocoWarnings().push_back(msg); };
  auto out = std::make_unique<MujocoModel>();
  char err[1000] = "";
  out->m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  if (!out->m) {
    out->error = err;
    return out;
  }
  if (err[0]) mujocoWarnings().push_back(err);  // a compiler warning lands in the buffer too
  out->d = mj_makeData(out->m);
  if (out->d) mj_forward(out->m, out->d);
  return out;
}

/// Deepest contact of the current state (m, ≥ 0): −min over contacts of dist.
inline double mujocoDeepestContact(const mjData* d) {
  double deepest = 0;
  for (int i = 0; i < d->ncon; ++i) deepest = std::max(deepest, -d->contact[i].dist);
  return deepest;
}

/// Warnings MuJoCo raised in mjData (contact / constraint buffers full, bad qacc, ...).
inline int mujocoDataWarnings(const mjData* d) {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += d->warning[i].number;
  return n;
}

/// Highest centre of mass (world z) over the bodies 1.. (body 0 is the world).
inline double mujocoTopHeight(const mjModel* m, const mjData* d) {
  double top = -INFINITY;
  for (int b = 1; b < m->nbody; ++b) top = std::max(top, d->xipos[3 * b + 2]);
  return top;
}

/// Largest angle (degrees) between a body's frame Z axis (its mesh Z) and world Z.
inline double mujocoMaxTiltDeg(const mjModel* m, const mjData* d) {
  double tilt = 0;
  for (int b = 1; b < m->nbody; ++b) {
    const double zz = std::clamp(d->xmat[9 * b + 8], -1.0, 1.0);  // R(2, 2)
    tilt = std::max(tilt, std::acos(zz) * 180.0 / M_PI);
  }
  return tilt;
}

}  // namespace ssv::bench
