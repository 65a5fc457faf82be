#pragma once
// Registry of `ssv` subcommands. Each command lives in its own cli/<name>_command.cpp and is
// listed in commands.cpp.
#include <vector>

namespace ssv::cli {

struct Command {
  const char* name;
  int (*run)(int argc, char** argv);  ///< argv[0] is the command name
};

const std::vector<Command>& commands();

int runApproximate(int argc, char** argv);
int runInfo(int argc, char** argv);
int runView(int argc, char** argv);
int runEdit(int argc, char** argv);
int runSimulate(int argc, char** argv);

}  // namespace ssv::cli
