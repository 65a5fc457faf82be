#pragma once
/// \file
/// Files that an asset references (a .gltf's external buffers, an .ssv.json's source mesh): a
/// reference may only reach a regular file inside the asset's own folder, so a hostile asset
/// cannot pull /etc/hostname, a device or a folder into a mesh.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "ssv/geometry/result.h"

namespace ssv::io {

/// Resolves `reference` (a relative path written inside an asset, already URI-decoded) against
/// `folder` (the asset's folder; "" = the current directory). Refuses, with a message that
/// completes "'REF' ..." (e.g. "leaves the asset's folder"): an empty reference, a NUL byte,
/// an absolute path, a target missing, outside the canonical folder after resolving `..` and
/// symlinks (std::filesystem::weakly_canonical), a folder, a device, fifo or socket, and a
/// regular file larger than `maxBytes`. Returns the canonical path of the file.
Result<std::filesystem::path> resolveAssetReference(const std::filesystem::path& folder,
                                                    std::string_view reference,
                                                    std::uintmax_t maxBytes = UINTMAX_MAX);

/// A mesh file named inside a document (an .ssv.json's "source.path", as `ssv approximate`
/// recorded the path it was given; a scene file's body "mesh"): resolved with
/// resolveAssetReference in the document's folder `assetFolder`, else in the current directory;
/// an absolute path must lie inside one of the two. So a document from elsewhere cannot make
/// the toolkit open /etc/... or a device. The error reads "'REF' <problem>".
Result<std::filesystem::path> resolveReferencedMesh(const std::filesystem::path& assetFolder,
                                                    const std::string& reference);

/// True when the canonical path `target` lies inside (or is) the canonical folder `folder`.
bool isInsideFolder(const std::filesystem::path& folder, const std::filesystem::path& target);

}  // namespace ssv::io
