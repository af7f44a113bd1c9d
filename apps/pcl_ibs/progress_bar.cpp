#include "progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace pcl_ibs_cli {

ProgressBar::ProgressBar(std::string what, bool quiet)
    : what_(std::move(what)), quiet_(quiet), terminal_(isatty(STDERR_FILENO) != 0),
      start_(Clock::now()), last_draw_(start_ - std::chrono::seconds(1)) {}

void ProgressBar::update(std::size_t done, std::size_t total) {
  if (quiet_ || total == 0)
    return;
  const double share = static_cast<double>(done) / static_cast<double>(total);
  const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  if (terminal_) {
    const auto now = Clock::now();
    if (done < total && now - last_draw_ < std::chrono::milliseconds(100))
      return;
    last_draw_ = now;
    constexpr int width = 30;
    const int filled = static_cast<int>(share * width);
    std::fprintf(stderr, "\r[pcl_ibs] %-10s [%s%s] %3.0f%% %zu/%zu %.1f s", what_.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
                 100.0 * share, done, total, seconds);
    std::fflush(stderr);
    drawn_ = true;
  } else {
    // Logs get a line per 10 %, and only once a job has run a while: a short one shows just
    // its summary line.
    const int decile = static_cast<int>(share * 10.0);
    if (decile == last_decile_ || seconds < 2.0)
      return;
    last_decile_ = decile;
    std::fprintf(stderr, "[pcl_ibs] %-10s %3d%% %zu/%zu %.1f s\n", what_.c_str(), decile * 10, done,
                 total, seconds);
  }
}

double ProgressBar::finish(const std::string& detail) {
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  if (quiet_)
    return ms;
  if (drawn_)
    std::fputc('\n', stderr);
  std::fprintf(stderr, "[pcl_ibs] %-10s %8.0f ms  %s\n", what_.c_str(), ms, detail.c_str());
  return ms;
}

} // namespace pcl_ibs_cli
