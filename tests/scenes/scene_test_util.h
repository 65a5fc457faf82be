#pragma once
// Helpers shared by the scene tests.
#include <filesystem>
#include <string>

namespace ssv::scenes::test {

/// An empty folder SSV_BINARY_DIR/<group>/<name> (removed and recreated).
inline std::string freshDir(const std::string& group, const std::string& name) {
  const std::string d = std::string(SSV_BINARY_DIR) + "/" + group + "/" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace ssv::scenes::test
