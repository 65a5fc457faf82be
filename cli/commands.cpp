#include "commands.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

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

int parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    for (char& c : what) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    std::fprintf(stderr, "ssv %s: %s (run 'ssv %s --help')\n", app.get_name().c_str(),
                 what.c_str(), app.get_name().c_str());
    return kExitUsage;
  }
  return -1;
}

}  // namespace ssv::cli
