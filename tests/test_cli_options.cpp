// Every command of the pcl_ibs tool takes the options it took when each listed them by hand
// (the lists below are those, as of main f58d611), now that a command's usage text is the one
// list of its options (apps/pcl_ibs/options.h, documentedOptions); and refuses an option it does
// not know in one line. The tool is run as a user runs it.
#include "cli_run.h"
#include "scratch_dir.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace {

struct CommandOptions {
  std::string command; ///< "compute", "motion describe", ...
  std::set<std::string> valued, flags;
};

std::set<std::string> with(std::set<std::string> base, const std::set<std::string>& more) {
  base.insert(more.begin(), more.end());
  return base;
}

const std::set<std::string> kSceneValued = {
    "samples", "refine-rounds", "seed", "sphere-scale", "label-scheme", "unit", "contact-length"};
const std::set<std::string> kSceneFlags = {"keep-all-points", "overwrite", "quiet", "verbose"};
const std::set<std::string> kUp = {"up", "up-from"};
const std::set<std::string> kRetrievalMeasure = {"kernel-power", "weights",   "kernel",
                                                 "pfh",          "direction", "context"};
const std::set<std::string> kMotionShared = {"frames-per-clip",
                                             "body-samples",
                                             "object-samples",
                                             "refinement-rounds",
                                             "keyframe-threshold",
                                             "normalisation",
                                             "w-multi",
                                             "w-pfh",
                                             "threads"};

std::vector<CommandOptions> commands() {
  return {
      {"compute", with(kSceneValued, {"output", "summary", "scene-cloud", "min-weight"}),
       kSceneFlags},
      {"segment", with(kSceneValued, {"output", "summary"}), kSceneFlags},
      {"section", with(kSceneValued, {"output", "normal", "at", "window", "size", "title"}),
       kSceneFlags},
      {"features",
       with(with(kSceneValued, kUp), {"reference", "other", "output", "ibs-samples", "ibs-cloud"}),
       kSceneFlags},
      {"hierarchy",
       with(with(kSceneValued, kUp), {"output", "tau", "contact-spacings", "closeness",
                                      "partner-ratio", "commitments", "picture", "view"}),
       kSceneFlags},
      {"render",
       {"scene-cloud", "ibs", "output", "width", "height", "up", "up-from", "view", "min-weight",
        "crop", "opacity", "label-scheme", "unit"},
       {"overwrite"}},
      {"scf",
       {"points", "open-space", "seed", "output", "bands", "degrees", "pole", "object",
        "label-scheme", "summary", "threads", "render"},
       {"invariant", "overwrite", "quiet"}},
      {"scf-bands",
       {"points", "open-space", "seed", "output", "max-bands", "pole", "object", "label-scheme",
        "summary", "title", "threads"},
       {"overwrite", "quiet"}},
      {"oracle",
       {"relation", "samples", "floor-tolerance", "penetration-depth", "contact", "tucked",
        "scan-contact-gap"},
       {"quiet"}},
      {"query",
       with(kRetrievalMeasure, {"scene", "object", "measure", "depth", "top", "output"}),
       {"overwrite", "quiet"}},
      {"retrieval",
       with(kRetrievalMeasure,
            {"roles", "output", "max-depth", "baseline-depth", "strip-roles", "strip-results"}),
       {"betti-switch", "overwrite", "quiet", "strips"}},
      {"classify",
       with(with(kSceneValued, kUp),
            {"output",           "table",    "labels",      "contact-spacings", "support-gate",
             "table-contact",    "model",    "ibs-samples", "threads",          "complete-support",
             "betti-hole-ratio", "features", "test",        "reference",        "split-seed",
             "max-rounds",       "splits",   "commit",      "layout-samples",   "sets"}),
       kSceneFlags},
      // dataset's parser also took the scene options, none of which any of its subcommands
      // applies ("does not apply" then, "unknown option" now).
      {"dataset",
       {"output", "count", "min-complex", "per-class", "size", "generator", "meshes", "hard-groups",
        "min-objects", "max-objects", "mesh-axes", "desks", "chairs", "lamps", "racks", "bags",
        "samples", "seed", "segment-truth"},
       {"canonical", "overwrite", "quiet"}},
      {"index add",
       with(kSceneValued,
            {"tau", "contact-spacings", "closeness", "partner-ratio", "commitments",
             "distance-range", "importance-range", "local-profile", "max-depth", "threads"}),
       with(kSceneFlags, {"force"})},
      {"motion describe",
       {"output", "frames", "step", "body-samples", "object-samples", "refinement-rounds",
        "shape-samples", "keyframe-threshold", "threads"},
       {"overwrite", "quiet"}},
      {"motion generate",
       {"output", "count", "seed", "set", "classes", "frame-rate", "skeleton", "skeleton-unit"},
       {"overwrite", "quiet"}},
      {"motion scene", {"kind", "unit", "up", "output"}, {"overwrite", "quiet"}},
      {"motion render",
       {"frame", "output", "level", "body-samples", "object-samples", "refinement-rounds", "width",
        "height"},
       {"overwrite"}},
      {"motion retrieve",
       with(kMotionShared, {"query", "measure", "output"}),
       {"overwrite", "quiet"}},
      {"motion report", with(kMotionShared, {"output"}), {"overwrite", "quiet"}},
      {"synthesize",
       {"new",
        "mesh-up",
        "output",
        "top",
        "upright-deg",
        "open-space",
        "feature-points",
        "candidates",
        "seed",
        "threads",
        "view",
        "scan-object",
        "support",
        "label-scheme",
        "free-space-tolerance",
        "completion",
        "max-clearing-shift",
        "max-support-slide",
        "level-facing-cos",
        "stability-band",
        "mesh-unit",
        "size",
        "real-size-change",
        "max-penetration",
        "final-samples"},
       {"render", "overwrite", "quiet", "verbose", "free-height", "free-rest", "independent",
        "support-fits-resting", "carry-hanging", "hang-held-region",
        "open-space-inside-open-meshes", "slide-ignores-resting", "hang-held-part", "hang-free",
        "hang-fit-judged", "prior-starts"}},
  };
}

class CliOptionsTest : public ::testing::Test {
protected:
  /** `pcl_ibs ARGS` (stdout discarded); its exit code, its stderr in `err`. */
  int run(const std::string& args, std::string& err) const {
    return pcl_ibs_test::runCli(pcl_ibs_test::cliPath(), args,
                                (scratch_.path() / "err.txt").string(), err);
  }

  pcl_ibs_test::ScratchDir scratch_{"cli_options"};
};

// One run a command (each run loads the tool): every option given, the valued ones with a
// value, then --help. A name the parser did not know would be an error line instead of the help
// (on stdout), and so would the last switch taken as valued (it swallows --help; the command then
// runs and fails on its arguments). Which takes a value was checked once against the lists too,
// when they were replaced (docs/library.md).
TEST_F(CliOptionsTest, EveryCommandTakesItsOptionsAsBefore) {
  for (const auto& c : commands()) {
    std::string args = c.command, err;
    for (const auto& name : c.valued)
      args += " --" + name + " 1";
    for (const auto& name : c.flags)
      args += " --" + name;
    EXPECT_EQ(run(args + " --help", err), 0) << args << ": " << err;
    EXPECT_EQ(err, "") << args;
  }
}

TEST_F(CliOptionsTest, AnUnknownOptionIsRefusedInOneLine) {
  for (const char* command : {"compute", "classify", "index add", "motion describe"}) {
    std::string err;
    EXPECT_EQ(run(std::string(command) + " --no-such-option 1", err), 2) << command;
    EXPECT_EQ(err,
              "pcl_ibs " + std::string(command) + ": error: unknown option --no-such-option\n");
  }
}

} // namespace
