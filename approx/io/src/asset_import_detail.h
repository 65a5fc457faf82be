#pragma once
/// \file
/// Internal: the steps behind importAsset (asset_import.h).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "ssv/geometry/result.h"
#include "ssv/io/asset_import.h"

struct aiScene;

namespace ssv::io::detail {

/// The file the library may open for the name `file` it asks for (absolute, or relative to
/// `folder`, the canonical folder of the asset): a regular file inside `folder`
/// (resolveAssetReference), else nullopt.
std::optional<std::filesystem::path> resolveImportedFile(const std::filesystem::path& folder,
                                                         const std::string& file);

/// Runs the library in this process on the file `path`, or on `bytes` named `path` when
/// `fromMemory` (its extension selects the importer).
Result<ImportedMesh> importInProcess(const std::string& path, std::string_view bytes,
                                     bool fromMemory);

/// Appends every triangle of every node of `scene` (node transforms applied, one part per node
/// holding triangles) and the scene's counts and declared up axis and unit to `out`. Fails,
/// with a message whose reason is true, when there is no triangle.
Status collectScene(const aiScene& scene, ImportedMesh& out);

/// importInProcess in a forked child; the mesh comes back through a pipe. A child that dies
/// (signal, exit without a mesh) or outlives `timeoutSeconds` (0 = no limit) fails this file.
Result<ImportedMesh> importIsolated(const std::string& path, unsigned timeoutSeconds);

/// The wire format between child and parent (exposed for tests of the parent's parser).
std::string encodeImported(const Result<ImportedMesh>& r);
/// Parses encodeImported's bytes, checking every count and index against the bytes present.
Result<ImportedMesh> decodeImported(std::string_view bytes, const std::string& path);

}  // namespace ssv::io::detail
