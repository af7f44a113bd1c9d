#pragma once
// What the classify subcommands share (classify.cpp dispatches): the descriptor options, a data
// set's descriptors and training with a progress bar (dataset_descriptors.cpp), the model and
// the scene pipeline set up from it (classify_pipeline.cpp), and the subcommands report
// (classify_report.cpp) and scans (classify_scans.cpp).
#include "options.h"

#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/analysis/relation_report.h>
#include <pcl/ibs/analysis/scene_relation_pipeline.h>

#include <set>
#include <string>
#include <vector>

namespace pcl_ibs_cli {

struct DescriptorOptions {
  pcl::ibs::PairDescriptionParameters pipeline;
  unsigned threads = 0;
};

/** --samples, --ibs-samples, --seed, --layout-samples over the library's defaults
 * (PairDescriptionParameters); --threads. With `layout` (a feature set that needs the layout
 * part) --layout-samples defaults to pcl::ibs::kDefaultLayoutSamples and 0 is refused. */
DescriptorOptions parseDescriptorOptions(const Options& opt, bool layout = false);

/** Whether feature set `set` has the layout part (features/ibs_layout.h). */
bool needsLayout(pcl::ibs::FeatureSet set);

/** Every pair's descriptor (cached in the data set), with a progress bar. Pairs that fail are
 * reported on stderr and left out; a data set with none left is an error. */
pcl::ibs::DescribedDataset describeDatasetWithProgress(const std::string& dir,
                                                       const DescriptorOptions& o, bool quiet);

/** classifier.train with a progress bar over the grid search's trainings. */
bool trainWithProgress(pcl::ibs::RelationClassifier& classifier,
                       const std::vector<pcl::ibs::RelationDescriptor>& descriptors,
                       const std::vector<int>& labels, bool quiet,
                       pcl::ibs::GridSearchResult& search);

/** The options scenePipeline reads beyond the scene options. */
const std::set<std::string>& pipelineOptions();

/** The model of --model (UsageError if none is given; std::runtime_error if it cannot be read). */
pcl::ibs::RelationClassifier::Ptr loadModel(const Options& opt);

/** A pipeline classifying with `model`, describing as its training pairs were described unless
 * the options say otherwise (--samples, --seed, --ibs-samples, ...), with --threads and
 * --complete-support LABEL: `classify predict` and `classify scans` describe a scan alike. */
pcl::ibs::SceneRelationPipeline scenePipeline(const Options& opt,
                                              const pcl::ibs::RelationClassifier::ConstPtr& model);

/** pcl_ibs classify report: thesis tables 4.2 and 4.3, or the benchmark on honest data sets. */
int report(const Options& opt, const pcl::ibs::GridSearchParameters& grid);

/** The options `classify scans` takes beyond the scene options. */
const std::set<std::string>& scansOptions();

/** pcl_ibs classify scans: a model's support relations on labelled tabletop scans, scored
 * against the support read from each scan's ground-truth segmentation (support_relations.h). */
int scans(const Options& opt);

} // namespace pcl_ibs_cli
