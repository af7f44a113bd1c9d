// pcl_ibs: command-line front end. Each subcommand lives in its own file; this one dispatches.
#include "commands.h"

#include <cstdio>
#include <cstring>
#include <string>

namespace {
void printUsage(std::FILE* out) {
  std::fprintf(out, "usage: pcl_ibs <command> [options]\n\ncommands:\n");
  for (const auto& c : pcl_ibs_cli::commands())
    std::fprintf(out, "  %-11s %s\n", c.name, c.summary);
  std::fprintf(out, "\nRun 'pcl_ibs <command> --help' for a command's options.\n");
}
} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(stderr);
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    printUsage(stdout);
    return 0;
  }
  for (const auto& c : pcl_ibs_cli::commands())
    if (command == c.name)
      return c.run(argc - 1, argv + 1);
  std::fprintf(stderr, "pcl_ibs: error: unknown command '%s' (see 'pcl_ibs --help')\n",
               command.c_str());
  return 2;
}
