#pragma once
/// \file
/// The `ssv approximate MESH` pipeline around approx::approximate, shared by the CLI and the
/// Python module so both write the same `.ssv.json` bytes: read + range check + prepare the
/// mesh, then the approximation document (SSVs, input-triangle regions, error and stats).

#include <functional>
#include <string>

#include "ssv/approx/approximate.h"
#include "ssv/geometry/result.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/io/asset_import.h"
#include "ssv/io/mesh_validate.h"
#include "ssv/io/ssv_json.h"

namespace ssv::scenes {

/// A mesh as read from a file and as prepared for the approximation.
struct MeshInput {
  std::string path;           ///< as given (the document's "source"; used in messages)
  TriangleMesh input;         ///< as read (times `scale`)
  io::PreparedMesh prepared;  ///< validated, oriented, degenerate triangles dropped
  io::MeshSourceInfo source;  ///< the reader, the file's declared up axis and unit
  double scale = 1.0;         ///< factor applied to the file's coordinates (> 0)
};

/// One line when the mesh's coordinates are outside what the pipeline can compute with (any
/// |coordinate| > 1e100, or a largest bounding-box side < 1e-100); "" otherwise.
std::string checkCoordinateRange(const TriangleMesh& mesh, const std::string& path);

/// Validates `input` (read from `path`): coordinate range, then io::prepareMesh. `say`
/// receives "validating N triangles" and one "warning: …" per fix. Fails with the one-line
/// message of the CLI.
Result<MeshInput> prepareMeshInput(TriangleMesh input, const std::string& path,
                                   const io::PrepareMeshOptions& options,
                                   const std::function<void(const std::string&)>& say);

/// Reads `path` (say: "reading PATH"), multiplies its coordinates by `scale` (> 0), then
/// prepareMeshInput.
Result<MeshInput> readMeshInput(const std::string& path, const io::PrepareMeshOptions& options,
                                const std::function<void(const std::string&)>& say,
                                double scale = 1.0);

/// The "source" keys of the document of `mesh`: path, counts, defects, reader, declared frame,
/// scale.
void setSource(io::ApproximationFile& file, const MeshInput& mesh);

/// Region of every input triangle from the regions of the kept ones (`originalTriangle`):
/// dropped triangles take the smallest region among their vertex neighbours (repeated until
/// stable), isolated ones that of the nearest kept triangle by centroid.
std::vector<int> regionsOfInput(const TriangleMesh& input, const std::vector<int>& originalTriangle,
                                const std::vector<int>& region);

/// The `.ssv.json` document of `result` (computed from `mesh.prepared.mesh` with `options`):
/// source counts, SSVs, one region per input triangle, error, medial axis and the stats of
/// `ssv approximate --json` (`level` is the preset's name, recorded for medial / auto).
io::ApproximationFile approximationFile(const MeshInput& mesh,
                                        const approx::ApproximateResult& result,
                                        const approx::ApproximateOptions& options,
                                        const std::string& level);

}  // namespace ssv::scenes
