#pragma once
// Registry of `ssv` subcommands. Each command lives in its own cli/<name>_command.cpp and is
// listed in commands.cpp.
#include <string>
#include <vector>

namespace CLI {
class App;
}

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

/// Exit codes shared by the commands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  ///< bad input file, failed computation or write
inline constexpr int kExitUsage = 2;    ///< unknown option, missing or impossible value

/// Parses `argv` with `app`. Returns −1 to continue, or the exit code to return now: 0 after
/// --help (printed on stdout), kExitUsage after a parse error, reported as ONE line on stderr
/// ("ssv <command>: <problem> (run 'ssv <command> --help')").
int parseCommandLine(CLI::App& app, int argc, char** argv);

}  // namespace ssv::cli
