#pragma once
/// \file
/// The edit-script file format and the `.ssv.json` of an edited approximation.
///
/// An edit script is a JSON list of edits (ssv/approx/edit_script.h):
///   {"op":"cut"|"merge","camera":{...},"stroke":[[x,y],...]}  stroke in the camera's NDC;
///   {"op":"grow","level":"tight"|"balanced"|"coarse","max_ssvs":N,"grid":G}.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssv/approx/camera.h"
#include "ssv/approx/edit_script.h"
#include "ssv/approx/segmentation.h"
#include "ssv/geometry/result.h"
#include "ssv/io/ssv_json.h"

namespace ssv::io {

using approx::Camera;
using approx::Edit;
using approx::EditScript;

/// {"eye":[x,y,z],"target":[..],"up":[..],"fovy_deg":f,"aspect":a,"near":n,"far":f}.
nlohmann::json cameraToJson(const Camera& camera);
/// Parses the object written by cameraToJson (missing optional keys keep defaults; eye and
/// target are required). Errors name `where` and the field.
Result<Camera> cameraFromJson(const nlohmann::json& j, const std::string& where);

nlohmann::json editToJson(const Edit& edit);
nlohmann::json editScriptToJson(const EditScript& script);
/// Deterministic text (2-space indent, shortest round-trip numbers, trailing newline).
std::string editScriptToText(const EditScript& script);
/// Parses one edit; errors name `where` (e.g. "edits.json: edit 3") and the field.
Result<Edit> editFromJson(const nlohmann::json& j, const std::string& where);
/// Parses a JSON list of edits; errors name `path`.
Result<EditScript> parseEditScript(const std::string& text, const std::string& path);
Result<EditScript> readEditScript(const std::string& path);
/// Writes atomically.
Status writeEditScript(const std::string& path, const EditScript& script);

/// Where the edited (prepared) mesh came from, for the .ssv.json.
struct EditSource {
  std::string meshPath;    ///< recorded as the file's source
  int inputTriangles = 0;  ///< triangles / vertices of the mesh as read
  int inputVertices = 0;
  std::vector<int> originalTriangle;  ///< prepared triangle → input triangle (empty = identity)
  std::string baseName;               ///< approx::EditBase::name
  std::string level = "balanced";     ///< stats only
  int maxSSVs = 0;                    ///< stats only
};

/// The .ssv.json content of an edited approximation: SSVs, error, medial points, one region
/// per INPUT triangle (input triangles dropped by prepareMesh take the region of the closest
/// lower-numbered kept one, else 0), stats {"method":"edit","base","level","max_ssvs","edits"}.
ApproximationFile editedApproximationFile(const approx::EditedApproximation& edited,
                                          const EditSource& source);

/// Deterministic JSON text of a segmentation (labels, medial points, neighbours) for
/// comparisons and debugging.
std::string segmentationToJsonText(const approx::Segmentation& segmentation);

}  // namespace ssv::io
