#pragma once
// parallelFor over a range cut into chunks, for core's loops over many small items (the surface
// test's IBS vertices, the CGAL extraction's cells and sites). Private to core.
#include <pcl/ibs/parallel_for.h>

#include <algorithm>
#include <cstddef>

namespace pcl {
namespace ibs {
namespace detail {

/**
 * job(begin, end, c) for the c-th chunk [begin, end) of [0, n), `chunk` items each (the last may
 * be shorter), on `threads` threads (0: every core), so parallelFor's per-job cost stays
 * negligible. A job that writes only to its chunk's own slots gives the same result on any
 * number of threads.
 */
template <typename Job>
void parallelForChunks(std::size_t n, std::size_t chunk, unsigned threads, Job&& job) {
  chunk = std::max<std::size_t>(chunk, 1);
  parallelFor((n + chunk - 1) / chunk, threads,
              [&](std::size_t c) { job(c * chunk, std::min(n, (c + 1) * chunk), c); });
}

} // namespace detail
} // namespace ibs
} // namespace pcl
