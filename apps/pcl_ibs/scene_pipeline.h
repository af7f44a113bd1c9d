#pragma once
// What the subcommands that start from a scene share: its options, parsed into the library's
// parameters, and the library's load -> prepare (pcl/ibs/analysis/scene_preparation.h: segment an
// unlabelled scan) -> sample -> IBS, with a progress line a stage.
#include "options.h"

#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/filters/tabletop_segmentation.h>
#include <pcl/ibs/scene.h>
#include <pcl/ibs/scene_io.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace pcl_ibs_cli {

/** Progress on stderr: one line a stage, so a long run shows where it is. A stage's line holds
 * counts and fits a terminal; what each counted item was goes on indented lines below it, only
 * with --verbose (and into the command's summary JSON). */
class Progress {
public:
  explicit Progress(bool quiet, bool verbose = false);
  /** Quiet and verbose as the options --quiet and --verbose say. */
  explicit Progress(const Options& opt);
  /** Ends the current stage; returns its milliseconds. */
  double done(const char* what, const std::string& detail = "");
  /** A stage timed elsewhere (a library call that measured its own steps); returns ms. */
  double report(const char* what, double ms, const std::string& detail = "");
  /** One indented line under the last stage's, printed only when verbose. */
  void detail(const std::string& line) const;
  double total() const;

private:
  using Clock = std::chrono::steady_clock;
  bool quiet_, verbose_;
  Clock::time_point start_, stage_;
};

/** The options every scene-based subcommand takes (those sceneUsage documents). */
const OptionNames& sceneOptions();
/** A subcommand's usage text: its format with "%s" where the scene options' help goes (with
 * the up-axis options' first when with_up), stating the defaults the subcommand uses. */
std::string sceneUsage(const char* format, bool with_up = false,
                       const pcl::ibs::SceneIBSParameters& defaults = {});
/** --up and --up-from, for the subcommands whose descriptors depend on the up axis. */
const std::set<std::string>& upOptions();

/** One scene-based command's run: the scene options, the scene, its IBS. */
struct SceneRun {
  std::string scene_path;
  std::string label_scheme;        ///< as given (--label-scheme), for the summary
  pcl::ibs::SceneLoadOptions load; ///< --label-scheme and --unit (metres per unit of a cloud)
  bool split_touching = false;     ///< --split-touching (ScenePreparationParameters's)
  /** --samples, --seed, --keep-all-points, --refine-rounds, --sphere-scale over the library's
   * defaults (SceneIBSParameters). */
  pcl::ibs::SceneIBSParameters params;
  pcl::ibs::Scene scene;
  /** An unlabelled scan's clusters that were too small to be objects (merged or dropped). */
  std::vector<pcl::ibs::SmallCluster> small_clusters;
  pcl::ibs::SceneIBS result;
  nlohmann::json timings;

  const pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL>& ibs() const {
    return *result.surface;
  }
};

/** How a scene file is read, as --label-scheme and --unit say (UsageError on bad values): the
 * one parser of these options for every command. */
pcl::ibs::SceneLoadOptions parseLoadOptions(const Options& opt);
/** --split-touching on|off (default off; UsageError on other values). */
bool parseSplitTouching(const Options& opt);

/** Parses the scene options (UsageError on bad values); call before any output is written. */
std::unique_ptr<SceneRun> parseSceneOptions(const Options& opt);
/** The same for a command whose positional arguments hold more than the scene. */
std::unique_ptr<SceneRun> parseSceneOptions(const Options& opt, const std::string& scene_path);
/** Sets the sampling and IBS parameters the options give (and only those) in `sampling` and
 * `ibs`; UsageError on bad values. */
void applySceneOptions(const Options& opt, pcl::ibs::SceneSamplingParameters& sampling,
                       pcl::ibs::IBSParameters& ibs);

/** Loads the scene (segmenting an unlabelled scan) and computes its IBS; throws on failure
 * (one-line messages). */
void computeSceneIBS(SceneRun& run, Progress& progress);
/** The two halves of computeSceneIBS, for commands that check object names in between. */
void loadSceneObjects(SceneRun& run, Progress& progress);
/** loadSceneObjects, then the scene's up as --up / --up-from say (sceneUp): for the commands
 * whose descriptors or pictures depend on it. */
void loadSceneObjects(SceneRun& run, Progress& progress, const Options& up_options);
void computeLoadedSceneIBS(SceneRun& run, Progress& progress);

/** The up axis the options ask for: --up x,y,z, or --up-from OBJECT (the normal of the plane
 * fitted to that object, toward the others: the table of a tabletop scan), else the scene's.
 * UsageError on bad values; SceneError if the object has no plane. */
Eigen::Vector3f sceneUp(const Options& opt, const pcl::ibs::Scene& scene);

/** The scene object named `key`, or with label `key` when it is a number
 * (pcl::ibs::findSceneObject); UsageError if none. */
const pcl::ibs::SceneObject& findObject(const pcl::ibs::Scene& scene, const std::string& key);

} // namespace pcl_ibs_cli
