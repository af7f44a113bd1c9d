#pragma once
// pcl_ibs classify report on a data set of the honest generator: the benchmark of issue 8
// (relation_benchmark.h) as tables, instead of thesis tables 4.2 / 4.3.
#include "dataset_descriptors.h"

#include <pcl/ibs/analysis/relation_classifier.h>

#include <string>

namespace pcl_ibs_cli {

/** Runs the benchmark on `data` (described from `dataset`), writes DIR/benchmark.md and
 * DIR/benchmark.json and prints the tables. */
int benchmarkReport(const std::string& dataset, const LabelledDescriptors& data,
                    const std::string& dir, const pcl::ibs::GridSearchParameters& grid, bool quiet);

/** Whether the data set records groups (the honest generator's), so report runs the benchmark. */
bool recordsGroups(const std::string& dataset);

} // namespace pcl_ibs_cli
