#pragma once
/// \file
/// Assets in the formats games and film tools export (FBX, COLLADA, .blend, 3DS, X, B3D, MD2,
/// MD5, IQM, LWO, ... every format the Open Asset Import Library reads), besides the toolkit's
/// own readers for OFF/OBJ/STL/PLY/glTF/GLB (mesh_io.h). The library opens files only through
/// an IOSystem that reaches regular files inside the asset's own folder (the rule of
/// asset_path.h). Node transforms are applied; coordinates are the file's own, in its own
/// units, as the library imports them by default (no global scale, no axis conversion).
///
/// A hostile file may crash a third-party parser: importAsset runs the library in a forked
/// child process by default, so such a file fails with a one-line error and the caller (a batch
/// of assets) goes on.

#include <string>
#include <string_view>
#include <vector>

#include "ssv/geometry/result.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::io {

/// What a mesh file holds besides its triangles (reported by `ssv info`, recorded in the
/// .ssv.json `source`).
struct MeshSourceInfo {
  std::string format;  ///< "OFF", "glTF", or the library's importer name ("Autodesk FBX Importer")
  int nodes = 0;       ///< nodes of the scene graph (0: the format has none)
  int meshes = 0;      ///< meshes in the file (0: not counted by the reader)
  /// The up axis the file declares ("+Y", "-Z", ...); "" when it declares none.
  std::string upAxis;
  /// Metres per file unit as the file declares it (FBX UnitScaleFactor, COLLADA <unit>); 0
  /// when it declares none. The coordinates are never rescaled by it.
  double unitMeters = 0;
  /// One name per part: a node holding triangles (its name, or "node<i>" when unnamed). Empty
  /// for the toolkit's own readers (the whole file is one part).
  std::vector<std::string> partNames;
  /// Per triangle of the mesh, its index in partNames (empty when partNames is).
  std::vector<int> trianglePart;
};

/// A mesh and where it came from.
struct ImportedMesh {
  TriangleMesh mesh;  ///< every triangle of every node, in the file's coordinates
  MeshSourceInfo source;
};

struct ImportOptions {
  /// Run the library in a forked child process that sends the mesh back through a pipe: a
  /// crash, abort or hang (more than timeoutSeconds) there fails this file only. Off runs it in
  /// this process (fuzzing, where the crash is the finding).
  bool isolate = true;
  /// Wall-clock limit of the isolated import, seconds (0 = none).
  unsigned timeoutSeconds = 300;
};

/// True when the file's extension (case-insensitive) is one the library reads and the toolkit
/// has no reader of its own for (.fbx, .dae, .blend, .3ds, .x, .b3d, .md2, .md5mesh, .iqm, ...).
bool isImportedFormat(const std::string& path);

/// The extensions isImportedFormat accepts, space separated ("*.3d *.3ds ..."), for messages.
std::string importedFormatList();

/// Imports every triangle of every node of the default scene of `path` (an isImportedFormat
/// file). Vertices are not welded (readMesh welds). Errors are one line naming the file: the
/// library's own message, "no triangles: a point cloud", "no triangles: only lines", "no
/// triangles: no meshes in the file", "the importer crashed (signal 11)", ...
Result<ImportedMesh> importAsset(const std::string& path, const ImportOptions& options = {});

/// The same from bytes in memory, always in this process; `name`'s extension selects the
/// importer, its folder is where references may be opened (restricted as for a file).
Result<ImportedMesh> importAssetFromMemory(std::string_view bytes, const std::string& name);

}  // namespace ssv::io
