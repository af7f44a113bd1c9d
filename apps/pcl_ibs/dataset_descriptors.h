#pragma once
// What the classify subcommands share: the descriptor options, a data set's descriptors with a
// progress bar, and training with one.
#include "options.h"

#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/relation_extraction.h>

#include <map>
#include <string>
#include <vector>

namespace pcl_ibs_cli {

struct DescriptorOptions {
  pcl::ibs::PairDescriptionParameters pipeline;
  unsigned threads = 0;
};

/** --samples (per object, default 1000), --ibs-samples (1000), --seed (1), --threads. */
DescriptorOptions parseDescriptorOptions(const Options& opt);
/** The options as model metadata, and back (missing keys keep the defaults). */
std::map<std::string, std::string> descriptorMetadata(const DescriptorOptions& o);
DescriptorOptions descriptorOptionsFromMetadata(const std::map<std::string, std::string>& m);

struct LabelledDescriptors {
  std::vector<pcl::ibs::RelationDescriptor> descriptors; ///< the pairs that could be described
  std::vector<int> labels;                               ///< their class ids
  std::vector<bool> complex;                             ///< their complex flags
  std::vector<std::string> class_names;                  ///< the index's, class 1 first
  long long seed = -1;                                   ///< the data set's generator seed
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
