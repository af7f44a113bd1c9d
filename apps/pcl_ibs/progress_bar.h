#pragma once
// A progress bar on stderr for the long loops (data set writing, feature extraction, grid
// search): redrawn in place on a terminal, one line per 10 % otherwise (logs, CI), silent when
// quiet.
#include <chrono>
#include <cstddef>
#include <string>

namespace pcl_ibs_cli {

class ProgressBar {
public:
  ProgressBar(std::string what, bool quiet);
  /** done of total units; cheap to call often (redraws at most every 0.1 s). */
  void update(std::size_t done, std::size_t total);
  /** Ends the bar with a summary line; returns the milliseconds since construction. */
  double finish(const std::string& detail);

private:
  using Clock = std::chrono::steady_clock;
  std::string what_;
  bool quiet_, terminal_;
  Clock::time_point start_, last_draw_;
  int last_decile_ = -1;
  bool drawn_ = false;
};

} // namespace pcl_ibs_cli
