#include "ssv/io/asset_path.h"

#include <algorithm>
#include <system_error>

namespace ssv::io {

namespace fs = std::filesystem;

bool isInsideFolder(const fs::path& folder, const fs::path& target) {
  const auto [f, t] = std::mismatch(folder.begin(), folder.end(), target.begin(), target.end());
  // Every component of the folder matched; a trailing "" (folder given with a final '/') too.
  return f == folder.end() || (std::next(f) == folder.end() && f->empty());
}

Result<fs::path> resolveAssetReference(const fs::path& folder, std::string_view reference,
                                       std::uintmax_t maxBytes) {
  using R = Result<fs::path>;
  if (reference.empty()) return R::failure("is empty");
  if (reference.find('\0') != std::string_view::npos) return R::failure("contains a NUL byte");
  const fs::path ref(reference);
  if (ref.is_absolute() || ref.has_root_name()) {
    return R::failure("is an absolute path (only files in the asset's folder may be referenced)");
  }
  std::error_code ec;
  const fs::path base = fs::canonical(folder.empty() ? fs::path(".") : folder, ec);
  if (ec) return R::failure("cannot be resolved (the asset's folder: " + ec.message() + ")");
  const fs::path target = fs::weakly_canonical(base / ref, ec);
  if (ec) return R::failure("cannot be resolved (" + ec.message() + ")");
  if (!isInsideFolder(base, target)) {
    return R::failure("leaves the asset's folder (resolves to " + target.string() + ")");
  }
  const fs::file_status st = fs::status(target, ec);
  if (ec || st.type() == fs::file_type::not_found) return R::failure("does not exist");
  if (st.type() == fs::file_type::directory) return R::failure("is a folder, not a file");
  if (st.type() != fs::file_type::regular) {
    return R::failure("is not a regular file (a device, fifo or socket)");
  }
  const std::uintmax_t size = fs::file_size(target, ec);
  if (ec) return R::failure("cannot be read (" + ec.message() + ")");
  if (size > maxBytes) {
    return R::failure("has " + std::to_string(size) + " bytes, more than the " +
                      std::to_string(maxBytes) + " declared");
  }
  return target;
}

Result<fs::path> resolveReferencedMesh(const fs::path& assetFolder, const std::string& reference) {
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  std::string firstError;
  for (const fs::path& folder : {assetFolder, cwd}) {
    std::string relative = reference;
    if (fs::path(reference).is_absolute()) {  // its place relative to this folder
      const fs::path target = fs::weakly_canonical(reference, ec);
      const fs::path base = fs::canonical(folder.empty() ? fs::path(".") : folder, ec);
      relative = ec ? std::string() : target.lexically_relative(base).string();
      if (relative.empty()) relative = reference;  // refused below as absolute
    }
    Result<fs::path> r = resolveAssetReference(folder, relative);
    if (r) return r;
    if (firstError.empty()) firstError = r.error();
  }
  return Result<fs::path>::failure("'" + reference + "' " + firstError);
}

}  // namespace ssv::io
