#pragma once
// The subcommands of the pcl_ibs tool.
#include <vector>

namespace pcl_ibs_cli {

struct Command {
  const char* name;
  const char* summary;               ///< one line for `pcl_ibs --help`
  int (*run)(int argc, char** argv); ///< argv[0] is the command name
};

int runCompute(int argc, char** argv);
int runSegment(int argc, char** argv);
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
int runRetrieval(int argc, char** argv);
int runOracle(int argc, char** argv);
int runMotion(int argc, char** argv);

inline const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      {"compute", "compute the Interaction Bisector Surface of a scene", runCompute},
      {"segment", "the objects a scene is prepared into (a scan segmented), as a labelled cloud",
       runSegment},
      {"features", "relation descriptors of an object w.r.t. the others", runFeatures},
      {"dataset", "write data sets: object pairs (16 classes), scenes with roles", runDataset},
      {"classify", "train, apply and evaluate the relationship classifier", runClassify},
      {"render", "render a scene and its IBS to a PNG image", runRender},
      {"section", "draw a planar cut through a scene and its IBS to a PNG", runSection},
      {"scf", "shape coverage feature of query points around an object", runSCF},
      {"scf-bands", "how the SCF converges with the ray grid's bandwidth (fig. 6.12)", runSCFBands},
      {"synthesize", "scenes like an example, from candidate objects (thesis 6.4)", runSynthesize},
      {"oracle", "judge synthesis results by geometry alone (no IBS, no classifier)", runOracle},
      {"hierarchy", "the scene's objects grouped level by level by shared IBS (thesis 4.2)",
       runHierarchy},
      {"index", "add scenes to a retrieval index (SQLite; mpirun shares them out), list it",
       runIndex},
      {"query", "objects of an index ranked by how alike their relations are (thesis 4.3)",
       runQuery},
      {"retrieval", "precision-recall of retrieval by ground-truth role (thesis 4.3.4)",
       runRetrieval},
      {"motion", "per-frame IBS of a character and objects, body-region vectors (thesis 5.3)",
       runMotion}};
  return all;
}

} // namespace pcl_ibs_cli
