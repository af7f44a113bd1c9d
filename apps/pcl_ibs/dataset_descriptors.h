#pragma once
// What the classify subcommands share: the descriptor options, a data set's descriptors with a
// progress bar, and training with one.
#include "options.h"

#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/relation_extraction.h>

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

/** A data set's described pairs and how they were obtained. */
struct LabelledDescriptors : pcl::ibs::LabelledDescriptors {
  double milliseconds = 0.0;
  std::size_t computed = 0, from_cache = 0;
};

/** Every pair's descriptor (cached in the data set), with a progress bar. Pairs that fail are
 * reported on stderr and left out; a data set with none left is an error. */
LabelledDescriptors describeDatasetWithProgress(const std::string& dir, const DescriptorOptions& o,
                                                bool quiet);

/** classifier.train with a progress bar over the grid search's trainings. */
bool trainWithProgress(pcl::ibs::RelationClassifier& classifier,
                       const std::vector<pcl::ibs::RelationDescriptor>& descriptors,
                       const std::vector<int>& labels, bool quiet,
                       pcl::ibs::GridSearchResult& search);

} // namespace pcl_ibs_cli
