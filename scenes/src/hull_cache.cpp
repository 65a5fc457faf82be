// On-disk cache of the hull baseline's convex decompositions (see hull_cache.h).
#include "ssv/scenes/hull_cache.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "ssv/io/atomic_file.h"

#include "cache_key.h"

namespace ssv::scenes {

namespace {

using detail::hex;
using detail::meshHash;
using detail::cachePath;

/// The hulls of a cache file whose key matches, or a failure (stale / unreadable entry).
Result<sim::ConvexHullSet> readHullCache(const std::string& path, const std::string& key) {
  using R = Result<sim::ConvexHullSet>;
  Result<std::string> text = io::readFile(path);
  if (!text.ok()) return R::failure(text.error());
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("key", std::string()) != key ||
      !j.contains("hulls") || !j["hulls"].is_array() || j["hulls"].empty()) {
    return R::failure(path + ": stale or unreadable hull cache entry");
  }
  sim::ConvexHullSet hulls;
  for (const nlohmann::json& h : j["hulls"]) {
    if (!h.is_array() || h.size() < 12 || h.size() % 3 != 0) {
      return R::failure(path + ": a hull is not a flat list of ≥ 4 points");
    }
    std::vector<Vec3> pts;
    pts.reserve(h.size() / 3);
    for (std::size_t k = 0; k < h.size(); k += 3) {
      if (!h[k].is_number() || !h[k + 1].is_number() || !h[k + 2].is_number()) {
        return R::failure(path + ": a hull coordinate is not a number");
      }
      const Vec3 p(h[k].get<double>(), h[k + 1].get<double>(), h[k + 2].get<double>());
      if (!p.allFinite()) return R::failure(path + ": a hull coordinate is not finite");
      pts.push_back(p);
    }
    hulls.push_back(std::move(pts));
  }
  return hulls;
}

}  // namespace

Result<HullCacheResult> decomposeHullsCached(const TriangleMesh& mesh,
                                             const sim::HullOptions& options,
                                             const std::string& cacheDir, const std::string& label,
                                             bool progress) {
  using R = Result<HullCacheResult>;
  const std::string key = std::string(kHullCacheVersion) + "|" + sim::hullOptionsKey(options) +
                          "|mesh=" + hex(meshHash(mesh));
  HullCacheResult out;
  out.file = cachePath(cacheDir, key, ".hulls.json");
  if (!out.file.empty() && std::filesystem::exists(out.file)) {
    Result<sim::ConvexHullSet> cached = readHullCache(out.file, key);
    if (cached.ok()) {
      out.hulls = std::make_shared<const sim::ConvexHullSet>(std::move(*cached));
      out.fromCache = true;
      return out;
    }
    if (progress) std::fprintf(stderr, "scenes: %s; recomputing\n", cached.error().c_str());
  }
  if (progress) {
    std::fprintf(stderr,
                 "scenes: convex decomposition of %s (%d triangles, simplified to ≤ %d)...\n",
                 label.c_str(), mesh.numTriangles(), options.targetTriangles);
  }
  Result<sim::HullDecompositionResult> d = sim::decomposeConvexHulls(mesh, options);
  if (!d.ok()) return R::failure(label + ": " + d.error());
  if (progress) {
    std::size_t points = 0;
    for (const auto& h : d->hulls) points += h.size();
    std::fprintf(stderr, "scenes: %s -> %zu hulls (%zu points) from %d triangles in %.1f s\n",
                 label.c_str(), d->hulls.size(), points, d->simplifiedTriangles, d->seconds);
  }
  if (!out.file.empty()) {
    nlohmann::json j;
    j["key"] = key;
    j["simplified_triangles"] = d->simplifiedTriangles;
    j["simplified_vertices"] = d->simplifiedVertices;
    j["hulls"] = nlohmann::json::array();
    for (const std::vector<Vec3>& h : d->hulls) {
      nlohmann::json flat = nlohmann::json::array();
      for (const Vec3& p : h) {
        flat.push_back(p.x());
        flat.push_back(p.y());
        flat.push_back(p.z());
      }
      j["hulls"].push_back(std::move(flat));
    }
    std::error_code ec;
    std::filesystem::create_directories(cacheDir, ec);
    Status st = io::writeFileAtomic(out.file, j.dump() + "\n");
    if (!st.ok() && progress) {
      std::fprintf(stderr, "scenes: warning: hull cache not written: %s\n", st.error().c_str());
    }
  }
  out.hulls = std::make_shared<const sim::ConvexHullSet>(std::move(d->hulls));
  return out;
}

}  // namespace ssv::scenes
