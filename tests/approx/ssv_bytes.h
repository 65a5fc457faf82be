#pragma once
// The bytes of a list of SSVs (kind, then the struct), for bit-identity checks in tests.
#include <string>
#include <variant>
#include <vector>

#include "ssv/geometry/ssv.h"

namespace ssv::approx::test {

inline std::string ssvBytes(const std::vector<SSV>& v) {
  std::string out;
  for (const SSV& s : v)
    std::visit(
        [&](const auto& x) {
          out.push_back(static_cast<char>(kindOf(SSV(x))));
          out.append(reinterpret_cast<const char*>(&x), sizeof(x));
        },
        s);
  return out;
}

}  // namespace ssv::approx::test
