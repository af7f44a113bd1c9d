#pragma once
/**
 * \file dataset_features.h
 * The relationship descriptors of every pair of a pair data set (pair_dataset.h), computed once,
 * in parallel over pairs, and cached beside the data.
 *
 * The cache is `<dataset>/features.cache.json`. It is keyed by a descriptor format version,
 * parametersKey() and the contents of index.json (so a regenerated data set invalidates it; the
 * scene and mesh files themselves are not hashed: edit a pair by hand and delete the cache), and
 * stores every descriptor (with the box baselines of box_baseline.h, computed from the objects'
 * full geometry; a cache without them has them added) with float round-trip precision: a descriptor
 * read from it equals the one computed, bit for bit. A cache with another key is replaced;
 * writePairDataset deletes it with the pairs it belonged to.
 */
#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/features/relation_descriptor.h>
#include <pcl/ibs/generators/pair_dataset.h>
#include <pcl/ibs/progress.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

struct DatasetFeatures {
  PairIndex index;
  /** Parallel to index.pairs; empty for a failed pair. */
  std::vector<RelationDescriptor> descriptors;
  /** "<scene file>: <reason>" for every pair whose descriptor could not be computed. */
  std::vector<std::string> failed;
  std::size_t from_cache = 0; ///< descriptors read from the cache
  std::size_t computed = 0;   ///< descriptors computed now
  double milliseconds = 0.0;
  /** Set when the cache could not be written (the descriptors are fine). */
  std::string cache_warning;
};

/**
 * The descriptor of object "a" with respect to object "b" for every pair of the data set in
 * `dir`, on `threads` threads (0 = all cores; each pair's shape loop then runs on one). Cached
 * pairs are read, the rest computed and the cache rewritten (atomically, by rename; if that
 * fails, cache_warning says so and the result is still complete). A pair that fails is listed
 * in `failed` (and not cached), the others go on.
 *
 * \throws std::runtime_error if the index cannot be read.
 */
DatasetFeatures describeDataset(const std::string& dir, const PairDescriptionParameters& params,
                                unsigned threads, const ProgressCallback& progress = {});

/** The pairs of a described data set that have a descriptor, with their classes: what a
 * classifier trains on. */
struct LabelledDescriptors {
  std::vector<RelationDescriptor> descriptors;
  std::vector<int> labels;   ///< class ids, parallel to descriptors
  std::vector<bool> complex; ///< complex-relation flags (classes 1-5), parallel
  /** Parallel: the pair's group (PairIndexEntry::group; a pair without one is its own group,
   * "pair:<scene file>"), shape family, size and hard-negative kind (empty / 0 when the index
   * does not say). */
  std::vector<std::string> groups, families, hard;
  std::vector<float> sizes;
  /** Parallel: where objects a and b come from ("primitive" or the mesh file "category/name",
   * PairIndexEntry::source_a / source_b); empty strings when the index does not say. */
  std::vector<std::string> sources_a, sources_b;
  std::vector<std::string> class_names; ///< the index's, class 1 first
  long long seed = -1;                  ///< the data set's generator seed (-1 unknown)
};

/** The described pairs of `features` (the failed ones left out).
 * \throws std::runtime_error if no pair could be described. */
LabelledDescriptors labelledDescriptors(const DatasetFeatures& features);

} // namespace ibs
} // namespace pcl
