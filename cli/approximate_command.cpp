#include "commands.h"
#include <cstdio>

namespace ssv::cli {
// Placeholder until the command lands.
int runApproximate(int, char**) {
  std::fprintf(stderr, "ssv approximate: not built yet\n");
  return 1;
}
}  // namespace ssv::cli
