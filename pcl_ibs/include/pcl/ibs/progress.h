#pragma once
/**
 * \file progress.h
 * How the long jobs report progress to a caller (a progress bar, a log), and time their steps.
 */
#include <chrono>
#include <cstddef>
#include <functional>

namespace pcl {
namespace ibs {

/** Called with (units done, units in all) as work finishes; possibly from worker threads, but
 * never concurrently. An empty function is not called. */
using ProgressCallback = std::function<void(std::size_t, std::size_t)>;

/** Milliseconds of steady-clock time since `start`: how the long jobs time their steps. */
inline double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

} // namespace ibs
} // namespace pcl
