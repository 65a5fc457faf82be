#include "commands.h"
#include <cstdio>

namespace ssv::cli {
// Placeholder until the command lands.
int runView(int, char**) {
  std::fprintf(stderr, "ssv view: not built yet\n");
  return 1;
}
}  // namespace ssv::cli
