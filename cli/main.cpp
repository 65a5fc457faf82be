// The `ssv` command. Subcommands are registered in cli/commands.h.
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include "commands.h"
#include "ssv/geometry/version.h"
#include "ssv/io/ssv_json.h"

namespace {
void usage(FILE* out) {
  std::fprintf(out,
               "usage: ssv <command> [options]\n"
               "commands:\n"
               "  approximate MESH -o OUT.ssv.json [...]   fit swept sphere volumes to a mesh\n"
               "  info MESH [--json]                        validate a mesh and print its report\n"
               "  view, edit, simulate                      see 'ssv <command> --help'\n"
               "  --version                                 toolkit, format and Bullet build\n"
               "run 'ssv <command> --help' for the options of a command\n");
}
// "ssv approximate x.gltf" for an error line: the command and its first argument (the file).
std::string commandLine(int argc, char** argv) {
  std::string s = std::string("ssv ") + argv[1];
  if (argc > 2) s += std::string(" ") + argv[2];
  return s;
}

// One line, however many lines the exception's text has.
std::string oneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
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
  if (cmd == "--version") {
    // e.g. "Bullet 3.24 source thread-safe double" or "Bullet 3.24 system double".
    std::printf("ssv %s\n.ssv.json format %d\nBullet %s %s%s %s\n", ssv::kToolkitVersion,
                ssv::io::kSsvJsonFormatVersion, ssv::kBulletVersion, ssv::kBulletBuild,
                ssv::kBulletThreadSafe ? " thread-safe" : "", ssv::kBulletPrecision);
    return 0;
  }
  // No exception leaves main: out of memory (a hostile input that slipped past the readers'
  // checks) or any other exception is a one-line error and exit 1. Outputs are only written
  // whole (writeFileAtomic), so nothing partial is left behind.
  try {
    for (const ssv::cli::Command& c : ssv::cli::commands()) {
      if (cmd == c.name) return c.run(argc - 1, argv + 1);
    }
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory (the input is too large or malformed)\n",
                 commandLine(argc, argv).c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", commandLine(argc, argv).c_str(),
                 oneLine(e.what()).c_str());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "%s: internal error (unknown exception)\n",
                 commandLine(argc, argv).c_str());
    return 1;
  }
  std::fprintf(stderr, "ssv: unknown command '%s' (run 'ssv --help')\n", cmd.c_str());
  return 2;
}
