#pragma once
// The subcommands of the pcl_ibs tool.
#include <vector>

namespace pcl_ibs_cli {

struct Command {
  const char* name;
  int (*run)(int argc, char** argv); ///< argv[0] is the command name
};

int runCompute(int argc, char** argv);
int runRender(int argc, char** argv);
int runFeatures(int argc, char** argv);
int runDataset(int argc, char** argv);
int runClassify(int argc, char** argv);
int runSection(int argc, char** argv);
int runSCF(int argc, char** argv);
int runSCFBands(int argc, char** argv);
int runSynthesize(int argc, char** argv);
int runHierarchy(int argc, char** argv);
int runIndex(int argc, char** argv);
int runQuery(int argc, char** argv);

inline const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      {"compute", runCompute},   {"features", runFeatures},  {"dataset", runDataset},
      {"classify", runClassify}, {"render", runRender},      {"section", runSection},
      {"scf", runSCF},           {"scf-bands", runSCFBands}, {"synthesize", runSynthesize}, {"hierarchy", runHierarchy},
      {"index", runIndex},       {"query", runQuery}};
  return all;
}

} // namespace pcl_ibs_cli
