#pragma once
/**
 * \file parallel_for.h
 * Runs independent jobs (object pairs of a data set, cells x folds of a grid search) on a few
 * std::threads. Nothing to link, no OpenMP runtime, and an exception thrown by a job reaches the
 * caller instead of terminating the process.
 */
#include <cstddef>
#include <functional>

namespace pcl {
namespace ibs {

/** std::thread::hardware_concurrency(), at least 1; `requested` when it is not 0. */
unsigned effectiveThreads(unsigned requested);

/**
 * Calls job(i) for every i in [0, n), on min(n, effectiveThreads(threads)) threads; each thread
 * takes the next unclaimed index, so uneven jobs balance. Returns when all are done. If a job
 * throws, no new job starts and the first exception is rethrown here.
 */
void parallelFor(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& job);

} // namespace ibs
} // namespace pcl
