#pragma once
// pcl_ibs dataset pictures: a contact sheet of the first pairs of every class.
#include "options.h"

namespace pcl_ibs_cli {

int datasetPictures(const Options& opt);

} // namespace pcl_ibs_cli
