#pragma once
/**
 * \file pair_dataset_report.h
 * What `pcl_ibs dataset pairs` says of a generated pair data set: the thesis's share of complex
 * pairs a data set of any size gets by default, and the counts of its progress line.
 */
#include <pcl/ibs/generators/pair_dataset.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The complex pairs (classes 1-5) a thesis data set of `count` pairs has at least by
 * default: the thesis's share, 92 in 1381, but one for each complex class (5), and never more
 * than `count`.
 * \param[in] count the data set's pairs
 * \return the min_complex of generatePairDataset */
std::size_t defaultComplexPairs(std::size_t count);

/** \brief The counts of a thesis data set: "N pairs, C complex, K classes".
 * \param[in] pairs the generated pairs (generatePairDataset)
 * \return the line */
std::string pairDatasetCounts(const std::vector<PairSample>& pairs);

/** \brief The counts of an honest data set: "N pairs, H of them in hard-negative groups".
 * \param[in] pairs the generated pairs (generateHonestPairDataset)
 * \return the line */
std::string honestDatasetCounts(const std::vector<PairSample>& pairs);

} // namespace ibs
} // namespace pcl
