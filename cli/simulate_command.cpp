#include "commands.h"
#include <cstdio>

namespace ssv::cli {
// Placeholder until the command lands.
int runSimulate(int, char**) {
  std::fprintf(stderr, "ssv simulate: not built yet\n");
  return 1;
}
}  // namespace ssv::cli
