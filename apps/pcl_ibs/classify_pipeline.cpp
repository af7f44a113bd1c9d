#include "classify_commands.h"

#include "scene_pipeline.h"

#include <cmath>
#include <stdexcept>

namespace pcl_ibs_cli {

const std::set<std::string>& pipelineOptions() {
  static const std::set<std::string> o = {"model", "ibs-samples", "threads", "complete-support",
                                          "betti-hole-ratio"};
  return o;
}

pcl::ibs::RelationClassifier::Ptr loadModel(const Options& opt) {
  const std::string path = opt.get("model");
  if (path.empty())
    throw UsageError("--model M is required");
  auto model = std::make_shared<pcl::ibs::RelationClassifier>();
  if (!model->load(path))
    throw std::runtime_error(model->getLastError());
  return model;
}

pcl::ibs::SceneRelationPipeline scenePipeline(const Options& opt,
                                              const pcl::ibs::RelationClassifier::ConstPtr& model) {
  pcl::ibs::SceneRelationPipeline pipeline;
  pipeline.setClassifier(model);
  pcl::ibs::PairDescriptionParameters params = pipeline.getParameters();
  applySceneOptions(opt, params.sampling, params.ibs);
  params.relation.ibs_samples =
      opt.getCount("ibs-samples", params.relation.ibs_samples, 50000000UL);
  if (opt.has("seed"))
    params.relation.seed = params.sampling.seed;
  // Over the model's own value: the rule changes only the b1 of pairs whose IBS has a hole no
  // material passes through or a pinch, as a scan's open shells and grids make
  // (docs/scan_metrics.md says what a model trained without it gives).
  params.relation.betti_hole_rim_ratio =
      static_cast<float>(opt.getNumber("betti-hole-ratio", params.relation.betti_hole_rim_ratio));
  if (!(std::isfinite(params.relation.betti_hole_rim_ratio) &&
        params.relation.betti_hole_rim_ratio >= 0.f))
    throw UsageError("--betti-hole-ratio must be a finite number >= 0");
  pipeline.setParameters(params);
  pipeline.setNumberOfThreads(static_cast<unsigned>(opt.getCount("threads", 0, 1024)));
  if (opt.has("complete-support"))
    pipeline.setSupportCompletion(
        static_cast<std::uint32_t>(opt.getCount("complete-support", 1, 0xffffffffUL)));
  return pipeline;
}

} // namespace pcl_ibs_cli
