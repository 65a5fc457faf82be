#pragma once
/// \file
/// The `.ssv.json` file (format "ssv-approximation", version 1):
/// {"format":"ssv-approximation","version":1,
///  "source":{"path","triangles","vertices"},
///  "ssvs":[{"type":"point"|"line"|"rectangle","radius":r,"points":[[x,y,z],...]}],
///  "triangle_region":[one int per input triangle, index into ssvs],
///  "error":{"epsilon","epsilon1","epsilon2","hausdorff","bbox_diagonal", ...},
///  "stats":{...}, optional "medial_axis":{"points","radius","region"}}
/// A point has 1 point, a line its 2 endpoints, a rectangle 3 corners p0, p1, p2 with core
/// {p0 + s(p1−p0) + t(p2−p0)} and (p1−p0) ⟂ (p2−p0). Coordinates in the mesh's units.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssv/geometry/result.h"
#include "ssv/geometry/ssv.h"

namespace ssv::io {

/// The `.ssv.json` format version this build reads and writes ("version" key).
inline constexpr int kSsvJsonFormatVersion = 1;

/// The union-based error (issue 21): the mesh surface M against the surface ∂U of the union U
/// of the SSVs, in mesh units. See ssv::approx::computeError for how each term is sampled.
struct UnionError {
  double epsilon = 0.0;    ///< ½(meshToSsv + ssvToMesh)
  double meshToSsv = 0.0;  ///< mean distance of the mesh vertices to ∂U
  double ssvToMesh = 0.0;  ///< mean distance of samples on ∂U to M
  double hausdorff = 0.0;  ///< max of both directions (two-sided Hausdorff, sampled)
};

struct ApproximationError {
  double epsilon = 0.0;    ///< ½(ε₁+ε₂), eq. (2)
  double epsilon1 = 0.0;   ///< eq. (3): mean |d_i − r| of vertices to their SSV
  double epsilon2 = 0.0;   ///< eq. (4): mean distance of SSV samples to nearest region vertex
  double hausdorff = 0.0;  ///< two-sided Hausdorff between mesh vertices/samples and SSVs
  double bboxDiagonal = 0.0;
  std::optional<double> iou;  ///< volume IoU of the SSV union vs the mesh interior
  /// "union_*" keys; absent in files written before issue 21.
  std::optional<UnionError> unionError;
};

struct MedialAxisData {
  std::vector<Vec3> points;
  std::vector<double> radius;
  std::vector<int> region;
};

struct ApproximationFile {
  std::string sourcePath;
  int sourceTriangles = 0;
  int sourceVertices = 0;
  std::vector<SSV> ssvs;
  std::vector<int> triangleRegion;  ///< one per input triangle, index into ssvs
  ApproximationError error;
  nlohmann::json stats = nlohmann::json::object();
  std::optional<MedialAxisData> medialAxis;
};

/// Serialises to the version-1 JSON text (deterministic: fixed key order, shortest round-trip
/// number formatting).
std::string toJsonText(const ApproximationFile& file);
nlohmann::json toJson(const ApproximationFile& file);

/// Parses and validates (types, counts, perpendicular rectangle edges, indices in range).
/// Errors name `path` and the offending field.
Result<ApproximationFile> parseApproximation(const std::string& text, const std::string& path);
Result<ApproximationFile> readApproximation(const std::string& path);
Status writeApproximation(const std::string& path, const ApproximationFile& file);

/// SSV <-> JSON object {"type","radius","points"}.
nlohmann::json ssvToJson(const SSV& s);
Result<SSV> ssvFromJson(const nlohmann::json& j, const std::string& where);

}  // namespace ssv::io
