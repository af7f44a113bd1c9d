#include "scf_inputs.h"

#include <pcl/ibs/filters/open_space_sampling.h>
#include <pcl/ibs/scene_io.h>

namespace pcl_ibs_cli {

void checkQueryPointOptions(const Options& opt) {
  if (opt.has("points") == opt.has("open-space"))
    throw UsageError("give the query points: --points P.pcd or --open-space N");
  if (opt.has("open-space") &&
      opt.getCount("open-space", 0, pcl::ibs::OpenSpaceSampling::kMaxSamples) == 0)
    throw UsageError("--open-space must be at least 1");
  opt.getCount("seed", 0, 0xffffffffUL);
}

pcl::ibs::Scene loadSCFObjects(const Options& opt, const SceneRun& run) {
  pcl::ibs::Scene scene = pcl::ibs::loadObjectScene(run.scene_path, run.load);
  if (opt.has("object")) {
    const pcl::ibs::SceneObject only = findObject(scene, opt.get("object"));
    scene.objects = {only};
  }
  return scene;
}

pcl::ibs::ShapeCoverage::Points queryPoints(const Options& opt, const pcl::ibs::Scene& scene) {
  if (opt.has("points"))
    return pcl::ibs::loadQueryPoints(opt.get("points"));
  return pcl::ibs::openSpaceQueryPoints(
      scene, opt.getCount("open-space", 0),
      static_cast<unsigned>(opt.getCount("seed", 0, 0xffffffffUL)));
}

} // namespace pcl_ibs_cli
