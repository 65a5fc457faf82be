#pragma once
/// \file
/// The `hull` baseline's convex decompositions (sim::decomposeConvexHulls: vertex-clustering
/// simplification + HACD), cached on disk next to the SSV approximations so that only the first
/// use of a mesh pays for the decomposition.

#include <memory>
#include <string>

#include "ssv/geometry/result.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/sim/hull_decomposition.h"

namespace ssv::scenes {

/// Bump when the cache file format or the scenes' use of the decomposition changes (changes of
/// the decomposition itself bump sim::kHullDecompositionVersion, which is part of the key).
constexpr const char* kHullCacheVersion = "scenes-hulls-v1";

struct HullCacheResult {
  std::shared_ptr<const sim::ConvexHullSet> hulls;  ///< in `mesh`'s coordinates
  bool fromCache = false;  ///< true: read from cacheDir, no decomposition ran
  std::string file;        ///< the cache file ("" when caching is disabled)
};

/// Convex decomposition of `mesh` with `options`, read from / written to
/// `cacheDir`/<key hash>.hulls.json (key: kHullCacheVersion, sim::hullOptionsKey(options),
/// FNV-1a hash of the mesh's vertex and index bits; written atomically; a stale, unreadable or
/// mismatching file is recomputed and replaced). The cached numbers round-trip exactly, so a
/// cache hit returns bit-identical hulls. `cacheDir` "" disables the cache. `label` names the
/// mesh in progress lines (stderr, when `progress`) and in errors.
Result<HullCacheResult> decomposeHullsCached(const TriangleMesh& mesh,
                                             const sim::HullOptions& options,
                                             const std::string& cacheDir, const std::string& label,
                                             bool progress = false);

}  // namespace ssv::scenes
