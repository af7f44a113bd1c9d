#pragma once
// What `classify predict` and `classify scans` share: the model, and the scene pipeline set up
// from it and the options, so a scan is described the same way by both.
#include "options.h"

#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/scene_relation_pipeline.h>

#include <set>
#include <string>

namespace pcl_ibs_cli {

/** The options scenePipeline reads beyond the scene options. */
const std::set<std::string>& pipelineOptions();

/** The model of --model (UsageError if none is given; std::runtime_error if it cannot be read). */
pcl::ibs::RelationClassifier::Ptr loadModel(const Options& opt);

/** A pipeline classifying with `model`, describing as its training pairs were described unless
 * the options say otherwise (--samples, --seed, --ibs-samples, ...), with --threads and
 * --complete-support LABEL. */
pcl::ibs::SceneRelationPipeline scenePipeline(const Options& opt,
                                              const pcl::ibs::RelationClassifier::ConstPtr& model);

} // namespace pcl_ibs_cli
