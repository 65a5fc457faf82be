// The `ssv` command. Subcommands are registered in cli/commands.h.
#include <cstdio>
#include <cstring>
#include <string>

#include "commands.h"

namespace {
void usage(FILE* out) {
  std::fprintf(out,
               "usage: ssv <command> [options]\n"
               "commands:\n"
               "  approximate MESH -o OUT.ssv.json [...]   fit swept sphere volumes to a mesh\n"
               "  info MESH [--json]                        validate a mesh and print its report\n"
               "  view, edit, simulate                      see 'ssv <command> --help'\n"
               "run 'ssv <command> --help' for the options of a command\n");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    usage(stdout);
    return 0;
  }
  for (const ssv::cli::Command& c : ssv::cli::commands()) {
    if (cmd == c.name) return c.run(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "ssv: unknown command '%s' (run 'ssv --help')\n", cmd.c_str());
  return 2;
}
