#include "classify_pipeline.h"

#include "scene_pipeline.h"

#include <stdexcept>

namespace pcl_ibs_cli {

const std::set<std::string>& pipelineOptions() {
  static const std::set<std::string> o = {"model", "ibs-samples", "threads", "complete-support"};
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
  pipeline.setParameters(params);
  pipeline.setNumberOfThreads(static_cast<unsigned>(opt.getCount("threads", 0, 1024)));
  if (opt.has("complete-support"))
    pipeline.setSupportCompletion(
        static_cast<std::uint32_t>(opt.getCount("complete-support", 1, 0xffffffffUL)));
  return pipeline;
}

} // namespace pcl_ibs_cli
