#pragma once
/// \file
/// Mesh readers: OFF, OBJ, STL (ascii + binary), PLY (ascii + binary), glTF/GLB (every triangle
/// primitive of the default scene with node transforms applied), and every other format the Open
/// Asset Import Library reads (FBX, COLLADA, .blend, 3DS, X, ...: asset_import.h, imported in a
/// child process). Format chosen by extension
/// (case-insensitive), with content sniffing for STL ascii/binary and PLY encodings.
/// Polygons are fan-triangulated. Exactly coincident vertices are welded: STL and glTF always
/// and imported formats always
/// (they do not share vertices between triangles / primitives / meshes), OFF, OBJ and PLY when
/// ReadMeshOptions::weldCoincident is set (default) and welding does not damage the topology.
/// Errors name the file and the problem in one line ("bunny.stl: truncated binary STL (expected
/// 84+50*1000 bytes, got 3000)").

#include <optional>
#include <string>
#include <string_view>

#include "ssv/geometry/result.h"
#include "ssv/geometry/triangle_mesh.h"
#include "ssv/io/asset_import.h"

namespace ssv::io {

struct ReadMeshOptions {
  /// Merge vertices with exactly equal coordinates in OFF/OBJ/PLY too (STL and glTF are always
  /// welded), unless welding would add more defects (non-manifold edges and vertices, boundary
  /// edges) than it removes (then the file's own indexing is kept). Off keeps the file's own
  /// vertex indexing.
  bool weldCoincident = true;
  /// How imported (non-native) formats are run: in a child process by default.
  ImportOptions import;
};

/// Mesh file formats. glTF covers both .gltf (JSON) and .glb (binary); the content decides.
/// kImported: a format of the Open Asset Import Library (isImportedFormat), by extension.
enum class MeshFormat { kOff, kObj, kStl, kPly, kGltf, kImported };

/// The format for a file name by its extension (case-insensitive: .off .obj .stl .ply .gltf
/// .glb, or one isImportedFormat accepts); nullopt for anything else.
std::optional<MeshFormat> meshFormatFromPath(const std::string& path);

/// Parses a mesh held in memory (fuzzing, tests, archives). `name` prefixes error messages;
/// for glTF and imported formats its folder resolves external references; for kImported its
/// extension selects the importer, which runs in this process.
Result<TriangleMesh> readMeshFromMemory(std::string_view bytes, MeshFormat format,
                                        const std::string& name,
                                        const ReadMeshOptions& options = {});

/// Reads a triangle mesh from `path`. Refuses empty files, truncated data, non-finite
/// coordinates, indices out of range, and files with no triangles.
Result<TriangleMesh> readMesh(const std::string& path, const ReadMeshOptions& options = {});

/// readMesh, and what the file holds besides its triangles: the format's name, for imported
/// formats the node and mesh counts, declared up axis and unit, and one part per node.
Result<ImportedMesh> readMeshWithSource(const std::string& path,
                                        const ReadMeshOptions& options = {});

/// Writes a mesh as OFF or binary STL or OBJ (by extension) atomically (tests, tools).
Status writeMesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace ssv::io
