#pragma once
/// \file
/// The `.ssv.json` file (format "ssv-approximation", version kSsvJsonFormatVersion):
/// {"format":"ssv-approximation","version":2,
///  "source":{"path","triangles","vertices","format","up_axis","unit_m","scale", since version 2
///            optional "defects":{"boundary_edges","non_manifold_edges","non_manifold_vertices",
///            "components","flipped_patches","non_orientable"}},
///  "ssvs":[{"type":"point"|"line"|"rectangle","radius":r,"points":[[x,y,z],...]}],
///  "triangle_region":[one int per input triangle, index into ssvs],
///  "error":{"epsilon","epsilon1","epsilon2","hausdorff","bbox_diagonal", ...},
///  "stats":{...}, optional "medial_axis":{"points","radius","region"}}
/// A point has 1 point, a line its 2 endpoints, a rectangle 3 corners p0, p1, p2 with core
/// {p0 + s(p1−p0) + t(p2−p0)} and (p1−p0) ⟂ (p2−p0). Coordinates in the mesh's units times
/// source.scale (`ssv approximate --scale`); source.up_axis and source.unit_m are what the file
/// declares (null: nothing declared), source.format the reader's name (version 2 on).
///
/// Versioning (docs/formats.md): the version moves whenever keys are added; the reader accepts
/// every version from 1 to kSsvJsonFormatVersion (a key added after a file's version is
/// optional for that file) and refuses newer ones with a one-line error.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssv/approx/error.h"
#include "ssv/approx/segmentation.h"
#include "ssv/geometry/result.h"
#include "ssv/geometry/ssv.h"
#include "ssv/io/mesh_validate.h"

namespace ssv::io {

/// The `.ssv.json` format version this build writes (and the newest it reads).
inline constexpr int kSsvJsonFormatVersion = 2;

/// The contents of one `.ssv.json` file.
struct ApproximationFile {
  std::string sourcePath;
  int sourceTriangles = 0;
  int sourceVertices = 0;
  std::optional<MeshDefects> sourceDefects;  ///< the input's defects (prepareMesh), when known
  std::string sourceFormat;     ///< the reader's name ("OFF", "Autodesk FBX Importer"); "" unknown
  std::string sourceUpAxis;     ///< declared up axis of the file ("+Y"); "" none declared
  double sourceUnitMeters = 0;  ///< declared metres per file unit; 0 none declared
  double sourceScale = 1;       ///< factor applied to the file's coordinates (> 0)
  std::vector<SSV> ssvs;
  std::vector<int> triangleRegion;  ///< one per input triangle, index into ssvs
  approx::ApproximationError error;
  nlohmann::json stats = nlohmann::json::object();
  std::optional<approx::MedialAxisData> medialAxis;
};

/// Serialises to the current version's JSON text (deterministic: fixed key order, shortest
/// round-trip number formatting).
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
