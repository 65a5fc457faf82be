#include "commands.h"
#include <cstdio>

namespace ssv::cli {
// Placeholder until the command lands.
int runEdit(int, char**) {
  std::fprintf(stderr, "ssv edit: not built yet\n");
  return 1;
}
}  // namespace ssv::cli
