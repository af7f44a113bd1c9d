#pragma once
/**
 * \file progress.h
 * How the long analysis jobs report progress to a caller (a progress bar, a log).
 */
#include <cstddef>
#include <functional>

namespace pcl {
namespace ibs {

/** Called with (units done, units in all) as work finishes; possibly from worker threads, but
 * never concurrently. An empty function is not called. */
using ProgressCallback = std::function<void(std::size_t, std::size_t)>;

} // namespace ibs
} // namespace pcl
