#pragma once
// The `pcl_ibs dataset` subcommands beside pairs (dataset.cpp dispatches): each parses its
// options into the generators' or the visualization's parameters, calls it, writes outputs.
#include "options.h"

namespace pcl_ibs_cli {

/** pcl_ibs dataset scenes: the seeded indoor scenes with ground-truth roles. */
int datasetScenes(const Options& opt);
/** Its usage lines, for pcl_ibs dataset --help. */
extern const char* kScenesUsage;

/** pcl_ibs dataset furniture: seeded new shapes for the synthesis experiments. */
int datasetFurniture(const Options& opt);
/** Its usage lines, for pcl_ibs dataset --help. */
extern const char* kFurnitureUsage;

/** pcl_ibs dataset scans: simulated Kinect tabletop scans with their support truth. */
int datasetScans(const Options& opt);
/** Its usage lines, for pcl_ibs dataset --help. */
extern const char* kScansUsage;

/** pcl_ibs dataset pictures: a contact sheet of the first pairs of every class. */
int datasetPictures(const Options& opt);

} // namespace pcl_ibs_cli
