// pcl_ibs: command-line front end. Each subcommand lives in its own file; this one dispatches.
#include "commands.h"

#include <cstdio>
#include <cstring>
#include <string>

namespace {
void printUsage(std::FILE* out) {
  std::fprintf(out,
               "usage: pcl_ibs <command> [options]\n\n"
               "commands:\n"
               "  compute   compute the Interaction Bisector Surface of a scene\n"
               "  features  relation descriptors of an object w.r.t. the others\n"
               "  dataset   write the 16-class benchmark of object pairs\n"
               "  classify  train, apply and evaluate the relationship classifier\n"
               "  render    render a scene and its IBS to a PNG image\n"
               "  section   draw a planar cut through a scene and its IBS to a PNG\n"
               "  scf       shape coverage feature of query points around an object\n"
               "  scf-bands how the SCF converges with the ray grid's bandwidth (fig. 6.12)\n"
               "  synthesize scenes like an example, from candidate objects (thesis 6.4)\n"
               "  hierarchy the scene's objects grouped level by level by shared IBS (4.2)\n"
               "  index     add scenes to a retrieval index (SQLite; mpirun shares them out), list it\n"
               "  query     objects of an index ranked by how alike their relations are (4.3)\n\n"
               "Run 'pcl_ibs <command> --help' for a command's options.\n");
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
