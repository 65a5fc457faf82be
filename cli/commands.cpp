#include "commands.h"

namespace ssv::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> kCommands = {
      {"approximate", runApproximate},
      {"info", runInfo},
      {"view", runView},
      {"edit", runEdit},
      {"simulate", runSimulate},
  };
  return kCommands;
}

}  // namespace ssv::cli
