#include "commands.h"
#include <cstdio>

namespace ssv::cli {
// Placeholder until the command lands.
int runInfo(int, char**) {
  std::fprintf(stderr, "ssv info: not built yet\n");
  return 1;
}
}  // namespace ssv::cli
