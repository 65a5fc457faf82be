#pragma once
/// \file
/// Mesh readers: OFF, OBJ, STL (ascii + binary), PLY (ascii + binary), glTF/GLB (every triangle
/// primitive of the default scene with node transforms applied). Format chosen by extension
/// (case-insensitive), with content sniffing for STL ascii/binary and PLY encodings.
/// Polygons are fan-triangulated. Exactly coincident vertices are welded (STL always; others
/// keep their indexing). Errors name the file and the problem in one line.

#include <string>

#include "ssv/geometry/result.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::io {

struct ReadMeshOptions {
  bool weldCoincident = true;  ///< merge vertices with bit-identical coordinates (all formats)
};

/// Reads a triangle mesh from `path`. Refuses empty files, truncated data, non-finite
/// coordinates, indices out of range, and files with no triangles.
Result<TriangleMesh> readMesh(const std::string& path, const ReadMeshOptions& options = {});

/// Writes a mesh as OFF or binary STL or OBJ (by extension) atomically (tests, tools).
Status writeMesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace ssv::io
